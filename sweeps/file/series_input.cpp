#include "sweeps/file/series_input.hpp"

#include "base/format.hpp"
#include "output/h5_file.hpp"
#include "output/input_file.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>

namespace snake {

namespace {


std::vector<std::string> split_csv(const std::string& line) {
    std::vector<std::string> out;
    std::string cell;
    bool quoted = false;
    for (char c : line) {
        if (c == '"') quoted = !quoted;
        else if ((c == ',' || c == ';' || c == '\t') && !quoted) {
            out.push_back(cell);
            cell.clear();
        } else if (c != '\r') cell += c;
    }
    out.push_back(cell);
    for (auto& s : out) {
        s.erase(0, s.find_first_not_of(" "));
        s.erase(s.find_last_not_of(" ") + 1);
    }
    return out;
}

/// std::getline that refuses a line longer than kMaxCsvLine (never holds more of one).
bool read_line(std::istream& in, std::string& line, const std::string& path, std::size_t lineno) {
    line.clear();
    std::streambuf* sb = in.rdbuf();
    for (;;) {
        const int c = sb->sbumpc();
        if (c == std::char_traits<char>::eof()) {
            in.setstate(std::ios::eofbit);
            return !line.empty();
        }
        if (c == '\n') return true;
        if (line.size() >= kMaxCsvLine)
            throw SeriesInputError(path + ":" + std::to_string(lineno) + ": a line of more than " +
                             std::to_string(kMaxCsvLine >> 20) + " MiB (not a CSV table)");
        line += static_cast<char>(c);
    }
}

// A decimal number ("1.5", "-2e-3"; "inf" and "nan" parse and are refused as not finite
// later); strtod's hexadecimal floats ("0x10" = 16, "0x1p-3") are no CSV numbers.
bool parse_number(const std::string& s, double& v) {
    if (s.empty() || s.find_first_of("xX") != std::string::npos) return false;
    char* end = nullptr;
    v = std::strtod(s.c_str(), &end);
    return end && *end == '\0';
}

bool is_time_name(std::string s) {
    std::transform(s.begin(), s.end(), s.begin(), ::tolower);
    return s == "t" || s == "time" || s == "t [s]" || s == "time [s]" || s == "t_s";
}

}  // namespace

// Reads the column (by name, else the first column that is not time) and the time column.
void read_series_csv(std::istream& in, const std::string& path, const std::string& want, std::vector<double>& x,
                     std::vector<double>& t, std::string& name) {
    {
        char head[8] = {0};
        in.read(head, 8);
        if (std::string(head, 4) == "\x89HDF")
            throw SeriesInputError(path + " is an HDF5 file: name the dataset, as " + path + ":/runs/000000/omega");
        for (std::streamsize i = 0; i < in.gcount(); ++i)
            if (head[i] == '\0') throw SeriesInputError(path + " is not a text (CSV) file");
        in.clear();
        in.seekg(0);
    }
    std::string line;
    std::size_t lineno = 0;
    std::vector<std::string> header;
    while (read_line(in, line, path, lineno + 1)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        header = split_csv(line);
        break;
    }
    if (header.empty()) throw SeriesInputError(path + ": the file is empty");
    if (header[0].rfind("\xEF\xBB\xBF", 0) == 0) header[0].erase(0, 3);  // a UTF-8 byte-order mark (spreadsheets write one)
    double probe;
    const bool has_header = !parse_number(header[0], probe);
    std::vector<std::string> names = header;
    if (!has_header)
        for (std::size_t i = 0; i < names.size(); ++i) names[i] = "column" + std::to_string(i + 1);
    int tcol = -1, xcol = -1;
    for (std::size_t i = 0; i < names.size(); ++i)
        if (has_header && is_time_name(names[i])) {
            if (tcol >= 0)
                throw SeriesInputError(path + ": two time columns, '" + excerpt(names[static_cast<std::size_t>(tcol)]) + "' and '" +
                                       excerpt(names[i]) + "': rename or remove one");
            tcol = static_cast<int>(i);
        }
    if (!want.empty()) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == want) xcol = static_cast<int>(i);
        if (xcol < 0) {
            std::string known;
            for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
            throw SeriesInputError(path + ": no column '" + excerpt(want) + "' (columns: " + excerpt(known, 200) + ")");
        }
    } else {
        for (std::size_t i = 0; i < names.size() && xcol < 0; ++i)
            if (static_cast<int>(i) != tcol) xcol = static_cast<int>(i);
        if (xcol < 0) throw SeriesInputError(path + ": no data column besides the time column");
    }
    name = names[static_cast<std::size_t>(xcol)];
    auto take = [&](const std::vector<std::string>& cells, std::size_t ln) {
        const auto need = static_cast<std::size_t>(std::max(xcol, tcol)) + 1;
        if (cells.size() < need)
            throw SeriesInputError(path + ":" + std::to_string(ln) + ": expected at least " + std::to_string(need) + " cells, got " +
                             std::to_string(cells.size()));
        double v;
        if (!parse_number(cells[static_cast<std::size_t>(xcol)], v))
            throw SeriesInputError(path + ":" + std::to_string(ln) + ": column '" + excerpt(name) + "': '" +
                             excerpt(cells[static_cast<std::size_t>(xcol)]) + "' is not a number");
        if (!std::isfinite(v))
            throw SeriesInputError(path + ":" + std::to_string(ln) + ": column '" + excerpt(name) + "': " +
                             excerpt(cells[static_cast<std::size_t>(xcol)]) + " (NaN or Inf) is not a usable value");
        x.push_back(v);
        if (tcol >= 0) {
            double tv;
            if (!parse_number(cells[static_cast<std::size_t>(tcol)], tv) || !std::isfinite(tv))
                throw SeriesInputError(path + ":" + std::to_string(ln) + ": time column: '" +
                                 excerpt(cells[static_cast<std::size_t>(tcol)]) + "' is not a number");
            if (!t.empty() && !(tv > t.back()))
                throw SeriesInputError(path + ":" + std::to_string(ln) + ": the time column is not increasing (" +
                                 excerpt(cells[static_cast<std::size_t>(tcol)]) + " after " + std::to_string(t.back()) + ")");
            t.push_back(tv);
        }
    };
    if (!has_header) take(header, lineno);
    while (read_line(in, line, path, lineno + 1)) {
        ++lineno;
        if (line.empty() || line[0] == '#') continue;
        take(split_csv(line), lineno);
    }
    if (x.empty()) throw SeriesInputError(path + ": no data rows");
}

