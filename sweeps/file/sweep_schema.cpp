#include "sweeps/file/sweep_schema.hpp"

#include "base/format.hpp"
#include "engine/parameters.hpp"
#include "sweeps/file/run_to_h5.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cmath>
#include <set>
#include <cstdio>
#include <limits>

namespace snake {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// "v,v,..." of format 1's text attributes as numbers; throws for anything else.
std::vector<double> parse_numbers(const std::string& text, const std::string& where) {
    std::vector<double> v;
    std::size_t p = 0;
    while (p <= text.size() && !text.empty()) {
        std::size_t comma = text.find(',', p);
        if (comma == std::string::npos) comma = text.size();
        const std::string cell = text.substr(p, comma - p);
        char* stop = nullptr;
        const double d = std::strtod(cell.c_str(), &stop);
        if (cell.empty() || stop == cell.c_str() || *stop != '\0')
            throw out::H5Error(where + ": expected numbers, found '" + excerpt(cell) + "'");
        v.push_back(d);
        if (v.size() > 10000000) throw out::H5Error(where + ": more than 10,000,000 values");
        p = comma + 1;
    }
    return v;
}

std::vector<std::string> split_names(const std::string& text) {
    std::vector<std::string> names;
    std::size_t p = 0;
    while (!text.empty() && p <= text.size()) {
        std::size_t comma = text.find(',', p);
        if (comma == std::string::npos) comma = text.size();
        names.push_back(text.substr(p, comma - p));
        p = comma + 1;
    }
    return names;
}


}  // namespace

std::string run_group_name(std::int64_t id) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%06lld", static_cast<long long>(id));
    return buf;
}

std::string run_path(std::int64_t id) { return "runs/" + run_group_name(id); }

// ---- the attributes' kinds and the run group's datasets ------------------------------------

const out::Schema& sweep_schema() {
    static const out::Schema schema = [] {
        using K = out::Schema::Kind;
        out::Schema s;
        for (const char* n : {"program", "program_version", "config", "created", "config_path", "config_hash",
                              "config_name", "preset", "shard", "swept", "merged_from", "data_hash", "units.", "description", "description.",
                              "columns", "units", "walls", "walls_format", "boxes", "boxes_format", "ramps",
                              "ramps_format", "status", "message", "record_hash", "model_exponent_verdict", "stop_reason",
                              "adaptive_cells", "adaptive_cells_axes", "grid."})
            s.attrs[n] = K::string;
        for (const char* n : {"format_version", "run_count", "complete", "adaptive_levels", "adaptive_runs", "run_id"})
            s.attrs[n] = K::integer;
        for (const char* n : {"stats.", "wall_time", "stopped_at", "model_lyapunov", "model_lyapunov_uncertainty"})
            s.attrs[n] = K::number;
        for (const ParamInfo& p : parameter_table()) s.attrs[p.name] = K::number;
        for (const ParamInfo* f : car_fields()) s.attrs[car_list_key(*f)] = K::string;
        // A sweep has at most a billion runs (a config's grid is far smaller).
        s.bounds["run_count"] = {0, 1000000000};
        s.bounds["format_version"] = {1, out::kFormatVersion};
        s.bounds["run_id"] = {0, 1000000000};
        for (const out::Column& c : summary_columns()) s.columns[c.name] = c.type;
        for (const out::Column& c : label_columns()) s.columns[c.name] = c.type;
        return s;
    }();
    return schema;
}

