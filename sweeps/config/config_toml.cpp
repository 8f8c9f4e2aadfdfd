#include "sweeps/config/config_toml.hpp"
#include "sweeps/config/toml_limits.hpp"
#include "sweeps/config/toml_reader.hpp"

#include "base/format.hpp"
#include "base/suggest.hpp"
#include "engine/parameters.hpp"

#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <optional>
#include <sstream>
#include <sys/stat.h>

namespace snake {

namespace {

using namespace toml_reading;

/// Where each key was given, for messages about keys given twice.
struct Places {
    std::map<std::string, int> fixed;                         ///< parameter -> line
    std::map<std::string, std::pair<std::string, int>> swept; ///< parameter -> (section.key, line)
    std::map<std::string, int> per_car;                       ///< car field -> line of car_<field>
};

class ConfigReader {
public:
    ConfigReader(const std::string& text, const std::string& path, const std::string& preset, const RunLimit& limit)
        : r_(path), limit_(limit), command_line_preset_(preset) {
        c_.path = path;
        c_.text = text;
        c_.base.numerics.duration = kSweepDuration;
        c_.base.numerics.early_stop = true;  // a sweep's default (engine/robot_spec.hpp)
    }

    SweepConfig read() {
        if (!command_line_preset_.empty()) {
            const Preset* p = find_preset(command_line_preset_);
            if (!p) throw ConfigError("--preset: " + unknown_preset(command_line_preset_));
            apply_preset(*p, c_.base);
            c_.preset = p->name;
        }
        toml::table root;
        if (const TomlLimitProblem over = toml_limit_problem(c_.text); over.line > 0) r_.fail(over.line, "", over.message);
        try {
            root = toml::parse(c_.text, c_.path);
        } catch (const toml::parse_error& e) {
            r_.fail(static_cast<int>(e.source().begin.line), "", "TOML syntax error: " + std::string(e.description()));
        }
        for (auto [k, n] : in_file_order(root)) section(*k, *n);
        if (!sets_something_ && command_line_preset_.empty())
            c_.warnings.push_back(c_.path + ": sets no parameter (no [fixed] or [vary] key, no [[zip]], no preset): one run "
                                            "of the defaults (snakesweep keys lists them)");
        check_given_once();
        check_run_count();
        check_run_limit();
        c_.transient_given = places_.fixed.count("transient") || places_.swept.count("transient");
        check_runs();
        if (c_.adaptive_levels > 0 && c_.axes.size() != 2)
            r_.fail(adaptive_line_, "adaptive",
                    "refines a diagram over two axes ([vary] keys or [[zip]] groups); this config has " +
                        std::to_string(c_.axes.size()));
        if (c_.adaptive_levels > 0 && c_.has_continuation)
            r_.fail(adaptive_line_, "adaptive", "a [continuation] config is not a grid to refine");
        warn_short_window();
        c_.hash = config_hash(c_);
        return std::move(c_);
    }

private:
    void section(const toml::key& k, const toml::node& n) {
        const std::string key(k.str());
        const toml::table* table = n.as_table();
        const toml::array* tables = n.as_array();
        if (key != "name" && key != "description" && key != "classify" &&
            !(table && table->empty()) && !(tables && tables->empty()))
            sets_something_ = true;
        if (key == "name" || key == "description") {
            if (!n.is_string()) r_.fail(Reader::line_of(k), key, "expected a string, got " + Reader::type_name(n));
            if (key == "name") c_.name = *n.value<std::string>();
        } else if (key == "preset") {
            // a top-level key, so it precedes every table: [fixed] and [vary] override it
            if (!n.is_string())
                r_.fail(Reader::line_of(k), key, "expected one of: " + preset_names() + " (a string), got " + Reader::type_name(n));
            const Preset* p = find_preset(*n.value<std::string>());
            if (!p) r_.fail(Reader::line_of(k), key, unknown_preset(*n.value<std::string>()));
            if (!command_line_preset_.empty())
                r_.fail(Reader::line_of(k), key,
                        "the config names preset '" + *n.value<std::string>() + "' and --preset names '" + command_line_preset_ +
                            "': give one of them");
            apply_preset(*p, c_.base);
            c_.preset = p->name;
        } else if (key == "fixed") {
            const toml::table* t = n.as_table();
            if (!t) r_.fail(Reader::line_of(k), key, "expected a table [fixed]");
            for (auto [fk, fn] : in_file_order(*t)) fixed(*fk, *fn);
        } else if (key == "vary") {
            const toml::table* t = n.as_table();
            if (!t) r_.fail(Reader::line_of(k), key, "expected a table [vary]");
            for (auto [vk, vn] : in_file_order(*t)) {
                Axis a;
                a.line = Reader::line_of(*vk);
                add_to_axis(a, *vk, *vn, "vary.");
                c_.axes.push_back(a);
            }
        } else if (key == "zip") {
            zip(k, n);
        } else if (key == "walls") {
            c_.base.arena.walls = objects<WallSpec>(r_, n, "walls", wall_fields());
        } else if (key == "boxes") {
            c_.base.arena.boxes = objects<BoxSpec>(r_, n, "boxes", box_fields());
        } else if (key == "ramps") {
            c_.base.arena.ramps = objects<RampSpec>(r_, n, "ramps", ramp_fields());
        } else if (key == "continuation") {
            continuation(k, n);
        } else if (key == "classify") {
            classify(k, n);
        } else if (key == "adaptive") {
            adaptive(k, n);
        } else if (key == "record") {
            record(k, n);
        } else {
            const std::vector<std::string> top = {"name", "description", "preset", "record", "fixed", "vary", "zip", "walls",
                                                  "boxes", "ramps", "continuation", "classify", "adaptive"};
            r_.fail(Reader::line_of(k), key,
                    "unknown key; " + did_you_mean(key, top) +
                        "expected name, description, preset, record, [fixed], [vary], [[zip]], [[walls]], [[boxes]], "
                        "[[ramps]], [continuation], [classify] or [adaptive]");
        }
    }

