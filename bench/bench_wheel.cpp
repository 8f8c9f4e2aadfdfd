// Isolated-wheel benchmark: a bifurcation diagram of 2,000 continuation points in k for
// one a (the stable rotating branch from k = 60 down to its saddle-node and on along the
// unstable branch), plus the bisections of the heteroclinic connections.
//   bench_wheel [--a A] [--points N]
#include "engine/wheel/bifurcations.hpp"
#include "engine/wheel/cycles.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>

using namespace snake::wheel;

int main(int argc, char** argv) {
    double a = 0.95;
    int points = 2000;
    for (int i = 1; i + 1 < argc; i += 2) {
        const std::string k = argv[i];
        if (k == "--a") a = std::atof(argv[i + 1]);
        else if (k == "--points") points = std::atoi(argv[i + 1]);
    }
    Params p;
    p.a = a;
    p.k = 60;
    auto t0 = std::chrono::steady_clock::now();
    const Cycle c = settle_rotating(p, 20);
    ContinuationOptions o;
    o.k_min = 0.01;
    o.k_max = 100;
    o.max_points = points;
    o.ds = o.ds_max = 60.0 / points;  // about `points` steps over the branch
    o.max_multiplier = 1e12;          // do not stop early: this is a timing
    const Branch b = continue_cycle(p, c, -1, o);
    const double t_cont = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    t0 = std::chrono::steady_clock::now();
    int found = 0;
    for (const Connection& conn : route_connections(a)) found += connection_k(p, conn, 0.5, 60).found;
    const double t_het = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("a = %g: continuation %zu points in %.2f s (%.2f ms per point), folds at", a, b.points.size(), t_cont,
                1e3 * t_cont / b.points.size());
    for (double f : b.folds) std::printf(" %.6f", f);
    std::printf("; end: %s\n", b.end.c_str());
    std::printf("a = %g: %d heteroclinic connection(s) by bisection to 1e-9 in %.2f s\n", a, found, t_het);
    return 0;
}
