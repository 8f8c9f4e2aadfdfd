#include "sweeps/cli/cli_checks.hpp"

#include <cmath>
#include <cstdlib>
#include <sys/stat.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

namespace snake {

std::string non_finite_argument(int argc, char** argv) {
    for (int i = 1; i < argc; ++i) {
        const char* s = argv[i];
        char* end = nullptr;
        const double v = std::strtod(s, &end);
        if (end == s || *end != '\0' || std::isfinite(v)) continue;
        const std::string flag = i > 1 && argv[i - 1][0] == '-' ? std::string(argv[i - 1]) + " " : std::string();
        return flag + s + ": expected a finite number (NaN and Inf are refused)";
    }
    return {};
}

std::string bad_output(const std::string& output, const std::vector<std::string>& inputs) {
    if (output == "-") return "-o -: writing to standard output is not supported; give a file name";
    std::string dir = std::filesystem::path(output).parent_path().string();
    if (dir.empty()) dir = ".";
    struct stat sd;
    if (::stat(dir.c_str(), &sd) != 0 || !S_ISDIR(sd.st_mode))
        return "-o " + output + ": the directory " + dir + " does not exist";
    if (::access(dir.c_str(), W_OK) != 0) return "-o " + output + ": the directory " + dir + " is not writable";
    struct stat so;
    if (::stat(output.c_str(), &so) != 0) return {};
    if (S_ISDIR(so.st_mode)) return "-o " + output + " is a directory";
    for (const std::string& in : inputs) {
        struct stat si;
        if (::stat(in.c_str(), &si) == 0 && si.st_dev == so.st_dev && si.st_ino == so.st_ino)
            return output + " is the input " + in + "; refusing to overwrite it";
    }
    return {};
}

std::string write_text_atomically(const std::string& path, const std::string& text) {
    const std::string tmp = path + ".partial";
    {
        std::ofstream f(tmp);
        f << text;
        f.flush();
        if (!f) {
            std::remove(tmp.c_str());
            return "cannot write " + tmp;
        }
    }
    if (std::rename(tmp.c_str(), path.c_str()) != 0) return "cannot rename " + tmp + " to " + path;
    return {};
}

}  // namespace snake