    // The keys of the small option tables ([adaptive], [classify]): each key's kind and where
    // its value goes; the rules on the values are the options' own (validate()).
    struct OptionKey {
        const char* name;
        enum Kind { boolean, number, integer, model_mode } kind;
        std::function<void(SweepConfig&, double)> set;
    };

    // Reads table `section` by `keys`: every key known and of its kind. Returns each key's line.
    std::map<std::string, int> read_options(const toml::key& k, const toml::node& n, const std::string& section,
                                            const std::vector<OptionKey>& keys) {
        const toml::table* t = n.as_table();
        if (!t) r_.fail(Reader::line_of(k), section, "expected a table [" + section + "]");
        std::map<std::string, int> lines;
        for (auto [ok, on] : in_file_order(*t)) {
            const std::string name(ok->str()), key = section + "." + name;
            const int line = lines[name] = Reader::line_of(*ok);
            const auto it = std::find_if(keys.begin(), keys.end(), [&](const OptionKey& o) { return name == o.name; });
            if (it == keys.end()) {
                std::vector<std::string> names;
                for (const OptionKey& o : keys) names.push_back(o.name);
                r_.fail(line, key, unknown("key", name, names, false));
            }
            if (it->kind == OptionKey::model_mode) {
                // "off", "residual", "all" (config.hpp's words); true and false as before: "all" and "off"
                const char* expected = "expected \"residual\" (the default), \"all\" or \"off\" (true: \"all\", false: \"off\")";
                ModelTests mode = ModelTests::off;
                if (on->is_boolean()) {
                    mode = *on->value<bool>() ? ModelTests::all : ModelTests::off;
                    it->set(c_, static_cast<double>(mode));
                } else if (on->is_string()) {
                    const std::string w = *on->value<std::string>();
                    if (!model_tests_from_string(w, mode)) r_.fail(line, key, expected + std::string(", found \"") + w + "\"");
                    it->set(c_, static_cast<double>(mode));
                } else {
                    r_.fail(line, key, expected);
                }
            } else if (it->kind == OptionKey::boolean) {
                if (!on->is_boolean()) r_.fail(line, key, "expected true or false");
                it->set(c_, *on->value<bool>() ? 1 : 0);
            } else if (it->kind == OptionKey::integer) {
                if (!on->is_integer()) r_.fail(line, key, "expected an integer");
                const std::int64_t v = *on->value<std::int64_t>();
                // clamped so that the cast to int cannot overflow (the options' rules then refuse it)
                it->set(c_, v < -1000000 ? -1000000.0 : v > 1000000 ? 1000000.0 : static_cast<double>(v));
            } else {
                it->set(c_, r_.finite(*on, key));
            }
        }
        return lines;
    }

