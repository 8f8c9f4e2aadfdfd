#include "sweeps/config/sweep_size.hpp"

#include "base/format.hpp"

#include <algorithm>
#include <cmath>

namespace snake {

std::size_t shard_run_count(std::size_t run_count, int index, int count) {
    const auto i = static_cast<std::size_t>(std::max(index, 0)), n = static_cast<std::size_t>(std::max(count, 1));
    return i >= run_count ? 0 : (run_count - i - 1) / n + 1;
}

double estimated_core_seconds(const SimSpec& spec) {
    // bench_engine (docs/validation/benchmarks.md, 2026-12-20): about (0.6 + 6.9 cars) microseconds per
    // step at 10 solver iterations, at 1, 2 and 4 ms alike, of which about 45 % grow with the
    // iterations.
    const double per_step =
        (0.6 + 6.9 * spec.cars) * 1e-6 * (0.55 + 0.45 * spec.numerics.solver_iterations / 10.0);
    return spec.numerics.duration / spec.numerics.dt * per_step;
}

std::size_t visit_cost_sample(const SweepConfig& c, int shard_index, int shard_count,
                              const std::function<void(std::size_t, double)>& visit) {
    const std::size_t runs = shard_run_count(c.run_count(), shard_index, shard_count);
    const auto first = static_cast<std::size_t>(std::max(shard_index, 0)),
               stride = static_cast<std::size_t>(std::max(shard_count, 1));
    if (runs <= kExactCostRuns) {
        for (std::size_t i = 0; i < runs; ++i) visit(first + i * stride, 1.0);
        return runs;
    }
    // kCostSample runs spread evenly over the shard, the first and the last among them
    const double weight = static_cast<double>(runs) / static_cast<double>(kCostSample);
    for (std::size_t j = 0; j < kCostSample; ++j) {
        const std::size_t i = static_cast<std::size_t>(
            std::llround(static_cast<double>(j) * static_cast<double>(runs - 1) / static_cast<double>(kCostSample - 1)));
        visit(first + std::min(i, runs - 1) * stride, weight);
    }
    return kCostSample;
}

SweepCost sweep_cost(const SweepConfig& c, int shard_index, int shard_count) {
    SweepCost k;
    k.runs = shard_run_count(c.run_count(), shard_index, shard_count);
    k.visited = visit_cost_sample(c, shard_index, shard_count, [&](std::size_t id, double w) {
        const SimSpec s = c.run_spec(id);
        k.simulated += w * s.numerics.duration;
        k.core_seconds += w * estimated_core_seconds(s);
    });
    return k;
}

std::string core_time_text(double s) {
    if (!(s < 1e300)) return "beyond counting";
    if (s < 120) return "about " + strprintf("%.3g", s) + " core-seconds";
    if (s < 7200) return "about " + strprintf("%.3g", s / 60) + " core-minutes";
    if (s < 2 * 86400) return "about " + strprintf("%.3g", s / 3600) + " core-hours";
    if (s < 2 * 365.25 * 86400) return "about " + strprintf("%.3g", s / 86400) + " core-days";
    return "about " + strprintf("%.3g", s / (365.25 * 86400)) + " core-years";
}

}  // namespace snake
