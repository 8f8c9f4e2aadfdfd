// Limit cycles of the isolated wheel: shooting on a Poincare section with Newton, Floquet
// multipliers, and pseudo-arclength continuation in k (which passes the saddle-node of
// cycles and follows the unstable branch).
//
// Sections: a rotating cycle (locomotion, mean omega != 0) is a fixed point of the map
// phi = phi_s -> phi = phi_s + 2 pi (omega > 0); a librating cycle (forth-and-back, mean
// omega = 0) around phi_c is a fixed point of the map from phi = phi_c with omega > 0 to
// the next such crossing. The unknowns are (x, omega) on the section.
//
// Errors: throws nothing but std::bad_alloc; a cycle not found is reported in the result.
#pragma once

#include "engine/wheel/model.hpp"

#include <complex>
#include <vector>

namespace snake::wheel {

enum class CycleKind { rotating, librating };
const char* to_string(CycleKind k);

struct Cycle {
    CycleKind kind = CycleKind::rotating;
    double section_phi = 0;          ///< phi_s (rotating) or phi_c (librating)
    double k = 0;
    double x = 0, omega = 0;         ///< the point on the section
    double period = 0;
    double mean_omega = 0;           ///< 2 pi / period for rotating (direction +), 0 for librating
    double omega_min = 0, omega_max = 0;
    double phi_min = 0, phi_max = 0; ///< over one period
    std::complex<double> multipliers[2];  ///< nontrivial Floquet multipliers (of the section map)
    bool stable = false;             ///< both |multipliers| < 1
    bool converged = false;
    double residual = 0;
};

/// Newton on the section map from the guess (x, omega) at parameters p. Fills every field.
Cycle find_cycle(const Params& p, CycleKind kind, double section_phi, double x, double omega);

/// Integrates from a rotating start (x = 0, phi = 0, omega = omega0) for t_settle and, if it
/// keeps rotating, refines the cycle it settled on. converged = false if none.
Cycle settle_rotating(const Params& p, double omega0 = 10.0, double t_settle = 200.0);
/// Same for a librating cycle around phi_c (started next to the fixpoint there).
Cycle settle_librating(const Params& p, double phi_c, double t_settle = 400.0);

struct ContinuationOptions {
    double ds = 0.02;          ///< initial arclength step in (x, omega, k)
    double ds_min = 1e-6;
    double ds_max = 0.5;
    int max_points = 2000;
    double k_min = 0, k_max = 1e3;
    double max_period = 500;   ///< stop when the cycle approaches a homoclinic/heteroclinic orbit
    double max_multiplier = 1e5;  ///< stop where single shooting loses its accuracy
};

struct Branch {
    std::vector<Cycle> points;       ///< in the order followed
    std::vector<double> folds;       ///< k of the saddle-nodes of cycles passed (turning points)
    std::string end;                 ///< why it stopped
};

/// Pseudo-arclength continuation from a converged cycle, first in the direction of dk_sign.
Branch continue_cycle(const Params& p, const Cycle& start, int dk_sign, const ContinuationOptions& opt = {});

}  // namespace snake::wheel
