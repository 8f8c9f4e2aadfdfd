#include "output/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace snake::out {

std::string input_file_problem(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) != 0)
        return path + (errno == ENOENT ? ": no such file" : ": cannot look at it (" + std::string(std::strerror(errno)) + ")");
    if (S_ISREG(st.st_mode)) return {};
    const char* kind = S_ISFIFO(st.st_mode)  ? "a FIFO (a named pipe)"
                       : S_ISDIR(st.st_mode) ? "a directory"
                       : S_ISCHR(st.st_mode) ? "a character device"
                       : S_ISBLK(st.st_mode) ? "a block device"
                       : S_ISSOCK(st.st_mode) ? "a socket"
                                              : "a special file";
    return path + " is " + kind + ", not a file";
}

}  // namespace snake::out
