// The stage profile (engine/stage_profile.hpp) times Bullet's zones of the calling thread:
// every step's zones once per step, a zone's children within it, nothing when it is off.
#include "engine/simulation.hpp"

#include <cmath>
#include "engine/stage_profile.hpp"

#include <catch2/catch.hpp>

#include <algorithm>

namespace {
const snake::StageTime* find(const std::vector<snake::StageTime>& z, const std::string& leaf) {
    for (const auto& s : z)
        if (s.zone.size() >= leaf.size() && s.zone.compare(s.zone.size() - leaf.size(), leaf.size(), leaf) == 0) return &s;
    return nullptr;
}
}  // namespace

TEST_CASE("the stage profile times each of Bullet's zones once per step and nests them", "[engine][profile]") {
    snake::SimSpec s;
    s.cars = 2;
    s.numerics.duration = 0.2;
    snake::enable_stage_profile(true);
    snake::Simulation sim(s);
    sim.advance(0.1);
    const long steps = std::lround(0.1 / s.numerics.dt);
    const auto zones = snake::stage_profile();
    snake::enable_stage_profile(false);
    const snake::StageTime* step = find(zones, "internalSingleStepSimulation");
    const snake::StageTime* solve = find(zones, "internalSingleStepSimulation/solveConstraints");
    REQUIRE(step);
    REQUIRE(solve);
    CHECK(step->calls == steps);
    CHECK(solve->calls == steps);
    CHECK(solve->seconds > 0);
    CHECK(solve->seconds <= step->seconds);
    // off: nothing is timed
    snake::enable_stage_profile(false);
    sim.advance(0.05);
    CHECK(snake::stage_profile().empty());
}
