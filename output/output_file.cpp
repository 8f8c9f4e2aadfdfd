#include "output/output_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace snake::out {

namespace fs = std::filesystem;

namespace {

std::string errno_text(const std::string& what, int e) { return what + ": " + std::strerror(e); }

bool same_file(const struct stat& a, const struct stat& b) { return a.st_dev == b.st_dev && a.st_ino == b.st_ino; }

// The process's umask, read without changing it (umask(2) would, for every thread).
mode_t current_umask() {
    std::ifstream status("/proc/self/status");
    std::string line;
    while (std::getline(status, line))
        if (line.rfind("Umask:", 0) == 0) return static_cast<mode_t>(std::strtoul(line.c_str() + 6, nullptr, 8));
    return 022;
}

// "dir" and "name" of an output path ("a/b.csv" -> "a", "b.csv"; "b.csv" -> ".", "b.csv").
std::pair<std::string, std::string> split(const std::string& path) {
    const fs::path p(path);
    std::string dir = p.parent_path().string();
    return {dir.empty() ? std::string(".") : dir, p.filename().string()};
}

void sync_dir(const std::string& dir) {
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) return;
    ::fsync(fd);  // best effort: some file systems refuse fsync on a directory
    ::close(fd);
}

// True if `dir` (a stat) is `path` or one of its ancestors, by device and inode.
bool contains(const struct stat& dir, const std::string& path) {
    std::error_code ec;
    fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    if (ec) return false;
    for (;;) {
        struct stat s;
        if (::stat(p.c_str(), &s) == 0 && same_file(s, dir)) return true;
        if (!p.has_relative_path()) return false;
        p = p.parent_path();
    }
}

}  // namespace

void write_fully(int fd, const char* bytes, std::size_t n, const std::string& what) {
    while (n > 0) {
        const ssize_t w = ::write(fd, bytes, n);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw IoError(errno_text("cannot write " + what, errno));
        }
        bytes += w;
        n -= static_cast<std::size_t>(w);
    }
}

std::string output_problem(const std::string& output, const std::vector<std::string>& inputs, OutputKind kind) {
    if (output.empty()) return "-o: an empty name; give a file name";
    if (output == "-")
        return "'-' (standard output) is no output this command writes to (only export -o - does: the same as no -o); "
               "give a file name";
    const auto [dir, name] = split(output);
    if (kind == OutputKind::file && (name.empty() || name == "." || name == ".."))
        return "-o " + output + " is a directory (the name ends in /); give a file name";
    struct stat sd;
    if (::stat(dir.c_str(), &sd) != 0 || !S_ISDIR(sd.st_mode))
        return "-o " + output + ": the directory " + dir + " does not exist";
    if (::access(dir.c_str(), W_OK) != 0) return "-o " + output + ": the directory " + dir + " is not writable";
    struct stat so;
    if (::stat(output.c_str(), &so) != 0) {
        struct stat sl;
        if (::lstat(output.c_str(), &sl) == 0 && kind == OutputKind::directory)
            return "-o " + output + " is a dangling symlink; give a new directory";
        return {};  // nothing there (or a dangling symlink, which the rename replaces)
    }
    for (const std::string& in : inputs) {
        struct stat si;
        if (::stat(in.c_str(), &si) == 0 && same_file(si, so))
            return "-o " + output + " is the input " + in + "; refusing to overwrite it";
    }
    if (kind == OutputKind::file) {
        if (S_ISDIR(so.st_mode)) return "-o " + output + " is a directory; give a file name";
        if (!S_ISREG(so.st_mode)) return "-o " + output + " is not a regular file (a device, pipe or socket); give a file name";
        return {};
    }
    struct stat sl;
    if (::lstat(output.c_str(), &sl) == 0 && S_ISLNK(sl.st_mode))
        return "-o " + output + " is a symlink; give the directory itself or a new one";
    if (!S_ISDIR(so.st_mode)) return "-o " + output + " exists and is not a directory";
    for (const std::string& in : inputs)
        if (contains(so, in)) return "-o " + output + " holds the input " + in + "; refusing to replace it";
    if (contains(so, ".")) return "-o " + output + " is the working directory or holds it; give another directory";
    return {};
}

void check_output(const std::string& output, const std::vector<std::string>& inputs, OutputKind kind) {
    const std::string why = output_problem(output, inputs, kind);
    if (!why.empty()) throw OutputRefused(why);
}

void check_new_output(const std::string& output, const std::vector<std::string>& inputs, bool force,
                      const std::vector<std::string>& others) {
    check_output(output, inputs, OutputKind::file);
    std::error_code ec;
    const fs::path mine = fs::absolute(output, ec).lexically_normal();
    for (const std::string& other : others) {
        if (other.empty() || other == "-") continue;
        std::error_code e1, e2;
        const bool same = fs::absolute(other, e1).lexically_normal() == mine || fs::equivalent(output, other, e2);
        if (same) throw OutputRefused(output + " is named for two outputs of one command (" + other + "): two outputs are never one file");
    }
    struct stat st;
    if (::lstat(output.c_str(), &st) == 0 && !force) throw OutputRefused(output + " exists (use --force to overwrite)");
}