out::ArrayExpect run_array_expect(const out::Attrs& run, const std::string& name, std::size_t samples) {
    constexpr auto npos = static_cast<std::size_t>(-1);
    out::ArrayExpect e;
    const double duration = out::number_attr(run, "duration", -1), rate = out::number_attr(run, "record_rate", -1);
    const double cars = out::number_attr(run, "cars", -1);
    if (name == "t") {
        e.rank = 1;
        // the recorder's samples t = 0, 1/rate, ... <= duration, one more for rounding
        if (std::isfinite(duration) && std::isfinite(rate) && duration >= 0 && rate > 0 && duration * rate < 1e15) {
            e.max_rows = static_cast<std::size_t>(std::floor(duration * rate)) + 2;
            e.why_rows = "the run's duration x record_rate";
        }
        return e;
    }
    // the record's datasets, one row per sample; the model tests' (model_lyapunov_running,
    // model_cross_distance) have rows of their own, bounded by the reading layer's limits
    static const std::set<std::string> per_sample = {"omega", "phi", "x", "head_pose", "tail_pose", "com",
                                                     "joint_yaw", "joint_pitch", "v_slope", "pose", "box_pose"};
    if (name == "walls" || name == "boxes" || name == "ramps" || name == "cars") {  // the run's tables (sweep_schema.hpp)
        e.rank = 2;
        e.cols = name == "walls" ? wall_fields().size() : name == "boxes" ? box_fields().size()
                 : name == "ramps" ? ramp_fields().size() : car_fields().size();
        e.max_rows = 1000000;
        if (name == "cars" && cars >= 1 && cars <= 1e6 && cars == std::floor(cars)) {
            e.rows = static_cast<std::size_t>(cars);
            e.why_rows = "the run's cars";
        }
        return e;
    }
    if (!per_sample.count(name)) return e;
    e.rows = samples;
    if (samples != npos) e.why_rows = "t's length";
    if (!(cars >= 1 && cars <= 1e6 && cars == std::floor(cars))) return e;
    const auto n = static_cast<std::size_t>(cars);
    if (name == "omega" || name == "phi" || name == "x") e.cols = 2 * n;
    else if (name == "joint_yaw" || name == "joint_pitch") e.cols = n - 1;
    else if (name == "pose") e.cols = 3 * n;
    else if (name == "head_pose" || name == "tail_pose") e.cols = 4;
    else if (name == "com") e.cols = 3;
    return e;
}

// ---- the label columns -------------------------------------------------------------------

LabelValues::LabelValues()
    : lyapunov(kNaN), k01(kNaN), dominant_freq(kNaN), spectral_entropy(kNaN), lr_sync(kNaN), swing_freq(kNaN),
      swing_phase(kNaN), model_lyapunov(kNaN), mv_lyapunov(kNaN) {}

const std::vector<LabelField>& label_fields() {
    using T = out::Column::Type;
    using V = LabelValues;
    static const std::vector<LabelField> fields = {
        {"label", T::str, "", "the run's mode: stationary, oscillating, straight, meandering, irregular (moving, not regular, chaos not shown), chaotic (a positive exponent shown), diverged, error (snakesweep keys --labels)", &V::label},
        {"lyapunov", T::f64, "1/s", "largest Lyapunov exponent of the lateral swing (residual runs whose divergence resolves one; else NaN)", nullptr, &V::lyapunov},
        {"k01", T::f64, "", "0-1 test for chaos, K of the lateral swing (0 regular, 1 chaotic; NaN where not run)", nullptr, &V::k01},
        {"dominant_freq", T::f64, "Hz", "strongest spectral line of the head car's left wheel rate (NaN without a line)", nullptr, &V::dominant_freq},
        {"spectral_entropy", T::f64, "", "normalized spectral entropy of the head car's left wheel rate (0 one line, 1 white)", nullptr, &V::spectral_entropy},
        {"lr_sync", T::f64, "", "std of the left-right wheel-rate difference over mean |omega|, mean over the cars (NaN at rest)", nullptr, &V::lr_sync},
        {"swing_freq", T::f64, "Hz", "frequency of the lateral swing, the last car's left-right difference (NaN without a swing)", nullptr, &V::swing_freq},
        {"swing_phase", T::f64, "rad", "phase of the last car's right wheel against its left at the swing frequency", nullptr, &V::swing_phase},
        // model tests (sweeps/studies/model_chaos.hpp), where a run has them: NaN and "" where not
        {"model_lyapunov", T::f64, "1/s", "largest Lyapunov exponent of the model itself, by twins (NaN without model tests)", nullptr, &V::model_lyapunov},
        {"model_cross", T::str, "", "cross-distance verdict of the model tests: regular, partially_predictable, strongly_chaotic", &V::model_cross},
        {"chaos_evidence", T::str, "", "what decided the label: data, model or data+model", &V::chaos_evidence},
        // every wheel's omega and every joint's yaw together (classify --multivariate,
        // classify/labels/multivariate.hpp): "" and NaN where not run
        {"mv_label", T::str, "", "the label from all wheel rates and joint yaws together (classify --multivariate)", &V::mv_label},
        {"mv_lyapunov", T::f64, "1/s", "largest Lyapunov exponent in the mixed embedding (NaN unless chaotic and resolved)", nullptr, &V::mv_lyapunov},
        {"mv_coordinates", T::i64, "", "coordinates of the mixed embedding (0 where not run)", nullptr, nullptr, &V::mv_coordinates},
    };
    return fields;
}

