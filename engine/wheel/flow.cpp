#include "engine/wheel/flow.hpp"

#include <boost/numeric/odeint.hpp>

#include <array>
#include <cmath>

namespace snake::wheel {

namespace {

using Arr = std::array<double, 3>;
namespace ode = boost::numeric::odeint;

State to_state(const Arr& a) { return State(a[0], a[1], a[2]); }

}  // namespace

FlowResult integrate(const Params& p, const State& s0, double t_max, const Event* event,
                     const std::function<bool(double, const State&)>& stop, double sample_dt,
                     std::vector<State>* samples, const FlowOptions& opt) {
    auto sys = [&p](const Arr& s, Arr& ds, double) {
        const State d = field(p, State(s[0], s[1], s[2]));
        ds = {d[0], d[1], d[2]};
    };
    auto stepper = ode::make_dense_output(opt.abs_tol, opt.rel_tol, opt.max_step, ode::runge_kutta_dopri5<Arr>());
    Arr start = {s0[0], s0[1], s0[2]};
    stepper.initialize(start, 0.0, std::min(1e-4, opt.max_step));
    FlowResult res;
    res.end = s0;
    double next_sample = 0;
    if (samples && sample_dt > 0) {
        samples->push_back(s0);
        next_sample = sample_dt;
    }
    double g_prev = event ? event->g(s0) : 0;
    int passed = 0;
    Arr tmp;
    while (stepper.current_time() < t_max) {
        const auto [t0, t1] = stepper.do_step(sys);
        const State s1 = to_state(stepper.current_state());
        if (samples && sample_dt > 0)
            for (; next_sample <= t1 && next_sample <= t_max; next_sample += sample_dt) {
                stepper.calc_state(next_sample, tmp);
                samples->push_back(to_state(tmp));
            }
        if (event) {
            const double g1 = event->g(s1);
            const bool up = g_prev < 0 && g1 >= 0, down = g_prev > 0 && g1 <= 0;
            if ((event->direction >= 0 && up) || (event->direction <= 0 && down)) {
                if (passed++ >= event->skip) {
                    // Bracketed root on the dense output: bisection with a secant guess.
                    double a = t0, b = t1, ga = g_prev, gb = g1;
                    for (int it = 0; it < 100 && b - a > 1e-14 * std::max(1.0, std::fabs(b)); ++it) {
                        double m = a - ga * (b - a) / (gb - ga);
                        if (!(m > a && m < b) || it % 3 == 2) m = 0.5 * (a + b);
                        stepper.calc_state(m, tmp);
                        const double gm = event->g(to_state(tmp));
                        if ((gm < 0) == (ga < 0)) {
                            a = m;
                            ga = gm;
                        } else {
                            b = m;
                            gb = gm;
                        }
                    }
                    stepper.calc_state(b, tmp);
                    res.end = to_state(tmp);
                    res.t = b;
                    res.hit = true;
                    return res;
                }
            }
            g_prev = g1;
        }
        res.end = s1;
        res.t = t1;
        if (stop && stop(t1, s1)) {
            res.stopped = true;
            return res;
        }
    }
    if (res.t > t_max) {
        stepper.calc_state(t_max, tmp);
        res.end = to_state(tmp);
        res.t = t_max;
    }
    return res;
}

}  // namespace snake::wheel
