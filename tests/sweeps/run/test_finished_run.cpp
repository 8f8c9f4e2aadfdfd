// A finished run: an engine exception is status "error" (not "diverged", which is a
// physical blow-up), and the MPI wire format gives back exactly what it was given.
#include "sweeps/run/finished_run.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

using snake::FinishedRun;

namespace {
// Equal values, NaN equal to NaN (a car field whose cars differ is NaN in the record).
bool same(const snake::out::AttrValue& a, const snake::out::AttrValue& b) {
    if (a.index() != b.index()) return false;
    if (const double* x = std::get_if<double>(&a)) {
        const double y = std::get<double>(b);
        return std::memcmp(x, &y, sizeof y) == 0;
    }
    return a == b;
}
template <class Container>
bool same_values(const Container& a, const Container& b) {
    if (a.size() != b.size()) return false;
    auto i = a.begin();
    auto j = b.begin();
    for (; i != a.end(); ++i, ++j) {
        if constexpr (std::is_same_v<typename Container::value_type, snake::out::AttrValue>) {
            if (!same(*i, *j)) return false;
        } else {
            if (i->first != j->first || !same(i->second, j->second)) return false;
        }
    }
    return true;
}
}  // namespace

TEST_CASE("a run the engine refuses is status error with the engine's message", "[sweeps][finished_run]") {
    snake::SweepConfig c;  // built by hand: parse_config would refuse it
    c.base.cars = 0;
    c.base.numerics.duration = 0.1;
    const FinishedRun r = snake::simulate_run(c, 0);
    CHECK(r.failed);
    CHECK(std::get<std::string>(r.data.attrs.at("status")) == "error");
    CHECK_THAT(std::get<std::string>(r.data.attrs.at("message")), Catch::Contains("cars"));
}

TEST_CASE("the wire format of a finished run round-trips exactly", "[sweeps][finished_run][mpi]") {
    snake::SweepConfig c;
    c.base.cars = 2;
    c.base.numerics.duration = 0.3;
    c.base.per_car.push_back({"k", {1.5, 2.5}});
    const FinishedRun a = snake::simulate_run(c, 7);
    const std::vector<char> bytes = snake::serialize(a);
    const FinishedRun b = snake::deserialize(bytes);
    CHECK(b.id == 7);
    CHECK(b.failed == a.failed);
    CHECK(same_values(b.row, a.row));
    CHECK(b.data.id == a.data.id);
    CHECK(same_values(b.data.attrs, a.data.attrs));
    CHECK(std::isnan(std::get<double>(a.data.attrs.at("k"))));  // the cars differ
    REQUIRE(b.data.arrays.size() == a.data.arrays.size());
    for (std::size_t i = 0; i < a.data.arrays.size(); ++i) {
        INFO(a.data.arrays[i].name);
        CHECK(b.data.arrays[i].name == a.data.arrays[i].name);
        CHECK(b.data.arrays[i].data == a.data.arrays[i].data);
        CHECK(b.data.arrays[i].rows == a.data.arrays[i].rows);
        CHECK(b.data.arrays[i].cols == a.data.arrays[i].cols);
        CHECK(b.data.arrays[i].float32 == a.data.arrays[i].float32);
        CHECK(b.data.arrays[i].units == a.data.arrays[i].units);
        CHECK(b.data.arrays[i].column_names == a.data.arrays[i].column_names);
    }
    CHECK(snake::serialize(b) == bytes);
    // a cut buffer is refused, not read past its end
    std::vector<char> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() / 2));
    CHECK_THROWS_AS(snake::deserialize(cut), std::runtime_error);
}