const std::vector<out::Column>& label_columns() {
    static const std::vector<out::Column> cols = [] {
        std::vector<out::Column> c;
        for (const LabelField& f : label_fields()) c.push_back({f.name, f.type, f.units, f.description});
        return c;
    }();
    return cols;
}

bool is_label_column(const std::string& name) {
    for (const LabelField& f : label_fields())
        if (name == f.name) return true;
    return false;
}

void append_label_values(out::Row& row, const LabelValues& v) {
    for (const LabelField& f : label_fields()) {
        if (f.text) row.emplace_back(std::in_place_type<std::string>, v.*(f.text));
        else if (f.number) row.emplace_back(std::in_place_type<double>, v.*(f.number));
        else row.emplace_back(std::in_place_type<std::int64_t>, v.*(f.integer));
    }
}

std::vector<SummaryField> summary_fields() {
    std::vector<SummaryField> f;
    for (const out::Column& c : summary_columns()) f.push_back({c, "run"});
    for (const out::Column& c : label_columns()) f.push_back({c, "classify"});
    return f;
}

// ---- /summary by column name -------------------------------------------------------------

SummaryTable::SummaryTable(std::string path, std::vector<out::Column> columns, std::vector<out::Row> rows)
    : path_(std::move(path)), columns_(std::move(columns)), rows_(std::move(rows)) {
    id_col_ = column("run_id");
}

SummaryTable SummaryTable::read(const out::H5File& f, bool check_ids) {
    return SummaryTable(f.path(), f.summary_columns(), read_sweep_summary(f, check_ids));
}

std::size_t column_index(const std::vector<out::Column>& cols, const std::string& name) {
    for (std::size_t c = 0; c < cols.size(); ++c)
        if (cols[c].name == name) return c;
    return cols.size();
}

std::optional<std::size_t> SummaryTable::find(const std::string& name) const {
    const std::size_t c = column_index(columns_, name);
    return c < columns_.size() ? std::optional<std::size_t>(c) : std::nullopt;
}

std::size_t SummaryTable::column(const std::string& name) const {
    if (const auto c = find(name)) return *c;
    throw out::H5Error(path_ + ": /summary: no column '" + name + "'" +
                       (is_label_column(name) ? " (the label columns: snakesweep classify " + path_ + ")" : std::string()));
}

std::int64_t SummaryTable::run_id(std::size_t r) const {
    const std::int64_t* id = std::get_if<std::int64_t>(&rows_[r][id_col_]);
    return id ? *id : -1;
}

double SummaryTable::number(std::size_t r, std::size_t c) const {
    const out::AttrValue& v = rows_[r][c];
    if (const double* d = std::get_if<double>(&v)) return *d;
    if (const std::int64_t* n = std::get_if<std::int64_t>(&v)) return static_cast<double>(*n);
    return kNaN;
}

