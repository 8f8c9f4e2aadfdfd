#include "output/atomic_file.hpp"

#include "base/fnv1a.hpp"
#include "base/memory_limit.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

namespace snake::out {

namespace {

// Journal layout (native byte order; a journal never leaves the machine that wrote it
// except together with its file):
//   header   "SNKJRNL1", u64 original size, u64 region count, u64 FNV-1a of the 24 bytes before
//   regions  u64 offset, u64 bytes, the original bytes                     (region count times)
//   trailer  u64 FNV-1a of all region bytes (offsets and lengths included), "SNKJEND1"
constexpr char kHeadMagic[8] = {'S', 'N', 'K', 'J', 'R', 'N', 'L', '1'};
constexpr char kTailMagic[8] = {'S', 'N', 'K', 'J', 'E', 'N', 'D', '1'};
constexpr std::size_t kHeaderBytes = 32, kTrailerBytes = 16;

std::string errno_text(const std::string& what, const std::string& path) {
    return "cannot " + what + " " + path + ": " + std::strerror(errno);
}

void write_all(int fd, const void* data, std::size_t n, std::uint64_t offset, const std::string& path) {
    const auto* p = static_cast<const unsigned char*>(data);
    while (n > 0) {
        const ssize_t w = ::pwrite(fd, p, n, static_cast<off_t>(offset));
        if (w < 0 && errno == EINTR) continue;
        if (w < 0) throw IoError(errno_text("write", path));
        if (w == 0) {
            errno = EIO;
            throw IoError(errno_text("write", path));
        }
        p += w;
        n -= static_cast<std::size_t>(w);
        offset += static_cast<std::uint64_t>(w);
    }
}

// Reads exactly n bytes or up to the end of the file; returns the count read.
std::size_t read_all(int fd, void* out, std::size_t n, std::uint64_t offset, const std::string& path) {
    auto* p = static_cast<unsigned char*>(out);
    std::size_t got = 0;
    while (got < n) {
        const ssize_t r = ::pread(fd, p + got, n - got, static_cast<off_t>(offset + got));
        if (r < 0 && errno == EINTR) continue;
        if (r < 0) throw IoError(errno_text("read", path));
        if (r == 0) break;
        got += static_cast<std::size_t>(r);
    }
    return got;
}

void sync_fd(int fd, const std::string& path) {
    while (::fdatasync(fd) != 0)
        if (errno != EINTR) throw IoError(errno_text("sync", path));
}

void resize_fd(int fd, std::uint64_t size, const std::string& path) {
    while (::ftruncate(fd, static_cast<off_t>(size)) != 0)
        if (errno != EINTR) throw IoError(errno_text("resize", path));
}

// Makes a file's creation or removal in its directory durable.
void sync_directory_of(const std::string& path) {
    std::string dir = std::filesystem::path(path).parent_path().string();
    if (dir.empty()) dir = ".";
    const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    if (fd < 0) throw IoError(errno_text("open directory", dir));
    const int rc = ::fsync(fd);
    const int saved = errno;
    ::close(fd);
    errno = saved;
    if (rc != 0 && errno != EINVAL) throw IoError(errno_text("sync directory", dir));
}

void remove_journal(const std::string& journal) {
    if (::unlink(journal.c_str()) != 0 && errno != ENOENT) throw IoError(errno_text("remove", journal));
    sync_directory_of(journal);
}

void lock_fd(int fd, int how, const std::string& path) {
    while (::flock(fd, how) != 0)
        if (errno != EINTR) throw IoError(errno_text("lock", path));
}

struct Region {
    std::uint64_t offset = 0;
    std::vector<unsigned char> bytes;
};

struct Journal {
    bool valid = false;
    std::uint64_t original_size = 0;
    std::vector<Region> regions;
};

Journal parse_journal(const std::vector<unsigned char>& j) {
    Journal out;
    auto u64 = [&](std::size_t at) {
        std::uint64_t v;
        std::memcpy(&v, j.data() + at, 8);
        return v;
    };
    if (j.size() < kHeaderBytes + kTrailerBytes || std::memcmp(j.data(), kHeadMagic, 8) != 0) return out;
    Fnv1a head;
    head.add(j.data(), 24);
    if (head.value() != u64(24)) return out;
    out.original_size = u64(8);
    const std::uint64_t count = u64(16);
    std::size_t at = kHeaderBytes;
    Fnv1a body;
    for (std::uint64_t i = 0; i < count; ++i) {
        if (j.size() - at < 16 + kTrailerBytes) return out;
        const std::uint64_t off = u64(at), len = u64(at + 8);
        if (len > j.size() - at - 16 - kTrailerBytes) return out;
        body.add(j.data() + at, 16 + len);
        Region r;
        r.offset = off;
        r.bytes.assign(j.begin() + static_cast<long>(at + 16), j.begin() + static_cast<long>(at + 16 + len));
        out.regions.push_back(std::move(r));
        at += 16 + len;
    }
    if (j.size() - at != kTrailerBytes || u64(at) != body.value() || std::memcmp(j.data() + at + 8, kTailMagic, 8) != 0)
        return out;
    out.valid = true;
    return out;
}

// With the file's exclusive lock held: undoes an interrupted commit from its journal.
bool roll_back_locked(int fd, const std::string& path) {
    const std::string jpath = journal_path(path);
    const int jfd = ::open(jpath.c_str(), O_RDONLY | O_NOFOLLOW | O_CLOEXEC);
    if (jfd < 0) {
        if (errno == ENOENT) return false;
        if (errno == ELOOP) {  // not a journal this program wrote: the link goes, its target stays
            remove_journal(jpath);
            return false;
        }
        throw IoError(errno_text("open", jpath));
    }
    std::vector<unsigned char> bytes;
    struct stat st;
    if (::fstat(jfd, &st) == 0) {
        // Read whole into memory: one that is no regular file or larger than half the
        // machine's memory is not a journal this program wrote (it holds one commit's bytes).
        if (!S_ISREG(st.st_mode) || static_cast<std::uint64_t>(st.st_size) > memory_limit_bytes()) {
            ::close(jfd);
            throw IoError(jpath + ": not a journal of this program (" + std::to_string(st.st_size) +
                          " bytes, or not a regular file); move it away to open the file");
        }
        bytes.resize(static_cast<std::size_t>(st.st_size));
        bytes.resize(read_all(jfd, bytes.data(), bytes.size(), 0, jpath));
    }
    ::close(jfd);
    const Journal j = parse_journal(bytes);
    if (!j.valid) {  // the commit died before it touched the file
        remove_journal(jpath);
        return false;
    }
    for (const Region& r : j.regions) write_all(fd, r.bytes.data(), r.bytes.size(), r.offset, path);
    resize_fd(fd, j.original_size, path);
    sync_fd(fd, path);
    remove_journal(jpath);
    return true;
}

bool journal_exists(const std::string& path) {
    struct stat st;  // lstat: a dangling symlink is there too (and is removed, never followed)
    return ::lstat(journal_path(path).c_str(), &st) == 0;
}

}  // namespace

std::string journal_path(const std::string& path) { return path + "-journal"; }

bool recover_journal(const std::string& path) {
    if (!journal_exists(path)) return false;
    const int fd = ::open(path.c_str(), O_RDWR | O_CLOEXEC);
    if (fd < 0) {
        if (errno == ENOENT) {  // a journal without its file: nothing to restore
            remove_journal(journal_path(path));
            return false;
        }
        throw IoError(errno_text("open", path) +
                      " to roll back its interrupted commit (it has a journal; open it once with write permission)");
    }
    try {
        lock_fd(fd, LOCK_EX, path);
        const bool rolled = roll_back_locked(fd, path);
        ::close(fd);
        return rolled;
    } catch (...) {
        ::close(fd);
        throw;
    }
}

AtomicFile::AtomicFile(const std::string& path, Mode mode) : path_(path), mode_(mode) {
    if (mode != Mode::read) recover_journal(path);
    const int flags = mode == Mode::read ? O_RDONLY : O_RDWR | (mode == Mode::create ? O_CREAT : 0);
    fd_ = ::open(path.c_str(), flags | O_CLOEXEC, 0644);
    if (fd_ < 0) throw IoError(errno_text("open", path));
    try {
        if (mode == Mode::read) {
            // A shared lock: waits for a commit in progress. A journal seen under it is hot.
            for (;;) {
                lock_fd(fd_, LOCK_SH, path);
                if (!journal_exists(path)) break;
                lock_fd(fd_, LOCK_UN, path);
                recover_journal(path);
            }
        }
        struct stat st;
        if (::fstat(fd_, &st) != 0) throw IoError(errno_text("inspect", path));
        dev_ = static_cast<std::uint64_t>(st.st_dev);
        ino_ = static_cast<std::uint64_t>(st.st_ino);
        disk_size_ = low_water_ = size_ = static_cast<std::uint64_t>(st.st_size);
        if (mode == Mode::create) low_water_ = size_ = 0;
    } catch (...) {
        ::close(fd_);
        throw;
    }
}

AtomicFile::~AtomicFile() {
    if (fd_ >= 0) ::close(fd_);  // closing releases the lock
}

void AtomicFile::read(std::uint64_t offset, std::size_t bytes, void* out) const {
    auto* o = static_cast<unsigned char*>(out);
    std::memset(o, 0, bytes);
    const std::uint64_t end = offset + bytes;
    if (offset < low_water_) {
        const std::size_t n = static_cast<std::size_t>(std::min(end, low_water_) - offset);
        read_all(fd_, o, n, offset, path_);  // a short read leaves zeros
    }
    auto it = pending_.upper_bound(offset);
    if (it != pending_.begin()) --it;
    for (; it != pending_.end() && it->first < end; ++it) {
        const std::uint64_t a = std::max(offset, it->first), b = std::min(end, it->first + it->second.size());
        if (a < b) std::memcpy(o + (a - offset), it->second.data() + (a - it->first), static_cast<std::size_t>(b - a));
    }
}

void AtomicFile::write(std::uint64_t offset, std::size_t bytes, const void* data) {
    if (mode_ == Mode::read) throw IoError(path_ + " is open read-only");
    if (bytes == 0) return;
    const auto* p = static_cast<const unsigned char*>(data);
    const std::uint64_t end = offset + bytes;
    auto it = pending_.upper_bound(offset);
    if (it != pending_.begin()) {
        --it;
        if (it->first + it->second.size() <= offset) ++it;
    }
    while (it != pending_.end() && it->first < end) {  // cut what the new bytes cover
        const std::uint64_t a = it->first, b = a + it->second.size();
        std::vector<unsigned char> old = std::move(it->second);
        it = pending_.erase(it);
        pending_bytes_ -= old.size();
        if (a < offset) {
            pending_.emplace(a, std::vector<unsigned char>(old.begin(), old.begin() + static_cast<long>(offset - a)));
            pending_bytes_ += offset - a;
        }
        if (b > end) {
            pending_.emplace(end, std::vector<unsigned char>(old.begin() + static_cast<long>(end - a), old.end()));
            pending_bytes_ += b - end;
        }
    }
    // Sequential writes extend the extent before them.
    auto next = pending_.lower_bound(offset);
    if (next != pending_.begin()) {
        auto prev = std::prev(next);
        if (prev->first + prev->second.size() == offset) {
            prev->second.insert(prev->second.end(), p, p + bytes);
            pending_bytes_ += bytes;
            size_ = std::max(size_, end);
            return;
        }
    }
    pending_.emplace(offset, std::vector<unsigned char>(p, p + bytes));
    pending_bytes_ += bytes;
    size_ = std::max(size_, end);
}

void AtomicFile::truncate(std::uint64_t size) {
    if (mode_ == Mode::read) throw IoError(path_ + " is open read-only");
    if (size < size_) {
        auto it = pending_.lower_bound(size);
        if (it != pending_.begin()) {
            auto prev = std::prev(it);
            if (prev->first + prev->second.size() > size) {
                pending_bytes_ -= prev->second.size() - (size - prev->first);
                prev->second.resize(static_cast<std::size_t>(size - prev->first));
            }
        }
        while (it != pending_.end()) {
            pending_bytes_ -= it->second.size();
            it = pending_.erase(it);
        }
        low_water_ = std::min(low_water_, size);
    }
    size_ = size;
}

std::vector<AtomicFile::Range> AtomicFile::regions_to_restore() const {
    std::vector<Range> out;
    auto add = [&](std::uint64_t a, std::uint64_t b) {
        if (a >= b) return;
        if (!out.empty() && out.back().offset + out.back().bytes >= a)
            out.back().bytes = std::max(out.back().offset + out.back().bytes, b) - out.back().offset;
        else
            out.push_back({a, b - a});
    };
    for (const auto& [off, bytes] : pending_) {
        if (off >= low_water_) break;
        add(off, std::min<std::uint64_t>(off + bytes.size(), low_water_));
    }
    add(low_water_, disk_size_);
    return out;
}

void AtomicFile::write_journal(const std::vector<Range>& regions) {
    const std::string jpath = journal_path(path_);
    // Created anew, never through a symlink nor over a file that is there (a journal left by
    // a killed commit was rolled back or removed when the file was opened).
    const int jfd = ::open(jpath.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (jfd < 0) throw IoError(errno_text("create", jpath));
    try {
        unsigned char header[kHeaderBytes];
        const std::uint64_t count = regions.size();
        std::memcpy(header, kHeadMagic, 8);
        std::memcpy(header + 8, &disk_size_, 8);
        std::memcpy(header + 16, &count, 8);
        Fnv1a head;
        head.add(header, 24);
        const std::uint64_t hv = head.value();
        std::memcpy(header + 24, &hv, 8);
        std::uint64_t at = 0;
        write_all(jfd, header, kHeaderBytes, at, jpath);
        at += kHeaderBytes;
        Fnv1a body;
        std::vector<unsigned char> buf;
        for (const Range& r : regions) {
            const std::uint64_t rec[2] = {r.offset, r.bytes};
            body.add(rec, 16);
            write_all(jfd, rec, 16, at, jpath);
            at += 16;
            constexpr std::uint64_t kChunk = 1u << 20;
            for (std::uint64_t done = 0; done < r.bytes; done += kChunk) {
                const std::size_t n = static_cast<std::size_t>(std::min(kChunk, r.bytes - done));
                buf.assign(n, 0);
                read_all(fd_, buf.data(), n, r.offset + done, path_);
                body.add(buf.data(), n);
                write_all(jfd, buf.data(), n, at, jpath);
                at += n;
            }
        }
        unsigned char trailer[kTrailerBytes];
        const std::uint64_t bv = body.value();
        std::memcpy(trailer, &bv, 8);
        std::memcpy(trailer + 8, kTailMagic, 8);
        write_all(jfd, trailer, kTrailerBytes, at, jpath);
        sync_fd(jfd, jpath);
        ::close(jfd);
    } catch (...) {
        ::close(jfd);
        throw;
    }
    sync_directory_of(jpath);
}

void AtomicFile::apply() {
    if (low_water_ < disk_size_) resize_fd(fd_, low_water_, path_);
    for (const auto& [off, bytes] : pending_) write_all(fd_, bytes.data(), bytes.size(), off, path_);
    struct stat st;
    if (::fstat(fd_, &st) != 0) throw IoError(errno_text("inspect", path_));
    if (static_cast<std::uint64_t>(st.st_size) != size_) resize_fd(fd_, size_, path_);
    sync_fd(fd_, path_);
}

void AtomicFile::discard_pending() {
    pending_.clear();
    pending_bytes_ = 0;
}

bool AtomicFile::commit(bool wait_for_readers) {
    if (mode_ == Mode::read || failed()) return true;
    if (pending_.empty() && size_ == disk_size_ && low_water_ == disk_size_) return true;
    bool told = false;
    while (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        if (errno == EINTR) continue;
        if (errno != EWOULDBLOCK) {
            error_ = errno_text("lock", path_);
            throw IoError(error_);
        }
        if (!wait_for_readers) return false;
        if (!told) {  // a reader holds the file (an open h5py session, say)
            std::fprintf(stderr, "snakesweep: waiting for the programs reading %s to close it\n", path_.c_str());
            told = true;
        }
        ::usleep(20000);
    }
    try {
        write_journal(regions_to_restore());
        apply();
        remove_journal(journal_path(path_));  // the commit point
    } catch (const IoError& e) {
        error_ = e.what();
        // Put the file back as it was; if even that fails, the journal stays hot and the
        // next open rolls back. The pending changes stay in memory (reads still see them),
        // but no later commit writes them.
        try {
            roll_back_locked(fd_, path_);
        } catch (const IoError& again) {
            error_ += std::string("; rolling back failed too (") + again.what() +
                      "), the next open of the file rolls it back";
        }
        ::flock(fd_, LOCK_UN);
        throw IoError(error_);
    }
    ::flock(fd_, LOCK_UN);
    disk_size_ = low_water_ = size_;
    discard_pending();
    return true;
}

}  // namespace snake::out
