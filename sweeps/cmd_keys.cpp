// snakesweep keys [--markdown]: every parameter with units, default and allowed range,
// as accepted by `simulate` flags and by sweep configs ([fixed], [vary], [[zip]]).
#include "engine/parameters.hpp"
#include "sweeps/commands.hpp"
#include "sweeps/config.hpp"

#include <cstdio>
#include <memory>

namespace snake {

CommandRunner add_keys_command(CLI::App& app) {
    auto markdown = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("keys", "list every parameter: units, default, allowed range");
    cmd->add_flag("--markdown", *markdown, "as a Markdown table");
    return [markdown]() -> int {
        const SimSpec d;
        if (*markdown) std::printf("| key | units | default | allowed | meaning |\n|---|---|---|---|---|\n");
        for (const ParamInfo& p : parameter_table()) {
            char def[64], range[96];
            if (p.kind == ParamInfo::Kind::flag) {
                std::snprintf(def, sizeof def, "%s", p.get(d) != 0 ? "true" : "false");
                std::snprintf(range, sizeof range, "true, false");
            } else {
                std::snprintf(def, sizeof def, "%g", p.get(d));
                std::snprintf(range, sizeof range, "%s %g, <= %g%s", p.lo_open ? ">" : ">=", p.lo, p.hi,
                              p.kind == ParamInfo::Kind::integer ? " (whole)" : "");
            }
            if (*markdown)
                std::printf("| `%s` | %s | %s | %s | %s |\n", p.name, *p.units ? p.units : "-", def, range, p.help);
            else
                std::printf("%-18s %-10s %-10s %-28s %s\n", p.name, *p.units ? p.units : "-", def, range, p.help);
        }
        return 0;
    };
}

}  // namespace snake
