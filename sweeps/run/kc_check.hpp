// `snakesweep kc --check FILE.toml`: k_c as a regression test. Runs every case of an
// expectations file (sweeps/config/kc_expect.hpp), judges each critical value against its
// interval, and reports as text (one line per case), JSON and JUnit XML (what CI systems read).
// `kc --write-expect` writes such a file from today's results (expectations_text).
//
// A value holds when its bracket (below, above] lies in the interval [lo, hi]: k_c is then in
// it, whatever point of the bracket it is. A bracket that reaches beyond the interval fails
// (the check cannot show that k_c is in it: a finer tol decides), as does a value not found.
//
// Errors: find_kc's (InvalidSpec) for a case the engine refuses; nothing else but std::bad_alloc.
#pragma once

#include "sweeps/config/kc_expect.hpp"
#include "sweeps/studies/critical_k.hpp"

#include <string>
#include <vector>

namespace snake {

struct KcCaseCheck {
    const KcExpectCase* expect = nullptr;
    KcResult result;
    std::vector<std::string> failures;  ///< one per expectation not met, with measured and expected values
    double seconds = 0;                 ///< s of wall time: its share of its group's (by simulated time)
    bool pass() const { return failures.empty(); }
};

struct KcCheckReport {
    std::string file;
    std::vector<KcCaseCheck> cases;
    double seconds = 0;  ///< s of wall time, all cases
    std::size_t failed() const;
};

/// "" if the bracket lies in the interval, else why not ("k_c(start) 0.3506 N in (0.34961,
/// 0.35156] N, expected in [0.36, 0.4] N").
std::string interval_failure(const char* what, const KcBracket& b, const KcInterval& expected);

/// Runs the cases: those with the same options together (their trials in parallel),
/// `threads` (0: all cores). Bit-identical results whatever the threads (find_kc).
KcCheckReport run_kc_check(const std::vector<KcExpectCase>& cases, int threads, const std::string& file);

/// "PASS  name  start 0.3506 N in (...] N in [0.33, 0.35] N; cycle ...  (9.8 s)".
std::string to_text(const KcCaseCheck& c);
std::string to_json(const KcCheckReport& r);
/// A JUnit XML report: one testsuite per case holding its testcase (classname "kc", its
/// time), a failure element with the measured and expected values; the program version, the
/// case's config hash and file:line as the suite's properties.
std::string to_junit(const KcCheckReport& r);

/// One case of `--write-expect`: its name, what it was given and what it measured.
struct KcExpectWrite {
    std::string name;
    std::string preset;                                   ///< "" for none
    std::vector<std::pair<std::string, double>> keys;     ///< parameter keys (not k)
    std::vector<CarList> car_lists;
    KcOptions options;
    KcResult result;
};
/// An expectations file holding every case found: each interval its bracket widened by
/// `margin` (a fraction of the value) on both sides; the program version, the date, the
/// command line and the margin as comments. A value not found is left out (noted).
std::string expectations_text(const std::vector<KcExpectWrite>& cases, double margin, const std::string& command_line);

}  // namespace snake
