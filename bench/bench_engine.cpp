// Engine benchmark: simulated seconds per wall-clock second on one core, for trains of
// 1, 2, 3, 4, 5 and 10 cars at the default (converged) settings, and Bullet's share.
//   bench_engine [--duration S] [--cars 1,2,3,4,5,10] [--a A] [--k K] [--iterations N] [--dt DT] [--warm-start W] [--preset NAME] [--stages 1]
// --stages 1: also the share of each of Bullet's profile zones (engine/stage_profile.hpp).
#include "engine/parameters.hpp"
#include "engine/simulation.hpp"
#include "engine/stage_profile.hpp"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <sstream>
#include <string>
#include <vector>

int main(int argc, char** argv) {
    double duration = 300, a = 1, k = 2, dt = -1;
    int iterations = -1;
    double warm = -1;
    const snake::Preset* preset = nullptr;
    bool stages = false;
    std::vector<int> cars = {1, 2, 3, 4, 5, 10};
    for (int i = 1; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            std::printf("bench_engine [--duration S] [--cars 1,2,3,4,5,10] [--a A] [--k K] [--iterations N] [--dt DT] [--warm-start W] [--preset NAME] [--stages 1]\n"
                        "simulated seconds per wall second on one core, per train length (docs/validation/benchmarks.md)\n");
            return 0;
        }
    if (argc % 2 == 0) {
        std::fprintf(stderr, "bench_engine: every option takes a value (--help)\n");
        return 2;
    }
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string key = argv[i];
        const char* v = argv[i + 1];
        if (key == "--duration") duration = std::atof(v);
        else if (key == "--a") a = std::atof(v);
        else if (key == "--k") k = std::atof(v);
        else if (key == "--dt") dt = std::atof(v);
        else if (key == "--iterations") iterations = std::atoi(v);
        else if (key == "--warm-start") warm = std::atof(v);
        else if (key == "--stages") stages = std::atoi(v) != 0;
        else if (key == "--preset") {
            preset = snake::find_preset(v);
            if (!preset) {
                std::fprintf(stderr, "bench_engine: unknown preset %s; expected one of: %s\n", v, snake::preset_names().c_str());
                return 2;
            }
        }
        else if (key == "--cars") {
            cars.clear();
            std::stringstream s(v);
            std::string item;
            while (std::getline(s, item, ',')) cars.push_back(std::atoi(item.c_str()));
        } else {
            std::fprintf(stderr, "bench_engine: unknown option %s\n", key.c_str());
            return 2;
        }
    }
    std::printf("# a = %g, k = %g, duration = %g s simulated per run, preset %s\n", a, k, duration,
                preset ? preset->name : "none (the defaults)");
    std::printf("%5s %10s %10s %14s %12s %12s %10s\n", "cars", "dt", "iters", "sim_s/wall_s", "bullet_share",
                "mean_omega", "status");
    for (int n : cars) {
        snake::SimSpec spec;
        spec.cars = n;
        spec.car.k = k;
        spec.controller.a = a;
        spec.numerics.duration = duration;
        spec.numerics.transient = duration / 2;
        if (preset) snake::apply_preset(*preset, spec);
        if (dt > 0) spec.numerics.dt = dt;
        if (iterations > 0) spec.numerics.solver_iterations = iterations;
        if (warm >= 0) spec.numerics.warm_start = warm;
        if (stages) snake::enable_stage_profile(true);
        const snake::RunRecord r = snake::simulate(spec);
        const std::vector<snake::StageTime> zones = stages ? snake::stage_profile() : std::vector<snake::StageTime>{};
        snake::enable_stage_profile(false);
        std::printf("%5d %10g %10d %14.1f %11.1f%% %12.4f %10s\n", n, spec.numerics.dt, spec.numerics.solver_iterations,
                    duration / r.wall_seconds, 100.0 * r.bullet_seconds / r.wall_seconds, r.stats.mean_omega,
                    snake::to_string(r.status));
        for (const snake::StageTime& z : zones) {  // zones of at least 0.5 % of the run, nested by depth
            const double share = z.seconds / r.wall_seconds;
            if (share < 0.005) continue;
            const auto depth = static_cast<int>(std::count(z.zone.begin(), z.zone.end(), '/'));
            const std::string leaf = z.zone.substr(z.zone.rfind('/') == std::string::npos ? 0 : z.zone.rfind('/') + 1);
            std::printf("      %*s%-*s %6.1f %%  %8.2f us/step\n", 2 * depth, "", 48 - 2 * depth, leaf.c_str(),
                        100 * share, 1e6 * z.seconds * spec.numerics.dt / duration);
        }
    }
    return 0;
}
