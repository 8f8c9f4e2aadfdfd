// Local and global bifurcations of the isolated wheel in k.
//
// Local: the pitchfork of the x = 0 fixpoints at a_c = 1; for a > 1 the Hopf point of the
// x = 0 fixpoint at phi = pi/2, in closed form from the Hurwitz condition of its
// characteristic polynomial  l^3 + (F + 1/tau) l^2 + (F/tau - K) l + K (a - 1)/tau  with
// K = k/I, F = f/I:  c2 c1 = c0  <=>  K_H = F (F + 1/tau) / (tau (F + a/tau)).
//
// Global: a heteroclinic connection, where a branch of a saddle's 1-D unstable manifold
// reaches another saddle, found by bisection in k on the branch's fate (it turns back
// before the target saddle, or passes it).
//
// Errors: throws nothing but std::bad_alloc; what is not found is reported in the result
// (a note, an empty branch).
#pragma once

#include "engine/wheel/model.hpp"

#include <string>

namespace snake::wheel {

/// The pitchfork point of the x = 0 fixpoints.
constexpr double kPitchforkA = 1.0;

/// k of the Hopf bifurcation of the x = 0 fixpoint (a > 1; NaN otherwise). p.k is ignored.
double hopf_k(const Params& p);

/// A branch of the unstable manifold of a saddle, and the saddle it may reach.
struct Connection {
    std::string name;       ///< "het" (a <= 1), "SHE", "HE" (a > 1)
    double from_phi;        ///< the saddle the branch leaves
    double from_x;
    int direction;          ///< +1: the branch with omega > 0, -1: omega < 0
    double target_phi;      ///< phi of the saddle it may reach
};

/// The connections of the routes to locomotion: for a <= 1 the one-step heteroclinic
/// (saddle pi/2 -> saddle 3 pi/2); for a > 1, with p1 = acos(x*), the branch of the saddle
/// at p1 with omega > 0 reaching the saddle at pi - p1 (SHE: by the symmetry
/// (x, phi, omega) -> (-x, pi - phi, -omega) the connection back exists at the same k) and
/// the saddle at pi + p1 (HE).
std::vector<Connection> route_connections(double a);

/// Fate of the branch at k: +1 it passes the target saddle, -1 it turns back first (or
/// settles), 0 undecided within t_max.
int fate(const Params& p, const Connection& c, double t_max = 400.0);

struct Crossing {
    double k = 0;
    bool found = false;
    std::string note;
};

/// The k between lo and hi where the fate changes (it is `fate_lo` at lo and the other at
/// hi), by bisection to the relative tolerance.
double bisect_fate(Params p, const Connection& c, double lo, double hi, int fate_lo, double rel_tol);

/// Bisection on the fate between k_lo (turns back) and k_hi (passes), to rel. tolerance.
/// If the fates at the ends do not differ, scans k_lo..k_hi for a sign change first.
Crossing connection_k(Params p, const Connection& c, double k_lo, double k_hi, double rel_tol = 1e-9);

}  // namespace snake::wheel