    // [adaptive] levels = L (sweeps/run/adaptive.hpp, docs/adaptive.md).
    void adaptive(const toml::key& k, const toml::node& n) {
        const auto lines = read_options(k, n, "adaptive", {{"levels", OptionKey::integer, [](SweepConfig& c, double v) {
                                                                 c.adaptive_levels = static_cast<int>(v);
                                                             }}});
        if (!lines.count("levels")) r_.fail(Reader::line_of(k), "adaptive.levels", "missing: levels = 1..10");
        if (c_.adaptive_levels < 1 || c_.adaptive_levels > 10)
            r_.fail(lines.at("levels"), "adaptive.levels",
                    "expected an integer from 1 to 10 (the first level takes every 2^levels-th value)");
        adaptive_line_ = Reader::line_of(k);
    }

    // [classify] model_tests = "residual" | "all" | "off" (or true / false), model_interval, model_pairs, model_max_horizon,
    // cross_distance (docs/classify.md, "Chaos from the model"); multivariate = true (the
    // labels of `run` also from all wheels and joints together).
    void classify(const toml::key& k, const toml::node& n) {
        using K = OptionKey;
        const std::vector<OptionKey> keys = {
            {"model_tests", K::model_mode, [](SweepConfig& c, double v) { c.model_tests = static_cast<ModelTests>(static_cast<int>(v)); }},
            {"model_interval", K::number, [](SweepConfig& c, double v) { c.model_options.interval = v; }},
            {"model_pairs", K::integer, [](SweepConfig& c, double v) { c.model_options.pairs = static_cast<int>(v); }},
            {"model_max_horizon", K::number, [](SweepConfig& c, double v) { c.model_options.max_horizon = v; }},
            {"cross_distance", K::boolean, [](SweepConfig& c, double v) { c.model_options.cross_distance = v != 0; }},
            {"multivariate", K::boolean, [](SweepConfig& c, double v) { c.multivariate_labels = v != 0; }},
        };
        const auto lines = read_options(k, n, "classify", keys);
        // "all" runs the cross-distance test too unless told not to (as simulate --model-tests)
        if (!lines.count("cross_distance")) c_.model_options.cross_distance = c_.model_tests == ModelTests::all;
        for (const SpecError& e : c_.model_options.validate()) {  // the options' own rules (simulate checks the same)
            const std::string key = "model_" + e.field;
            r_.fail(lines.count(key) ? lines.at(key) : Reader::line_of(k), "classify." + key, e.message);
        }
    }

    // [continuation] parameter = "slope", values = {from, to, step}, there_and_back, warmup,
    // settle, window (docs/continuation.md).
    void continuation(const toml::key& k, const toml::node& n) {
        const toml::table* t = n.as_table();
        if (!t) r_.fail(Reader::line_of(k), "continuation", "expected a table [continuation]");
        ContinuationSpec c;
        std::map<std::string, int> lines;  // the line of each field read, for the rules' messages
        for (auto [ck, cn] : in_file_order(*t)) {
            const std::string name(ck->str()), key = "continuation." + name;
            const int line = lines[name] = Reader::line_of(*ck);
            if (name == "parameter") {
                if (!cn->is_string()) r_.fail(line, key, "expected \"slope\", \"k\" or \"a\" (what a running train can change)");
                c.parameter = *cn->value<std::string>();
            } else if (name == "values") {
                continuation_values(*cn, key, line, c);
                lines["step"] = line;
            } else if (name == "there_and_back") {
                if (!cn->is_boolean()) r_.fail(line, key, "expected true or false");
                c.there_and_back = *cn->value<bool>();
            } else if (name == "warmup" || name == "settle" || name == "window") {
                (name == "warmup" ? c.warmup : name == "settle" ? c.settle : c.window) = r_.finite(*cn, key);
            } else {
                r_.fail(line, key, "unknown key; expected parameter, values, there_and_back, warmup, settle or window");
            }
        }
        if (!lines.count("values")) r_.fail(Reader::line_of(k), "continuation.values", "missing: values = {from = ..., to = ..., step = ...}");
        // the rules, in ContinuationSpec::validate (the command line checks the same)
        for (const SpecError& e : c.validate())
            r_.fail(lines.count(e.field) ? lines[e.field] : Reader::line_of(k),
                    e.field == "step" ? "continuation.values.step" : "continuation." + e.field, e.message);
        c_.has_continuation = true;
        c_.continuation = c;
        continuation_line_ = Reader::line_of(k);
    }