void read_series_h5(const std::string& spec, std::vector<double>& x, std::vector<double>& t, std::string& name,
             const std::string& column) {
    const auto colon = spec.find(".h5:");
    const std::string path = spec.substr(0, colon + 3), ds = spec.substr(colon + 4);
    out::H5File f = open_sweep_file(path, false);
    // The time axis first (a sibling "t"), then the dataset with its shape checked against the
    // run's record (sweep_file.hpp: t's length, the columns the train fixes) before it is read.
    const auto slash = ds.rfind('/');
    const std::string group = slash == std::string::npos ? std::string() : ds.substr(0, slash);
    const std::string tpath = (group.empty() ? std::string() : group + "/") + "t";
    const std::string leaf = slash == std::string::npos ? ds : ds.substr(slash + 1);
    const out::Attrs run = group.find_first_not_of('/') != std::string::npos && f.has_object(group) ? f.attrs(group)
                                                                                                     : out::Attrs{};
    if (tpath != ds && f.has_object(tpath)) {
        try {
            t = f.read_array(tpath, nullptr, nullptr, run_array_expect(run, "t"));
        } catch (const out::H5Error& e) {
            if (std::string(e.what()).find("expected at most") != std::string::npos) throw;
            t.clear();  // not a 1-D time axis: dt from --dt, else 1
        }
    }
    std::size_t rows = 0, cols = 0;
    const auto data = f.read_array(ds, &rows, &cols,
                                   run_array_expect(run, leaf, t.empty() || tpath == ds ? static_cast<std::size_t>(-1) : t.size()));
    if (rows == 0 || cols == 0)
        throw SeriesInputError(spec + ": the dataset holds no values (" + std::to_string(rows) + " x " + std::to_string(cols) + ")");
    std::size_t c = 0;
    if (!column.empty()) {
        // a name the dataset stores (its attribute columns: "car0_left"), else an index
        const std::vector<std::string> names = out::column_names(f.attrs(ds));
        const auto named = std::find(names.begin(), names.end(), column);
        char* end = nullptr;
        if (named != names.end() && static_cast<std::size_t>(named - names.begin()) < cols) {
            c = static_cast<std::size_t>(named - names.begin());
        } else {
            c = std::strtoul(column.c_str(), &end, 10);
            if (column.find_first_not_of("0123456789") != std::string::npos || !end || *end || c >= cols) {
                std::string known;
                for (const std::string& n : names) known += (known.empty() ? "" : ", ") + n;
                throw SeriesInputError(spec + ": --column must be one of the dataset's columns" +
                                       (known.empty() ? std::string() : " (" + excerpt(known, 200) + ")") +
                                       " or an index below " + std::to_string(cols) + ", got '" + excerpt(column) + "'");
            }
        }
    }
    for (std::size_t r = 0; r < rows; ++r) {
        const double v = data[r * cols + c];
        if (!std::isfinite(v)) throw SeriesInputError(spec + ": row " + std::to_string(r) + " is not finite (NaN or Inf)");
        x.push_back(v);
    }
    const std::vector<std::string> names = cols > 1 ? out::column_names(f.attrs(ds)) : std::vector<std::string>{};
    name = ds + (cols > 1 ? "[" + (c < names.size() && !names[c].empty() ? names[c] : std::to_string(c)) + "]" : "");
    if (tpath == ds) t.clear();
}

