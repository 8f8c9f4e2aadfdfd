// A scratch directory for one test process (CTest runs test cases of one executable in
// parallel, so each process gets its own directory under the build tree).
#pragma once

#include <fstream>
#include <sstream>
#include <string>
#include <sys/stat.h>
#include <unistd.h>

namespace snake_test {

inline std::string tmp(const std::string& name) {
    static const std::string dir = [] {
        std::string d = std::string(SNAKESWEEP_TEST_TMP) + "/p" + std::to_string(::getpid());
        ::mkdir(d.c_str(), 0755);
        return d;
    }();
    return dir + "/" + name;
}

inline bool exists(const std::string& p) {
    struct stat st;
    return ::stat(p.c_str(), &st) == 0;
}

/// The whole content of a file ("" if it cannot be read).
inline std::string slurp(const std::string& path) {
    std::ifstream in(path);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

}  // namespace snake_test
