#include "engine/wheel/curves.hpp"

#include "base/format.hpp"
#include "base/json.hpp"
#include "engine/wheel/bifurcations.hpp"
#include "engine/wheel/cycles.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

namespace snake::wheel {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Connection connection_named(double a, const std::string& name) {
    for (const Connection& c : route_connections(a))
        if (c.name == name) return c;
    return {};
}

/// One connection curve continued in a from a_start towards a_end.
Curve continue_connection(Params p, const std::string& name, double a_start, double a_end, const CurveOptions& o) {
    Curve curve;
    curve.name = name;
    p.a = a_start;
    const Crossing first = connection_k(p, connection_named(a_start, name), 0.01, o.k_max, o.rel_tol);
    if (!first.found) {
        curve.end = "no connection at a = " + exact(a_start) + " for k in (0, " + exact(o.k_max) + "]";
        return curve;
    }
    curve.points.push_back({a_start, first.k});
    const double sign = a_end > a_start ? 1.0 : -1.0;
    double step = o.da;
    while (sign * (a_end - curve.points.back().a) > 1e-12) {
        const CurvePoint& last = curve.points.back();
        double a = sign > 0 ? std::min(a_end, last.a + step) : std::max(a_end, last.a - step);
        a = std::round(a * 1e9) / 1e9;  // no rounding residue piling up over the steps
        double predicted = last.k;
        if (curve.points.size() >= 2) {  // the secant through the last two points
            const CurvePoint& before = curve.points[curve.points.size() - 2];
            predicted += (last.k - before.k) / (last.a - before.a) * (a - last.a);
        }
        p.a = a;
        const Connection c = connection_named(a, name);
        bool found = false;
        for (double width = 0.01; width <= 0.64 && !found; width *= 4) {
            const double lo = std::max(1e-6, predicted * (1 - width)), hi = predicted * (1 + width);
            p.k = lo;
            const int f_lo = fate(p, c);
            p.k = hi;
            if (fate(p, c) == f_lo) continue;
            curve.points.push_back({a, bisect_fate(p, c, lo, hi, f_lo, o.rel_tol)});
            found = true;
        }
        if (found) {
            step = std::min(o.da, step * 1.5);
            continue;
        }
        step /= 2;
        if (step < o.da_min) {
            curve.end = "no root near the predicted k = " + exact(predicted) + " at a = " + exact(a) +
                        " (the step in a fell below " + exact(o.da_min) + ")";
            break;
        }
    }
    if (curve.end.empty()) curve.end = "reached a = " + exact(a_end);
    return curve;
}

/// The fold of the rotating branch at p.a, continued downward in k from `start` (a stable
/// cycle above the fold); `above`: the branch's stable cycle at about 1.1 times the fold's k,
/// the start at the next a.
bool fold_from(const Params& p, const Cycle& start, double& k_fold, Cycle& above, bool near) {
    ContinuationOptions co;  // from far above the fold: the defaults; from near it: fewer points
    if (near) co.max_points = 60;
    co.k_min = 1e-3;
    const Branch b = continue_cycle(p, start, -1, co);
    if (b.folds.empty()) return false;
    k_fold = b.folds.front();
    double best = std::numeric_limits<double>::infinity();
    for (const Cycle& c : b.points)
        if (c.stable && std::fabs(c.k - 1.1 * k_fold) < best) {
            best = std::fabs(c.k - 1.1 * k_fold);
            above = c;
        }
    return std::isfinite(best);
}

/// The SNC curve: found at a0 from a settled rotating cycle above the connection, then
/// continued in a both ways from the fold before.
Curve continue_snc(Params p, double a0, double k_above, const CurveOptions& o) {
    Curve curve;
    curve.name = "SNC";
    p.a = a0;
    p.k = k_above;
    const Cycle settled = settle_rotating(p);
    double k_fold = 0;
    Cycle fold;
    if (!settled.converged || !fold_from(p, settled, k_fold, fold, false)) {
        curve.end = "no fold of the rotating branch at a = " + exact(a0);
        return curve;
    }
    std::vector<CurvePoint> down, up;
    std::string end_down, end_up;
    for (const double sign : {-1.0, +1.0}) {
        std::vector<CurvePoint>& side = sign < 0 ? down : up;
        std::string& end = sign < 0 ? end_down : end_up;
        double a = a0, k = k_fold;
        Cycle at = fold;
        double step = std::max(o.da, 0.025);
        while (true) {
            const double next = std::round((a + sign * step) * 1e9) / 1e9;
            if (next < o.a_from - 1e-12 || next > o.a_to + 1e-12) {
                end = "reached the end of the a range";
                break;
            }
            Params q = p;
            q.a = next;
            // the stable cycle above the fold before, moved to the new a at 1.1 times the fold
            // predicted there (the secant through the last two folds)
            double predicted = k;
            if (side.size() >= 2) predicted += (k - side[side.size() - 2].k) / (a - side[side.size() - 2].a) * (next - a);
            q.k = 1.1 * predicted;
            const Cycle start = find_cycle(q, CycleKind::rotating, at.section_phi, at.x, at.omega);
            double kf = 0;
            Cycle f;
            // a few small steps first; where they do not reach the fold, the whole branch below
            if (!start.converged || (!fold_from(q, start, kf, f, true) && !fold_from(q, start, kf, f, false))) {
                step /= 2;
                if (step < 100 * o.da_min) {
                    end = "no fold found at a = " + exact(next) + " from the fold at a = " + exact(a) + ", k = " + exact(k);
                    break;
                }
                continue;
            }
            side.push_back({next, kf});
            a = next;
            k = kf;
            at = f;
        }
    }
    std::reverse(down.begin(), down.end());
    curve.points = down;
    curve.points.push_back({a0, k_fold});
    curve.points.insert(curve.points.end(), up.begin(), up.end());
    curve.end = "below: " + end_down + "; above: " + end_up;
    return curve;
}

const Curve* find_curve(const CurveSet& s, const std::string& name) {
    for (const Curve& c : s.curves)
        if (c.name == name && !c.points.empty()) return &c;
    return nullptr;
}

void add_regions(CurveSet& s) {
    const Curve *het = find_curve(s, "het"), *she = find_curve(s, "SHE"), *he = find_curve(s, "HE"),
                *hb = find_curve(s, "HB"), *snc = find_curve(s, "SNC");
    const double lo = std::max(s.options.a_from, 0.6);
    if (het && s.options.a_from < 1) {
        const double a = std::min(0.8, 0.5 * (lo + 1)), k = curve_k(*het, a);
        if (std::isfinite(k)) {
            s.regions.push_back({"rest", a, 0.5 * k});
            s.regions.push_back({"rotating", a, 1.5 * k});
        }
    }
    if (hb && she && he && s.options.a_to > 1) {
        const double a = std::clamp(1.5, std::max(s.options.a_from, 1.1), s.options.a_to), kh = curve_k(*hb, a), ks = curve_k(*she, a), ke = curve_k(*he, a);
        if (std::isfinite(kh) && std::isfinite(ks) && std::isfinite(ke)) {
            s.regions.push_back({"rest", a, 0.5 * kh});
            s.regions.push_back({"back-and-forth", a, 0.5 * (kh + ks)});
            s.regions.push_back({"rest", a, 0.5 * (ks + ke)});
            s.regions.push_back({"rotating", a, 1.3 * ke});
        }
    }
    if (snc) {  // between the fold and the connection above it: rest and rotating both stable
        const CurvePoint& m = snc->points[snc->points.size() / 2];
        const double top = m.a < 1 ? (het ? curve_k(*het, m.a) : kNaN) : (he ? curve_k(*he, m.a) : kNaN);
        if (std::isfinite(top) && top > m.k) s.regions.push_back({"bistable rest/rotating", m.a, 0.5 * (m.k + top)});
    }
}

void add_points(CurveSet& s) {
    const Params& p = s.p;
    if (s.options.a_from <= 1 && s.options.a_to >= 1) {
        s.points.push_back({"HB-SHE-pitchfork", 1.0, p.f / p.tau,
                            "the Hopf curve's closed form at a = 1 is k = f/tau; the SHE curve ends there too (its "
                            "point nearest a = 1 below)"});
        const Curve *het = find_curve(s, "het"), *he = find_curve(s, "HE");
        if (het && he) {
            const double k1 = het->points.back().k, k2 = he->points.back().k;
            s.points.push_back({"het-HE-pitchfork", 1.0, 0.5 * (k1 + k2),
                                "the het curve (a < 1) and the HE curve (a > 1) meet on the pitchfork line: their ends at a = " +
                                    exact(het->points.back().a) + " and " + exact(he->points.back().a) + " give k = " +
                                    exact(k1) + " and " + exact(k2)});
        }
    }
    if (const Curve* snc = find_curve(s, "SNC"))
        for (const CurvePoint* end : {&snc->points.front(), &snc->points.back()}) {
            const Curve* con = find_curve(s, end->a < 1 ? "het" : "HE");
            const double kc = con ? curve_k(*con, end->a) : kNaN;
            if (std::isfinite(kc) && std::fabs(kc - end->k) < 0.02 * kc)
                s.points.push_back({"SNC-" + con->name, end->a, end->k,
                                    "the fold curve ends on the " + con->name + " curve (its last point, " +
                                        exact(kc) + " there)"});
        }
}

}  // namespace

