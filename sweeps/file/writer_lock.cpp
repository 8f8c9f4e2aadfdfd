#include "sweeps/file/writer_lock.hpp"

#include "sweeps/file/sweep_file.hpp"

#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

namespace snake {

WriterLock::WriterLock(const std::string& path) {
    const std::string lock = path + ".lock";
    // Never through a symlink, and never a file that is not a lock of ours: its pid is
    // written over whatever it holds.
    fd_ = ::open(lock.c_str(), O_RDWR | O_CREAT | O_NOFOLLOW | O_CLOEXEC, 0644);
    if (fd_ < 0 && errno == ELOOP)
        throw SweepError(lock + " is a symlink, not a lock file of snakesweep; refusing to follow it (remove it)");
    if (fd_ < 0) throw SweepError(lock + ": cannot create the lock file: " + std::strerror(errno));
    struct stat st;
    if (::fstat(fd_, &st) != 0 || !S_ISREG(st.st_mode) || st.st_nlink != 1 || st.st_size > 32) {
        ::close(fd_);
        fd_ = -1;
        throw SweepError(lock + " is not a lock file of snakesweep (another kind of file, a hard link, or more than a "
                                "pid); refusing to write over it (remove it)");
    }
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
        char buf[32] = {0};
        const ssize_t n = ::pread(fd_, buf, sizeof buf - 1, 0);
        ::close(fd_);
        fd_ = -1;
        const std::string holder = n > 0 ? std::string(buf, static_cast<std::size_t>(n)) : std::string("?");
        throw SweepError(path + " is being written by another snakesweep (pid " + holder + ", lock " + lock +
                         "); refusing to touch it");
    }
    const std::string pid = std::to_string(::getpid());
    if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, pid.data(), pid.size(), 0) < 0) {
        // the lock holds without the pid; the message of a second writer then says "pid ?"
    }
}

WriterLock::~WriterLock() {
    if (fd_ >= 0) {
        ::flock(fd_, LOCK_UN);
        ::close(fd_);
    }
}

}  // namespace snake
