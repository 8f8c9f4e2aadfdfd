#include "classify/exponents/global_model.hpp"

#include "base/format.hpp"

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>
#include <random>

namespace snake::cls {
namespace {

void add_monomials(std::vector<std::vector<std::size_t>>& out, std::vector<std::size_t>& cur, std::size_t first,
                   std::size_t d, int left) {
    if (left == 0) {
        out.push_back(cur);
        return;
    }
    for (std::size_t i = first; i < d; ++i) {
        cur.push_back(i);
        add_monomials(out, cur, i, d, left - 1);
        cur.pop_back();
    }
}

std::size_t count_monomials(std::size_t d, int degree) {
    // C(d + degree, degree)
    double c = 1;
    for (int k = 1; k <= degree; ++k) c = c * static_cast<double>(d + static_cast<std::size_t>(k)) / k;
    return static_cast<std::size_t>(std::llround(c));
}

void features(const std::vector<std::vector<std::size_t>>& mono, const double* z, double* out) {
    for (std::size_t t = 0; t < mono.size(); ++t) {
        double v = 1;
        for (std::size_t i : mono[t]) v *= z[i];
        out[t] = v;
    }
}

/// The rows a model of this kind can use: a map's inputs 0..n-2 (target: the next row), a
/// flow's 3..n-4 (target: the sixth-order central difference).
std::size_t first_row(bool flow) { return flow ? 3 : 0; }
std::size_t usable_rows(const StateSeries& s, bool flow) {
    if (flow) return s.n >= 7 ? s.n - 6 : 0;
    return s.n >= 1 ? s.n - 1 : 0;
}

void target(const StateSeries& s, double dt, bool flow, std::size_t i, double* out) {
    for (std::size_t c = 0; c < s.d; ++c) {
        if (!flow) {
            out[c] = s.row(i + 1)[c];
            continue;
        }
        const auto x = [&](long k) { return s.row(static_cast<std::size_t>(static_cast<long>(i) + k))[c]; };
        out[c] = (x(3) - 9 * x(2) + 45 * x(1) - 45 * x(-1) + 9 * x(-2) - x(-3)) / (60 * dt);
    }
}

/// first x the product of monomial m's factors at z but its a-th (a term of the product rule).
double partial_term(const std::vector<std::size_t>& m, std::size_t a, const double* z, double first) {
    for (std::size_t b = 0; b < m.size(); ++b)
        if (b != a) first *= z[m[b]];
    return first;
}

/// out = J(z) v for the model (terms x d coefficients).
void jacobian_times(const ModelFit& f, std::size_t d, const double* z, const double* v, std::vector<double>& dphi,
                    double* out) {
    const std::size_t p = f.monomials.size();
    dphi.resize(p);  // every entry is set below
    for (std::size_t t = 0; t < p; ++t) {
        const auto& m = f.monomials[t];
        double sum = 0;
        for (std::size_t a = 0; a < m.size(); ++a) sum += partial_term(m, a, z, v[m[a]]);
        dphi[t] = sum;
    }
    for (std::size_t c = 0; c < d; ++c) out[c] = 0;
    for (std::size_t t = 0; t < p; ++t) {
        if (dphi[t] == 0) continue;
        const double* coef = f.coefficients.data() + t * d;
        for (std::size_t c = 0; c < d; ++c) out[c] += coef[c] * dphi[t];
    }
}

/// The gradient (in the raw coordinates, times a common positive factor) of relation k,
/// sum_t w_t phi_t(u), at the state z, u = (z - mean) / scale.
void relation_gradient(const ModelFit& f, const Relations& rel, std::size_t k, const double* z, double* u,
                       double* out) {
    const std::size_t d = rel.mean.size();
    for (std::size_t c = 0; c < d; ++c) u[c] = (z[c] - rel.mean[c]) / rel.scale[c];
    for (std::size_t c = 0; c < d; ++c) out[c] = 0;
    const std::vector<double>& w = rel.weights[k];
    for (std::size_t t = 0; t < f.monomials.size(); ++t) {
        if (w[t] == 0) continue;
        const auto& m = f.monomials[t];
        for (std::size_t a = 0; a < m.size(); ++a) out[m[a]] += partial_term(m, a, u, w[t]);
    }
    // d/dz_c = (1 / scale_c) d/du_c, here times the largest scale (no underflow for tiny data)
    const double top = *std::max_element(rel.scale.begin(), rel.scale.end());
    for (std::size_t c = 0; c < d; ++c) out[c] *= top / rel.scale[c];
}

/// Removes from v its components normal to the manifold the relations define, at z: the
/// directions their gradients span there (the eigenvectors of the sum of the gradients' outer
/// products whose eigenvalue is at least kNormalShare of the largest). A degree brings
/// relations that are one relation times coordinates (N, x N, y N, ...): their gradients on the
/// manifold N = 0 all lie along grad N but for what the fit blurs, and a single one can vanish
/// at a point where its factor does; the sum sees the normal directions they share.
constexpr double kNormalShare = 1e-2;  // (a tenth in the gradients' norm)

void project_on_manifold(const ModelFit& f, const Relations& rel, const double* z, std::vector<double>& v,
                         std::vector<double>& u, std::vector<double>& g) {
    const std::size_t d = v.size();
    u.resize(d);
    g.resize(d);
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(d), static_cast<Eigen::Index>(d));
    for (std::size_t k = 0; k < rel.weights.size(); ++k) {
        relation_gradient(f, rel, k, z, u.data(), g.data());
        const Eigen::Map<const Eigen::VectorXd> gk(g.data(), static_cast<Eigen::Index>(d));
        m.noalias() += gk * gk.transpose();
    }
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(m);
    if (eig.info() != Eigen::Success) return;
    const Eigen::VectorXd& lambda = eig.eigenvalues();  // ascending
    const double top = lambda(lambda.size() - 1);
    if (!(top > 0)) return;
    Eigen::Index normals = 0;
    for (Eigen::Index j = 0; j < lambda.size(); ++j) normals += lambda(j) >= kNormalShare * top;
    if (normals >= lambda.size()) return;  // no tangent space: a state off the manifold (a departure)
    Eigen::Map<Eigen::VectorXd> vv(v.data(), static_cast<Eigen::Index>(d));
    for (Eigen::Index j = 0; j < lambda.size(); ++j)
        if (lambda(j) >= kNormalShare * top) {
            const auto q = eig.eigenvectors().col(j);
            vv -= q.dot(vv) * q;
        }
}

/// The design of the fit rows in the standardized coordinates (polynomials of the same span as
/// the raw ones'), its columns of unit norm (their norms in `norm`), and its Gram matrix.
struct Design {
    Eigen::MatrixXd b, gram;
    Eigen::VectorXd norm;
};

Design design_of(const StateSeries& s, const ModelFit& f, const Relations& rel, std::size_t r0, std::size_t rows) {
    const std::size_t d = s.d, p = f.terms;
    Design out;
    out.b.resize(static_cast<Eigen::Index>(rows), static_cast<Eigen::Index>(p));
    std::vector<double> u(d), phi(p);
    for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t c = 0; c < d; ++c) u[c] = (s.row(r0 + r)[c] - rel.mean[c]) / rel.scale[c];
        features(f.monomials, u.data(), phi.data());
        for (std::size_t t = 0; t < p; ++t) out.b(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = phi[t];
    }
    out.norm = out.b.colwise().norm().transpose();
    for (Eigen::Index t = 0; t < out.norm.size(); ++t)
        if (!(out.norm(t) > 0)) out.norm(t) = 1;  // a zero column: itself a relation
    out.b = out.b * out.norm.cwiseInverse().asDiagonal();
    out.gram = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
    out.gram.selfadjointView<Eigen::Lower>().rankUpdate(out.b.transpose());
    out.gram = out.gram.selfadjointView<Eigen::Lower>();
    return out;
}

}  // namespace

