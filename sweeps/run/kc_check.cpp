#include "sweeps/run/kc_check.hpp"

#include "base/json.hpp"
#include "base/format.hpp"
#include "engine/parameters.hpp"

#include <chrono>
#include <cmath>
#include <ctime>
#include <map>

#ifndef SNAKESWEEP_VERSION
#define SNAKESWEEP_VERSION "0.0.0"
#endif

namespace snake {

namespace {

/// The options that decide a result (the cases sharing them run together).
std::string options_key(const KcOptions& o) {
    return criterion_json(o) + exact(o.k_lo) + "," + exact(o.k_hi) + (o.cycle ? ",cycle" : ",start");
}

std::string xml_text(const std::string& s) {
    std::string out;
    for (char ch : s) {
        switch (ch) {
            case '&': out += "&amp;"; break;
            case '<': out += "&lt;"; break;
            case '>': out += "&gt;"; break;
            case '"': out += "&quot;"; break;
            case '\'': out += "&apos;"; break;
            default:
                // XML 1.0 has no control characters but tab, newline and carriage return
                if (static_cast<unsigned char>(ch) < 0x20 && ch != '\t' && ch != '\n' && ch != '\r') out += "?";
                else out += ch;
        }
    }
    return out;
}

std::string today() {
    std::time_t now = std::time(nullptr);
    char buf[32];
    std::strftime(buf, sizeof buf, "%Y-%m-%d", std::gmtime(&now));
    return buf;
}

/// v rounded down (up) to 4 significant digits: an interval's ends as a reader writes them.
double round_out(double v, bool up) {
    if (!(v > 0) || !std::isfinite(v)) return v;
    const double scale = std::pow(10.0, 3 - std::floor(std::log10(v)));
    const double r = (up ? std::ceil(v * scale - 1e-9) : std::floor(v * scale + 1e-9)) / scale;
    return std::stod(strprintf("%.4g", r));
}

/// A TOML basic string.
std::string toml_string(const std::string& s) { return json_string(s); }

std::string measured(const char* what, const KcBracket& b, const std::optional<KcInterval>& e) {
    if (!e) return "";
    return std::string(what) + " " + to_text(b) + " in " + e->text();
}

}  // namespace

std::size_t KcCheckReport::failed() const {
    std::size_t n = 0;
    for (const KcCaseCheck& c : cases) n += c.pass() ? 0 : 1;
    return n;
}

std::string interval_failure(const char* what, const KcBracket& b, const KcInterval& e) {
    if (!b.found()) return std::string(what) + " not found (" + b.note + "), expected in " + e.text();
    if (b.below >= e.lo && b.above <= e.hi) return "";
    const bool outside = b.above < e.lo || b.below > e.hi;
    return std::string(what) + " " + to_text(b) + ", expected in " + e.text() +
           (outside ? "" : ": the bracket reaches beyond the interval (a finer tol decides)");
}

KcCheckReport run_kc_check(const std::vector<KcExpectCase>& cases, int threads, const std::string& file) {
    KcCheckReport r;
    r.file = file;
    r.cases.resize(cases.size());
    std::map<std::string, std::vector<std::size_t>> groups;  // in the file's order within each
    for (std::size_t i = 0; i < cases.size(); ++i) {
        r.cases[i].expect = &cases[i];
        groups[options_key(cases[i].options)].push_back(i);
    }
    const auto t0 = std::chrono::steady_clock::now();
    for (const auto& [key, members] : groups) {
        std::vector<SimSpec> specs;
        for (std::size_t i : members) specs.push_back(cases[i].spec);
        KcOptions o = cases[members.front()].options;
        o.threads = threads;
        const auto g0 = std::chrono::steady_clock::now();
        const std::vector<KcResult> results = find_kc(specs, o);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - g0).count();
        double simulated = 0;
        for (const KcResult& x : results) simulated += x.start.simulated + x.cycle.simulated;
        for (std::size_t m = 0; m < members.size(); ++m) {
            KcCaseCheck& c = r.cases[members[m]];
            c.result = results[m];
            const double own = results[m].start.simulated + results[m].cycle.simulated;
            c.seconds = simulated > 0 ? wall * own / simulated : wall / static_cast<double>(members.size());
            const KcExpectCase& e = cases[members[m]];
            if (e.start)
                if (std::string f = interval_failure("k_c(start)", c.result.start, *e.start); !f.empty()) c.failures.push_back(f);
            if (e.cycle)
                if (std::string f = interval_failure("k_c(cycle)", c.result.cycle, *e.cycle); !f.empty()) c.failures.push_back(f);
        }
    }
    r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return r;
}

std::string to_text(const KcCaseCheck& c) {
    const KcExpectCase& e = *c.expect;
    std::string what = measured("start", c.result.start, e.start);
    const std::string cyc = measured("cycle", c.result.cycle, e.cycle);
    if (!cyc.empty()) what += (what.empty() ? "" : "; ") + cyc;
    std::string t = std::string(c.pass() ? "PASS" : "FAIL") + "  " + e.name + "  " + what + strprintf("  (%.1f s)", c.seconds);
    for (const std::string& f : c.failures) t += "\n      " + f;
    return terminal_text(t, true);
}

