// The `snakesweep` command line.
#include "sweeps/commands.hpp"

#include <cstdio>
#include <map>

int main(int argc, char** argv) {
    CLI::App app{"snakesweep: parameter sweeps of self-organized wheeled snake robots"};
    app.require_subcommand(1);
    app.set_version_flag("--version", SNAKESWEEP_VERSION);
    std::map<std::string, snake::CommandRunner> commands;
    commands["simulate"] = snake::add_simulate_command(app);
    commands["run"] = snake::add_run_command(app);
    commands["export"] = snake::add_export_command(app);
    try {
        app.parse(argc, argv);
    } catch (const CLI::CallForHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForAllHelp& e) {
        return app.exit(e);
    } catch (const CLI::CallForVersion& e) {
        return app.exit(e);
    } catch (const CLI::ParseError& e) {
        std::fprintf(stderr, "snakesweep: error: %s\nRun with --help for the flags.\n", e.what());
        return snake::kExitBadInput;
    }
    for (CLI::App* sub : app.get_subcommands()) return commands.at(sub->get_name())();
    return snake::kExitBadInput;
}