Relations relations_of(const StateSeries& s, const ModelFit& f, bool flow) {
    Relations rel;
    const std::size_t d = s.d, p = f.terms, rows = f.fit_rows, r0 = first_row(flow);
    if (rows == 0 || p == 0 || rows < p) return rel;
    rel.mean.assign(d, 0);
    rel.scale.assign(d, 0);
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < d; ++c) rel.mean[c] += s.row(r0 + r)[c] / static_cast<double>(rows);
    for (std::size_t r = 0; r < rows; ++r)
        for (std::size_t c = 0; c < d; ++c) {
            const double x = s.row(r0 + r)[c] - rel.mean[c];
            rel.scale[c] += x * x;
        }
    for (std::size_t c = 0; c < d; ++c) {
        rel.scale[c] = std::sqrt(rel.scale[c] / static_cast<double>(rows));
        if (!(rel.scale[c] > 0) || !std::isfinite(rel.scale[c])) rel.scale[c] = 1;  // a constant coordinate: u = 0
    }
    // The singular values squared are the Gram matrix's eigenvalues (ascending): a relation
    // below 1e-6 of the largest singular value is one below 1e-12 of the largest eigenvalue,
    // well above the eigensolver's rounding (1e-16 of the largest) and well below what a
    // state that fills its space gives (1e-8 and more).
    Design all = design_of(s, f, rel, r0, rows);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(all.gram);
    if (eig.info() != Eigen::Success) return rel;
    const double top = eig.eigenvalues()(static_cast<Eigen::Index>(p) - 1);
    if (!(top > 0)) return rel;
    const double tol = kRelationTolerance * kRelationTolerance * top, small = kRelationSmall * kRelationSmall * top;
    // First pass, all rows: a small direction that only a few rows carry (its participation
    // number (sum r^2)^2 / sum r^4 over the rows' residuals r) marks those rows as departures
    // (a sine with two phase jumps and its delayed copy: on an ellipse but for 4 rows). The
    // smallest kRelationCandidates directions above the tolerance are looked at.
    const std::size_t few = static_cast<std::size_t>(std::max(kRelationFewRows, kRelationRowShare * static_cast<double>(rows)));
    std::vector<char> departs(rows, 0);
    std::size_t looked = 0;
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(p) && looked < kRelationCandidates; ++k) {
        const double lambda = eig.eigenvalues()(k);
        if (lambda < tol) continue;
        if (!(lambda < small)) break;
        ++looked;
        const Eigen::ArrayXd res = (all.b * eig.eigenvectors().col(k)).array().square();
        const double s2 = res.sum(), s4 = res.square().sum();
        if (!(s4 > 0) || !(s2 * s2 / s4 < static_cast<double>(few))) continue;
        std::vector<std::size_t> order(rows);
        for (std::size_t r = 0; r < rows; ++r) order[r] = r;
        std::partial_sort(order.begin(), order.begin() + static_cast<long>(few), order.end(),
                          [&](std::size_t x, std::size_t y) { return res(static_cast<Eigen::Index>(x)) > res(static_cast<Eigen::Index>(y)); });
        for (std::size_t j = 0; j < few; ++j) departs[order[j]] = 1;
    }
    // Second pass, without the departures (their rows' products taken out of the Gram matrix):
    // the relations that hold to rounding.
    for (std::size_t r = 0; r < rows; ++r)
        if (departs[r]) {
            const auto row = all.b.row(static_cast<Eigen::Index>(r));
            all.gram.noalias() -= row.transpose() * row;
            ++rel.departures;
        }
    if (rel.departures) {
        eig.compute(all.gram);
        if (eig.info() != Eigen::Success) return Relations{};
    }
    const Eigen::VectorXd& ev = eig.eigenvalues();
    const double bulk_top = ev(static_cast<Eigen::Index>(p) - 1);
    if (!(bulk_top > 0)) return Relations{};
    rel.smallest = std::sqrt(std::max(0.0, ev(0)) / bulk_top);
    for (Eigen::Index k = 0; k < static_cast<Eigen::Index>(p); ++k) {
        if (!(ev(k) < kRelationTolerance * kRelationTolerance * bulk_top)) break;
        std::vector<double> w(p);
        for (std::size_t t = 0; t < p; ++t)
            w[t] = eig.eigenvectors()(static_cast<Eigen::Index>(t), k) / all.norm(static_cast<Eigen::Index>(t));
        rel.weights.push_back(std::move(w));
    }
    if (rel.weights.empty()) rel.departures = 0;  // no relation: nothing departs from one
    return rel;
}