    // values = {from = ..., to = ..., step = ...}: each present, each a finite number.
    void continuation_values(const toml::node& n, const std::string& key, int line, ContinuationSpec& c) {
        const toml::table* vt = n.as_table();
        if (!vt) r_.fail(line, key, "expected {from = ..., to = ..., step = ...}");
        std::map<std::string, double> got;
        for (auto [vk, vn] : in_file_order(*vt)) {
            const std::string part(vk->str());
            if (part != "from" && part != "to" && part != "step")
                r_.fail(Reader::line_of(*vk), key + "." + part, "unknown key; expected from, to and step");
            got[part] = r_.finite(*vn, key + "." + part);
        }
        for (const char* need : {"from", "to", "step"})
            if (!got.count(need)) r_.fail(line, key, std::string("missing '") + need + "'");
        c.start = got["from"];
        c.stop = got["to"];
        c.step = got["step"];
    }

    /// record = ["pose", "phi", ...] or "all": the datasets each run keeps (the labels' t,
    /// omega and joint_yaw always).
    void record(const toml::key& k, const toml::node& n) {
        const std::vector<std::string>& known = record_dataset_names();
        if (n.is_string() && *n.value<std::string>() == "all") {
            c_.record = known;
            return;
        }
        const toml::array* arr = n.as_array();
        if (!arr) r_.fail(Reader::line_of(k), "record", "expected a list of dataset names or \"all\", got " + Reader::type_name(n));
        std::vector<std::string> names;
        for (const toml::node& e : *arr) {
            if (!e.is_string()) r_.fail(Reader::line_of(e), "record", "expected a dataset name (a string), got " + Reader::type_name(e));
            const std::string name = *e.value<std::string>();
            if (std::find(known.begin(), known.end(), name) == known.end())
                r_.fail(Reader::line_of(e), "record", unknown(("dataset '" + name + "'").c_str(), name, known) + " (or \"all\")");
            names.push_back(name);
        }
        c_.record.clear();
        for (const std::string& d : known)  // in the record's order, the labels' datasets always
            if (std::find(names.begin(), names.end(), d) != names.end() || d == "t" || d == "omega" || d == "joint_yaw")
                c_.record.push_back(d);
    }

    void fixed(const toml::key& k, const toml::node& n) {
        const std::string name(k.str());
        if (name.rfind("car_", 0) == 0) {
            CarList l = car_list(r_, k, n, "fixed.");
            places_.per_car[l.field] = Reader::line_of(k);
            c_.base.per_car.push_back(std::move(l));
            return;
        }
        const ParamInfo* p = parameter_or_fail(r_, k, "fixed.");
        p->set(c_.base, r_.number(n, "fixed." + name, p));
        places_.fixed[name] = Reader::line_of(k);
    }

    void add_to_axis(Axis& a, const toml::key& k, const toml::node& n, const std::string& section) {
        const ParamInfo* p = parameter_or_fail(r_, k, section);
        const std::string name(k.str());
        a.names.push_back(name);
        a.values.push_back(r_.values(n, section + name, p));
        if (places_.swept.count(name))
            r_.fail(Reader::line_of(k), section + name,
                    "is swept twice (also " + places_.swept[name].first + " at line " +
                        std::to_string(places_.swept[name].second) + ")");
        places_.swept[name] = {section + name, Reader::line_of(k)};
    }

