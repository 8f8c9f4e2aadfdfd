// The classifier on published chaotic flows (classify/testing/published_flows.hpp), as a markdown table
// for docs/validation/classify.md ("Published flows"):
//   build/bench/classify_flows [--only NAME] [--periods P] [--series DIR]
// For each flow: its mean period P (crossings of the mean of its first coordinate, finely
// sampled), its largest exponent by Benettin's method on the equations (RK4 at P/400, 1000
// periods after 100), then its first coordinate sampled at 15 and 50 points per mean period
// over 400 mean periods (--periods), classified without parameters. A row: the label, the
// exponent with its method where it is resolved, its error against Benettin's, or why it is not
// resolved. The summary counts, at 50 points per period, the goals: chaotic labels,
// exponents within 25 % and 10 %, and exponents more than 25 % off yet reported as resolved.
// --series DIR: each observed series also as DIR/<flow>_<points per period>.csv (t, x), to look
// at one row with `snakesweep series FILE.csv --json`. About 5 minutes on one core.
#include "classify/model_tests/benettin.hpp"
#include "classify/labels/classify.hpp"
#include "classify/exponents/lyapunov.hpp"
#include "classify/testing/published_flows.hpp"

#include <algorithm>
#include <cctype>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <string>
#include <vector>

namespace {

using namespace snake::cls;

bool finite_state(const std::vector<double>& s) {
    for (double v : s)
        if (!std::isfinite(v) || std::fabs(v) > 1e6) return false;
    return true;
}

/// n samples of coordinate 0, dt apart, after `skip` time units, integrated at about step h
/// (a whole number of steps per sample). Empty if the flow leaves every bound.
std::vector<double> observe(const snake::PublishedFlow& f, double dt, std::size_t n, double skip, double h) {
    const double steps = std::ceil(dt / h);
    snake::OdeTwin s(f.field, f.start, dt / steps, f.name);
    s.advance_reference(skip);
    std::vector<double> x;
    x.reserve(n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto o = s.observable(false);
        if (!finite_state(o)) return {};
        x.push_back(o[0]);
        s.advance_reference(dt);
    }
    return x;
}

struct Counts {
    int flows = 0, chaotic = 0, within25 = 0, within10 = 0, wrong_resolved = 0, resolved = 0;
    int classic = 0, classic10 = 0;
};

/// DIR/<name, spaces and punctuation as '_'>_<rate>.csv with the header t,x; false on a write error.
bool write_series(const std::string& dir, const std::string& name, double rate, const std::vector<double>& x, double dt) {
    std::string file;
    for (char c : name) file += std::isalnum(static_cast<unsigned char>(c)) ? c : '_';
    const std::string path = dir + "/" + file + "_" + std::to_string(static_cast<int>(rate)) + ".csv";
    std::FILE* out = std::fopen(path.c_str(), "wx");  // never over an existing file
    if (!out) return false;
    bool ok = std::fprintf(out, "t,x\n") > 0;
    for (std::size_t i = 0; i < x.size() && ok; ++i) ok = std::fprintf(out, "%.17g,%.17g\n", static_cast<double>(i) * dt, x[i]) > 0;
    return std::fclose(out) == 0 && ok;
}

std::string short_reason(const Evidence& ev) {
    std::string why = exponent_status(ev).why;
    if (ev.rule == Rule::non_stationary) why = "not stationary";
    if (why.size() > 90) why = why.substr(0, 87) + "...";
    return why;
}

}  // namespace