std::string to_json(const KcCheckReport& r) {
    auto expected = [](const std::optional<KcInterval>& v) {
        return v ? Json(JsonArray().add(v->lo).add(v->hi)) : Json::null();
    };
    JsonArray results;
    for (const KcCaseCheck& c : r.cases) {
        const KcExpectCase& e = *c.expect;
        results.add(JsonObject()
                        .add("name", e.name)
                        .add("line", e.line)
                        .add("pass", c.pass())
                        .add("config_hash", e.hash_hex())
                        .add("start", e.start ? Json::raw(to_json(c.result.start)) : Json::null())
                        .add("expected_start", expected(e.start))
                        .add("cycle", e.cycle ? Json::raw(to_json(c.result.cycle)) : Json::null())
                        .add("expected_cycle", expected(e.cycle))
                        .add("failures", c.failures)
                        .add("seconds", c.seconds)
                        .add("criterion", Json::raw(criterion_json(e.options))));
    }
    return JsonObject()
               .add("file", r.file)
               .add("program_version", SNAKESWEEP_VERSION)
               .add("cases", r.cases.size())
               .add("failed", r.failed())
               .add("seconds", r.seconds)
               .add("results", Json::raw(results.str(1)))
               .str() +
           "\n";
}

std::string to_junit(const KcCheckReport& r) {
    // one testsuite per case (its properties: the program's version, the case's config hash,
    // where it is), so that the schemas without properties on a testcase (Ant's, Jenkins')
    // take it as well as those with them
    std::string t = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    t += strprintf("<testsuites name=\"%s\" tests=\"%zu\" failures=\"%zu\" errors=\"0\" time=\"%.3f\">\n",
                   xml_text("snakesweep kc --check " + r.file).c_str(), r.cases.size(), r.failed(), r.seconds);
    for (const KcCaseCheck& c : r.cases) {
        const KcExpectCase& e = *c.expect;
        t += strprintf("  <testsuite name=\"%s\" tests=\"1\" failures=\"%d\" errors=\"0\" skipped=\"0\" time=\"%.3f\">\n",
                       xml_text("kc: " + e.name).c_str(), c.pass() ? 0 : 1, c.seconds);
        t += "    <properties>\n      <property name=\"program\" value=\"snakesweep\"/>\n";
        t += "      <property name=\"program_version\" value=\"" + xml_text(SNAKESWEEP_VERSION) + "\"/>\n";
        t += "      <property name=\"config_hash\" value=\"" + e.hash_hex() + "\"/>\n";
        t += "      <property name=\"expectations\" value=\"" + xml_text(r.file + ":" + std::to_string(e.line)) + "\"/>\n";
        t += "    </properties>\n";
        t += strprintf("    <testcase name=\"%s\" classname=\"kc\" time=\"%.3f\">\n", xml_text(e.name).c_str(), c.seconds);
        if (!c.pass()) {
            std::string all;
            for (const std::string& f : c.failures) all += (all.empty() ? "" : "; ") + f;
            t += "      <failure message=\"" + xml_text(all) + "\" type=\"kc regression\">" + xml_text(all) + "</failure>\n";
        }
        std::string out = measured("start", c.result.start, e.start);
        const std::string cyc = measured("cycle", c.result.cycle, e.cycle);
        if (!cyc.empty()) out += (out.empty() ? "" : "\n") + cyc;
        t += "      <system-out>" + xml_text(out) + "</system-out>\n    </testcase>\n  </testsuite>\n";
    }
    return t + "</testsuites>\n";
}

std::string expectations_text(const std::vector<KcExpectWrite>& cases, double margin, const std::string& command_line) {
    std::string t = "# k_c expectations written by snakesweep " + std::string(SNAKESWEEP_VERSION) + " on " + today() + "\n";
    t += "# " + command_line + "\n";
    t += "# each interval is the measured bracket (below, above] widened by " + exact(100 * margin) +
         " % of the value on both sides (4 significant digits, rounded outwards); check with: snakesweep kc --check FILE\n";
    for (const KcExpectWrite& c : cases) {
        std::string t0 = t;  // without this case, for one that found nothing to expect
        bool expects = false;
        t += "\n[[case]]\nname = " + toml_string(c.name) + "\n";
        if (!c.preset.empty()) t += "preset = " + toml_string(c.preset) + "\n";
        for (const auto& [k, v] : c.keys) {
            const ParamInfo* p = find_parameter(k);
            t += k + " = " + (p && p->kind == ParamInfo::Kind::flag ? (v != 0 ? "true" : "false") : exact(v)) + "\n";
        }
        for (const CarList& l : c.car_lists) {
            t += "car_" + l.field + " = [";
            for (std::size_t i = 0; i < l.values.size(); ++i) t += (i ? ", " : "") + exact(l.values[i]);
            t += "]\n";
        }
        const KcOptions& o = c.options;
        t += "k_lo = " + exact(o.k_lo) + "\nk_hi = " + exact(o.k_hi) + "\ntol = " + exact(o.tol) + "\nstep = " + exact(o.cycle_step) +
             "\ntrial = " + exact(o.criterion.trial) + "\nsettle = " + exact(o.criterion.settle) + "\nwindow = " +
             exact(o.criterion.window) + "\nmoving_omega = " + exact(o.criterion.moving_omega) + "\nhorizon = " +
             exact(o.criterion.horizon) + "\nhold = " + exact(o.criterion.hold) + "\n";
        for (const auto& [key, b, asked] : {std::tuple{"start", c.result.start, true}, std::tuple{"cycle", c.result.cycle, o.cycle}}) {
            if (!asked) continue;
            if (!b.found()) {
                t += std::string("# ") + key + ": not found (" + b.note + "), no expectation\n";
                continue;
            }
            const double m = margin * b.value();
            t += std::string(key) + " = [" + exact(round_out(std::max(0.0, b.below - m), false)) + ", " +
                 exact(round_out(b.above + m, true)) + "]   # measured " +
                 to_text(b) + "\n";
            expects = true;
        }
        if (!expects) t = t0 + "\n# case " + toml_string(c.name) + ": no k_c found, nothing to expect (left out)\n";
    }
    return t;
}

}  // namespace snake
