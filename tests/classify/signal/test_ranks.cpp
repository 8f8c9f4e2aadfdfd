// classify/signal/ranks.hpp: the radix rank order is the order of a stable sort by value (ties by
// index, -0 as +0), for negative, positive, repeated and extreme values.
#include "classify/signal/ranks.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <random>

namespace {

std::vector<std::size_t> stable_order(const std::vector<double>& v) {
    std::vector<std::size_t> o(v.size());
    std::iota(o.begin(), o.end(), 0);
    std::stable_sort(o.begin(), o.end(), [&](std::size_t a, std::size_t b) { return v[a] < v[b]; });
    return o;
}

}  // namespace

TEST_CASE("the radix rank order is a stable sort's", "[classify]") {
    std::mt19937 g(11);
    std::normal_distribution<double> normal(0, 1);
    std::uniform_int_distribution<int> level(-3, 3);
    std::vector<double> v;
    for (int i = 0; i < 5000; ++i) v.push_back(normal(g) * std::pow(10.0, level(g) * 50));  // 1e-150 .. 1e150
    for (int i = 0; i < 3000; ++i) v.push_back(0.25 * level(g));                           // many ties
    for (int i = 0; i < 50; ++i) v.push_back(i % 2 ? -0.0 : 0.0);                          // signed zeros
    v.push_back(std::numeric_limits<double>::max());
    v.push_back(-std::numeric_limits<double>::max());
    v.push_back(std::numeric_limits<double>::denorm_min());
    v.push_back(-std::numeric_limits<double>::infinity());
    std::shuffle(v.begin(), v.end(), g);
    CHECK(snake::cls::rank_order(v) == stable_order(v));
    // the buffered form gives the same, also when its buffers held a longer series before
    snake::cls::RankBuffers work;
    std::vector<std::size_t> out;
    snake::cls::rank_order(std::vector<double>(20000, 1.0), work, out);
    snake::cls::rank_order(v, work, out);
    CHECK(out == stable_order(v));
    CHECK(snake::cls::rank_order({}).empty());
    CHECK(snake::cls::rank_order({2.0}) == std::vector<std::size_t>{0});
}
