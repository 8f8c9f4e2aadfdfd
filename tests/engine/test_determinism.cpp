// Determinism: the same spec gives bit-identical records, on any thread, in any order.
#include "engine/simulation.hpp"
#include "tests/engine/spec_for.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstdio>
#include <thread>
#include <vector>

using snake::SimSpec;

// 5 cars, k = 2, 2 s, defaults. A change of the physics changes it: update it consciously with
// the value this test prints (build/tests/test_engine_determinism "[golden]").
#define GOLDEN_HASH "1ef9300e5a77b7bb"  // the 2 ms default step (ab2ca71644dd9e07 at 1 ms before: the original's contact model, 10 iterations, warm start of every row, canonical solver order, friction rows that see the step's torques, ODE's joint softness on the car-car joints)

namespace {
using snake_test::spec_for;
std::string hex(std::uint64_t h) {
    char b[32];
    std::snprintf(b, sizeof b, "%016llx", static_cast<unsigned long long>(h));
    return b;
}
}  // namespace

TEST_CASE("a run's record hashes to the same value twice", "[engine][determinism]") {
    const SimSpec s = spec_for(2.0, 5, 5.0);
    const auto a = snake::simulate(s);
    const auto b = snake::simulate(s);
    CHECK(a.samples() == 501);
    CHECK(hex(a.hash()) == hex(b.hash()));
    CHECK(a.omega == b.omega);
    CHECK(a.head_pose == b.head_pose);
}

TEST_CASE("runs on two threads at once equal the same runs in series bit for bit", "[engine][determinism]") {
    const std::vector<SimSpec> specs = {spec_for(2.0, 5, 4.0), spec_for(5.0, 3, 4.0), spec_for(1.0, 1, 4.0),
                                        spec_for(0.7, 2, 4.0)};
    std::vector<std::uint64_t> serial, parallel(specs.size());
    for (const auto& s : specs) serial.push_back(snake::simulate(s).hash());
    // Two threads, each taking every other run, in the reverse order.
    auto worker = [&](std::size_t start) {
        for (std::size_t i = specs.size() - 1 - start;; i -= 2) {
            parallel[i] = snake::simulate(specs[i]).hash();
            if (i < 2) break;
        }
    };
    std::thread t0(worker, 0), t1(worker, 1);
    t0.join();
    t1.join();
    for (std::size_t i = 0; i < specs.size(); ++i) {
        INFO("run " << i);
        CHECK(hex(parallel[i]) == hex(serial[i]));
    }
}

TEST_CASE("stepping through the API equals run(): a Simulation is restartable state", "[engine][determinism]") {
    SimSpec s = spec_for(2.0, 5, 2.0);
    snake::Simulation sim(s);
    sim.advance(1.0);
    const auto w = sim.wheel(3);
    snake::Simulation again(s);
    const long steps = std::lround(1.0 / s.numerics.dt);
    for (long i = 0; i < steps; ++i) again.step();
    const auto w2 = again.wheel(3);
    CHECK(w.phi == w2.phi);
    CHECK(w.omega == w2.omega);
    CHECK(w.x == w2.x);
    CHECK(sim.time() == Approx(1.0));
}

TEST_CASE("golden hash of a short reference run", "[engine][determinism][golden]") {
    // Pins the engine's numerics on this platform (Debian 12, Bullet 3.24 double). A change
    // of the physics must change this value consciously (see docs/validation/convergence.md).
    const auto r = snake::simulate(spec_for(2.0, 5, 2.0));
    INFO("hash " << hex(r.hash()));
    CHECK(hex(r.hash()) == GOLDEN_HASH);
}

TEST_CASE("a replica seed gives a different but reproducible run and seed 0 the exact start", "[engine][determinism]") {
    SimSpec s = spec_for(2.0, 3, 2.0);
    const auto base = snake::simulate(s);
    s.seed = 7;
    const auto a = snake::simulate(s), b = snake::simulate(s);
    CHECK(hex(a.hash()) == hex(b.hash()));
    CHECK(hex(a.hash()) != hex(base.hash()));
    CHECK(a.phi[0] != base.phi[0]);
    CHECK(std::fabs(a.phi[0] - base.phi[0]) < 0.01);  // a small shift of the start
    CHECK(base.phi[0] == Approx(-M_PI / 3).epsilon(1e-12));
    s.seed = 8;
    CHECK(hex(snake::simulate(s).hash()) != hex(a.hash()));
}

TEST_CASE("clone() continues bit for bit and replays changes and perturbations", "[engine][determinism]") {
    SimSpec s = spec_for(1.0, 3, 10.0);
    snake::Simulation a(s);
    a.advance(0.4);
    a.set_drive(2.0, 1.2);       // adiabatic-continuation style change
    a.advance(0.3);
    a.perturb_wheel(2, 1e-6, 0);  // twin-run style perturbation
    a.advance(0.3);
    const auto b = a.clone();
    CHECK(b->steps() == a.steps());
    a.advance(1.0);
    b->advance(1.0);
    for (int w = 0; w < a.wheels(); ++w) {
        CHECK(a.wheel(w).phi == b->wheel(w).phi);
        CHECK(a.wheel(w).omega == b->wheel(w).omega);
        CHECK(a.wheel(w).x == b->wheel(w).x);
    }
    double pa[3], va[3], pb[3], vb[3];
    a.centre_of_mass(pa, va);
    b->centre_of_mass(pb, vb);
    CHECK(pa[0] == pb[0]);
    CHECK(va[1] == vb[1]);
    // a twin with a tiny perturbation separates from the original, but only slightly at first
    const auto twin = a.clone();
    twin->perturb_wheel(0, 1e-9, 0);
    twin->advance(0.1);
    a.advance(0.1);
    CHECK(twin->wheel(0).x != a.wheel(0).x);
    CHECK(std::fabs(twin->wheel(0).x - a.wheel(0).x) < 1e-3);
}

TEST_CASE("set_slope tilts gravity of a running simulation", "[engine]") {
    SimSpec s = spec_for(0.0, 2, 3.0);
    s.controller.wheel_friction = 0;
    snake::Simulation sim(s);
    sim.advance(0.5);
    double p0[3], v0[3];
    sim.centre_of_mass(p0, v0);
    sim.set_slope(0.2);
    sim.advance(1.0);
    double p1[3], v1[3];
    sim.centre_of_mass(p1, v1);
    CHECK(std::fabs(v0[0]) < 1e-3);
    CHECK(v1[0] < -1.0);  // rolls downhill (-x) once the ground is tilted
    CHECK_THROWS_AS(sim.set_slope(3.0), snake::InvalidSpec);
}