StateSeries states_of_columns(const std::vector<std::vector<double>>& columns) {
    StateSeries s;
    s.d = columns.size();
    s.n = columns.empty() ? 0 : columns[0].size();
    s.values.resize(s.n * s.d);
    for (std::size_t c = 0; c < s.d; ++c)
        for (std::size_t i = 0; i < s.n; ++i) s.values[i * s.d + c] = columns[c][i];
    return s;
}

StateSeries states_of_embedding(const Embedding& e) {
    StateSeries s;
    s.n = e.n;
    s.d = e.m;
    s.values = e.points;
    return s;
}

std::vector<std::vector<std::size_t>> monomials(std::size_t d, int degree) {
    std::vector<std::vector<std::size_t>> out;
    std::vector<std::size_t> cur;
    for (int k = 0; k <= degree; ++k) add_monomials(out, cur, 0, d, k);
    return out;
}

ModelFit fit_model(const StateSeries& s, double dt, bool flow, int degree, const ModelOptions& opt) {
    ModelFit f;
    f.degree = degree;
    f.monomials = monomials(s.d, degree);
    f.terms = f.monomials.size();
    const std::size_t usable = std::min(usable_rows(s, flow), opt.max_rows);
    f.fit_rows = 3 * usable / 4;
    f.test_rows = usable - f.fit_rows;
    if (f.fit_rows < 3 * f.terms || f.test_rows < 10) {
        f.fit_rows = f.test_rows = 0;
        return f;  // too few rows for this many terms: error stays 1
    }
    const std::size_t p = f.terms, d = s.d, r0 = first_row(flow);
    Eigen::MatrixXd a(static_cast<Eigen::Index>(f.fit_rows), static_cast<Eigen::Index>(p));
    Eigen::MatrixXd y(static_cast<Eigen::Index>(f.fit_rows), static_cast<Eigen::Index>(d));
    std::vector<double> phi(p), tgt(d);
    for (std::size_t r = 0; r < f.fit_rows; ++r) {
        features(f.monomials, s.row(r0 + r), phi.data());
        target(s, dt, flow, r0 + r, tgt.data());
        for (std::size_t t = 0; t < p; ++t) a(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(t)) = phi[t];
        for (std::size_t c = 0; c < d; ++c) y(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = tgt[c];
    }
    Eigen::MatrixXd g = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(p), static_cast<Eigen::Index>(p));
    g.selfadjointView<Eigen::Lower>().rankUpdate(a.transpose());
    g = g.selfadjointView<Eigen::Lower>();
    const double ridge = 1e-10 * g.trace() / static_cast<double>(p);
    g.diagonal().array() += ridge;
    const Eigen::MatrixXd coef = g.ldlt().solve(a.transpose() * y);
    f.coefficients.resize(p * d);
    for (std::size_t t = 0; t < p; ++t)
        for (std::size_t c = 0; c < d; ++c)
            f.coefficients[t * d + c] = coef(static_cast<Eigen::Index>(t), static_cast<Eigen::Index>(c));
    // out of sample: the last quarter
    std::vector<double> sum(d, 0), sum2(d, 0), res2(d, 0);
    for (std::size_t r = f.fit_rows; r < f.fit_rows + f.test_rows; ++r) {
        features(f.monomials, s.row(r0 + r), phi.data());
        target(s, dt, flow, r0 + r, tgt.data());
        for (std::size_t c = 0; c < d; ++c) {
            double pred = 0;
            for (std::size_t t = 0; t < p; ++t) pred += f.coefficients[t * d + c] * phi[t];
            res2[c] += (pred - tgt[c]) * (pred - tgt[c]);
            sum[c] += tgt[c];
            sum2[c] += tgt[c] * tgt[c];
        }
    }
    const double m = static_cast<double>(f.test_rows);
    double worst = 0;
    for (std::size_t c = 0; c < d; ++c) {
        const double var = sum2[c] / m - (sum[c] / m) * (sum[c] / m);
        if (!(var > 1e-300)) continue;  // a coordinate that does not vary in the test rows
        worst = std::max(worst, std::sqrt(res2[c] / m / var));
    }
    f.error = std::isfinite(worst) ? worst : 1.0;
    return f;
}

