// SIGINT and SIGTERM during a sweep: the first one stops the sweep cleanly (no new run is
// started, the runs in flight finish and are written, the file is flushed and stays
// resumable); a second one ends the process at once (the default action).
//
// Errors: throws nothing (signal handlers only set a flag).
#pragma once

namespace snake {

/// Installs the handlers for its lifetime (restores the previous ones after).
class InterruptGuard {
public:
    InterruptGuard();
    ~InterruptGuard();
    InterruptGuard(const InterruptGuard&) = delete;
    InterruptGuard& operator=(const InterruptGuard&) = delete;
};

/// The signal that asked the sweep to stop (SIGINT, SIGTERM), or 0.
int interrupt_signal();

/// 128 + the signal: the exit status of an interrupted sweep (130 for SIGINT, 143 for SIGTERM).
inline int interrupted_exit_status(int signal) { return 128 + signal; }

}  // namespace snake
