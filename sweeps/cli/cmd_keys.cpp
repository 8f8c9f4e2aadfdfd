// snakesweep keys [--markdown] [--only k,a,...]: every parameter with units, default and
// allowed range, as accepted by `simulate` flags and by sweep configs ([fixed], [vary],
// [[zip]]); the per-car lists; the fields of [[walls]] and [[boxes]]. All from
// engine/parameters.hpp. --only: those parameters' rows only (the README's table).
// snakesweep keys --labels [--json]: the label table (classify/labels/label.hpp): every robot label in
// physical order with its colour, hatch and meaning, what the report and the figure scripts draw.
#include "classify/labels/label.hpp"
#include "engine/parameters.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/config/config.hpp"

#include "base/suggest.hpp"

#include <algorithm>
#include <cstdio>
#include <memory>
#include <sstream>

namespace snake {

namespace {

/// The parameters --only names, in its order (all of them without it); an unknown name is bad input.
std::vector<const ParamInfo*> selected(const std::string& only) {
    std::vector<const ParamInfo*> shown;
    if (only.empty()) {
        for (const ParamInfo& p : parameter_table()) shown.push_back(&p);
        return shown;
    }
    const std::vector<std::string> names = parameter_names();
    std::stringstream list(only);
    for (std::string name; std::getline(list, name, ',');) {
        const ParamInfo* p = find_parameter(name);
        if (p == nullptr) bad_input("--only: no parameter '" + name + "'; " + did_you_mean(name, names) + "see snakesweep keys");
        shown.push_back(p);
    }
    return shown;
}

/// One parameter's row: name, units, default, allowed range, meaning.
void print_parameter(const ParamInfo& p, bool md) {
    char range[96];
    const std::string def = default_text(p);  // transient: 2/3 of duration, as simulate and run apply it
    if (p.kind == ParamInfo::Kind::flag) {
        std::snprintf(range, sizeof range, "true, false");
    } else {
        std::snprintf(range, sizeof range, "%s %g, <= %g%s", p.lo_open ? ">" : ">=", p.lo, p.hi,
                      p.kind == ParamInfo::Kind::integer ? " (whole)" : "");
    }
    const std::string help = std::string(p.help) + (p.affects_record ? "" : " (a limit: changes no healthy run)");
    if (md) std::printf("| `%s` | %s | %s | %s | %s |\n", p.name, *p.units ? p.units : "-", def.c_str(), range, help.c_str());
    else std::printf("%-18s %-10s %-10s %-28s %s\n", p.name, *p.units ? p.units : "-", def.c_str(), range, help.c_str());
}

/// The label table: one line per label (name, colour, hatch, meaning), or its JSON.
int print_labels(bool json, bool md) {
    if (json) {
        std::printf("%s\n", cls::robot_label_table_json().c_str());
        return 0;
    }
    if (md) std::printf("| label | colour | hatch | meaning |\n|---|---|---|---|\n");
    for (const cls::RobotLabelInfo& l : cls::robot_label_table()) {
        if (md) std::printf("| `%s` | %s | %s | %s |\n", l.name, l.colour, *l.hatch ? l.hatch : "-", l.meaning);
        else std::printf("%-12s %-8s %-3s %s\n", l.name, l.colour, *l.hatch ? l.hatch : "-", l.meaning);
    }
    return 0;
}

}  // namespace

CommandRunner add_keys_command(CLI::App& app) {
    auto markdown = std::make_shared<bool>(false);
    auto only = std::make_shared<std::string>();
    auto labels = std::make_shared<bool>(false), json = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("keys", "list every parameter: units, default, allowed range");
    cmd->footer("Example: snakesweep keys | grep contact\n"
                "         snakesweep keys --only k,a --markdown\n"
                "         snakesweep keys --labels --json");
    cmd->add_flag("--markdown", *markdown, "as a Markdown table");
    cmd->add_option("--only", *only, "these parameters only, in this order (comma-separated)")->type_name("K1,K2");
    CLI::Option* by_label = cmd->add_flag("--labels", *labels, "the label table: every label with its colour and meaning");
    cmd->add_flag("--json", *json, "the label table as JSON (with --labels)")->needs(by_label);
    by_label->excludes("--only");
    return [markdown, only, labels, json]() -> int {
        if (*labels) return print_labels(*json, *markdown);
        const bool md = *markdown;
        const std::vector<const ParamInfo*> shown = selected(*only);
        if (md) std::printf("| key | units | default | allowed | meaning |\n|---|---|---|---|---|\n");
        for (const ParamInfo* p : shown) print_parameter(*p, md);
        if (!only->empty()) return 0;
        std::printf(md ? "\nPer-car lists in [fixed] (one value per car, head first; a field is given per car or for "
                         "every car, never both, and is never swept):\n\n| key | units | meaning |\n|---|---|---|\n"
                       : "\nper-car lists ([fixed], one value per car):\n");
        for (const ParamInfo* f : car_fields()) {
            const std::string key = car_list_key(*f);
            if (md) std::printf("| `%s` | %s | %s, per car |\n", key.c_str(), *f->units ? f->units : "-", f->help);
            else std::printf("%-18s %-10s %s, per car\n", key.c_str(), *f->units ? f->units : "-", f->help);
        }
        auto objects = [md](const char* title, const auto& fields, std::size_t required, const auto& defaults) {
            std::printf(md ? "\n%s\n\n| key | units | default | meaning |\n|---|---|---|---|\n" : "\n%s\n", title);
            for (std::size_t i = 0; i < fields.size(); ++i) {
                const auto& f = fields[i];
                char def[64];
                std::snprintf(def, sizeof def, "%g", defaults.*(f.member));
                const std::string help = std::string(f.help) + (i < required ? " (required on the command line)" : "");
                if (md) std::printf("| `%s` | %s | %s | %s |\n", f.name, f.units, def, help.c_str());
                else std::printf("%-18s %-10s %-10s %s\n", f.name, f.units, def, help.c_str());
            }
        };
        objects(md ? "Fields of `[[walls]]` (static; `--wall` takes them in this order):" : "[[walls]] fields (--wall order):",
                wall_fields(), kWallRequired, WallSpec{});
        objects(md ? "Fields of `[[boxes]]` (movable; `--box` takes them in this order):" : "[[boxes]] fields (--box order):",
                box_fields(), kBoxRequired, BoxSpec{});
        objects(md ? "Fields of `[[ramps]]` (inclined ground planes; `--ramp` takes them in this order):"
                   : "[[ramps]] fields (--ramp order):",
                ramp_fields(), kRampRequired, RampSpec{});
        return 0;
    };
}

}  // namespace snake
