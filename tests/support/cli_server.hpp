// Test helper: a client of tests/support/cli_forkserver.cpp for C++ tests of hundreds of
// commands. The server starts at the first job (with `preload` as its LD_PRELOAD, e.g. the
// fault injector, inert until a job sets FAULT_MATCH) and ends with this process (the end of
// its input). Each job is a `snakesweep` command line in a fresh forked child of the server.
#pragma once

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace snake_test {

struct ServerOutcome {
    bool signalled = false;  ///< ended by a signal
    int code = -1;           ///< the exit status, or the signal's number
};

class CliServer {
public:
    explicit CliServer(std::string preload = "") : preload_(std::move(preload)) {}
    CliServer(const CliServer&) = delete;
    CliServer& operator=(const CliServer&) = delete;
    ~CliServer() {
        if (requests_) std::fclose(requests_);  // the server's end of input: it exits
        if (answers_) std::fclose(answers_);
        if (pid_ > 0) {
            int st = 0;
            ::waitpid(pid_, &st, 0);
        }
    }

    /// Runs `snakesweep ARGS` in `cwd`, standard output and error to the two files, with the
    /// variables `env` ("NAME=VALUE") set in the child only. A server that cannot answer
    /// gives {true, -1}.
    ServerOutcome run(const std::vector<std::string>& args, const std::string& cwd, const std::string& out,
                      const std::string& err, const std::vector<std::string>& env = {}) {
        if (!start()) return {true, -1};
        std::string line;
        for (const std::string& v : env) line += "\x1e" + v + "\x1f";
        line += cwd + "\x1f" + out + "\x1f" + err;
        for (const std::string& a : args) line += "\x1f" + a;
        line += "\n";
        if (std::fputs(line.c_str(), requests_) < 0 || std::fflush(requests_) != 0) return {true, -1};
        char kind[16] = {};
        int code = -1;
        long rss = 0;
        if (std::fscanf(answers_, "%15s %d %ld", kind, &code, &rss) != 3) return {true, -1};
        return {std::string(kind) == "signal", code};
    }

private:
    bool start() {
        if (pid_ > 0) return true;
        if (pid_ == 0) return false;  // a start failed before
        int to[2], from[2];
        if (::pipe(to) != 0 || ::pipe(from) != 0) return (pid_ = 0, false);
        pid_ = ::fork();
        if (pid_ < 0) return (pid_ = 0, false);
        if (pid_ == 0) {
            ::dup2(to[0], 0);
            ::dup2(from[1], 1);
            for (int fd : {to[0], to[1], from[0], from[1]}) ::close(fd);
            if (!preload_.empty()) ::setenv("LD_PRELOAD", preload_.c_str(), 1);
            ::setenv("LD_BIND_NOW", "1", 1);  // symbols bound once in the server, not in every child
            ::execl(CLI_FORKSERVER, "cli_forkserver", static_cast<char*>(nullptr));
            std::_Exit(127);
        }
        ::close(to[0]);
        ::close(from[1]);
        requests_ = ::fdopen(to[1], "w");
        answers_ = ::fdopen(from[0], "r");
        return requests_ && answers_;
    }

    std::string preload_;
    pid_t pid_ = -1;
    std::FILE* requests_ = nullptr;
    std::FILE* answers_ = nullptr;
};

}  // namespace snake_test