    void zip(const toml::key& k, const toml::node& n) {
        const toml::array* arr = n.as_array();
        if (!arr || !arr->is_array_of_tables()) r_.fail(Reader::line_of(k), "zip", "expected [[zip]] tables");
        for (const toml::node& z : *arr) {
            Axis a;
            a.line = Reader::line_of(z);
            for (auto [zk, zn] : in_file_order(*z.as_table())) {
                add_to_axis(a, *zk, *zn, "zip.");
                if (a.values.back().size() != a.values.front().size())
                    r_.fail(Reader::line_of(*zk), "zip." + a.names.back(),
                            "a zip group's lists must have equal lengths: " + std::to_string(a.values.back().size()) +
                                " values here, " + std::to_string(a.values.front().size()) + " for '" + a.names[0] + "'");
            }
            if (a.names.empty()) r_.fail(a.line, "zip", "empty [[zip]] group");
            c_.axes.push_back(a);
        }
    }

    // A value has one source: fixed or swept, per car or for the whole train; the parameter
    // that a [continuation] ramps is none of them.
    void check_given_once() const {
        if (c_.has_continuation) {
            const std::string& p = c_.continuation.parameter;
            if (places_.fixed.count(p) || places_.swept.count(p) || places_.per_car.count(p))
                r_.fail(continuation_line_, "continuation.parameter",
                        p + " is ramped by [continuation]; it cannot also be given in [fixed], [vary] or per car");
        }
        for (const auto& [name, line] : places_.fixed) {
            const auto s = places_.swept.find(name);
            if (s != places_.swept.end())
                r_.fail(line, "fixed." + name,
                        "is also swept (" + s->second.first + " at line " + std::to_string(s->second.second) +
                            "); give it in one place");
        }
        for (const auto& [field, line] : places_.per_car) {
            const std::string key = "fixed.car_" + field;
            if (places_.fixed.count(field))
                r_.fail(line, key,
                        "gives " + field + " per car, and fixed." + field + " (line " +
                            std::to_string(places_.fixed.at(field)) + ") gives it for every car; give one of them");
            const auto s = places_.swept.find(field);
            if (s != places_.swept.end())
                r_.fail(line, key,
                        "gives " + field + " per car, and " + s->second.first + " (line " +
                            std::to_string(s->second.second) + ") sweeps it; a field is either per car or swept");
            if (places_.swept.count("cars"))
                r_.fail(line, key, "per-car lists cannot be combined with a swept 'cars' (" +
                                       places_.swept.at("cars").first + ")");
        }
    }

    // The grid's size, without overflow: a product beyond kMaxRuns is refused at once.
    void check_run_count() const {
        double runs = 1;
        for (const Axis& a : c_.axes) {
            runs *= static_cast<double>(a.size());
            if (runs > static_cast<double>(kMaxRuns))
                r_.fail(a.line, a.names.front(),
                        "the grid has more than " + std::to_string(kMaxRuns) + " runs (the axes up to this one: " +
                            exact(runs) + ")");
        }
    }

    // The runs of this shard (this process, this file) against the limit, from the axes' sizes:
    // nothing is expanded or checked before.
    void check_run_limit() const {
        if (limit_.shard_count < 1 || limit_.shard_index < 0 || limit_.shard_index >= limit_.shard_count)
            throw ConfigError(c_.path + ": bad shard " + std::to_string(limit_.shard_index) + "/" +
                              std::to_string(limit_.shard_count));
        const std::size_t all = c_.run_count();
        const std::size_t mine = shard_run_count(all, limit_.shard_index, limit_.shard_count);
        const std::size_t allowed = std::min(limit_.max_runs, kMaxFileRuns);
        if (mine <= allowed) return;
        const Axis& last = c_.axes.back();
        const SweepCost cost = sweep_cost(c_, limit_.shard_index, limit_.shard_count);
        std::string what = "the grid has " + std::to_string(all) + " runs";
        if (limit_.shard_count > 1) what += ", " + std::to_string(mine) + " in this shard";
        what += " (" + core_time_text(cost.core_seconds) +
                (cost.visited < cost.runs ? ", estimated from " + std::to_string(cost.visited) + " of them" : "") + ")";
        if (limit_.max_runs >= kMaxFileRuns)
            r_.fail(last.line, last.names.front(),
                    what + ", more than the " + std::to_string(kMaxFileRuns) +
                        " one sweep file holds; run it in shards of at most that many (--shard I/N, Python shard=(I, N)) "
                        "and merge them");
        r_.fail(last.line, last.names.front(),
                what + ", more than the " + std::to_string(limit_.max_runs) + " allowed; to run them: " + limit_.raise_hint);
    }

