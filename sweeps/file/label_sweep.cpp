#include "sweeps/file/label_sweep.hpp"

#include "classify/labels/multivariate.hpp"
#include "base/format.hpp"
#include "base/thread_count.hpp"
#include "output/h5_file.hpp"
#include "sweeps/file/sweep_file.hpp"
#include "sweeps/file/writer_lock.hpp"
#include "sweeps/studies/model_chaos.hpp"

#include <algorithm>
#include <cmath>
#include <exception>
#include <map>
#include <cstdio>
#include <limits>
#include <stdexcept>

namespace snake {

namespace {

using out::Column;

struct Labelled {
    std::vector<Column> columns;
    std::vector<out::Row> rows;
};

struct ModelEvidence {
    double lyapunov = std::numeric_limits<double>::quiet_NaN();  // not computed
    std::string cross;                                           // "" if not run
    std::string evidence = "data";
};

// A run with model tests (sweeps/studies/model_chaos.hpp): a positive model exponent makes a
// swinging train chaotic (a residual run, or a meandering one whose swing only looks regular);
// a model exponent that is not positive leaves chaos not shown: a residual run is irregular
// (the data's slope of one coordinate does not outweigh the equations), a meandering one stays
// meandering. The data alone decide stationary, oscillating and straight; an undetermined
// model verdict (the twin failed) decides nothing.
ModelEvidence model_evidence(const out::Attrs& at, cls::RobotLabel& label) {
    ModelEvidence m;
    const std::string word = out::string_attr(at, "model_exponent_verdict");
    if (word.empty()) return m;
    ModelVerdict verdict = ModelVerdict::undetermined;  // a word that is no verdict decides nothing
    model_verdict_from_string(word, verdict);
    m.lyapunov = out::number_attr(at, "model_lyapunov", m.lyapunov);
    m.cross = out::string_attr(at, "model_cross_label");
    using cls::RobotLabel;
    const bool swinging = cls::residual(label) || label == RobotLabel::meandering;
    if (swinging && verdict != ModelVerdict::undetermined) {
        const RobotLabel by_model = verdict == ModelVerdict::chaotic ? RobotLabel::chaotic
                                    : label == RobotLabel::meandering ? RobotLabel::meandering
                                                                      : RobotLabel::irregular;
        m.evidence = by_model == label ? "data+model" : "model";
        label = by_model;
    }
    return m;
}

struct MultivariateLabel {
    std::string label;  // "" if not run
    double lyapunov = std::numeric_limits<double>::quiet_NaN();
    std::int64_t coordinates = 0;
};

// Every wheel's omega and every joint's yaw after the transient, labelled together.
MultivariateLabel multivariate_label(const std::vector<double>& omega, std::size_t W, const std::vector<double>& yaw,
                                     std::size_t J, std::size_t first, std::size_t T, double dt) {
    MultivariateLabel m;
    cls::Columns cols;
    for (std::size_t w = 0; w < W; ++w) {
        cols.emplace_back();
        for (std::size_t i = first; i < T; ++i) cols.back().push_back(omega[i * W + w]);
    }
    for (std::size_t j = 0; j < J; ++j) {
        cols.emplace_back();
        for (std::size_t i = first; i < T; ++i) cols.back().push_back(yaw[i * J + j]);
    }
    try {
        const cls::MultivariateEvidence ev = cls::classify_multivariate(cols, dt);
        m.label = cls::to_string(ev.label);
        if (cls::lyapunov_not_applicable(ev).empty()) m.lyapunov = ev.exponent;
        m.coordinates = static_cast<std::int64_t>(ev.lyapunov.dimension);
    } catch (const std::invalid_argument& e) {
        m.label = "";  // too short, or a column that does not move: not labelled this way
    }
    return m;
}

// Why a run's series cannot be labelled ("" if they can): non-finite values, or sample
// times that do not increase; the dataset, the first bad sample (its time) and its column.
std::string unusable_series(const std::vector<double>& t, const std::vector<double>& omega, std::size_t W,
                            const std::vector<double>& yaw, std::size_t J) {
    for (std::size_t i = 0; i < t.size(); ++i)
        if (!std::isfinite(t[i]) || (i > 0 && !(t[i] > t[i - 1])))
            return "t: sample " + std::to_string(i) + " of " + std::to_string(t.size()) + " is " +
                   (std::isfinite(t[i]) ? exact(t[i]) : std::isnan(t[i]) ? "NaN" : "infinite") +
                   (std::isfinite(t[i]) ? ", not after the one before (" + exact(t[i - 1]) + ")" : std::string());
    for (const auto& [v, cols, name] : {std::tuple{&omega, W, "omega"}, std::tuple{&yaw, J, "joint_yaw"}})
        for (std::size_t i = 0; i < v->size(); ++i)
            if (!std::isfinite((*v)[i])) {
                const std::size_t row = cols ? i / cols : i, col = cols ? i % cols : 0;
                return std::string(name) + ": sample " + std::to_string(row) + " of " + std::to_string(t.size()) +
                       (row < t.size() ? " (t = " + exact(t[row]) + " s)" : std::string()) + ", column " +
                       std::to_string(col) + ", is " + (std::isnan((*v)[i]) ? "NaN" : (*v)[i] > 0 ? "+Inf" : "-Inf");
            }
    return {};
}

/// The first sample at or after `transient`.
std::size_t first_sample(const std::vector<double>& t, double transient) {
    std::size_t first = 0;
    while (first < t.size() && t[first] < transient) ++first;
    return first;
}

LabelValues label_values(const cls::RobotEvidence& ev, const ModelEvidence& model, const MultivariateLabel& mv) {
    LabelValues v;
    v.label = cls::to_string(ev.label);
    v.lyapunov = ev.lyapunov;
    v.k01 = ev.k01;
    v.dominant_freq = ev.dominant_freq;
    v.spectral_entropy = ev.spectral_entropy;
    v.lr_sync = ev.sync;
    v.swing_freq = ev.swing_freq;
    v.swing_phase = ev.swing_phase;
    v.model_lyapunov = model.lyapunov;
    v.model_cross = model.cross;
    v.chaos_evidence = model.evidence;
    v.mv_label = mv.label;
    v.mv_lyapunov = mv.lyapunov;
    v.mv_coordinates = mv.coordinates;
    return v;
}

}  // namespace

LabelValues label_run(const std::vector<double>& t, const std::vector<double>& omega, std::size_t W,
                      const std::vector<double>& yaw, std::size_t J, const out::Attrs& attrs,
                      const cls::RobotThresholds& th, bool multivariate, std::string* unusable) {
    cls::RobotEvidence ev;
    ModelEvidence model;
    MultivariateLabel mv;
    const std::string status = out::string_attr(attrs, "status");
    if (status != "ok") {
        // diverged (a physical blow-up), else error (the run failed; also any other status)
        ev.label = status == "diverged" ? cls::RobotLabel::diverged : cls::RobotLabel::error;
        return label_values(ev, model, mv);
    }
    const std::string bad = unusable_series(t, omega, W, yaw, J);
    if (!bad.empty()) {  // never labelled from numbers that are not numbers
        if (unusable) *unusable = bad;
        ev.label = cls::RobotLabel::error;
        return label_values(ev, model, mv);
    }
    const std::size_t T = t.size();
    const double transient = statistics_start(attrs);  // the run's statistics window
    ev = robot_evidence(t, omega, W, yaw, J, transient, th);
    model = model_evidence(attrs, ev.label);
    if (multivariate && ev.label != cls::RobotLabel::stationary)
        mv = multivariate_label(omega, W, yaw, J, first_sample(t, transient), T, T > 1 ? t[1] - t[0] : 1.0);
    return label_values(ev, model, mv);
}

namespace {

/// One run's inputs to label_run, read from the file.
struct RunInput {
    out::Attrs attrs;
    std::vector<double> t, omega, yaw;
    std::size_t W = 0, J = 0;
};

RunInput read_run_input(const out::H5File& f, const SummaryTable& table, std::size_t ri, std::size_t status_col) {
    RunInput in;
    const std::string g = run_path(table.run_id(ri));
    in.attrs["status"] = table.text(ri, status_col);
    if (table.text(ri, status_col) == "ok") {
        in.attrs = f.attrs(g);
        in.attrs["status"] = table.text(ri, status_col);  // the summary's word decides, as it always has
        // every shape checked against the run's record before it is read (sweep_file.hpp)
        in.t = f.read_array(g + "/t", nullptr, nullptr, run_array_expect(in.attrs, "t"));
        out::ArrayExpect we = run_array_expect(in.attrs, "omega", in.t.size()), ye = run_array_expect(in.attrs, "joint_yaw", in.t.size());
        we.rank = ye.rank = 2;
        we.min_cols = 1;
        in.omega = f.read_array(g + "/omega", nullptr, &in.W, we);
        in.yaw = f.read_array(g + "/joint_yaw", nullptr, &in.J, ye);
    }
    return in;
}

/// Labels the rows `rows` of `table` (row indices, in order): each run's data read here, one
/// after another (the HDF5 library is serial), and labelled on `threads` threads in batches of
/// a few runs per thread (the memory of a batch, not of the file). done(row, values) is called
/// in row order; a run whose data are not numbers is reported on standard error, labelled error.
template <class Done>
void label_rows(const std::string& path, const out::H5File& f, const SummaryTable& table, const std::vector<std::size_t>& rows,
                const cls::RobotThresholds& th, bool multivariate, int threads, Done done) {
    const std::size_t status_col = table.column("status");
    const std::size_t batch = 4 * static_cast<std::size_t>(std::max(threads, 1));
    for (std::size_t from = 0; from < rows.size(); from += batch) {
        const std::size_t n = std::min(batch, rows.size() - from);
        std::vector<RunInput> in;
        for (std::size_t k = 0; k < n; ++k) in.push_back(read_run_input(f, table, rows[from + k], status_col));
        std::vector<LabelValues> values(n);
        std::vector<std::string> bad(n);
        std::vector<std::exception_ptr> failed(n);
#pragma omp parallel for schedule(dynamic, 1) num_threads(threads)
        for (long long k = 0; k < static_cast<long long>(n); ++k) {
            const auto i = static_cast<std::size_t>(k);
            try {
                values[i] = label_run(in[i].t, in[i].omega, in[i].W, in[i].yaw, in[i].J, in[i].attrs, th, multivariate, &bad[i]);
            } catch (...) {
                failed[i] = std::current_exception();  // rethrown below, in row order
            }
        }
        for (std::size_t k = 0; k < n; ++k) {
            if (failed[k]) std::rethrow_exception(failed[k]);
            if (!bad[k].empty())
                std::fprintf(stderr, "snakesweep classify: %s: /%s/%s; labelled error\n", path.c_str(),
                             run_path(table.run_id(rows[from + k])).c_str(), bad[k].c_str());
            done(rows[from + k], values[k]);
        }
    }
}

// Reads every run through a read-only handle (HDF5's evicting cache) and labels it.
Labelled label_runs(const std::string& path, const cls::RobotThresholds& th, bool multivariate, int threads) {
    out::H5File f = open_sweep_file(path, false);
    SummaryTable table = SummaryTable::read(f);
    const std::vector<Column>& cols = table.columns();
    // drop earlier label columns (re-runnable)
    std::vector<std::size_t> keep;
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (!is_label_column(cols[c].name)) keep.push_back(c);
    std::vector<Column> new_cols;
    for (std::size_t c : keep) new_cols.push_back(cols[c]);
    new_cols.insert(new_cols.end(), label_columns().begin(), label_columns().end());
    std::vector<out::Row>& rows = table.rows();
    std::vector<std::size_t> all(rows.size());
    for (std::size_t ri = 0; ri < rows.size(); ++ri) all[ri] = ri;
    // done() replaces a row only after its whole batch was read: no row is read after it changed
    label_rows(path, f, table, all, th, multivariate, thread_count(threads), [&](std::size_t ri, const LabelValues& v) {
        out::Row nr;
        for (std::size_t c : keep) nr.push_back(rows[ri][c]);
        append_label_values(nr, v);
        rows[ri] = std::move(nr);
    });
    return {std::move(new_cols), std::move(rows)};
}

}  // namespace

cls::RobotEvidence robot_evidence(const std::vector<double>& t, const std::vector<double>& omega, std::size_t W,
                                  const std::vector<double>& yaw, std::size_t J, double transient,
                                  const cls::RobotThresholds& th, bool motion_only) {
    const std::size_t T = t.size(), first = first_sample(t, transient);
    const double dt = T > 1 ? t[1] - t[0] : 1.0;
    const std::vector<double> tail(omega.begin() + static_cast<long>(first * W), omega.end());
    std::vector<double> swing;  // the last joint's yaw: the tail's sideways swing
    for (std::size_t i = first; J > 0 && i < T; ++i) swing.push_back(yaw[i * J + J - 1]);
    return motion_only ? cls::classify_robot_motion(tail, W, dt, th, swing.empty() ? nullptr : &swing)
                       : cls::classify_robot(tail, W, dt, th, swing.empty() ? nullptr : &swing);
}

std::vector<std::pair<std::int64_t, std::string>> labels_of_sweep_file(const std::string& path,
                                                                       const cls::RobotThresholds& th, bool multivariate,
                                                                       int threads, const std::map<std::int64_t, std::string>* known) {
    out::H5File f = open_sweep_file(path, false);
    const SummaryTable table = SummaryTable::read(f);
    std::vector<std::pair<std::int64_t, std::string>> out(table.size());
    std::vector<std::size_t> rows;
    for (std::size_t r = 0; r < table.size(); ++r) {
        out[r].first = table.run_id(r);
        if (known) {
            const auto it = known->find(out[r].first);
            if (it != known->end()) {
                out[r].second = it->second;
                continue;
            }
        }
        rows.push_back(r);
    }
    label_rows(path, f, table, rows, th, multivariate, thread_count(threads),
               [&](std::size_t r, const LabelValues& v) { out[r].second = v.label; });
    return out;
}

std::size_t label_sweep_file(const std::string& path) { return label_sweep_file(path, cls::RobotThresholds{}); }

std::size_t label_sweep_file(const std::string& path, const cls::RobotThresholds& th, bool multivariate, int threads) {
    const WriterLock lock(path);
    const Labelled l = label_runs(path, th, multivariate, threads);
    out::H5File w = open_sweep_file(path, true);
    w.rewrite_summary(l.columns, l.rows);
    w.flush();
    return l.rows.size();
}

}  // namespace snake
