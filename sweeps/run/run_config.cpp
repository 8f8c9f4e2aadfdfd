#include "sweeps/run/run_config.hpp"

#include "base/format.hpp"
#include "sweeps/config/sweep_size.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/run/finished_run.hpp"
#include "sweeps/run/mpi_driver.hpp"
#include "sweeps/studies/model_chaos.hpp"

#include <cstdio>

namespace snake {

ConfigRun run_config(const SweepConfig& config, const SweepOptions& options, bool label) {
    ConfigRun r;
    MpiSession* mpi = current_mpi();
    r.ranks = mpi && mpi->size() > 1;
    r.worker = r.ranks && mpi->rank() != 0;
    r.adaptive = config.adaptive_levels > 0;
    if (r.ranks && r.adaptive) throw SweepError("an [adaptive] sweep runs in one process (with threads)");
    if (r.adaptive) {
        r.levels = run_adaptive(config, options);
        r.sweep = r.levels.total;
    } else {
        r.sweep = r.ranks ? run_sweep_mpi(config, options, *mpi) : run_sweep(config, options);
    }
    // a complete file resumed is relabelled only if it holds no labels (snakesweep classify
    // labels it again on demand)
    if (label && !r.worker && !r.sweep.interrupted && !(r.sweep.unchanged && r.sweep.labelled)) {
        label_sweep_file(options.output, cls::RobotThresholds{}, config.multivariate_labels, options.threads);
        r.labelled = true;
    }
    return r;
}

SweepPlan plan_sweep(const SweepConfig& c, const SweepOptions& o, int threads) {
    SweepPlan p;
    p.threads = threads;
    p.runs = shard_run_count(c.run_count(), o.shard_index, o.shard_count);
    for (std::size_t i = 0; i < p.runs && i < 10; ++i)
        p.first.push_back(static_cast<std::size_t>(o.shard_index) + i * static_cast<std::size_t>(o.shard_count));
    p.visited = visit_cost_sample(c, o.shard_index, o.shard_count, [&](std::size_t id, double w) {
        const SimSpec s = c.run_spec(id);
        const double run_core = estimated_core_seconds(s);
        p.core_seconds += w * run_core;
        p.simulated += w * s.numerics.duration;
        if (c.model_tests == ModelTests::all) {
            const double m = model_chaos_simulated(s, c.model_options);
            p.model_simulated += w * m;
            p.core_seconds += w * run_core * m / s.numerics.duration;  // the same train, m seconds more
        } else if (c.model_tests == ModelTests::residual) {
            // only the runs whose motion turns out residual: not known before they ran
            p.model_simulated += w * model_chaos_simulated(s, residual_options(c, s), false);
        }
    });
    return p;
}


std::string to_text(const SweepPlan& p, const SweepConfig& c, const SweepOptions& o) {
    std::string t = "config        " + c.path + " (hash " + c.hash_hex() + ")" + (c.name.empty() ? "" : ": ") + c.name + "\n";
    t += strprintf("runs          %zu", c.run_count());
    if (o.shard_count > 1) t += strprintf(" (shard %d/%d: %zu)", o.shard_index, o.shard_count, p.runs);
    std::string axes;
    for (const Axis& a : c.axes) {
        std::string n;
        for (const auto& name : a.names) n += (n.empty() ? "" : "+") + name;
        axes += (axes.empty() ? "" : " x ") + n + "(" + std::to_string(a.size()) + ")";
    }
    t += "\naxes          " + (axes.empty() ? std::string("(none: one run)") : axes) + "\n";
    t += strprintf("simulated     %.0f s in all%s\n", p.simulated,
                   c.base.numerics.early_stop ? " at most (runs that settle stop early: early_stop, the default)" : "");
    if (c.model_tests == ModelTests::all)
        t += strprintf("model tests   at most %.0f s more ([classify] model_tests = \"all\")\n", p.model_simulated);
    else if (c.model_tests == ModelTests::residual)
        t += strprintf("model tests   on the residual runs only, at most %.0f s more if every run were one, not in the estimate "
                       "([classify] model_tests = \"residual\", the default; \"off\" runs none)\n",
                       p.model_simulated);
    t += strprintf("estimate      %.0f core-seconds, about %.1f min on %d thread%s", p.core_seconds,
                p.core_seconds / p.threads / 60, p.threads, p.threads == 1 ? "" : "s");
    // what the figure assumes: this machine's speed per run (the model of sweep_size.cpp),
    // cores of its own, every run to its duration
    t += strprintf(" (assumes %s idle core%s; runs that stop early take less", p.threads == 1 ? "an" : "as many",
                   p.threads == 1 ? "" : "s");
    if (p.visited < p.runs) t += strprintf("; from an even sample of %zu of the runs", p.visited);
    t += ")\n";
    t += strprintf("\n%8s", "run_id");
    for (const auto& n : c.swept()) t += strprintf(" %14s", n.c_str());
    t += "\n";
    for (std::size_t id : p.first) {
        t += strprintf("%8zu", id);
        for (double v : c.swept_values(id)) t += strprintf(" %14.6g", v);
        t += "\n";
    }
    if (p.runs > p.first.size()) t += strprintf("     ... (%zu more)\n", p.runs - p.first.size());
    return t;
}

}  // namespace snake
