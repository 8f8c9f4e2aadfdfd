#include "engine/wheel/cycles.hpp"

#include "engine/wheel/flow.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>

#include <cmath>

namespace snake::wheel {

namespace {

constexpr double kTwoPi = 6.283185307179586;

struct MapResult {
    Eigen::Vector2d u;
    double period = 0;
    bool ok = false;
};

FlowOptions tight() {
    FlowOptions o;
    o.abs_tol = o.rel_tol = 1e-12;
    return o;
}

// One return to the section.
MapResult section_map(const Params& p, CycleKind kind, double phi_s, const Eigen::Vector2d& u, double t_max) {
    MapResult m;
    if (!(u[1] > 0) || !std::isfinite(u[0])) return m;
    const double target = kind == CycleKind::rotating ? phi_s + kTwoPi : phi_s;
    Event ev{[target](const State& s) { return s[1] - target; }, +1, 0};
    const FlowResult r = integrate(p, State(u[0], phi_s, u[1]), t_max, &ev, {}, 0, nullptr, tight());
    if (!r.hit) return m;
    m.u = Eigen::Vector2d(r.end[0], r.end[2]);
    m.period = r.t;
    m.ok = std::isfinite(m.u[0]) && std::isfinite(m.u[1]);
    return m;
}

// The section map with its derivatives from the variational equations along the orbit:
// Phi' = J Phi (Phi(0) = 1), psi' = J psi + df/dk (psi(0) = 0). With the hitting time
// varying, d s_T = (1 - f(s_T) e_phi^T / omega_T) (Phi ds_0 + psi dk).
struct MapDerivs {
    Eigen::Vector2d u;
    Eigen::Matrix<double, 2, 3> d;  // d(x', omega') / d(x, omega, k)
    double period = 0;
    bool ok = false;
};

MapDerivs section_map_d(const Params& p, CycleKind kind, double phi_s, const Eigen::Vector2d& u, double t_max) {
    namespace ode = boost::numeric::odeint;
    using Aug = std::array<double, 15>;
    MapDerivs m;
    if (!(u[1] > 0) || !std::isfinite(u[0])) return m;
    const double target = kind == CycleKind::rotating ? phi_s + kTwoPi : phi_s;
    auto sys = [&p](const Aug& y, Aug& dy, double) {
        const State s(y[0], y[1], y[2]);
        const State f = field(p, s);
        const Jac j = jacobian(p, s);
        dy[0] = f[0];
        dy[1] = f[1];
        dy[2] = f[2];
        Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> phi(&y[3]);
        Eigen::Map<Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> dphi(&dy[3]);
        dphi = j * phi;
        const Eigen::Vector3d psi(y[12], y[13], y[14]);
        Eigen::Vector3d dpsi = j * psi;
        dpsi[2] += (std::tanh(p.a * y[0]) - std::cos(y[1])) * std::sin(y[1]) / p.I;
        dy[12] = dpsi[0];
        dy[13] = dpsi[1];
        dy[14] = dpsi[2];
    };
    Aug y{};
    y[0] = u[0];
    y[1] = phi_s;
    y[2] = u[1];
    y[3] = y[7] = y[11] = 1.0;
    auto st = ode::make_dense_output(1e-12, 1e-12, 0.02, ode::runge_kutta_dopri5<Aug>());
    st.initialize(y, 0.0, 1e-4);
    double g_prev = 0;
    Aug tmp;
    while (st.current_time() < t_max) {
        const auto [t0, t1] = st.do_step(sys);
        const double g1 = st.current_state()[1] - target;
        if (g_prev < 0 && g1 >= 0) {
            double a = t0, b = t1, ga = g_prev;
            for (int it = 0; it < 200 && b - a > 1e-15 * std::max(1.0, b); ++it) {
                const double mid = 0.5 * (a + b);
                st.calc_state(mid, tmp);
                const double gm = tmp[1] - target;
                if ((gm < 0) == (ga < 0)) {
                    a = mid;
                    ga = gm;
                } else {
                    b = mid;
                }
            }
            st.calc_state(b, tmp);
            const State sT(tmp[0], tmp[1], tmp[2]);
            const State fT = field(p, sT);
            Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> phi(&tmp[3]);
            const Eigen::Vector3d psi(tmp[12], tmp[13], tmp[14]);
            Eigen::Matrix<double, 3, 4> full;  // columns x0, phi0 (unused), omega0, k
            full.leftCols<3>() = phi;
            full.col(3) = psi;
            const Eigen::Matrix<double, 3, 4> proj = full - fT * full.row(1) / fT[1];
            m.u = Eigen::Vector2d(sT[0], sT[2]);
            m.d << proj(0, 0), proj(0, 2), proj(0, 3), proj(2, 0), proj(2, 2), proj(2, 3);
            m.period = b;
            m.ok = std::isfinite(m.u[0]) && std::isfinite(m.u[1]) && m.d.allFinite();
            return m;
        }
        g_prev = g1;
    }
    return m;
}

// Residual G(x, omega; k) = P(x, omega) - (x, omega) and its 2x3 Jacobian (columns x, omega, k).
bool residual(const Params& p0, CycleKind kind, double phi_s, const Eigen::Vector3d& v, double t_max,
              Eigen::Vector2d& g, Eigen::Matrix<double, 2, 3>* dg, double* period) {
    Params p = p0;
    p.k = v[2];
    if (!dg) {
        const MapResult m = section_map(p, kind, phi_s, v.head<2>(), t_max);
        if (!m.ok) return false;
        g = m.u - v.head<2>();
        if (period) *period = m.period;
        return true;
    }
    const MapDerivs m = section_map_d(p, kind, phi_s, v.head<2>(), t_max);
    if (!m.ok) return false;
    g = m.u - v.head<2>();
    if (period) *period = m.period;
    *dg = m.d;
    dg->leftCols<2>() -= Eigen::Matrix2d::Identity();
    return true;
}

void describe(const Params& p, Cycle& c, const Eigen::Matrix2d& dp) {
    // multipliers: eigenvalues of the 2x2 section-map Jacobian
    const double tr = dp.trace(), det = dp.determinant();
    const std::complex<double> disc = std::sqrt(std::complex<double>(tr * tr / 4 - det));
    c.multipliers[0] = tr / 2 + disc;
    c.multipliers[1] = tr / 2 - disc;
    c.stable = std::abs(c.multipliers[0]) < 1 && std::abs(c.multipliers[1]) < 1;
    std::vector<State> samples;
    integrate(p, State(c.x, c.section_phi, c.omega), c.period, nullptr, {}, c.period / 400, &samples, tight());
    c.omega_min = c.omega_max = c.omega;
    c.phi_min = c.phi_max = c.section_phi;
    for (const State& s : samples) {
        c.omega_min = std::min(c.omega_min, s[2]);
        c.omega_max = std::max(c.omega_max, s[2]);
        c.phi_min = std::min(c.phi_min, s[1]);
        c.phi_max = std::max(c.phi_max, s[1]);
    }
    c.mean_omega = c.kind == CycleKind::rotating ? kTwoPi / c.period : 0.0;
}

}  // namespace

const char* to_string(CycleKind k) { return k == CycleKind::rotating ? "rotating" : "librating"; }

Cycle find_cycle(const Params& p, CycleKind kind, double phi_s, double x, double omega) {
    Cycle c;
    c.kind = kind;
    c.section_phi = phi_s;
    c.k = p.k;
    Eigen::Vector3d v(x, omega, p.k);
    const double t_max = 1000;
    Eigen::Vector2d g;
    Eigen::Matrix<double, 2, 3> dg;
    double period = 0;
    for (int it = 0; it < 40; ++it) {
        if (!residual(p, kind, phi_s, v, t_max, g, &dg, &period)) return c;
        c.residual = g.norm();
        if (c.residual < 1e-10 * std::max(1.0, dg.norm())) {
            c.converged = true;
            break;
        }
        const Eigen::Matrix2d jr = dg.leftCols<2>();
        Eigen::Vector2d step = jr.fullPivLu().solve(-g);
        // backtracking: accept the first step that reduces the residual
        double lambda = 1.0;
        bool improved = false;
        for (int b = 0; b < 12; ++b, lambda /= 2) {
            Eigen::Vector3d trial = v;
            trial.head<2>() += lambda * step;
            Eigen::Vector2d gt;
            if (residual(p, kind, phi_s, trial, t_max, gt, nullptr, nullptr) && gt.norm() < c.residual) {
                v = trial;
                improved = true;
                break;
            }
        }
        if (!improved) return c;
    }
    if (!c.converged) return c;
    residual(p, kind, phi_s, v, t_max, g, &dg, &period);
    c.x = v[0];
    c.omega = v[1];
    c.period = period;
    describe(p, c, dg.leftCols<2>() + Eigen::Matrix2d::Identity());
    return c;
}

Cycle settle_rotating(const Params& p, double omega0, double t_settle) {
    const FlowResult r = integrate(p, State(0.0, 0.0, omega0), t_settle, nullptr, {}, 0, nullptr, tight());
    Cycle none;
    if (!(r.end[2] > 0)) return none;
    // Go on to the next crossing of a multiple of 2 pi and shoot from there.
    const double next = kTwoPi * std::ceil(r.end[1] / kTwoPi + 1e-9);
    Event ev{[next](const State& s) { return s[1] - next; }, +1, 0};
    const FlowResult q = integrate(p, r.end, 100, &ev, {}, 0, nullptr, tight());
    if (!q.hit) return none;
    return find_cycle(p, CycleKind::rotating, 0.0, q.end[0], q.end[2]);
}

Cycle settle_librating(const Params& p, double phi_c, double t_settle) {
    const FlowResult r = integrate(p, State(std::cos(phi_c), phi_c + 0.05, 0.0), t_settle, nullptr, {}, 0, nullptr, tight());
    Event ev{[phi_c](const State& s) { return s[1] - phi_c; }, +1, 0};
    const FlowResult q = integrate(p, r.end, 100, &ev, {}, 0, nullptr, tight());
    Cycle none;
    if (!q.hit || !(q.end[2] > 1e-6)) return none;
    return find_cycle(p, CycleKind::librating, phi_c, q.end[0], q.end[2]);
}

namespace {

// The parts of continue_cycle: the tangent, the corrector, the point recorded, why it stops.

/// The unit tangent of the branch: the null direction of the map's 2 x 3 Jacobian.
Eigen::Vector3d branch_tangent(const Eigen::Matrix<double, 2, 3>& m) {
    Eigen::Vector3d t = Eigen::Vector3d(m.row(0)).cross(Eigen::Vector3d(m.row(1)));
    return Eigen::Vector3d(t.normalized());
}

/// Newton from the predicted point `up` onto the branch, in the plane normal to t through up
/// (at most 8 iterations): true when it converged; w, g, dg, period at the corrected point,
/// its the iterations taken.
bool correct(const Params& p, CycleKind kind, double phi_s, const ContinuationOptions& opt, const Eigen::Vector3d& up,
             const Eigen::Vector3d& t, Eigen::Vector3d& w, Eigen::Vector2d& g, Eigen::Matrix<double, 2, 3>& dg, double& period,
             int& its) {
    w = up;
    for (its = 0; its < 8; ++its) {
        if (!residual(p, kind, phi_s, w, opt.max_period, g, &dg, &period)) return false;
        const double arc = t.dot(w - up);
        // The map amplifies integration errors by its largest multiplier: scale the tolerance.
        const double tol = 1e-10 * std::max(1.0, dg.norm());
        if (g.norm() < tol && std::fabs(arc) < 1e-10) return true;
        Eigen::Matrix3d j;
        j.topRows<2>() = dg;
        j.row(2) = t.transpose();
        const Eigen::Vector3d rhs(-g[0], -g[1], -arc);
        w += j.fullPivLu().solve(rhs);
    }
    return false;
}

/// The cycle at the branch point v = (x, omega, k), with its multipliers.
Cycle branch_point(const Params& p, CycleKind kind, double phi_s, const Eigen::Vector3d& v, double period,
                   const Eigen::Vector2d& g, const Eigen::Matrix<double, 2, 3>& dg) {
    Params pk = p;
    pk.k = v[2];
    Cycle c;
    c.kind = kind;
    c.section_phi = phi_s;
    c.k = v[2];
    c.x = v[0];
    c.omega = v[1];
    c.period = period;
    c.converged = true;
    c.residual = g.norm();
    describe(pk, c, dg.leftCols<2>() + Eigen::Matrix2d::Identity());
    return c;
}

/// Why the branch ends at cycle c ("" while it goes on).
std::string branch_end(const Cycle& c, double period, const ContinuationOptions& opt) {
    if (c.k < opt.k_min || c.k > opt.k_max) return "k left [k_min, k_max]";
    if (std::max(std::abs(c.multipliers[0]), std::abs(c.multipliers[1])) > opt.max_multiplier)
        return "Floquet multiplier above max_multiplier: single shooting is ill-conditioned here (the branch "
               "goes on towards a homoclinic or heteroclinic orbit)";
    if (period > opt.max_period) return "period above max_period (near a homoclinic or heteroclinic orbit)";
    return "";
}

}  // namespace

Branch continue_cycle(const Params& p, const Cycle& start, int dk_sign, const ContinuationOptions& opt) {
    Branch br;
    if (!start.converged) {
        br.end = "the start cycle is not converged";
        return br;
    }
    const CycleKind kind = start.kind;
    const double phi_s = start.section_phi;
    Eigen::Vector3d v(start.x, start.omega, start.k);
    Eigen::Vector2d g;
    Eigen::Matrix<double, 2, 3> dg;
    double period = 0;
    if (!residual(p, kind, phi_s, v, opt.max_period, g, &dg, &period)) {
        br.end = "the section map fails at the start";
        return br;
    }
    Eigen::Vector3d t = branch_tangent(dg);
    if (t[2] * dk_sign < 0) t = -t;
    br.points.push_back(start);
    double ds = opt.ds;
    while (static_cast<int>(br.points.size()) < opt.max_points) {
        Eigen::Vector3d w;
        int its = 0;
        if (!correct(p, kind, phi_s, opt, v + ds * t, t, w, g, dg, period, its)) {
            ds /= 2;
            if (ds < opt.ds_min) {
                br.end = "step below ds_min (the branch ends or turns too sharply)";
                return br;
            }
            continue;
        }
        Eigen::Vector3d tn = branch_tangent(dg);
        if (tn.dot(t) < 0) tn = -tn;
        if (tn[2] * t[2] < 0) {
            // dk/ds changed sign: a turning point (saddle-node of cycles) between v and w.
            // Approach it in shorter steps until the step is small, then take the extremal k.
            if (ds > 1e-5) {
                ds /= 4;
                continue;
            }
            br.folds.push_back(t[2] > 0 ? std::max(v[2], w[2]) : std::min(v[2], w[2]));
        }
        v = w;
        t = tn;
        br.points.push_back(branch_point(p, kind, phi_s, v, period, g, dg));
        br.end = branch_end(br.points.back(), period, opt);
        if (!br.end.empty()) return br;
        if (its <= 3) ds = std::min(opt.ds_max, ds * 1.3);
    }
    br.end = "max_points reached";
    return br;
}

}  // namespace snake::wheel