OutputFile::OutputFile(std::string path, const std::vector<std::string>& inputs) : path_(std::move(path)) {
    check_output(path_, inputs, OutputKind::file);
    const auto [dir, name] = split(path_);
    std::string tmpl = dir + "/." + name + ".XXXXXX.partial";
    fd_ = ::mkostemps(tmpl.data(), 8, O_CLOEXEC);  // O_CREAT | O_EXCL, mode 0600
    if (fd_ < 0) throw IoError(errno_text("cannot create a temporary file in " + dir, errno));
    temp_ = tmpl;
    ::fchmod(fd_, 0666 & ~current_umask());
}

OutputFile::~OutputFile() {
    if (fd_ >= 0) ::close(fd_);
    if (!committed_ && !temp_.empty()) ::unlink(temp_.c_str());
}

void OutputFile::commit() {
    const std::string text = text_.str();
    write_fully(fd_, text.data(), text.size(), path_);
    if (::fsync(fd_) != 0) throw IoError(errno_text("cannot write " + path_, errno));
    const int fd = fd_;
    fd_ = -1;
    if (::close(fd) != 0) throw IoError(errno_text("cannot write " + path_, errno));
    if (::rename(temp_.c_str(), path_.c_str()) != 0) throw IoError(errno_text("cannot rename " + temp_ + " to " + path_, errno));
    committed_ = true;
    sync_dir(split(path_).first);
}

OutputDir::OutputDir(std::string path, const std::vector<std::string>& inputs, std::string marker)
    : marker_(std::move(marker)) {
    while (path.size() > 1 && path.back() == '/') path.pop_back();  // "report/" -> "report"
    path_ = fs::path(path).lexically_normal().string();
    while (path_.size() > 1 && path_.back() == '/') path_.pop_back();
    check_output(path_, inputs, OutputKind::directory);
    std::error_code ec;
    if (fs::exists(path_, ec) && !fs::is_empty(path_, ec) && !fs::is_regular_file(fs::symlink_status(fs::path(path_) / marker_)))
        throw OutputRefused(path_ + " exists and is not a snakesweep report (no " + marker_ +
                            "); give a new or empty directory");
    const auto [dir, name] = split(fs::absolute(path_).lexically_normal().string());
    std::string tmpl = dir + "/." + name + ".XXXXXX";
    if (!::mkdtemp(tmpl.data())) throw IoError(errno_text("cannot create a temporary directory in " + dir, errno));
    temp_ = tmpl;
}

OutputDir::~OutputDir() {
    if (!committed_ && !temp_.empty()) {
        std::error_code ignored;
        fs::remove_all(temp_, ignored);  // ours: made by mkdtemp
    }
}

std::size_t OutputDir::write(const std::string& name, const std::string& text) {
    const fs::path p = fs::path(temp_) / name;
    if (p.parent_path() != fs::path(temp_) && ::mkdir(p.parent_path().c_str(), 0777) != 0 && errno != EEXIST)
        throw IoError(errno_text("cannot create " + p.parent_path().string(), errno));
    const int fd = ::open(p.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0666);
    if (fd < 0) throw IoError(errno_text("cannot create " + p.string(), errno));
    try {
        write_fully(fd, text.data(), text.size(), p.string());
        if (::fsync(fd) != 0) throw IoError(errno_text("cannot write " + p.string(), errno));
    } catch (...) {
        ::close(fd);
        throw;
    }
    if (::close(fd) != 0) throw IoError(errno_text("cannot write " + p.string(), errno));
    return text.size();
}

void OutputDir::commit() {
    ::chmod(temp_.c_str(), 0777 & ~current_umask());
    sync_dir(temp_);
    const auto [dir, name] = split(fs::absolute(path_).lexically_normal().string());
    std::string aside;
    struct stat st;
    if (::lstat(path_.c_str(), &st) == 0) {  // still empty or an earlier report (checked again)
        std::error_code ec;
        if (!S_ISDIR(st.st_mode) ||
            (!fs::is_empty(path_, ec) && !fs::is_regular_file(fs::symlink_status(fs::path(path_) / marker_))))
            throw OutputRefused(path_ + " changed while the report was written; it is left as it is");
        std::string tmpl = dir + "/." + name + ".old.XXXXXX";
        if (!::mkdtemp(tmpl.data())) throw IoError(errno_text("cannot create a temporary directory in " + dir, errno));
        aside = tmpl;
        if (::rename(path_.c_str(), aside.c_str()) != 0) {
            const int e = errno;
            ::rmdir(aside.c_str());
            throw IoError(errno_text("cannot move the earlier " + path_ + " aside", e));
        }
    }
    if (::rename(temp_.c_str(), path_.c_str()) != 0) {
        const int e = errno;
        if (!aside.empty()) ::rename(aside.c_str(), path_.c_str());
        throw IoError(errno_text("cannot rename " + temp_ + " to " + path_, e));
    }
    committed_ = true;
    sync_dir(dir);
    if (!aside.empty()) {
        std::error_code ignored;
        fs::remove_all(aside, ignored);  // the earlier report, moved aside by us
    }
}

std::string finish_stdout() {
    errno = 0;
    std::cout.flush();  // synchronized with stdio: this flushes stdout, and may fail first
    int e = errno;
    bool failed = !std::cout;
    if (std::fflush(stdout) != 0) {
        failed = true;
        if (errno != 0) e = errno;
    }
    failed = failed || std::ferror(stdout);
    if (!failed) return {};
    if (e == EPIPE) return {};
    return std::strerror(e != 0 ? e : EIO);
}

}  // namespace snake::out
