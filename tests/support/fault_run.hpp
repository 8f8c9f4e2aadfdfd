// Test helper: runs a program with the fault injector (tests/support/fault_shim.c) preloaded.
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <fcntl.h>
#include <fstream>
#include <string>
#include <vector>

namespace snake_test {

struct Fault {
    std::string match;         ///< count calls on paths containing this
    long at = 0;               ///< the call to fail (1-based); 0 counts only
    bool enospc = false;       ///< fail with ENOSPC from `at` on instead of being killed at it
    std::string count_file;    ///< where the shim writes its count at exit ("" for none)
};

struct Outcome {
    bool killed = false;  ///< ended by SIGKILL (the injected kill)
    int status = -1;      ///< exit status if it exited
};

/// Runs argv[0] with argv, stdout and stderr to `log`, under `fault` (no shim if match is "").
inline Outcome run_with_fault(const std::vector<std::string>& argv, const Fault& fault, const std::string& log) {
    const pid_t pid = fork();
    if (pid == 0) {
        const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
        if (fd >= 0) {
            dup2(fd, 1);
            dup2(fd, 2);
        }
        if (!fault.match.empty()) {
            setenv("LD_PRELOAD", FAULT_SHIM, 1);
            setenv("FAULT_MATCH", fault.match.c_str(), 1);
            setenv("FAULT_AT", std::to_string(fault.at).c_str(), 1);
            setenv("FAULT_MODE", fault.enospc ? "enospc" : "kill", 1);
            if (!fault.count_file.empty()) setenv("FAULT_COUNT_FILE", fault.count_file.c_str(), 1);
        }
        std::vector<char*> args;
        for (const std::string& a : argv) args.push_back(const_cast<char*>(a.c_str()));
        args.push_back(nullptr);
        execv(args[0], args.data());
        std::_Exit(127);
    }
    int st = 0;
    waitpid(pid, &st, 0);
    Outcome o;
    o.killed = WIFSIGNALED(st) && WTERMSIG(st) == SIGKILL;
    o.status = WIFEXITED(st) ? WEXITSTATUS(st) : -1;
    return o;
}

/// The count a counting run (at = 0) wrote to its count file.
inline long read_count(const std::string& count_file) {
    std::ifstream in(count_file);
    long n = -1;
    in >> n;
    return n;
}

}  // namespace snake_test
