#include "sweeps/config/config.hpp"

#include "base/fnv1a.hpp"
#include "base/format.hpp"
#include "base/spelling.hpp"
#include "engine/parameters.hpp"

#include <cmath>

namespace snake {

namespace {
constexpr Spellings<ModelTests, 3> kModelTestsWords = {{
    {ModelTests::off, "off"},
    {ModelTests::residual, "residual"},
    {ModelTests::all, "all"},
}};
}  // namespace

const char* to_string(ModelTests m) { return spelling(kModelTestsWords, m); }
bool model_tests_from_string(const std::string& word, ModelTests& m) { return parse_spelling(kModelTestsWords, word, m); }

std::vector<double> expand_step(double from, double to, double step) {
    const double n = std::floor((to - from) / step + 1e-9);
    std::vector<double> out;
    for (std::int64_t i = 0; i <= static_cast<std::int64_t>(n); ++i) out.push_back(from + static_cast<double>(i) * step);
    return out;
}

std::vector<double> expand_num(double from, double to, std::int64_t count, bool log) {
    std::vector<double> out;
    for (std::int64_t i = 0; i < count; ++i) {
        const double f = count == 1 ? 0.0 : static_cast<double>(i) / static_cast<double>(count - 1);
        out.push_back(log ? std::exp(std::log(from) + f * (std::log(to) - std::log(from))) : from + f * (to - from));
    }
    out.front() = from;  // the endpoints exactly
    if (count > 1) out.back() = to;
    return out;
}

std::size_t SweepConfig::run_count() const {
    std::size_t n = 1;
    for (const Axis& a : axes) n *= a.size();
    return n;
}

std::vector<std::string> SweepConfig::swept() const {
    std::vector<std::string> out;
    for (const Axis& a : axes) out.insert(out.end(), a.names.begin(), a.names.end());
    return out;
}

std::vector<double> SweepConfig::swept_values(std::size_t id) const {
    std::vector<std::size_t> index(axes.size());
    for (std::size_t i = axes.size(); i-- > 0;) {
        index[i] = id % axes[i].size();
        id /= axes[i].size();
    }
    std::vector<double> out;
    for (std::size_t i = 0; i < axes.size(); ++i)
        for (const auto& vals : axes[i].values) out.push_back(vals[index[i]]);
    return out;
}

SimSpec SweepConfig::run_spec(std::size_t id) const {
    // Swept values go into the spec like fixed ones; a field given per car is never also
    // swept (config_toml refuses it), so car_at() sees every value of this run.
    SimSpec s = base;
    const auto names = swept();
    const auto vals = swept_values(id);
    for (std::size_t i = 0; i < names.size(); ++i) find_parameter(names[i])->set(s, vals[i]);
    if (!transient_given) s.numerics.transient = default_transient(s.numerics.duration);
    return s;
}

std::string SweepConfig::hash_hex() const { return hex16(hash); }

std::uint64_t config_hash(const SweepConfig& c) {
    std::string canon;
    for (const ParamInfo& p : parameter_table())
        if (std::string(p.name) != "early_stop") canon += std::string(p.name) + "=" + exact(p.get(c.base)) + ";";
    // a swept early_stop is in its axis; the fixed one only where it is on (older hashes of
    // full-length sweeps kept)
    if (c.base.numerics.early_stop) canon += "early_stop:on;";
    canon += c.transient_given ? "transient:given;" : "transient:default;";
    for (const CarList& l : c.base.per_car) {
        canon += "car_" + l.field + "=";
        for (double v : l.values) canon += exact(v) + ",";
        canon += ";";
    }
    canon += "walls:" + objects_text(c.base.arena.walls) + ";boxes:" + objects_text(c.base.arena.boxes) + ";";
    if (!c.base.arena.ramps.empty()) canon += "ramps:" + objects_text(c.base.arena.ramps) + ";";  // older hashes kept
    for (const Axis& a : c.axes) {
        canon += "axis";
        for (std::size_t p = 0; p < a.names.size(); ++p) {
            canon += ":" + a.names[p] + "=";
            for (double v : a.values[p]) canon += exact(v) + ",";
        }
        canon += ";";
    }
    if (c.has_continuation) {
        const ContinuationSpec& k = c.continuation;
        canon += "continuation:" + k.parameter + "=" + exact(k.start) + "," + exact(k.stop) + "," + exact(k.step) +
                 (k.there_and_back ? ",back" : ",oneway") + ",warmup=" + exact(k.warmup) + ",settle=" + exact(k.settle) +
                 ",window=" + exact(k.window) + ";";
    }
    if (c.record != record_dataset_names()) {  // what each run's group holds (all: older hashes kept)
        canon += "record:";
        for (const std::string& d : c.record) canon += d + ",";
        canon += ";";
    }
    if (c.adaptive_levels > 0) canon += "adaptive:levels=" + std::to_string(c.adaptive_levels) + ";";
    if (c.model_tests == ModelTests::all) {
        const ModelChaosOptions& m = c.model_options;
        canon += "model_tests:interval=" + exact(m.interval) + ",pairs=" + std::to_string(m.pairs) +
                 ",max_horizon=" + exact(m.max_horizon) + (m.cross_distance ? ",cross" : ",nocross") + ";";
    } else if (c.model_tests == ModelTests::residual) {
        // what the residual runs hold depends on these too (and on the label's thresholds,
        // the program's: its version is in the file)
        const ModelChaosOptions& m = c.model_options;
        canon += "model_tests:residual,interval=" + exact(m.interval) + ",span=" + exact(kResidualModelSpan) + ",pairs=" +
                 std::to_string(m.pairs) + ",max_horizon=" + exact(m.max_horizon) + (m.cross_distance ? ",cross" : ",nocross") +
                 ";";
    }
    return fnv1a(canon);
}

}  // namespace snake
