#include "classify/model_tests/reference_flows.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace snake {

namespace {
struct VectorSnapshot : TwinSystem::Snapshot {
    std::vector<double> s;
};
const std::vector<double>& state_of(const TwinSystem::Snapshot& at) {
    return dynamic_cast<const VectorSnapshot&>(at).s;
}
std::vector<double> minus(const std::vector<double>& a, const std::vector<double>& b) {
    std::vector<double> d(a.size());
    for (std::size_t i = 0; i < a.size(); ++i) d[i] = a[i] - b[i];
    return d;
}
bool finite(const std::vector<double>& v) {
    for (double x : v)
        if (!std::isfinite(x)) return false;
    return true;
}
}  // namespace

VectorTwin::VectorTwin(std::vector<double> start, std::string name)
    : ref_(start), twin_(std::move(start)), name_(std::move(name)) {}
std::unique_ptr<TwinSystem::Snapshot> VectorTwin::snapshot() const {
    auto s = std::make_unique<VectorSnapshot>();
    s->s = ref_;
    return s;
}
void VectorTwin::place_twin(const Snapshot& at, const std::vector<double>& d) {
    twin_ = state_of(at);
    for (std::size_t i = 0; i < twin_.size(); ++i) twin_[i] += d[i];
}
std::vector<double> VectorTwin::difference() const { return minus(twin_, ref_); }
bool VectorTwin::healthy() const { return finite(ref_) && finite(twin_); }

OdeTwin::OdeTwin(Field f, std::vector<double> start, double step, std::string name)
    : VectorTwin(std::move(start), std::move(name)), f_(std::move(f)), h_(step) {}

double OdeTwin::advance(std::vector<double>& s, double span) const {
    const long n = std::lround(span / h_);
    const std::size_t m = s.size();
    std::vector<double> k1(m), k2(m), k3(m), k4(m), tmp(m);
    for (long i = 0; i < n; ++i) {
        f_(s, k1);
        for (std::size_t j = 0; j < m; ++j) tmp[j] = s[j] + 0.5 * h_ * k1[j];
        f_(tmp, k2);
        for (std::size_t j = 0; j < m; ++j) tmp[j] = s[j] + 0.5 * h_ * k2[j];
        f_(tmp, k3);
        for (std::size_t j = 0; j < m; ++j) tmp[j] = s[j] + h_ * k3[j];
        f_(tmp, k4);
        for (std::size_t j = 0; j < m; ++j) s[j] += h_ / 6.0 * (k1[j] + 2 * k2[j] + 2 * k3[j] + k4[j]);
    }
    return static_cast<double>(n) * h_;
}

MapTwin::MapTwin(Map g, std::vector<double> start, std::string name)
    : VectorTwin(std::move(start), std::move(name)), g_(std::move(g)) {}
double MapTwin::advance(std::vector<double>& s, double span) const {
    const long n = std::lround(span);
    for (long i = 0; i < n; ++i) g_(s);
    return static_cast<double>(n);
}

std::unique_ptr<OdeTwin> lorenz_twin(double h) {
    auto f = [](const std::vector<double>& s, std::vector<double>& ds) {
        ds[0] = 10.0 * (s[1] - s[0]);
        ds[1] = s[0] * (28.0 - s[2]) - s[1];
        ds[2] = s[0] * s[1] - 8.0 / 3.0 * s[2];
    };
    return std::make_unique<OdeTwin>(f, std::vector<double>{1, 1, 1}, h, "Lorenz (10, 28, 8/3)");
}

std::unique_ptr<OdeTwin> rossler_twin(double h) {
    auto f = [](const std::vector<double>& s, std::vector<double>& ds) {
        ds[0] = -s[1] - s[2];
        ds[1] = s[0] + 0.2 * s[1];
        ds[2] = 0.2 + s[2] * (s[0] - 5.7);
    };
    return std::make_unique<OdeTwin>(f, std::vector<double>{1, 1, 0}, h, "Roessler (0.2, 0.2, 5.7)");
}

std::unique_ptr<OdeTwin> thomas_twin(double h) {
    auto f = [](const std::vector<double>& s, std::vector<double>& ds) {
        const double b = 0.18;
        ds[0] = std::sin(s[1]) - b * s[0];
        ds[1] = std::sin(s[2]) - b * s[1];
        ds[2] = std::sin(s[0]) - b * s[2];
    };
    return std::make_unique<OdeTwin>(f, std::vector<double>{0.1, 0, 0}, h, "Thomas (b = 0.18)");
}

