// Assembled results of the isolated-wheel theory, for the command line and for scripts:
// the bifurcation diagram in k (critical values, continued cycle branches, fixpoint
// branches) and the phase portrait (trajectories, unstable manifolds, cycles).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "engine/wheel/bifurcations.hpp"
#include "engine/wheel/cycles.hpp"
#include "engine/wheel/model.hpp"

#include <ostream>
#include <string>
#include <utility>
#include <vector>

namespace snake::wheel {

/// The stable cycles at p.k: the rotating one from a start at omega0 and, for a > 1, the
/// librating one around phi = pi/2 (each only if found).
std::vector<Cycle> stable_cycles(const Params& p, double omega0);

struct DiagramOptions {
    double k_lo = 0.01, k_hi = 100;   ///< k searched
    double k_start = -1;              ///< k of the rotating start; <= 0: 1.3 x the largest critical k (at least 1)
    double omega0 = 10;               ///< initial omega of the rotating start
    int max_points = 2000;            ///< continuation points per branch
};

struct FoundConnection {
    Connection connection;
    Crossing crossing;
};

struct Diagram {
    Params p;
    DiagramOptions options;
    double k_hopf = 0;                          ///< > 0 for a > 1
    std::vector<FoundConnection> connections;   ///< the route's heteroclinic connections
    double k_start = 0;                         ///< where the rotating branch started
    bool rotating_found = false;
    std::vector<std::pair<std::string, Branch>> branches;  ///< "rotating", "librating"
};

Diagram bifurcation_diagram(const Params& p, const DiagramOptions& options);

/// CSV: branch,kind,k,stable,mean_omega,omega_min,omega_max,phi_min,phi_max,period,mu1,mu2
/// (cycle branches, then the fixpoint branches on 401 k values over [k_lo, k_hi]).
void write_diagram_csv(std::ostream& o, const Diagram& d);

/// CSV: curve,kind,t,x,phi,omega (sample trajectories, both branches of every saddle's
/// 1-D unstable manifold, saddles, stable fixpoints, stable cycles). Returns the curve count.
int write_portrait_csv(std::ostream& o, const Params& p, double omega0);

}  // namespace snake::wheel
