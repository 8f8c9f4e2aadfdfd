// The classifier's exponent against sampling and length, as markdown tables (docs/validation/
// classify.md, "Robustness"):
//   build/bench/classify_robustness [--quick]
// For each chaotic flow of the reference set (Roessler, Lorenz, Thomas, Mackey-Glass tau = 17)
// one coordinate is sampled at 10 to 200 points per mean period and 5,000 to 100,000 points,
// classified without parameters, and its exponent compared with Benettin's on the same
// equations (classify/model_tests/benettin.hpp, computed here); the maps (logistic r = 4, Henon) against
// length only. A cell: the exponent's error, "n/r" where the label is chaotic but the
// exponent is not resolved (the reason in the legend), or the label where it is not chaotic.
// The goal: within 10 % wherever the series holds at least 50 mean periods. About 10 minutes
// on one core (--quick: 3 sampling rates and 2 lengths, about 2 minutes).
#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/exponents/lyapunov.hpp"
#include "classify/model_tests/reference_flows.hpp"
#include "classify/testing/reference_series.hpp"

#include <cmath>
#include <cstdio>
#include <cstring>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace {

using namespace snake::cls;

struct Flow {
    const char* name;
    std::function<std::unique_ptr<snake::VectorTwin>()> make;
    int coordinate;            // the observed one (-1: the last, Mackey-Glass' x(t))
    double benettin_interval;  // renormalization interval of the reference
    double skip;               // time onto the attractor before sampling
};

std::vector<double> observe(const Flow& f, double dt, std::size_t n) {
    auto s = f.make();
    const int c = f.coordinate >= 0 ? f.coordinate : static_cast<int>(s->observable(false).size()) - 1;
    return snake::sample_observable(*s, dt, n, {c}, f.skip)[0];
}

/// The mean period (time) from a finely sampled stretch of the flow.
double mean_period_of(const Flow& f) {
    const double fine = f.coordinate >= 0 ? 0.01 : 0.5;
    const std::vector<double> x = observe(f, fine, 200000);
    return static_cast<double>(mean_period(x)) * fine;
}

int ok_cells = 0, long_cells = 0;

std::string cell(const std::vector<double>& x, double dt, double reference, double periods) {
    const Evidence ev = classify_series(x, dt);
    std::string c;
    bool ok = false;
    if (ev.rule == snake::cls::Rule::unresolved) {
        c = "n/r";  // undetermined: a positive exponent, its value not resolved (chaos not shown)
    } else if (ev.label != Label::chaotic) {
        c = to_string(ev.label);
    } else if (exponent_status(ev).use != ExponentUse::measured) {
        c = "n/r";
    } else {
        const double err = ev.exponent / reference - 1;
        char b[32];
        std::snprintf(b, sizeof b, "%+.0f %%", 100 * err);
        c = b;
        ok = std::fabs(err) <= 0.10;
    }
    if (periods >= 50) {
        ++long_cells;
        ok_cells += ok;
        if (!ok) c = "**" + c + "**";
    }
    return c;
}

}  // namespace

int main(int argc, char** argv) {
    const bool quick = argc > 1 && std::strcmp(argv[1], "--quick") == 0;
    const std::vector<double> per_period = quick ? std::vector<double>{15, 60, 200} : std::vector<double>{10, 20, 40, 60, 100, 200};
    const std::vector<std::size_t> lengths = quick ? std::vector<std::size_t>{5000, 20000}
                                                   : std::vector<std::size_t>{5000, 20000, 50000, 100000};
    const std::vector<Flow> flows = {
        {"Roessler (0.2, 0.2, 5.7), x", [] { return snake::rossler_twin(0.01); }, 0, 1.0, 500},
        {"Lorenz (10, 28, 8/3), x", [] { return snake::lorenz_twin(0.002); }, 0, 0.5, 50},
        {"Thomas (b = 0.18), x", [] { return snake::thomas_twin(0.02); }, 0, 1.0, 500},
        {"Mackey-Glass tau = 17, x(t)", [] { return snake::mackey_glass_twin(17); }, -1, 10.0, 1000},
    };
    std::printf("Cells: the exponent's error against Benettin's; n/r: undetermined, a positive exponent whose value is not resolved (chaos not shown); a label: not\n"
                "called chaotic. In bold: a cell of at least 50 mean periods that misses the 10 %% goal.\n\n");
    for (const Flow& f : flows) {
        auto s = f.make();
        const int intervals = f.benettin_interval >= 10 ? 3000 : 3000;
        const double reference = snake::largest_lyapunov(*s, f.skip, f.benettin_interval, intervals).exponent;
        const double period = mean_period_of(f);
        std::printf("**%s**: Benettin %.4g, mean period %.4g\n\n| points per mean period (dt) |", f.name, reference, period);
        for (std::size_t n : lengths) std::printf(" %zu |", n);
        std::printf("\n|---|");
        for (std::size_t i = 0; i < lengths.size(); ++i) std::printf("---|");
        std::printf("\n");
        for (double p : per_period) {
            const double dt = period / p;
            std::printf("| %.0f (%.3g) |", p, dt);
            const std::vector<double> all = observe(f, dt, lengths.back());
            for (std::size_t n : lengths) {
                const std::vector<double> x(all.begin(), all.begin() + static_cast<long>(n));
                std::printf(" %s |", cell(x, dt, reference, static_cast<double>(n) / p).c_str());
                std::fflush(stdout);
            }
            std::printf("\n");
        }
        std::printf("\n");
    }
    {  // the maps: length only
        namespace ref = snake::cls::reference;
        auto h = snake::henon_twin();
        const double henon = snake::largest_lyapunov(*h, 100, 1, 20000).exponent;
        std::printf("**Maps** (lag 1)\n\n| map | Benettin |");
        for (std::size_t n : lengths) std::printf(" %zu |", n);
        std::printf("\n|---|---|");
        for (std::size_t i = 0; i < lengths.size(); ++i) std::printf("---|");
        std::printf("\n| logistic r = 4 | %.4g |", std::log(2.0));
        for (std::size_t n : lengths) std::printf(" %s |", cell(ref::logistic(4.0, n), 1, std::log(2.0), 1e9).c_str());
        std::printf("\n| Henon (1.4, 0.3) | %.4g |", henon);
        for (std::size_t n : lengths) std::printf(" %s |", cell(ref::henon(n), 1, henon, 1e9).c_str());
        std::printf("\n\n");
    }
    std::printf("%d of %d cells with at least 50 mean periods within 10 %%\n", ok_cells, long_cells);
    return 0;
}
