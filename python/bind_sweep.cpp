// _run(...): a sweep as `snakesweep run` makes it (sweeps/run/run_config.hpp: the same file,
// resumable, labelled); _keys(): the parameter table (engine/parameters.hpp).
#include "python/bindings.hpp"

#include "base/thread_count.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "output/output_file.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/run_config.hpp"

#include <pybind11/functional.h>
#include <pybind11/stl.h>

#include <memory>

namespace snake::py {

namespace {

/// A message of the sweep's in Python's words: "(use --force to overwrite or --resume to
/// complete it)" says force=True and resume=True, the keywords of snakesweep.run.
std::string python_words(std::string m) {
    for (const auto& [flag, keyword] : {std::pair<std::string, std::string>{"--force", "force=True"}, {"--resume", "resume=True"}})
        for (std::size_t at = m.find(flag); at != std::string::npos; at = m.find(flag, at + keyword.size()))
            m.replace(at, flag.size(), keyword);
    return m;
}

pyb::dict run_sweep_config(const std::string& text, const std::string& path, const std::string& output, int threads,
                           bool resume, bool force, const std::string& preset, const pyb::object& progress,
                           bool classify, const pyb::object& warn, int shard_index, int shard_count, bool dry_run,
                           std::int64_t max_runs) {
    if (resume && force) throw pyb::value_error("resume and force exclude each other");
    if (shard_count < 1 || shard_index < 0 || shard_index >= shard_count)
        throw pyb::value_error("shard: expected (I, N) with 0 <= I < N, got (" + std::to_string(shard_index) + ", " +
                               std::to_string(shard_count) + ")");
    if (max_runs < 1 || static_cast<std::uint64_t>(max_runs) > kMaxFileRuns)
        throw pyb::value_error("max_runs: expected 1 .. " + std::to_string(kMaxFileRuns) + " (one file), got " +
                               std::to_string(max_runs));
    RunLimit limit;  // checked from the axes' sizes before any run is expanded
    limit.max_runs = static_cast<std::size_t>(max_runs);
    limit.shard_index = shard_index;
    limit.shard_count = shard_count;
    limit.raise_hint = "max_runs=N (at most " + std::to_string(kMaxFileRuns) + " per file)";
    const SweepConfig config =
        path.empty() ? parse_config(text, "snakesweep", preset, limit) : load_config(path, preset, limit);
    if (config.has_continuation)
        throw pyb::value_error("the config has a [continuation]: run it with snakesweep continuation");
    pyb::list warnings;
    for (const std::string& w : config.warnings) {  // said before the sweep runs, as the command line does
        warnings.append(w);
        if (!warn.is_none()) warn(w);
    }
    SweepOptions o;
    o.output = output;
    o.threads = threads;
    o.resume = resume;
    o.force = force;
    o.progress = false;
    o.shard_index = shard_index;
    o.shard_count = shard_count;
    if (dry_run) {  // the runs of this shard and their cost, as `run --dry-run` prints them
        const SweepPlan plan = plan_sweep(config, o, thread_count(threads));
        pyb::dict d;
        // the ids as a range (index, index + count, ...): no list of a million numbers
        d["runs"] = pyb::module_::import("builtins")
                        .attr("range")(shard_index, shard_index + static_cast<std::int64_t>(plan.runs) * shard_count,
                                       shard_count);
        d["estimate_from"] = plan.visited;
        d["simulated_seconds"] = plan.simulated + plan.model_simulated;
        d["core_seconds"] = plan.core_seconds;
        d["threads"] = plan.threads;
        d["warnings"] = warnings;
        return d;
    }
    try {
        out::check_output(output, path.empty() ? std::vector<std::string>{} : std::vector<std::string>{path});
    } catch (const out::OutputRefused& e) {
        throw pyb::value_error(python_words(e.what()));
    }
    if (!progress.is_none())
        // progress(done, total, failed): failed counts the failed runs so far, as the command
        // line's progress line does (the calls come one at a time, under the GIL)
        o.on_run = [progress, failures = std::make_shared<std::size_t>(0)](std::size_t done, std::size_t total, bool failed) {
            pyb::gil_scoped_acquire held;
            *failures += failed ? 1 : 0;
            try {
                progress(done, total, *failures);
            } catch (pyb::error_already_set& e) {  // a failing callback must not end the sweep
                e.discard_as_unraisable("snakesweep.run progress callback");
            }
        };
    ConfigRun r;
    try {
        pyb::gil_scoped_release free;
        Interrupts guard;
        r = run_config(config, o, classify);
    } catch (const SweepError& e) {
        if (e.status() == 2) throw pyb::value_error(python_words(e.what()));
        throw;
    }
    if (r.sweep.interrupted || Interrupts::requested())
        throw RunStopped("interrupted: " + std::to_string(r.sweep.done + r.sweep.skipped) + " runs kept in " + output +
                         "; resume=True continues");
    pyb::dict d;
    d["output"] = output;
    d["planned"] = r.sweep.planned;
    d["done"] = r.sweep.done;
    d["skipped"] = r.sweep.skipped;
    d["failed"] = r.sweep.failed;
    d["wall_seconds"] = r.sweep.wall_seconds;
    d["labelled"] = r.labelled;
    d["warnings"] = warnings;
    return d;
}

pyb::list keys() {
    const SimSpec d;
    pyb::list out;
    for (const ParamInfo& p : parameter_table()) {
        pyb::dict k;
        k["name"] = p.name;
        k["units"] = p.units;
        k["default"] = p.get(d);
        k["default_text"] = default_text(p);
        k["label"] = short_label(p);  // a figure's axis name (scripts/plot_phase_diagram.py)  // "2/3 of duration" for transient, as simulate and run apply it
        k["kind"] = p.kind == ParamInfo::Kind::flag ? "flag" : p.kind == ParamInfo::Kind::integer ? "integer" : "real";
        k["low"] = p.lo;
        k["high"] = p.hi;
        k["low_open"] = p.lo_open;
        k["description"] = p.help;
        k["car_field"] = p.car_field != nullptr;
        out.append(k);
    }
    return out;
}

}  // namespace

void bind_sweep(pyb::module_& m) {
    m.def("_run", &run_sweep_config, pyb::arg("text"), pyb::arg("path"), pyb::arg("output"), pyb::arg("threads"),
          pyb::arg("resume"), pyb::arg("force"), pyb::arg("preset"), pyb::arg("progress"), pyb::arg("classify"), pyb::arg("warn"), pyb::arg("shard_index"),
          pyb::arg("shard_count"), pyb::arg("dry_run"), pyb::arg("max_runs"));
    m.def("_keys", &keys, "the parameter table: name, units, default, kind, range, description");
    m.def("_presets", [] { return preset_names(); }, "the presets' names");
}

}  // namespace snake::py
