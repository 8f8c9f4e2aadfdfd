// Test tool: runs many `snakesweep` command lines, each in a forked child of this process, so
// that a test of thousands of commands (tests/output/hostile_h5.py) does not pay the dynamic
// loader's ~25 ms per command. The child calls snake::cli_main, the whole of the executable's
// main (sweeps/cli/cli_main.hpp), and ends through exit() as main's return does; this process
// does nothing before it forks but read its standard input with read(2) (no library state, no
// stream buffers the child could inherit), so each child starts as a fresh process would.
//
//   cli_forkserver [--timeout SECONDS]
//
// One job per line on standard input, its fields separated by the unit separator 0x1f:
//   [0x1e NAME=VALUE 0x1f ...] CWD 0x1f STDOUT_FILE 0x1f STDERR_FILE 0x1f ARG1 0x1f ARG2 ...
// (leading fields that start with the record separator 0x1e: variables set in the child's
// environment, e.g. the fault injector's FAULT_AT when the server runs under it, LD_PRELOAD).
// One line per job on standard output: "exit STATUS MAXRSS_KB" or "signal N MAXRSS_KB". The
// child's standard input is /dev/null; a child that runs longer than the timeout (default 120 s)
// is ended by SIGALRM (reported as "signal 14": a hang is a finding).
#include "sweeps/cli/cli_main.hpp"

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

namespace {

std::vector<std::string> split(const std::string& line) {
    std::vector<std::string> fields(1);
    for (char c : line) {
        if (c == '\x1f')
            fields.emplace_back();
        else
            fields.back() += c;
    }
    return fields;
}

bool write_all(int fd, const std::string& s) {
    std::size_t done = 0;
    while (done < s.size()) {
        const ssize_t n = ::write(fd, s.data() + done, s.size() - done);
        if (n < 0 && errno == EINTR) continue;
        if (n <= 0) return false;
        done += static_cast<std::size_t>(n);
    }
    return true;
}

[[noreturn]] void child(std::vector<std::string> f, unsigned timeout) {
    std::size_t vars = 0;
    for (; vars < f.size() && !f[vars].empty() && f[vars][0] == '\x1e'; ++vars) {
        const std::size_t eq = f[vars].find('=');
        if (eq == std::string::npos || ::setenv(f[vars].substr(1, eq - 1).c_str(), f[vars].c_str() + eq + 1, 1) != 0) _exit(127);
    }
    f.erase(f.begin(), f.begin() + static_cast<long>(vars));
    if (f.size() < 3) _exit(127);
    const int in = ::open("/dev/null", O_RDONLY);
    const int out = ::open(f[1].c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    const int err = ::open(f[2].c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    if (in < 0 || out < 0 || err < 0 || ::chdir(f[0].c_str()) != 0) _exit(127);
    ::dup2(in, 0);
    ::dup2(out, 1);
    ::dup2(err, 2);
    ::close(in);
    ::close(out);
    ::close(err);
    std::vector<std::string> args = {"snakesweep"};
    args.insert(args.end(), f.begin() + 3, f.end());
    std::vector<char*> argv;
    for (std::string& a : args) argv.push_back(a.data());
    argv.push_back(nullptr);
    ::alarm(timeout);
    std::exit(snake::cli_main(static_cast<int>(args.size()), argv.data()));
}

}  // namespace

int main(int argc, char** argv) {
    unsigned timeout = 120;
    if (argc == 3 && std::strcmp(argv[1], "--timeout") == 0) timeout = static_cast<unsigned>(std::atoi(argv[2]));
    std::string pending;
    char buffer[4096];
    for (;;) {
        const std::size_t eol = pending.find('\n');
        if (eol == std::string::npos) {
            const ssize_t n = ::read(0, buffer, sizeof buffer);
            if (n < 0 && errno == EINTR) continue;
            if (n <= 0) return 0;
            pending.append(buffer, static_cast<std::size_t>(n));
            continue;
        }
        const std::vector<std::string> fields = split(pending.substr(0, eol));
        pending.erase(0, eol + 1);
        if (fields.size() < 3) {
            std::fprintf(stderr, "cli_forkserver: error: a job needs CWD, STDOUT_FILE and STDERR_FILE\n");
            return 2;
        }
        const pid_t pid = ::fork();
        if (pid < 0) {
            std::perror("cli_forkserver: fork");
            return 1;
        }
        if (pid == 0) child(fields, timeout);
        int status = 0;
        struct rusage use {};
        while (::wait4(pid, &status, 0, &use) < 0)
            if (errno != EINTR) return 1;
        const std::string reply = (WIFSIGNALED(status) ? "signal " + std::to_string(WTERMSIG(status))
                                                       : "exit " + std::to_string(WEXITSTATUS(status))) +
                                  " " + std::to_string(use.ru_maxrss) + "\n";
        if (!write_all(1, reply)) return 1;
    }
}
