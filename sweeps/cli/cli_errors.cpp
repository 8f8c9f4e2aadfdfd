#include "sweeps/cli/cli_errors.hpp"

#include "engine/simulation.hpp"
#include "output/h5_file.hpp"
#include "output/output_file.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/file/series_input.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <CLI/CLI.hpp>

#include <cstdio>
#include <new>

namespace snake {

namespace {

std::string current_command = "snakesweep";

void print(const char* kind, const std::string& what) {
    std::fprintf(stderr, "%s: %s%s\n", current_command.c_str(), kind, what.c_str());
}

}  // namespace

void bad_input(const std::string& what) { throw CommandError(what, kExitBadInput); }
void failure(const std::string& what) { throw CommandError(what, kExitFailure); }
void warning(const std::string& what) { print("warning: ", what); }
void note(const std::string& what) { print("", what); }

int run_command(const std::string& name, const std::function<int()>& command) {
    current_command = "snakesweep " + name;
    const auto error = [](const std::string& what, int status) {
        print("error: ", what);
        return status;
    };
    try {
        return command();
    } catch (const CommandError& e) {
        return error(e.what(), e.status());
    } catch (const out::OutputRefused& e) {
        return error(e.what(), kExitBadInput);
    } catch (const ConfigError& e) {
        return error(e.what(), kExitBadInput);
    } catch (const SeriesInputError& e) {
        return error(e.what(), kExitBadInput);
    } catch (const InvalidSpec& e) {
        return error(e.what(), kExitBadInput);
    } catch (const CLI::ValidationError& e) {
        return error(e.what(), kExitBadInput);
    } catch (const SweepError& e) {
        return error(e.what(), e.status());
    } catch (const out::H5WriteError& e) {  // before H5Error, its base: a full disk is no bad input
        return error(e.what(), kExitFailure);
    } catch (const out::H5Error& e) {  // a damaged or foreign file
        return error(e.what(), kExitBadInput);
    } catch (const std::bad_alloc&) {
        return error("out of memory", kExitFailure);
    } catch (const std::exception& e) {  // out::IoError (a write failed) and the rest
        return error(e.what(), kExitFailure);
    }
}

}  // namespace snake
