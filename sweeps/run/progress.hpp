// Progress of a sweep on stderr: runs done / total, runs per minute, ETA, failed count.
// A live bar (rewritten in place) on a terminal; plain lines every 10 s otherwise.
//
// Errors: throws nothing but std::bad_alloc; a failed write to standard error is ignored.
#pragma once

#include <chrono>
#include <cstddef>
#include <cstdio>
#include <functional>

namespace snake {

/// Called after every finished run: runs done (those of a resumed file included), of how
/// many, and whether this one failed. On the writer's thread.
using ProgressCallback = std::function<void(std::size_t done, std::size_t total, bool failed)>;

class Progress {
public:
    Progress(std::size_t total, std::size_t already_done, bool enabled, ProgressCallback callback = {});
    /// One more run finished (failed: diverged or error).
    void tick(bool failed);
    /// Final line.
    void finish();

private:
    void print(bool force);
    std::size_t total_, base_, done_ = 0, failed_ = 0;
    bool enabled_, tty_;
    ProgressCallback callback_;
    std::chrono::steady_clock::time_point start_, last_;
};

}  // namespace snake
