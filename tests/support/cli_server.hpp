// Test helper: a client of tests/support/cli_forkserver.cpp for C++ tests of hundreds of
// commands. The server starts at the first job (with `preload` as its LD_PRELOAD, e.g. the
// fault injector, inert until a job sets FAULT_MATCH) and ends with this process (the end of
// its input). Each job is a `snakesweep` command line in a fresh forked child of the server.
#pragma once

#include "tests/support/line_server.hpp"

#include <cstdio>
#include <string>
#include <vector>

namespace snake_test {

struct ServerOutcome {
    bool signalled = false;  ///< ended by a signal
    int code = -1;           ///< the exit status, or the signal's number
};

class CliServer {
public:
    explicit CliServer(const std::string& preload = "")
        : server_({CLI_FORKSERVER}, preload.empty() ? std::vector<std::string>{"LD_BIND_NOW=1"}
                                                    : std::vector<std::string>{"LD_BIND_NOW=1", "LD_PRELOAD=" + preload}) {}

    /// Runs `snakesweep ARGS` in `cwd`, standard output and error to the two files, with the
    /// variables `env` ("NAME=VALUE") set in the child only. A server that cannot answer
    /// gives {true, -1}.
    ServerOutcome run(const std::vector<std::string>& args, const std::string& cwd, const std::string& out,
                      const std::string& err, const std::vector<std::string>& env = {}) {
        std::string line, answer;
        for (const std::string& v : env) line += "\x1e" + v + "\x1f";
        line += cwd + "\x1f" + out + "\x1f" + err;
        for (const std::string& a : args) line += "\x1f" + a;
        char kind[16] = {};
        int code = -1;
        long rss = 0;
        if (!server_.ask(line, answer) || std::sscanf(answer.c_str(), "%15s %d %ld", kind, &code, &rss) != 3) return {true, -1};
        return {std::string(kind) == "signal", code};
    }

private:
    LineServer server_;  // LD_BIND_NOW: symbols bound once in the server, not in every child
};

}  // namespace snake_test
