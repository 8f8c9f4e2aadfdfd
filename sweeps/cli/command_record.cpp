#include "sweeps/cli/command_record.hpp"

#include <algorithm>
#include <array>

namespace snake {

namespace {

bool shown_only(const std::string& long_name) {
    static const std::array<const char*, 10> names = {"help",    "output",    "json",  "quiet", "force",
                                                       "threads", "record-h5", "curve", "yes",   "version"};
    return std::any_of(names.begin(), names.end(), [&](const char* n) { return long_name == n; });
}

std::string shell_word(const std::string& s) {
    if (!s.empty() && s.find_first_not_of("abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789"
                                          "+-_.,:=/@%") == std::string::npos)
        return s;
    std::string q = "'";
    for (char c : s) q += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return q + "'";
}

}  // namespace

std::string recorded_command_line(const CLI::App& command) {
    std::string line = "snakesweep " + command.get_name();
    for (const CLI::Option* o : command.get_options()) {
        const std::string long_name = o->get_lnames().empty() ? "" : o->get_lnames().front();
        if (shown_only(long_name)) continue;
        const bool given = o->count() > 0;
        if (!given && o->get_default_str().empty()) continue;
        const std::string flag = !o->nonpositional()        ? ""
                                 : !long_name.empty()       ? "--" + long_name
                                                            : "-" + o->get_snames().front();
        if (o->get_expected_max() == 0) {  // a flag: there or not
            if (given) line += " " + flag;
            continue;
        }
        const std::vector<std::string> values = given ? o->results() : std::vector<std::string>{o->get_default_str()};
        const char delimiter = o->get_delimiter();
        if (delimiter != '\0') {  // --columns a,b: one option, its values joined again
            std::string joined;
            for (const std::string& v : values) joined += (joined.empty() ? "" : std::string(1, delimiter)) + v;
            line += (flag.empty() ? "" : " " + flag) + " " + shell_word(joined);
            continue;
        }
        for (const std::string& v : values) line += (flag.empty() ? "" : " " + flag) + " " + shell_word(v);
    }
    return line;
}

}  // namespace snake
