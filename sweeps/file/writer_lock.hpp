// One writer per sweep file: an exclusive lock on FILE.lock (flock, released by the kernel
// when the holder dies, so a killed writer leaves no stale lock), taken before the file is
// touched and held for the writer's whole life. A second writer (run, --resume, --force,
// classify, merge into it) is refused with the holder's pid.
//
// Errors: SweepError when the file is being written by another process, or the lock file is
// not one of snakesweep's (a symlink, a hard link, another kind of file) or cannot be made.
#pragma once

#include <string>

namespace snake {

class WriterLock {
public:
    /// Throws SweepError (exit status 2) if another process holds the lock of `path`.
    explicit WriterLock(const std::string& path);
    ~WriterLock();
    WriterLock(const WriterLock&) = delete;
    WriterLock& operator=(const WriterLock&) = delete;

private:
    int fd_ = -1;
};

}  // namespace snake
