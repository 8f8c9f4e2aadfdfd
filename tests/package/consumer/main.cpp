// A user's program against the installed snakesweep: simulate one run of the reference robot,
// then classify a series (a sine, and the run's own omega of its first wheel).
#include "classify/labels/classify.hpp"
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"

#include <cmath>
#include <cstdio>
#include <vector>

int main() {
    snake::SimSpec spec;
    snake::find_parameter("cars")->set(spec, 1);
    snake::find_parameter("duration")->set(spec, 5);
    snake::find_parameter("transient")->set(spec, 1);
    const snake::RunRecord record = snake::simulate(spec);
    std::printf("simulated: %zu samples, mean |omega| %.3f rad/s\n", record.t.size(), record.stats.mean_abs_omega);
    std::vector<double> x(4000);
    for (std::size_t i = 0; i < x.size(); ++i) x[i] = std::sin(0.05 * static_cast<double>(i));
    const snake::cls::Evidence e = snake::cls::classify_series(x, 0.01);
    std::printf("a sine: %s\n", snake::cls::to_string(e.label));
    return record.t.empty() ? 1 : 0;
}
