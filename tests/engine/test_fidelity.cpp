// The engine against the replica of the original simulation (docs/validation/fidelity.md): 5 cars,
// a = 1, flat ground, start from rest, 300 s, statistics over t = 240-300 s. The replica's
// numbers are pinned here from tests/data/fidelity_oracle.tsv, made by
//   bash scripts/fidelity/oracle_runs.sh build/oracle/lpz_replica tests/data/fidelity_oracle.tsv
// (each case: lpz_replica k=K a=1 cars=5 slope=0 T=300 t0=240 csv=1).
#include "engine/simulation.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>

namespace {

snake::RunRecord run(double k) {
    snake::SimSpec s;
    s.cars = 5;
    s.controller.a = 1;
    s.car.k = k;
    s.numerics.duration = 300;
    s.numerics.transient = 240;
    s.numerics.record_rate = 100;
    return snake::simulate(s);
}

/// sqrt(2) x RMS of the last joint's yaw about its mean over the statistics window (rad).
double tail_swing(const snake::RunRecord& r) {
    const std::size_t J = static_cast<std::size_t>(r.joints);
    double sum = 0, sum2 = 0;
    std::size_t n = 0;
    for (std::size_t i = 0; i < r.samples(); ++i)
        if (r.t[i] >= 240 - 1e-9) {
            const double y = r.joint_yaw[i * J + J - 1];
            sum += y;
            sum2 += y * y;
            ++n;
        }
    const double m = sum / n;
    return std::sqrt(2.0 * std::max(0.0, sum2 / n - m * m));
}

}  // namespace

TEST_CASE("5 cars at a = 1: the mean wheel speed of the original within 5 % and its snaking", "[engine][fidelity][slow]") {
    struct Case {
        double k, replica;  // mean |omega| of all wheels, rad/s
    };
    for (const Case c : {Case{0.4, 27.983}, Case{1.0, 31.484}, Case{2.0, 30.016}}) {
        const auto r = run(c.k);
        INFO("k = " << c.k << ": mean |omega| " << r.stats.mean_abs_omega << " rad/s, replica " << c.replica
                    << "; tail swing " << tail_swing(r) << " rad");
        REQUIRE(r.status == snake::RunStatus::ok);
        CHECK(r.stats.mean_abs_omega == Approx(c.replica).epsilon(0.05));
        // snaking, not straight: the tail swings (replica: 0.15 / 0.33 / 0.52 rad)
        CHECK(tail_swing(r) > 0.05);
    }
    const auto still = run(0.3);
    CHECK(still.stats.mean_abs_omega < 0.5);  // at rest below k_c, as the original
}
