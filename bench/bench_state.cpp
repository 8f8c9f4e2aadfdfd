// State benchmark: the cost of save_state, restore_state and clone() against a step and
// against replay_clone(), for trains of 1, 5 and 10 cars after 60 s (docs/validation/benchmarks.md).
//   bench_state [--at S] [--repeat N]
#include "engine/simulation.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
    double at = 60;
    int repeat = 200;
    for (int i = 1; i < argc; ++i) {
        const std::string key = argv[i];
        if (key == "--help" || key == "-h") {
            std::printf("bench_state [--at S] [--repeat N]: microseconds per save, restore, clone and step\n");
            return 0;
        }
        if (i + 1 >= argc) {
            std::fprintf(stderr, "bench_state: %s takes a value (--help)\n", key.c_str());
            return 2;
        }
        if (key == "--at") at = std::atof(argv[++i]);
        else if (key == "--repeat") repeat = std::atoi(argv[++i]);
        else {
            std::fprintf(stderr, "bench_state: unknown option %s\n", key.c_str());
            return 2;
        }
    }
    std::printf("# after %g s simulated; microseconds (one core); replay_clone in seconds\n", at);
    std::printf("%5s %10s %10s %10s %10s %10s %14s\n", "cars", "step", "save", "restore", "clone", "contacts",
                "replay_clone_s");
    for (int cars : {1, 5, 10}) {
        snake::SimSpec spec;
        spec.cars = cars;
        spec.numerics.duration = at + 10;
        snake::Simulation sim(spec);
        sim.advance(at);
        auto t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repeat; ++i) sim.step();
        const double step = seconds_since(t0) / repeat;
        t0 = std::chrono::steady_clock::now();
        snake::SimulationState st;
        for (int i = 0; i < repeat; ++i) st = sim.save_state();
        const double save = seconds_since(t0) / repeat;
        snake::Simulation target(spec);
        t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repeat; ++i) target.restore_state(st);
        const double restore = seconds_since(t0) / repeat;
        t0 = std::chrono::steady_clock::now();
        for (int i = 0; i < repeat / 10 + 1; ++i) (void)sim.clone();
        const double clone = seconds_since(t0) / (repeat / 10 + 1);
        t0 = std::chrono::steady_clock::now();
        (void)sim.replay_clone();
        const double replay = seconds_since(t0);
        std::printf("%5d %10.1f %10.1f %10.1f %10.1f %10d %14.2f\n", cars, 1e6 * step, 1e6 * save, 1e6 * restore,
                    1e6 * clone, sim.contact_points(), replay);
    }
    return 0;
}