/// The file a series is read from: "data.csv", or "f.h5" of "f.h5:/runs/000000/omega".
std::string series_input_file(const std::string& spec) {
    const auto colon = spec.find(".h5:");
    return colon == std::string::npos ? spec : spec.substr(0, colon + 3);
}


void read_series_csv(const std::string& path, const std::string& want, std::vector<double>& x, std::vector<double>& t,
                     std::string& name) {
    if (const std::string why = out::input_file_problem(path); !why.empty()) throw SeriesInputError(why);
    std::ifstream in(path, std::ios::binary);
    if (!in) throw SeriesInputError(path + ": cannot read the file");
    read_series_csv(in, path, want, x, t, name);
}

namespace {

/// Why the time axis t of n samples cannot give their spacing ("" if it can): as long as the
/// data, finite, increasing, evenly spaced.
std::string time_axis_problem(const std::vector<double>& t, std::size_t n) {
    if (t.size() != n) return "the time axis has " + std::to_string(t.size()) + " values for " + std::to_string(n) + " samples";
    for (std::size_t i = 0; i < t.size(); ++i) {
        if (!std::isfinite(t[i])) return "the time axis is not finite at sample " + std::to_string(i);
        if (i > 0 && !(t[i] > t[i - 1])) return "the time axis does not increase at sample " + std::to_string(i);
    }
    if (t.size() < 3) return {};
    std::vector<double> d;
    for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
    std::vector<double> sorted = d;
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double median = sorted[sorted.size() / 2];
    for (std::size_t i = 0; i < d.size(); ++i)
        if (std::fabs(d[i] - median) > kMaxStepDeviation * median) {
            char b[200];
            std::snprintf(b, sizeof b, "the time axis is not evenly spaced: the step before sample %zu is %.6g, the median %.6g", i + 1,
                          d[i], median);
            return b;
        }
    return {};
}

/// The sampling interval: `given` if set (> 0), else the median step of the time column, else 1.
double time_step(const std::vector<double>& t, double given) {
    if (given > 0) return given;
    if (t.size() < 2) return 1;
    std::vector<double> d;
    for (std::size_t i = 1; i < t.size(); ++i) d.push_back(t[i] - t[i - 1]);
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    return d[d.size() / 2] > 0 ? d[d.size() / 2] : 1;
}

/// The first of n samples at or after time `from` (--from: a transient left out); without a
/// time column sample i is at i dt. 0 if --from was not given.
std::size_t first_sample(const std::vector<double>& t, std::size_t n, double dt, double from) {
    if (!(from > -1e299)) return 0;
    std::size_t first = 0;
    while (first < n && (t.empty() ? dt * static_cast<double>(first) : t[first]) < from) ++first;
    return first;
}

}  // namespace

SeriesInput read_series(const std::string& input, const std::vector<std::string>& columns, double dt, double from) {
    SeriesInput in;
    std::vector<double> t;
    for (const std::string& c : columns.empty() ? std::vector<std::string>{""} : columns) {
        std::vector<double> x, tc;
        std::string name;
        if (input.find(".h5:") != std::string::npos) read_series_h5(input, x, tc, name, c);
        else read_series_csv(input, c, x, tc, name);
        if (std::find(in.names.begin(), in.names.end(), name) != in.names.end())
            throw SeriesInputError("--columns names " + excerpt(name) + " twice");
        in.columns.push_back(std::move(x));
        in.names.push_back(name);
        t = tc;
    }
    if (const std::string problem = t.empty() ? std::string() : time_axis_problem(t, in.columns[0].size()); !problem.empty()) {
        if (!(dt > 0))
            throw SeriesInputError(input + ": " + problem +
                                   " (resample it to even steps, or give --dt to take the rows as evenly spaced)");
        in.warnings.push_back(input + ": " + problem + "; the time axis is left out, the rows taken as evenly spaced at --dt " +
                              std::to_string(dt));
        t.clear();
    }
    in.dt = time_step(t, dt);
    const std::size_t first = first_sample(t, in.columns[0].size(), in.dt, from);
    for (auto& x : in.columns) x.erase(x.begin(), x.begin() + static_cast<long>(std::min(first, x.size())));
    return in;
}

}  // namespace snake