int main(int argc, char** argv) {
    std::string only, series_dir;
    double periods = 400;
    for (int i = 1; i < argc; ++i) {
        if (!std::strcmp(argv[i], "--only") && i + 1 < argc) only = argv[++i];
        else if (!std::strcmp(argv[i], "--periods") && i + 1 < argc) periods = std::atof(argv[++i]);
        else if (!std::strcmp(argv[i], "--series") && i + 1 < argc) series_dir = argv[++i];
        else {
            std::fprintf(stderr, "usage: classify_flows [--only NAME] [--periods P] [--series DIR]\n");
            return 2;
        }
    }
    std::printf("| flow | dim | period | Benettin | lambda x period | points per period | label | exponent (method) | error | s |\n"
                "|---|---|---|---|---|---|---|---|---|---|\n");
    Counts c15, c50;
    for (const snake::PublishedFlow& f : snake::published_flows()) {
        if (!only.empty() && f.name.find(only) == std::string::npos) continue;
        const auto t0 = std::chrono::steady_clock::now();
        // the mean period from a fine sample
        const std::vector<double> fine = observe(f, 0.01, 100000, 200, 0.002);
        if (fine.empty()) {
            std::printf("| %s | %zu | - | - | - | - | (the flow left every bound) | - | - | - |\n", f.name.c_str(), f.start.size());
            continue;
        }
        const double period = 0.01 * static_cast<double>(mean_period(fine));
        const double h = std::min(0.01, period / 400);
        snake::OdeTwin twin(f.field, f.start, h, f.name);
        const snake::BenettinResult b = snake::largest_lyapunov(twin, 200 + 100 * period, period / 2, 2000);
        for (double rate : {15.0, 50.0}) {
            const double dt = period / rate;
            const auto n = static_cast<std::size_t>(std::lround(periods * rate));
            const std::vector<double> x = observe(f, dt, n, 200 + 100 * period, h);
            Counts& k = rate == 50 ? c50 : c15;
            ++k.flows;
            std::string label = "(left every bound)", exponent = "-", error = "-";
            if (!series_dir.empty() && !x.empty() && !write_series(series_dir, f.name, rate, x, dt)) {
                std::fprintf(stderr, "classify_flows: error: cannot write the series into %s\n", series_dir.c_str());
                return 1;
            }
            if (!x.empty()) {
                try {
                    const Evidence ev = classify_series(x, dt);
                    label = to_string(ev.label);
                    const bool chaotic = ev.label == Label::chaotic;
                    k.chaotic += chaotic;
                    if (chaotic && exponent_status(ev).use == ExponentUse::measured) {
                        const double err = ev.exponent / b.exponent - 1;
                        char e[64];
                        std::snprintf(e, sizeof e, "%.4g (%s)", ev.exponent, to_string(ev.exponent_method));
                        exponent = e;
                        std::snprintf(e, sizeof e, "%+.0f %%", 100 * err);
                        error = e;
                        ++k.resolved;
                        k.within25 += std::fabs(err) <= 0.25;
                        k.within10 += std::fabs(err) <= 0.10;
                        k.wrong_resolved += std::fabs(err) > 0.25;
                        if (std::fabs(err) > 0.25) error = "**" + error + "**";
                        if (f.classic) k.classic10 += std::fabs(err) <= 0.10;
                    } else {
                        exponent = "not resolved: " + short_reason(ev);
                    }
                    if (f.classic) ++k.classic;
                } catch (const std::exception& e) {
                    label = std::string("(refused: ") + e.what() + ")";
                }
            }
            const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            std::printf("| %s | %zu | %.3g | %.4g | %.2f | %.0f | %s | %s | %s | %.0f |\n", f.name.c_str(), f.start.size(), period,
                        b.exponent, b.exponent * period, rate, label.c_str(), exponent.c_str(), error.c_str(), s);
            std::fflush(stdout);
        }
    }
    for (const auto* k : {&c15, &c50}) {
        const double n = std::max(1, k->flows);
        std::printf("\nAt %s points per mean period, %d flows: chaotic %d (%.0f %%); exponent within 25 %% %d (%.0f %%), within 10 %% "
                    "%d (%.0f %%); reported as resolved %d, of which more than 25 %% off %d (%.1f %% of the flows); classic flows "
                    "within 10 %%: %d of %d\n",
                    k == &c15 ? "15" : "50", k->flows, k->chaotic, 100 * k->chaotic / n, k->within25, 100 * k->within25 / n,
                    k->within10, 100 * k->within10 / n, k->resolved, k->wrong_resolved, 100 * k->wrong_resolved / n, k->classic10,
                    k->classic);
    }
    return 0;
}
