// The Lyapunov spectrum of a flow seen in one coordinate from local linear maps in its delay
// embedding (Eckmann & Ruelle 1985; Sano & Sawada 1985): around each point of a path through
// the embedding, the map taking its nearest neighbours' offsets to their offsets `span`
// samples later is fitted by least squares; the product of these maps along the path, kept
// orthonormal by QR (as Benettin's method keeps its tangent vectors), gives the exponents as
// the mean logs of R's diagonal.
//
// Where the divergence of nearest neighbours (lyapunov.hpp) measures finite separations, and so
// bends early for a flow whose separations grow slowly against the attractor's folds (Roessler:
// 10-29 % low at every sampling and length), the local maps measure the linearised flow itself.
// They can be wrong in their own way: a delay embedding with more coordinates than the flow has
// gives spurious exponents, and a fit spoiled by noise or curvature spreads the spectrum. The
// check is the flow's own: a flow's spectrum holds a zero exponent (the direction along the
// flow), so with one positive exponent the second must come out near zero, over one lag and
// over half a lag, and the largest must not depend on the span. Only an estimate that passes
// both is used (else the divergence's stands).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "classify/embedding/embedding.hpp"

#include <limits>
#include <string>
#include <vector>

namespace snake::cls {

/// |second exponent| at most this fraction of the largest, at both spans: the flow's zero
/// exponent found. Measured (20,000 points, 3-7 delays, Roessler, Lorenz, Thomas and
/// Mackey-Glass at 10-200 samples per period): every estimate that passes is within 12 % of
/// Benettin's; Thomas' flow in x fails at every dimension (0.12-0.55, the largest 46-270 %
/// high), as do embeddings wider than the flow needs (Lorenz in 4-7 delays: 0.52-0.64 at one
/// span, 19-115 % high) and Mackey-Glass in 3 (0.16-0.34, 66-84 % high).
inline constexpr double kZeroExponentTolerance = 0.1;
/// |largest over one lag / largest over half a lag - 1| at most this.
inline constexpr double kMaxSpanDrift = 0.15;
/// The longest product of local maps (maps along the path; the path's first
/// kMaxJacobianMaps x span samples): enough for Roessler's slow exponent to 1-3 %.
inline constexpr std::size_t kMaxJacobianMaps = 20000;

struct JacobianSpectrum {
    std::vector<double> exponents;  ///< per time unit, in QR's order (descending but for noise)
    double error = 0;               ///< per time unit: standard error of exponents[0] from 10 batch means
    std::size_t span = 0;           ///< samples each local map spans
    std::size_t maps = 0;           ///< local maps in the product
    std::size_t neighbours = 0;     ///< points per local fit
};

/// The spectrum from local maps over `span` samples, neighbours outside the Theiler window;
/// neighbours = 0: 2 m + 2. Empty exponents if no map could be fitted.
JacobianSpectrum jacobian_spectrum(const Embedding& e, double dt, std::size_t span, std::size_t theiler,
                                   std::size_t neighbours = 0, std::size_t max_maps = kMaxJacobianMaps);

struct JacobianExponent {
    enum class Status {
        accepted,
        not_tried,            ///< a map (lag 1: the global model's case), several columns, or a noisy series
        too_few_coordinates,  ///< fewer than 3 delay coordinates (a chaotic flow needs 3)
        too_few_maps,         ///< fewer than 100 local maps at either span
        not_positive,         ///< the largest exponent is not positive
        no_zero_exponent,     ///< the second exponent is not near zero at both spans
        span_dependent,       ///< the largest differs between the two spans
    } status = Status::not_tried;
    bool accepted() const { return status == Status::accepted; }
    double exponent = std::numeric_limits<double>::quiet_NaN();     ///< per time unit (at one lag)
    double uncertainty = std::numeric_limits<double>::quiet_NaN();  ///< max(batch error, half the two spans' difference)
    JacobianSpectrum at_lag, at_half_lag;  ///< spans of one lag and of half a lag (rounded down, at least 1 sample)
    std::size_t dimension = 0;             ///< delay coordinates of the embedding
    bool as_given = false;                 ///< of the series as given, not its noise-reduced copy (classify.cpp: where the reduction found "noise" it could not take away)
    std::string note;                      ///< why accepted or not, for the reader
};

/// The local maps' exponent of a flow embedded with lag >= 2, checked as above; the value is
/// the one over a lag.
JacobianExponent flow_jacobian_exponent(const Embedding& e, double dt, std::size_t theiler);

/// Delay coordinates tried by local_maps_exponent: the false-neighbour dimension and one more
/// (Mackey-Glass, tau = 17: 3 chosen, whose local maps are 66-178 % high with no zero
/// exponent; with 4 they pass and are within 7 %).
inline constexpr std::size_t kLocalMapDimensions = 2;

/// flow_jacobian_exponent of x embedded with the lag in `dimension`, then one delay more
/// (Theiler window: theiler_window, lyapunov.hpp): the first that passes, else the first's
/// result (its note says what the next gave).
JacobianExponent local_maps_exponent(const std::vector<double>& x, double dt, std::size_t lag, std::size_t dimension);

}  // namespace snake::cls