    // Every run of this shard must be a valid spec (cross-field rules such as transient < duration).
    void check_runs() const {
        const std::size_t mine = shard_run_count(c_.run_count(), limit_.shard_index, limit_.shard_count);
        for (std::size_t i = 0; i < mine; ++i) {
            const std::size_t id = static_cast<std::size_t>(limit_.shard_index) + i * static_cast<std::size_t>(limit_.shard_count);
            const auto errors = c_.run_spec(id).validate();
            if (errors.empty()) continue;
            const SpecError& e = errors.front();
            int line = 0;
            std::string key = e.field;
            if (places_.fixed.count(e.field)) {
                line = places_.fixed.at(e.field);
                key = "fixed." + e.field;
            } else if (places_.swept.count(e.field)) {
                line = places_.swept.at(e.field).second;
                key = places_.swept.at(e.field).first;
            } else if (e.field.rfind("car_", 0) == 0) {
                const std::string field = e.field.substr(4, e.field.find('[') == std::string::npos ? std::string::npos
                                                                                                   : e.field.find('[') - 4);
                if (places_.per_car.count(field)) line = places_.per_car.at(field);
                key = "fixed." + e.field;
            }
            r_.fail(line, key, (c_.run_count() > 1 ? "run " + std::to_string(id) + ": " : std::string()) + e.message);
        }
    }

    void warn_short_window() {
        if (!places_.fixed.count("duration") && !places_.fixed.count("transient")) return;
        if (places_.swept.count("duration") || places_.swept.count("transient")) return;
        const SimSpec s = c_.run_spec(0);
        const double transient = s.numerics.transient, window = s.numerics.duration - transient;
        if (transient < kMinTransient || window < kMinWindow)
            c_.warnings.push_back(c_.path + ": statistics over t in [" + strprintf("%.4g", transient) + ", " +
                                  strprintf("%.4g", s.numerics.duration) +
                                  "] s: the train needs 60-120 s to settle; steady-state statistics want about 300 s "
                                  "runs with the first 200 s discarded (transient >= " + exact(kMinTransient) +
                                  " s, window >= " + exact(kMinWindow) + " s)");
    }

    Reader r_;
    RunLimit limit_;
    std::string command_line_preset_;
    SweepConfig c_;
    Places places_;
    int continuation_line_ = 0;
    bool sets_something_ = false;  ///< a key beyond name, description and [classify]
    int adaptive_line_ = 0;
};

}  // namespace

SweepConfig parse_config(const std::string& text, const std::string& path, const std::string& preset,
                         const RunLimit& limit) {
    return ConfigReader(text, path, preset, limit).read();
}

std::string read_config_text(const std::string& path) {
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && !S_ISREG(st.st_mode))
        throw ConfigError(path + ": not a config file (a directory or a special file)");
    if (::stat(path.c_str(), &st) == 0 && static_cast<std::uint64_t>(st.st_size) > kMaxConfigBytes)
        throw ConfigError(path + ": " + std::to_string(st.st_size) + " bytes, more than the " +
                          std::to_string(kMaxConfigBytes >> 20) + " MiB a config may have");
    std::ifstream in(path, std::ios::binary);
    if (!in) throw ConfigError(path + ": cannot read the config file");
    std::stringstream ss;
    ss << in.rdbuf();
    if (in.bad()) throw ConfigError(path + ": cannot read the config file");
    return ss.str();
}

SweepConfig load_config(const std::string& path, const std::string& preset, const RunLimit& limit) {
    return parse_config(read_config_text(path), path, preset, limit);
}

}  // namespace snake