std::size_t distinct_states(const StateSeries& s, std::size_t rows) {
    rows = std::min(rows, s.n);
    std::vector<std::size_t> order(rows);
    for (std::size_t i = 0; i < rows; ++i) order[i] = i;
    const auto less = [&](std::size_t a, std::size_t b) {
        return std::lexicographical_compare(s.row(a), s.row(a) + s.d, s.row(b), s.row(b) + s.d);
    };
    std::sort(order.begin(), order.end(), less);
    std::size_t count = rows ? 1 : 0;
    for (std::size_t i = 1; i < rows; ++i) count += less(order[i - 1], order[i]);
    return count;
}

ModelExponent model_exponent(const StateSeries& s, double dt, bool flow, const ModelOptions& opt) {
    ModelExponent out;
    out.flow = flow;
    for (int degree = 1; degree <= opt.max_degree; ++degree) {
        if (count_monomials(s.d, degree) > opt.max_terms) break;
        ModelFit f = fit_model(s, dt, flow, degree, opt);
        if (f.fit_rows == 0) break;
        if (degree == 1) out.linear_error = f.error;
        // a higher degree is kept only where it halves the error (not for the last digits of
        // the finite differences)
        if (out.fit.terms == 0 || f.error < 0.5 * out.fit.error) out.fit = std::move(f);
    }
    if (out.fit.terms == 0) {
        out.note = "too few samples for a model of " + std::to_string(s.d) + " coordinates";
        return out;
    }
    if (!(out.fit.error < opt.accept_error)) {
        out.note = "no polynomial model predicts the " + std::string(flow ? "derivative" : "next state") +
                   " (best: degree " + std::to_string(out.fit.degree) + ", error " + std::to_string(out.fit.error) + ")";
        return out;
    }
    if (!(out.fit.error * opt.accept_gain < out.linear_error)) {
        out.note = "the best model is (nearly) linear (error " + std::to_string(out.fit.error) + ", linear " +
                   std::to_string(out.linear_error) + "): no nonlinear dynamics to model";
        return out;
    }
    if (const std::size_t states = distinct_states(s, out.fit.fit_rows); states < kMinStatesPerTerm * out.fit.terms) {
        out.note = "the fit rows hold " + std::to_string(states) + " distinct states for " + std::to_string(out.fit.terms) +
                   " terms: the data do not determine the model (a periodic orbit of a map revisits its points), nor its Jacobians";
        return out;
    }
    // Polynomial relations the states obey (they lie on a curve or surface: a delay vector of a
    // map holds the map's own relation, a sine and its delayed copy lie on an ellipse): the data
    // determine the Jacobians only along that manifold, so the tangent vector is kept in it.
    out.relations = relations_of(s, out.fit, flow);
    const bool on_manifold = !out.relations.weights.empty();
    // The tangent vector along the observed trajectory.
    const std::size_t d = s.d;
    std::vector<double> v(d), k1(d), k2(d), k3(d), k4(d), tmp(d), mid(d), dphi, pu, pg;
    std::mt19937_64 rng(1);
    std::normal_distribution<double> nd;
    double norm = 0;
    for (double& x : v) x = nd(rng), norm += x * x;
    for (double& x : v) x /= std::sqrt(norm);
    if (on_manifold) project_on_manifold(out.fit, out.relations, s.row(0), v, pu, pg);
    std::vector<double> logs;
    logs.reserve(s.n);
    for (std::size_t i = 0; i + 1 < s.n; ++i) {
        const double* z0 = s.row(i);
        const double* z1 = s.row(i + 1);
        if (!flow) {
            jacobian_times(out.fit, d, z0, v.data(), dphi, tmp.data());
            v = tmp;
        } else {
            for (std::size_t c = 0; c < d; ++c) mid[c] = 0.5 * (z0[c] + z1[c]);
            jacobian_times(out.fit, d, z0, v.data(), dphi, k1.data());
            for (std::size_t c = 0; c < d; ++c) tmp[c] = v[c] + 0.5 * dt * k1[c];
            jacobian_times(out.fit, d, mid.data(), tmp.data(), dphi, k2.data());
            for (std::size_t c = 0; c < d; ++c) tmp[c] = v[c] + 0.5 * dt * k2[c];
            jacobian_times(out.fit, d, mid.data(), tmp.data(), dphi, k3.data());
            for (std::size_t c = 0; c < d; ++c) tmp[c] = v[c] + dt * k3[c];
            jacobian_times(out.fit, d, z1, tmp.data(), dphi, k4.data());
            for (std::size_t c = 0; c < d; ++c) v[c] += dt / 6 * (k1[c] + 2 * k2[c] + 2 * k3[c] + k4[c]);
        }
        if (on_manifold) project_on_manifold(out.fit, out.relations, z1, v, pu, pg);
        double g = 0;
        for (double x : v) g += x * x;
        g = std::sqrt(g);
        if (!(g > 0) || !std::isfinite(g)) {
            out.note = "the tangent vector vanished or overflowed at row " + std::to_string(i);
            return out;
        }
        for (double& x : v) x /= g;
        logs.push_back(std::log(g));
    }
    const std::size_t skip = logs.size() / 10;
    const std::size_t rest = logs.size() - skip;
    constexpr int kBatches = 10;
    if (rest < 10 * kBatches) {
        out.note = "too few rows for the exponent";
        return out;
    }
    std::vector<double> batch(kBatches, 0);
    std::vector<std::size_t> count(kBatches, 0);
    double total = 0;
    for (std::size_t j = 0; j < rest; ++j) {
        const std::size_t b = std::min<std::size_t>(kBatches - 1, j * kBatches / rest);
        batch[b] += logs[skip + j];
        ++count[b];
        total += logs[skip + j];
    }
    out.exponent = total / static_cast<double>(rest) / dt;
    double var = 0;
    for (int b = 0; b < kBatches; ++b) {
        const double m = batch[b] / static_cast<double>(count[b]) / dt;
        var += (m - out.exponent) * (m - out.exponent);
    }
    out.uncertainty = std::sqrt(var / (kBatches - 1) / kBatches);
    out.accepted = true;
    out.note = "Jacobians of a degree-" + std::to_string(out.fit.degree) + " polynomial model of the " +
               (flow ? "time derivative" : "next state") + " (" + std::to_string(out.fit.terms) + " terms, out-of-sample error " +
               std::to_string(out.fit.error) + ", linear " + std::to_string(out.linear_error) + ")";
    if (on_manifold)
        out.note += "; the states obey " + std::to_string(out.relations.weights.size()) +
                    " polynomial relation(s) among its terms" +
                    (out.relations.departures
                         ? " (all but " + std::to_string(out.relations.departures) + " of the " + std::to_string(out.fit.fit_rows) + " fit rows)"
                         : std::string()) +
                    (out.relations.smallest < 1e-7 ? std::string(" (to rounding: least singular value below 1e-7 of the largest)")
                                                    : " (least singular value " + strprintf("%.1e", out.relations.smallest) + " of the largest)") +
                    ": the tangent vector kept on the manifold they define, where the data determine the Jacobians";
    return out;
}

}  // namespace snake::cls
