// Reference systems as TwinSystems, with known largest Lyapunov exponents: the ground truth
// of the model-based chaos tests (tests/classify/model_tests/test_benettin.cpp, test_cross_distance.cpp).
//   Lorenz (10, 28, 8/3)           lambda = 0.9056 (Sprott's table)   strongly chaotic
//   Henon map (1.4, 0.3)           lambda = 0.4192 per iteration      strongly chaotic
//   Stuart-Landau limit cycle      lambda = 0 (a neutral phase)       regular
//   Lorenz-96 (N, F = 8)           high-dimensional chaos (its exponent: from Benettin here)
//   coupled logistic maps          lambda = ln 2 per iteration without coupling
//   Mackey-Glass (tau 17, 30)      a delay equation: chaos in an infinite-dimensional state
//
// Errors: throws nothing but std::bad_alloc; a flow that blows up reports healthy() = false.
#pragma once

#include "classify/model_tests/twin_system.hpp"

#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace snake {

/// A system whose state is a vector of doubles: reference and twin, the Euclidean norm, the
/// state as its own observable. Derived classes advance a state.
class VectorTwin : public TwinSystem {
public:
    VectorTwin(std::vector<double> start, std::string name);

    int dimension() const override { return static_cast<int>(ref_.size()); }
    double time() const override { return t_; }
    void advance_reference(double span) override { t_ += advance(ref_, span); }
    void advance_twin(double span) override { advance(twin_, span); }
    std::unique_ptr<Snapshot> snapshot() const override;
    void place_twin(const Snapshot& at, const std::vector<double>& d) override;
    std::vector<double> difference() const override;
    std::vector<double> observable(bool twin) const override { return twin ? twin_ : ref_; }
    bool healthy() const override;
    std::string norm() const override { return name_ + ": Euclidean in the state coordinates"; }

protected:
    /// Advances s by span; returns the time actually advanced (whole steps).
    virtual double advance(std::vector<double>& s, double span) const = 0;

private:
    std::vector<double> ref_, twin_;
    double t_ = 0;
    std::string name_;
};

/// A flow ds/dt = f(s), integrated with classical RK4 at a fixed step (the same steps for
/// reference and twin, so their difference is the flow's, not the integrator's).
class OdeTwin : public VectorTwin {
public:
    using Field = std::function<void(const std::vector<double>& s, std::vector<double>& ds)>;
    OdeTwin(Field f, std::vector<double> start, double step, std::string name);

protected:
    double advance(std::vector<double>& s, double span) const override;

private:
    Field f_;
    double h_;
};

/// A map s -> g(s); span counts iterations (rounded).
class MapTwin : public VectorTwin {
public:
    using Map = std::function<void(std::vector<double>& s)>;
    MapTwin(Map g, std::vector<double> start, std::string name);

protected:
    double advance(std::vector<double>& s, double span) const override;

private:
    Map g_;
};

/// n samples of the reference's observable, dt apart, after `skip` time units: one column per
/// coordinate in `coords` (every coordinate if empty).
std::vector<std::vector<double>> sample_observable(TwinSystem& s, double dt, std::size_t n, const std::vector<int>& coords = {},
                                                   double skip = 0);

/// Lorenz (sigma 10, rho 28, beta 8/3) from (1, 1, 1), RK4 step h.
std::unique_ptr<OdeTwin> lorenz_twin(double h = 0.005);
/// Roessler (a 0.2, b 0.2, c 5.7) from (1, 1, 0), RK4 step h: a slow exponent (about 0.071)
/// against its main frequency (about 0.17: lambda / f about 0.4).
std::unique_ptr<OdeTwin> rossler_twin(double h = 0.01);
/// Thomas' cyclically symmetric flow dx/dt = sin y - b x (and cyclic), b = 0.18, from
/// (0.1, 0, 0), RK4 step h.
std::unique_ptr<OdeTwin> thomas_twin(double h = 0.02);
/// Stuart-Landau: dz/dt = (1 + i w) z - |z|^2 z, a stable limit cycle |z| = 1 of period 2 pi / w.
std::unique_ptr<OdeTwin> limit_cycle_twin(double w = 2.0, double h = 0.005);
/// Henon (a 1.4, b 0.3) from (0.1, 0.1).
std::unique_ptr<MapTwin> henon_twin();
/// Lorenz-96: dx_i/dt = (x_{i+1} - x_{i-2}) x_{i-1} - x_i + F, i = 0..n-1 cyclic, from x_i = F
/// with x_0 += 0.01; RK4 step h.
std::unique_ptr<OdeTwin> lorenz96_twin(int n, double forcing = 8.0, double h = 0.01);
/// A ring of n logistic maps f(x) = 4 x (1 - x), diffusively coupled:
/// x_i <- (1 - eps) f(x_i) + eps / 2 (f(x_{i-1}) + f(x_{i+1})); from a fixed irregular start.
std::unique_ptr<MapTwin> coupled_map_lattice_twin(int n, double eps);
/// Mackey-Glass: dx/dt = 0.2 x(t - tau) / (1 + x(t - tau)^10) - 0.1 x(t), from x = 1.2 on
/// [-tau, 0]. The state is the history x(t - tau .. t) on a grid of step h (tau / h + 1
/// values, oldest first; observable(..).back() is x(t)), advanced by Heun's method, whose two
/// delayed values lie on the grid. The twin is displaced in that history.
std::unique_ptr<VectorTwin> mackey_glass_twin(double tau, double h = 0.05);

}  // namespace snake