const std::string& SummaryTable::text(std::size_t r, std::size_t c) const {
    static const std::string none;
    const std::string* s = std::get_if<std::string>(&rows_[r][c]);
    return s ? *s : none;
}

std::int64_t integer_attr(const out::Attrs& attrs, const std::string& key, std::int64_t fallback) {
    const auto it = attrs.find(key);
    const std::int64_t* v = it == attrs.end() ? nullptr : std::get_if<std::int64_t>(&it->second);
    return v ? *v : fallback;
}

// ---- the run's arena and cars --------------------------------------------------------------

namespace {

template <class Object>
out::Array object_table(const char* name, const char* what, const std::vector<Object>& objects,
                        const std::vector<FieldInfo<Object>>& fields) {
    out::Array a;
    a.name = name;
    a.rows = objects.size();
    a.cols = fields.size();
    a.description = what;
    for (const Object& o : objects)
        for (const FieldInfo<Object>& f : fields) a.data.push_back(o.*(f.member));
    for (const FieldInfo<Object>& f : fields) {
        a.column_names.push_back(f.name);
        a.units += (a.units.empty() ? "" : ",") + std::string(*f.units ? f.units : "1");
    }
    return a;
}

/// Format 1's "f1,f2,...;f1,..." text of `key` as a table of `fields` columns; throws for text
/// that is not that.
out::Array parse_objects(const out::H5File& f, std::int64_t id, const out::Attrs& attrs, const char* key, out::Array a) {
    const std::string text = out::string_attr(attrs, key);
    a.data.clear();
    a.rows = 0;
    const std::string where = f.path() + ": /" + run_path(id) + " attribute '" + key + "'";
    std::size_t at = 0;
    while (at < text.size()) {
        std::size_t end = text.find(';', at);
        if (end == std::string::npos) end = text.size();
        const std::string item = text.substr(at, end - at);
        at = end + 1;
        if (item.find_first_not_of(" \t") == std::string::npos) continue;
        const std::vector<double> v = parse_numbers(item, where);
        const std::size_t fields = v.size();
        a.data.insert(a.data.end(), v.begin(), v.end());
        if (fields != a.cols)
            throw out::H5Error(where + ": an object of " + std::to_string(fields) + " fields, expected " + std::to_string(a.cols));
        if (++a.rows > 1000000) throw out::H5Error(where + ": more than 1,000,000 objects");
    }
    return a;
}

out::Array car_table(int cars) {
    out::Array a;
    a.name = "cars";
    a.rows = static_cast<std::size_t>(cars);
    a.description = "every car's own values of the car fields, head first";
    for (const ParamInfo* p : car_fields()) {
        a.column_names.push_back(p->name);
        a.units += (a.units.empty() ? "" : ",") + std::string(*p->units ? p->units : "1");
    }
    a.cols = a.column_names.size();
    return a;
}

}  // namespace

const std::vector<std::string>& run_table_names() {
    static const std::vector<std::string> names = {"walls", "boxes", "ramps", "cars"};
    return names;
}

std::vector<out::Array> run_tables(const SimSpec& spec) {
    std::vector<out::Array> t;
    if (!spec.arena.walls.empty())
        t.push_back(object_table("walls", "static walls, one per row", spec.arena.walls, wall_fields()));
    if (!spec.arena.boxes.empty())
        t.push_back(object_table("boxes", "movable boxes as placed at the start, one per row", spec.arena.boxes, box_fields()));
    if (!spec.arena.ramps.empty())
        t.push_back(object_table("ramps", "inclined ground planes, one per row", spec.arena.ramps, ramp_fields()));
    out::Array cars = car_table(spec.cars);
    for (int i = 0; i < spec.cars; ++i)
        for (const ParamInfo* p : car_fields()) cars.data.push_back(spec.car_at(i).*(p->car_field));
    t.push_back(std::move(cars));
    return t;
}

