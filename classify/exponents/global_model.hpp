// The largest Lyapunov exponent from the Jacobians of a global polynomial model fitted to the
// observed dynamics (in the spirit of Eckmann and Ruelle 1985 and of Brown, Bryant and
// Abarbanel 1991, with one global fit in place of local ones).
//
// Why: the divergence of nearest neighbours (lyapunov.hpp) needs neighbours much closer than
// the attractor's size. In a high-dimensional attractor they are not (Lorenz-96 with N = 40 has
// a Kaplan-Yorke dimension near 27: with 20,000 points the nearest neighbour is about 0.7 of
// the attractor's size away), so the divergence curve saturates before it shows a slope. A
// model needs no close neighbours: it needs the dynamics to be a smooth function of what is
// observed, which it is when the observed coordinates are the state (every coordinate of a
// lattice, the delay vector of a map).
//
// The model: each coordinate's next value (a map) or time derivative (a flow; from
// sixth-order central differences of the oversampled series) as a polynomial of degree 1, 2
// or 3 in the coordinates, least squares (with a tiny ridge) on the first three quarters of
// the rows, its error measured on the last quarter (out of sample). A higher degree is kept
// only where it halves the error. It is accepted only if it predicts well (the worst coordinate's RMS
// error under 5 % of that coordinate's spread) and is nonlinear (at least 4 times better than
// the best linear model: a linear model of a smooth stochastic process can predict its
// derivative well too). The exponent is the mean log growth of a tangent vector carried along
// the observed trajectory by the model's Jacobian (v <- J v for a map; dv/dt = J v by RK4
// between samples for a flow), after a tenth of the rows to align it; its uncertainty the
// standard error of 10 batch means.
//
// Errors: throws nothing but std::bad_alloc; a fit that fails is accepted = false with a note.
#pragma once

#include "classify/embedding/embedding.hpp"

#include <cstddef>
#include <string>
#include <vector>

namespace snake::cls {

/// States: n rows of d coordinates, row-major, row i + 1 one sample (dt) after row i.
struct StateSeries {
    std::vector<double> values;
    std::size_t n = 0, d = 0;
    const double* row(std::size_t i) const { return values.data() + i * d; }
};

/// The columns (equal length) as states: row i holds every column's sample i.
StateSeries states_of_columns(const std::vector<std::vector<double>>& columns);
/// The delay vectors of an embedding as states (row i + 1 is one sample after row i).
StateSeries states_of_embedding(const Embedding& e);

/// A model is accepted only if its fit rows hold at least this many distinct states per term:
/// a map's periodic orbit (the logistic map at r = 3.74 in two delays: its 5 points, 10 distinct
/// states to the last bit, for a cubic model's 10 terms) is fitted exactly by many polynomials
/// whose Jacobians differ, and one of them gave a "resolved" positive exponent to a period-5 window.
inline constexpr std::size_t kMinStatesPerTerm = 2;

/// Distinct rows (exactly equal coordinates count once) among the first `rows` of s.
std::size_t distinct_states(const StateSeries& s, std::size_t rows);

struct ModelOptions {
    std::size_t max_rows = 16000;   ///< rows used for the fit (the first ones); the exponent uses all
    std::size_t max_terms = 1000;   ///< a degree with more monomials (per coordinate) is not tried
    int max_degree = 3;
    double accept_error = 0.05;     ///< worst coordinate's out-of-sample RMS error / its spread
    double accept_gain = 4;         ///< linear model's error / the model's, at least
};

struct ModelFit {
    int degree = 0;
    std::size_t terms = 0, fit_rows = 0, test_rows = 0;
    double error = 1;               ///< worst coordinate's out-of-sample RMS error / its spread
    std::vector<std::vector<std::size_t>> monomials;  ///< each a multiset of coordinate indices
    std::vector<double> coefficients;                  ///< terms x d, row-major
};

/// A design singular value below this fraction of the largest (the standardized coordinates'
/// monomials, columns of unit norm) is a relation the states obey: an exact one holds to about
/// 1e-15 in double and 1e-7 in float data; a state that fills its space (the Henon map's, the
/// Lorenz flow's, noise) gives 1e-4 and more.
inline constexpr double kRelationTolerance = 1e-6;
/// A direction below this fraction of the largest singular value that fewer rows than the
/// larger of kRelationFewRows and kRelationRowShare of the fit rows carry (their participation
/// number) marks those rows as departures: the relations are then sought without them (the
/// bulk obeys them, and a few rows cannot determine the Jacobian across them). Measured: such
/// directions of a sine with two phase jumps and its delayed copy are carried by 2-5 of 7,494
/// rows; the smallest directions of the Lorenz flow, the Lorenz-96 lattices and the coupled
/// logistic maps by 10-95 % of the rows.
inline constexpr double kRelationSmall = 0.1;
inline constexpr double kRelationFewRows = 10;
inline constexpr double kRelationRowShare = 0.01;
/// The smallest directions looked at for departures (the sine's needed 3; a lattice in 40
/// coordinates has hundreds below kRelationSmall, each a pass over the fit rows).
inline constexpr std::size_t kRelationCandidates = 8;

/// Polynomial relations sum_t w_t phi_t(u) = 0 (u: the coordinates standardized by their
/// mean and spread over the fit rows) the fit rows obey: the design's near-null directions.
struct Relations {
    std::vector<double> mean, scale;           ///< per coordinate
    std::vector<std::vector<double>> weights;  ///< per relation, one weight per monomial of the fit
    double smallest = 1;                       ///< the least singular value / the largest (without the departures)
    std::size_t departures = 0;                ///< fit rows left out: the few that carry a direction the rest obey
};

/// The relations of the fit's monomials on its fit rows (empty: the terms are independent).
Relations relations_of(const StateSeries& s, const ModelFit& f, bool flow);

struct ModelExponent {
    bool accepted = false;
    bool flow = false;              ///< the model is of the time derivative (else of the next state)
    ModelFit fit;                   ///< the degree kept
    double linear_error = 1;        ///< the degree-1 model's error
    double exponent = 0, uncertainty = 0;  ///< per time unit
    Relations relations;            ///< relations the states obey: the tangent vector is kept on their manifold
    std::string note;               ///< why it was not accepted, or what it is
};

/// Monomials of degree <= degree in d variables (the constant first), as index multisets.
std::vector<std::vector<std::size_t>> monomials(std::size_t d, int degree);

/// The fit of one degree: least squares on the first 3/4 of the usable rows (at most
/// opt.max_rows), the error on the rest.
ModelFit fit_model(const StateSeries& s, double dt, bool flow, int degree, const ModelOptions& opt = {});

/// Fits degrees 1..max_degree, keeps the best, accepts or not, and (if accepted) the exponent.
ModelExponent model_exponent(const StateSeries& s, double dt, bool flow, const ModelOptions& opt = {});

}  // namespace snake::cls