double curve_k(const Curve& c, double a) {
    for (std::size_t i = 1; i < c.points.size(); ++i) {
        const CurvePoint &u = c.points[i - 1], &v = c.points[i];
        if ((a - u.a) * (a - v.a) <= 0 && u.a != v.a) return u.k + (v.k - u.k) * (a - u.a) / (v.a - u.a);
    }
    if (c.points.size() == 1 && c.points[0].a == a) return c.points[0].k;
    return kNaN;
}

CurveSet wheel_curves(const Params& p, const CurveOptions& o) {
    const auto t0 = std::chrono::steady_clock::now();
    CurveSet s;
    s.p = p;
    s.options = o;
    if (o.a_to > 1) {  // closed form
        Curve hb{"HB", {}, ""};
        const double from = std::max(1.0, o.a_from);
        const int n = std::max(2, static_cast<int>(std::ceil((o.a_to - from) / o.da)) + 1);
        for (int i = 0; i < n; ++i) {
            Params q = p;
            q.a = from + (o.a_to - from) * i / (n - 1);
            hb.points.push_back({q.a, q.a > 1 ? hopf_k(q) : p.f / p.tau});
        }
        s.curves.push_back(hb);
    }
    if (o.a_from <= 1 && o.a_to >= 1) s.curves.push_back({"pitchfork", {{1.0, 0.0}, {1.0, o.k_max}}, ""});
    if (o.a_from < 1) s.curves.push_back(continue_connection(p, "het", o.a_from, std::min(o.a_to, 1 - o.a_c_gap), o));
    if (o.a_to > 1)
        for (const char* name : {"SHE", "HE"})
            s.curves.push_back(continue_connection(p, name, o.a_to, std::max(o.a_from, 1 + o.a_c_gap), o));
    // the fold of the rotating cycles, found where the route is one-step (a < 1) and continued
    const double a0 = std::clamp(0.95, o.a_from, o.a_to);
    const Curve* above = find_curve(s, a0 < 1 ? "het" : "HE");
    const double k_above = above ? curve_k(*above, a0) : kNaN;
    if (std::isfinite(k_above)) s.curves.push_back(continue_snc(p, a0, 1.3 * k_above, o));
    add_points(s);
    add_regions(s);
    s.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return s;
}

