// Sweep benchmark: runs per hour, speed-up from 1 to 2 threads, the driver's overhead
// against the same simulations in a bare loop, and the HDF5 writer's share: its thread's time
// writing, and the time the simulating threads waited for it (a full hand-over queue). Short
// runs (--duration 1) give the highest run rate, where a slow writer would show; the same runs
// prepared on 2 threads without the writer show what it costs them.
//   bench_sweep [CONFIG.toml] [--duration S] [--out DIR]
// Defaults: sweeps/examples/paper_modes.toml with 60 s simulated per run.
#include "engine/simulation.hpp"
#include "sweeps/config/config.hpp"
#include "sweeps/config/config_toml.hpp"
#include "sweeps/run/driver.hpp"
#include "sweeps/run/finished_run.hpp"

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

int main(int argc, char** argv) {
    std::string path = "sweeps/examples/paper_modes.toml", out = "/tmp";
    double duration = 60;
    for (int i = 1; i < argc; ++i) {
        const std::string a = argv[i];
        if (a == "--duration" && i + 1 < argc) duration = std::atof(argv[++i]);
        else if (a == "--out" && i + 1 < argc) out = argv[++i];
        else path = a;
    }
    snake::SweepConfig c = snake::load_config(path);
    c.base.numerics.duration = duration;
    c.base.numerics.transient = duration / 2;
    const std::size_t n = c.run_count();
    std::printf("# %s: %zu runs of %g s simulated\n", path.c_str(), n, duration);

    auto t0 = std::chrono::steady_clock::now();
    for (std::size_t id = 0; id < n; ++id) snake::simulate(c.run_spec(id));
    const double bare = seconds_since(t0);

    // What a sweep's two threads do without the writer: simulate and prepare every run
    // (simulate_run: the record, its statistics and label), the results dropped.
    t0 = std::chrono::steady_clock::now();
    {
        std::atomic<std::size_t> next{0};
        std::vector<std::thread> workers;
        for (int w = 0; w < 2; ++w)
            workers.emplace_back([&] {
                for (std::size_t id = next++; id < n; id = next++) snake::simulate_run(c, id);
            });
        for (auto& w : workers) w.join();
    }
    const double unwritten = seconds_since(t0);

    double t[3] = {0, 0, 0}, writing[3] = {0, 0, 0}, cpu[3] = {0, 0, 0}, waiting[3] = {0, 0, 0};
    for (int threads : {1, 2}) {
        snake::SweepOptions o;
        o.output = out + "/bench_sweep_" + std::to_string(threads) + ".h5";
        o.threads = threads;
        o.force = true;
        o.progress = false;
        t0 = std::chrono::steady_clock::now();
        const snake::SweepResult r = snake::run_sweep(c, o);
        t[threads] = seconds_since(t0);
        writing[threads] = r.writer_seconds;
        waiting[threads] = r.writer_wait_seconds;
        cpu[threads] = r.writer_cpu_seconds;
    }
    std::printf("bare loop, 1 core        %8.2f s  (%.0f runs/hour)\n", bare, 3600 * n / bare);
    std::printf("sweep, 1 thread          %8.2f s  (%.0f runs/hour)  driver overhead %+.2f %%\n", t[1], 3600 * n / t[1],
                100 * (t[1] - bare) / bare);
    std::printf("sweep, 2 threads         %8.2f s  (%.0f runs/hour)  speed-up %.2fx\n", t[2], 3600 * n / t[2], t[1] / t[2]);
    std::printf("2 threads, no writer     %8.2f s  (%.0f runs/hour)  the runs prepared as a sweep does, not written\n",
                unwritten, 3600 * n / unwritten);
    for (int threads : {1, 2})
        std::printf("writer, %d thread%s        %8.3f s writing (%.2f ms per run; CPU %.3f s), simulating threads waited %.3f s\n",
                    threads, threads == 1 ? " " : "s", writing[threads], 1e3 * writing[threads] / static_cast<double>(n),
                    cpu[threads], waiting[threads]);
    return 0;
}
