// The `snakesweep` command line: everything main does, so that a test tool can run it in a
// forked child (tests/sweeps/cli/cli_forkserver.cpp) as the executable runs it.
#include "sweeps/cli/cli_main.hpp"

#include "output/output_file.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "sweeps/cli/cli_errors.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/cli/parse_errors.hpp"
#include "sweeps/run/mpi_driver.hpp"

#include <csignal>
#include <cstdio>
#include <map>
#include <memory>

namespace {

std::map<std::string, snake::CommandRunner> add_commands(CLI::App& app) {
    std::map<std::string, snake::CommandRunner> commands;
    commands["simulate"] = snake::add_simulate_command(app);
    commands["run"] = snake::add_run_command(app);
    commands["export"] = snake::add_export_command(app);
    commands["merge"] = snake::add_merge_command(app);
    commands["keys"] = snake::add_keys_command(app);
    commands["wheel"] = snake::add_wheel_command(app);
    commands["series"] = snake::add_series_command(app);
    commands["classify"] = snake::add_classify_command(app);
    commands["info"] = snake::add_info_command(app);
    commands["kc"] = snake::add_kc_command(app);
    commands["continuation"] = snake::add_continuation_command(app);
    commands["report"] = snake::add_report_command(app);
    return commands;
}

}  // namespace

namespace snake {

int cli_main(int argc, char** argv) {
    // A file-size limit (ulimit -f) makes a write fail with EFBIG, reported like a full disk
    // (exit 1, the file as of its last commit, --resume completes it), not a kill by SIGXFSZ.
    std::signal(SIGXFSZ, SIG_IGN);
    std::unique_ptr<snake::MpiSession> mpi;
    if (snake::launched_by_mpirun()) {
        if (!snake::mpi_available()) {
            std::fprintf(stderr, "snakesweep: error: started by mpirun, but built without MPI (install libopenmpi-dev "
                                 "and rebuild); every rank would write the same file\n");
            return snake::kExitBadInput;
        }
        mpi = std::make_unique<snake::MpiSession>(&argc, &argv);
        snake::set_current_mpi(mpi.get());
        if (mpi->rank() != 0) std::freopen("/dev/null", "w", stderr);  // rank 0 speaks for all
    }
    CLI::App app{"snakesweep: parameter sweeps of self-organized wheeled snake robots"};
    app.require_subcommand(1);
    app.set_version_flag("--version", SNAKESWEEP_VERSION);
    app.footer("Exit status: 0 done; 1 a failure while running (e.g. a write error: the file keeps what was\n"
               "written and --resume completes it); 2 bad input (flags, configs, files; nothing is written);\n"
               "130 / 143 a sweep stopped by SIGINT / SIGTERM (the finished runs are kept; --resume continues).");
    const std::map<std::string, snake::CommandRunner> commands = add_commands(app);
    const std::string non_finite = snake::non_finite_argument(argc, argv);
    if (!non_finite.empty()) {
        std::fprintf(stderr, "snakesweep: error: %s\n", non_finite.c_str());
        return snake::kExitBadInput;
    }
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "%s", snake::parse_error_text(app, e).c_str());
        return snake::kExitBadInput;
    }
    // What a command throws ends here with a message and the README's status, never as an
    // abort (sweeps/cli/cli_errors.hpp).
    for (CLI::App* sub : app.get_subcommands()) {
        const std::string name = sub->get_name();
        const int status = snake::run_command(name, commands.at(name));
        // Everything written to standard output arrived, or the command failed (a full disk
        // behind a redirection, /dev/full); a reader that closed the pipe ends it quietly.
        const std::string lost = snake::out::finish_stdout();
        if (!lost.empty()) {
            std::fprintf(stderr, "snakesweep %s: error: writing standard output: %s\n", name.c_str(), lost.c_str());
            return status == 0 ? snake::kExitFailure : status;
        }
        return status;
    }
    return snake::kExitBadInput;
}

}  // namespace snake
