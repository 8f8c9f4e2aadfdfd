// Test helper: a child process that answers one line for each line it is sent (the fork
// servers of tests/support/cli_forkserver.cpp and tests/scripts/script_batch.py --serve). It is
// started at the first request, with `env` ("NAME=VALUE") added to its environment, and ends
// with this object (the end of its input).
#pragma once

#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <string>
#include <utility>
#include <vector>

namespace snake_test {

class LineServer {
public:
    LineServer(std::vector<std::string> argv, std::vector<std::string> env) : argv_(std::move(argv)), env_(std::move(env)) {}
    LineServer(const LineServer&) = delete;
    LineServer& operator=(const LineServer&) = delete;
    ~LineServer() {
        if (requests_) std::fclose(requests_);  // the server's end of input: it exits
        if (answers_) std::fclose(answers_);
        if (pid_ > 0) {
            int st = 0;
            ::waitpid(pid_, &st, 0);
        }
    }

    /// Sends `line` (without its newline) and returns the answer's line without its newline;
    /// false where the server could not be started or did not answer.
    bool ask(const std::string& line, std::string& answer) {
        if (!start()) return false;
        if (std::fputs((line + "\n").c_str(), requests_) < 0 || std::fflush(requests_) != 0) return false;
        answer.clear();
        for (int c; (c = std::fgetc(answers_)) != EOF;) {
            if (c == '\n') return true;
            answer += static_cast<char>(c);
        }
        return false;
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
            for (const std::string& v : env_) ::putenv(const_cast<char*>(v.c_str()));
            std::vector<char*> args;
            for (const std::string& a : argv_) args.push_back(const_cast<char*>(a.c_str()));
            args.push_back(nullptr);
            ::execv(args[0], args.data());
            std::_Exit(127);
        }
        ::close(to[0]);
        ::close(from[1]);
        requests_ = ::fdopen(to[1], "w");
        answers_ = ::fdopen(from[0], "r");
        return requests_ && answers_;
    }

    std::vector<std::string> argv_, env_;
    pid_t pid_ = -1;
    std::FILE* requests_ = nullptr;
    std::FILE* answers_ = nullptr;
};

}  // namespace snake_test