std::vector<out::Array> read_run_tables(const out::H5File& f, std::int64_t id, const out::Attrs& attrs) {
    const std::string g = run_group_name(id);
    std::vector<out::Array> t;
    const SimSpec none;
    const double cars_attr = out::number_attr(attrs, "cars", 0);
    const auto cars = static_cast<std::size_t>(cars_attr >= 1 && cars_attr <= 1e6 ? cars_attr : 0);
    // format 2 writes a cars table for every run; format 1 none (its text attributes instead):
    // no read of the root's attributes for every run a report or a script reads
    if (f.has_run_dataset(g, "cars")) {
        for (const std::string& name : run_table_names()) {
            if (!f.has_run_dataset(g, name)) continue;
            out::Array a = name == "cars" ? car_table(0)
                           : name == "walls" ? object_table("walls", "", none.arena.walls, wall_fields())
                           : name == "boxes" ? object_table("boxes", "", none.arena.boxes, box_fields())
                                             : object_table("ramps", "", none.arena.ramps, ramp_fields());
            out::ArrayExpect e;
            e.rank = 2;
            e.cols = a.cols;
            if (name == "cars" && cars > 0) {
                e.rows = cars;
                e.why_rows = "the run's cars";
            }
            e.max_rows = 1000000;
            const out::Attrs da = f.attrs(run_path(id) + "/" + name);
            a.data = f.read_array(run_path(id) + "/" + name, &a.rows, nullptr, e);
            a.description = out::string_attr(da, "description");
            t.push_back(std::move(a));
        }
        return t;
    }
    // format 1: the same tables from their text attributes
    for (auto [key, a] : {std::pair{"walls", object_table("walls", "static walls, one per row", none.arena.walls, wall_fields())},
                          std::pair{"boxes", object_table("boxes", "movable boxes as placed at the start, one per row",
                                                          none.arena.boxes, box_fields())},
                          std::pair{"ramps", object_table("ramps", "inclined ground planes, one per row", none.arena.ramps,
                                                          ramp_fields())}}) {
        out::Array parsed = parse_objects(f, id, attrs, key, std::move(a));
        if (parsed.rows > 0) t.push_back(std::move(parsed));
    }
    out::Array c = car_table(static_cast<int>(cars));
    c.data.assign(cars * c.cols, kNaN);
    for (std::size_t j = 0; j < c.cols; ++j) {
        const ParamInfo* p = car_fields()[j];
        const std::string key = car_list_key(*p);
        std::vector<double> per_car(cars, out::number_attr(attrs, p->name, kNaN));
        if (attrs.count(key)) {  // "v0,v1,...": car i's value
            out::Array list;
            list.cols = cars;
            per_car = parse_objects(f, id, attrs, key.c_str(), std::move(list)).data;
            if (per_car.size() != cars)
                throw out::H5Error(f.path() + ": /" + run_path(id) + " attribute '" + key + "': expected " +
                                   std::to_string(cars) + " values, one per car");
        }
        for (std::size_t i = 0; i < cars; ++i) c.data[i * c.cols + j] = per_car[i];
    }
    t.push_back(std::move(c));
    return t;
}

// ---- the grid ------------------------------------------------------------------------------

const std::vector<double>* SweepGrid::values(const std::string& name) const {
    for (const auto& [n, v] : axes)
        if (n == name) return &v;
    return nullptr;
}

void write_sweep_grid(out::H5File& f, const SweepGrid& grid) {
    std::vector<out::Array> arrays;
    for (const auto& [name, values] : grid.axes) {
        out::Array a;
        a.name = name;
        a.data = values;
        a.rows = values.size();
        const ParamInfo* p = find_parameter(name);
        a.units = p && *p->units ? p->units : "";
        a.description = "the swept values of " + name + ", in grid order";
        arrays.push_back(std::move(a));
    }
    out::Attrs attrs;
    if (!grid.cell_axes.empty()) {
        out::Array c;
        c.name = "adaptive_cells";
        c.rows = grid.cells.size();
        c.cols = 4;
        c.column_names = {"i0", "i1", "j0", "j1"};
        c.description = "the cells an adaptive sweep kept: index ranges [i0, i1] of the grid of the axis named in "
                        "the attribute axes[0] and [j0, j1] of axes[1], inclusive";
        for (const auto& k : grid.cells)
            for (std::int64_t v : k) c.data.push_back(static_cast<double>(v));
        arrays.push_back(std::move(c));
        attrs["adaptive_cells_axes"] = grid.cell_axes[0] + "," + grid.cell_axes[1];
    }
    f.write_group("grid", arrays, attrs);
}