std::vector<std::vector<double>> sample_observable(TwinSystem& s, double dt, std::size_t n, const std::vector<int>& coords,
                                                   double skip) {
    if (skip > 0) s.advance_reference(skip);
    std::vector<int> which = coords;
    if (which.empty())
        for (int i = 0; i < static_cast<int>(s.observable(false).size()); ++i) which.push_back(i);
    std::vector<std::vector<double>> out(which.size());
    for (auto& col : out) col.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        s.advance_reference(dt);
        const std::vector<double> o = s.observable(false);
        for (std::size_t c = 0; c < which.size(); ++c) out[c].push_back(o[static_cast<std::size_t>(which[c])]);
    }
    return out;
}

std::unique_ptr<OdeTwin> limit_cycle_twin(double w, double h) {
    auto f = [w](const std::vector<double>& s, std::vector<double>& ds) {
        const double r2 = s[0] * s[0] + s[1] * s[1];
        ds[0] = s[0] - w * s[1] - r2 * s[0];
        ds[1] = w * s[0] + s[1] - r2 * s[1];
    };
    return std::make_unique<OdeTwin>(f, std::vector<double>{0.5, 0}, h, "Stuart-Landau limit cycle");
}

std::unique_ptr<MapTwin> henon_twin() {
    auto g = [](std::vector<double>& s) {
        const double x = 1.0 - 1.4 * s[0] * s[0] + s[1];
        s[1] = 0.3 * s[0];
        s[0] = x;
    };
    return std::make_unique<MapTwin>(g, std::vector<double>{0.1, 0.1}, "Henon (1.4, 0.3)");
}

std::unique_ptr<OdeTwin> lorenz96_twin(int n, double forcing, double h) {
    auto f = [n, forcing](const std::vector<double>& s, std::vector<double>& ds) {
        const auto at = [&](int i) { return s[static_cast<std::size_t>(((i % n) + n) % n)]; };
        for (int i = 0; i < n; ++i) ds[static_cast<std::size_t>(i)] = (at(i + 1) - at(i - 2)) * at(i - 1) - at(i) + forcing;
    };
    std::vector<double> start(static_cast<std::size_t>(n), forcing);
    start[0] += 0.01;
    return std::make_unique<OdeTwin>(f, start, h, "Lorenz-96 (N = " + std::to_string(n) + ", F = " + std::to_string(forcing) + ")");
}

std::unique_ptr<MapTwin> coupled_map_lattice_twin(int n, double eps) {
    auto g = [n, eps](std::vector<double>& s) {
        std::vector<double> f(s.size());
        for (std::size_t i = 0; i < s.size(); ++i) f[i] = 4.0 * s[i] * (1.0 - s[i]);
        for (int i = 0; i < n; ++i) {
            const double left = f[static_cast<std::size_t>((i + n - 1) % n)], right = f[static_cast<std::size_t>((i + 1) % n)];
            s[static_cast<std::size_t>(i)] = (1.0 - eps) * f[static_cast<std::size_t>(i)] + 0.5 * eps * (left + right);
        }
    };
    std::vector<double> start(static_cast<std::size_t>(n));
    for (int i = 0; i < n; ++i) start[static_cast<std::size_t>(i)] = 0.1 + 0.8 * std::fmod(0.618033988749895 * (i + 1), 1.0);
    return std::make_unique<MapTwin>(g, start, "coupled logistic maps (N = " + std::to_string(n) + ", eps = " + std::to_string(eps) + ")");
}

namespace {

class DelayTwin : public VectorTwin {
public:
    DelayTwin(double tau, double h, std::string name)
        : VectorTwin(std::vector<double>(static_cast<std::size_t>(std::lround(tau / h)) + 1, 1.2), std::move(name)), h_(h) {}

protected:
    double advance(std::vector<double>& s, double span) const override {
        const auto steps = static_cast<long>(std::lround(span / h_));
        const auto f = [](double x, double delayed) { return 0.2 * delayed / (1 + std::pow(delayed, 10)) - 0.1 * x; };
        for (long i = 0; i < steps; ++i) {
            const double x = s.back();
            const double k1 = f(x, s[0]), k2 = f(x + h_ * k1, s[1]);
            std::rotate(s.begin(), s.begin() + 1, s.end());  // the oldest value leaves, the slot takes the new one
            s.back() = x + 0.5 * h_ * (k1 + k2);
        }
        return static_cast<double>(steps) * h_;
    }

private:
    double h_;
};

}  // namespace

std::unique_ptr<VectorTwin> mackey_glass_twin(double tau, double h) {
    return std::make_unique<DelayTwin>(tau, h, "Mackey-Glass (tau = " + std::to_string(tau) + ")");
}

}  // namespace snake
