#include "sweeps/cli/parse_errors.hpp"

#include "base/suggest.hpp"

#include <vector>

namespace snake {

namespace {

/// The deepest sub-command that was parsed ("wheel bifurcations"), or nullptr.
const CLI::App* parsed_command(const CLI::App& app, std::string& name) {
    const CLI::App* at = nullptr;
    for (const CLI::App* sub : app.get_subcommands()) {
        name += (name.empty() ? "" : " ") + sub->get_name();
        const CLI::App* deeper = parsed_command(*sub, name);
        at = deeper ? deeper : sub;
        break;
    }
    return at;
}

/// Every long flag of the command, with its dashes ("--duration").
std::vector<std::string> long_flags(const CLI::App& command) {
    std::vector<std::string> flags;
    for (const CLI::Option* o : command.get_options())
        for (const std::string& n : o->get_lnames()) flags.push_back("--" + n);
    return flags;
}

}  // namespace

std::string parse_error_text(const CLI::App& app, const CLI::ParseError& e) {
    std::string name;
    const CLI::App* command = parsed_command(app, name);
    const std::string who = name.empty() ? "snakesweep" : "snakesweep " + name;
    const std::string help = "Run '" + who + " --help' for its flags.\n";
    if (command && dynamic_cast<const CLI::ExtrasError*>(&e)) {
        // the arguments it did not take, in the order given; a flag among them with a suggestion
        std::string text;
        const std::vector<std::string> flags = long_flags(*command);
        for (const std::string& arg : command->remaining()) {
            if (arg.rfind("--", 0) != 0) continue;
            const std::string flag = arg.substr(0, arg.find('='));
            text += who + ": error: unknown flag " + flag;
            const std::string c = closest(flag, flags);
            text += c.empty() ? "\n" : "; did you mean " + c + "?\n";
        }
        if (!text.empty()) return text + help;
        std::string args;
        for (const std::string& arg : command->remaining()) args += " " + arg;
        return who + ": error: arguments it does not take:" + args + "\n" + help;
    }
    return who + ": error: " + std::string(e.what()) + "\n" + help;
}

}  // namespace snake