SweepGrid read_sweep_grid(const out::H5File& f) {
    SweepGrid g;
    const out::Attrs root = f.root_attrs();
    const std::vector<std::string> swept = swept_parameters(root);
    const std::string at = f.path() + ": /grid";
    if (f.has_object("grid")) {
        for (const std::string& name : swept) {
            if (!f.has_object("grid/" + name)) continue;
            out::ArrayExpect e;
            e.rank = 1;
            e.max_rows = 10000000;
            g.axes.emplace_back(name, f.read_array("grid/" + name, nullptr, nullptr, e));
        }
        if (f.has_object("grid/adaptive_cells")) {
            g.cell_axes = split_names(out::string_attr(f.attrs("grid"), "adaptive_cells_axes"));
            if (g.cell_axes.size() != 2) throw out::H5Error(at + " attribute 'adaptive_cells_axes': expected two axis names");
            out::ArrayExpect e;
            e.rank = 2;
            e.cols = 4;
            e.max_rows = 10000000;
            std::size_t rows = 0;
            const std::vector<double> v = f.read_array("grid/adaptive_cells", &rows, nullptr, e);
            for (std::size_t r = 0; r < rows; ++r) {
                std::array<std::int64_t, 4> k{};
                for (std::size_t c = 0; c < 4; ++c) {
                    const double x = v[r * 4 + c];
                    if (!(x >= 0 && x < 1e9 && x == std::floor(x)))
                        throw out::H5Error(at + "/adaptive_cells: row " + std::to_string(r) + " holds " + exact(x) +
                                           ", not an index");
                    k[c] = static_cast<std::int64_t>(x);
                }
                g.cells.push_back(k);
            }
        }
        return g;
    }
    // format 1: an adaptive sweep's grid.<axis> and adaptive_cells root attributes
    for (const std::string& name : swept)
        if (root.count("grid." + name))
            g.axes.emplace_back(name, parse_numbers(out::string_attr(root, "grid." + name),
                                                    f.path() + ": / attribute 'grid." + name + "'"));
    const std::string cells = out::string_attr(root, "adaptive_cells");
    if (!root.count("adaptive_cells")) return g;
    g.cell_axes = split_names(out::string_attr(root, "adaptive_cells_axes"));
    if (g.cell_axes.size() != 2) throw out::H5Error(f.path() + ": / attribute 'adaptive_cells_axes': expected two axis names");
    std::size_t p = 0;
    while (p < cells.size()) {
        std::size_t semi = cells.find(';', p);
        if (semi == std::string::npos) semi = cells.size();
        const std::vector<double> v = parse_numbers(cells.substr(p, semi - p), f.path() + ": / attribute 'adaptive_cells'");
        if (v.size() != 4) throw out::H5Error(f.path() + ": / attribute 'adaptive_cells': a cell of " + std::to_string(v.size()) + " indices");
        std::array<std::int64_t, 4> k{};
        for (std::size_t c = 0; c < 4; ++c) {
            if (!(v[c] >= 0 && v[c] < 1e9 && v[c] == std::floor(v[c])))
                throw out::H5Error(f.path() + ": / attribute 'adaptive_cells': " + exact(v[c]) + " is not an index");
            k[c] = static_cast<std::int64_t>(v[c]);
        }
        g.cells.push_back(k);
        p = semi + 1;
    }
    return g;
}

}  // namespace snake