std::string to_json(const CurveSet& s) {
    JsonArray curves, points, regions;
    for (const Curve& c : s.curves) {
        JsonArray ak;
        for (const auto& p : c.points) ak.add(JsonArray().add(p.a).add(p.k));
        curves.add(JsonObject().add("name", c.name).add("points", ak).add("end", c.end));
    }
    for (const auto& p : s.points) points.add(JsonObject().add("name", p.name).add("a", p.a).add("k", p.k).add("note", p.note));
    for (const auto& r : s.regions) regions.add(JsonObject().add("phase", r.phase).add("sample", JsonArray().add(r.a).add(r.k)));
    return JsonObject()
               .add("tau", s.p.tau)
               .add("I", s.p.I)
               .add("f", s.p.f)
               .add("curves", Json::raw(curves.str(2)))
               .add("points", points)
               .add("regions", regions)
               .add("seconds", s.seconds)
               .str() +
           "\n";
}

std::string to_csv(const CurveSet& s) {
    std::string t = "# the isolated wheel's curves in (a, k): tau = " + exact(s.p.tau) + ", I = " + exact(s.p.I) +
                    ", f = " + exact(s.p.f) + "\nkind,name,a,k,note\n";
    const auto quoted = [](const std::string& x) { return "\"" + x + "\""; };
    for (const Curve& c : s.curves)
        for (const CurvePoint& q : c.points) t += "curve," + c.name + "," + exact(q.a) + "," + exact(q.k) + ",\n";
    for (const SpecialPoint& q : s.points) t += "point," + q.name + "," + exact(q.a) + "," + exact(q.k) + "," + quoted(q.note) + "\n";
    for (const Region& r : s.regions) t += "region," + r.phase + "," + exact(r.a) + "," + exact(r.k) + ",\n";
    return t;
}

std::string to_text(const CurveSet& s) {
    std::string t = "# isolated wheel in the (a, k) plane: tau = " + exact(s.p.tau) + ", I = " + exact(s.p.I) + ", f = " +
                    exact(s.p.f) + ", a in [" + exact(s.options.a_from) + ", " + exact(s.options.a_to) + "]\n";
    for (const Curve& c : s.curves) {
        char line[256];
        if (c.points.empty()) {
            std::snprintf(line, sizeof line, "%-10s not found: %s\n", c.name.c_str(), c.end.c_str());
        } else {
            std::snprintf(line, sizeof line, "%-10s %3zu points, a %.4g..%.4g, k %.6g..%.6g", c.name.c_str(), c.points.size(),
                          c.points.front().a, c.points.back().a, c.points.front().k, c.points.back().k);
            t += line;
            t += c.end.empty() ? "\n" : "; " + c.end + "\n";
            continue;
        }
        t += line;
    }
    for (const SpecialPoint& q : s.points) {
        char line[128];
        std::snprintf(line, sizeof line, "point      %-18s a = %.6g, k = %.6g: ", q.name.c_str(), q.a, q.k);
        t += line + q.note + "\n";
    }
    for (const Region& r : s.regions) {
        char line[128];
        std::snprintf(line, sizeof line, "region     %-24s e.g. (a, k) = (%.4g, %.4g)\n", r.phase.c_str(), r.a, r.k);
        t += line;
    }
    char line[64];
    std::snprintf(line, sizeof line, "# %.2f s\n", s.seconds);
    return t + line;
}

}  // namespace snake::wheel
