// The isolated wheel's two-parameter diagram in (a, k): the codimension-one curves, each
// traced by continuation in a, the codimension-two points where they meet or end, and a
// sample point of every phase region (docs/wheel_theory.md, "The (a, k) plane").
//
//   HB         the Hopf curve of the x = 0 fixpoint (a > 1), in closed form (bifurcations.hpp)
//   pitchfork  the line a = a_c = 1
//   het        the one-step heteroclinic connection (a < 1): saddle pi/2 -> saddle 3 pi/2
//   SHE, HE    the symmetric heteroclinic and the heteroclinic connections (a > 1)
//   SNC        the saddle-node (fold) of the rotating cycles
//
// A connection curve is continued in a: at each new a the connection's defining function
// (the fate of the saddle's unstable branch, bifurcations.hpp: it turns back before the
// target saddle or passes it) changes sign between the ends of a narrow bracket around the
// value predicted from the points before (secant), and bisection finds the root to the
// tolerance; a bracket that holds no root is widened, then the step in a halved. The SNC
// curve likewise: the rotating cycle at the fold before, moved to the new a, is the start of
// a short pseudo-arclength continuation in k (cycles.hpp) that passes the new fold.
//
// Errors: throws nothing but std::bad_alloc; a curve that cannot be continued says where
// and why it ended (Curve::end).
#pragma once

#include "engine/wheel/model.hpp"

#include <string>
#include <vector>

namespace snake::wheel {

struct CurveOptions {
    double a_from = 0.6, a_to = 2.0;   ///< a range
    double k_max = 100;                ///< k searched (the first point of a connection curve: (0, k_max])
    double da = 0.02;                  ///< step in a (halved where the continuation needs it, down to da_min)
    double da_min = 1e-4;
    double rel_tol = 1e-8;             ///< relative tolerance of k on a connection curve
    double a_c_gap = 2e-3;             ///< the connection curves stop this far from a_c = 1 (the saddles merge there)
};

struct CurvePoint {
    double a = 0, k = 0;
};

struct Curve {
    std::string name;                  ///< "HB", "pitchfork", "het", "SHE", "HE", "SNC"
    std::vector<CurvePoint> points;    ///< in the order traced
    std::string end;                   ///< why the continuation stopped ("" for a closed form)
};

struct SpecialPoint {
    std::string name;                  ///< e.g. "HB-SHE-pitchfork"
    double a = 0, k = 0;
    std::string note;                  ///< how it is located
};

struct Region {
    std::string phase;                 ///< "rest", "back-and-forth", "rotating", "bistable rest/rotating"
    double a = 0, k = 0;               ///< a sample point inside it
};

struct CurveSet {
    Params p;                          ///< tau, I, f (a and k are the plane's coordinates)
    CurveOptions options;
    std::vector<Curve> curves;
    std::vector<SpecialPoint> points;
    std::vector<Region> regions;
    double seconds = 0;                ///< wall time
};

/// Every curve over options.a_from..a_to (those that exist in the range).
CurveSet wheel_curves(const Params& p, const CurveOptions& options);

/// The curve's k at a by linear interpolation between its points; NaN outside them.
double curve_k(const Curve& c, double a);

/// JSON {"curves": [{"name", "points": [[a, k], ...], "end"}], "points": [...], "regions": [...]}.
std::string to_json(const CurveSet& s);
/// CSV: kind,name,a,k,note (a row per curve point, special point and region sample).
std::string to_csv(const CurveSet& s);
/// The text `snakesweep wheel curves` prints.
std::string to_text(const CurveSet& s);

}  // namespace snake::wheel
