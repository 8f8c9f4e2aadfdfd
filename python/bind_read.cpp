// Reading a sweep file from Python (snakesweep.open, docs/python.md "Read a sweep file"), through
// the same reader as every command: the file probed and checked against the schema
// (sweeps/file/sweep_schema.hpp), every dataset's shape checked against its run before it is
// read, the arrays of either format (1: text attributes, 2: datasets) as the same arrays.
//
//   _open(path)            root attributes, format, /summary column by column (numpy), its
//                          columns' types, units, descriptions and writers, /grid
//   _info(path)            `info --json` (read when asked for: it reads /summary again)
//   _read_run(path, id)    one run's record (as _simulate's) with its tables (walls, boxes, ramps, cars)
//   _classify(t, omega, joint_yaw, attrs, ...)  what `classify` writes for one run
//   _labels()              the label table (classify/labels/label.hpp)
#include "python/bindings.hpp"

#include "classify/labels/label.hpp"
#include "sweeps/file/info_report.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace snake::py {

namespace {

/// A reader's failure as Python's: OSError (the message names the file and the object) for a
/// file that cannot be read as a sweep file.
template <class F>
auto reading(F&& f) {
    try {
        return f();
    } catch (const out::H5Error& e) {
        PyErr_SetString(PyExc_OSError, e.what());
    } catch (const SweepError& e) {
        PyErr_SetString(PyExc_OSError, e.what());
    }
    throw pyb::error_already_set();
}

pyb::dict attrs_dict(const out::Attrs& attrs) {
    pyb::dict d;
    for (const auto& [key, value] : attrs) d[key.c_str()] = attr_value(value);
    return d;
}

const char* type_name(out::Column::Type t) {
    return t == out::Column::Type::f64 ? "f64" : t == out::Column::Type::i64 ? "i64" : "str";
}

pyb::dict open_file(const std::string& path) {
    pyb::dict d;
    const out::H5File f = open_sweep_file(path, false);
    const SummaryTable table = SummaryTable::read(f);
    d["root"] = attrs_dict(f.root_attrs());
    d["swept"] = swept_parameters(f.root_attrs());
    // who writes each column: the program's own columns by name, any other "file"
    std::map<std::string, std::string> writer;
    for (const SummaryField& s : summary_fields()) writer[s.column.name] = s.writer;
    pyb::list columns;
    pyb::dict data;
    for (std::size_t c = 0; c < table.columns().size(); ++c) {
        const out::Column& col = table.columns()[c];
        pyb::dict meta;
        meta["name"] = col.name;
        meta["type"] = type_name(col.type);
        meta["units"] = col.units;
        meta["description"] = col.description;
        meta["writer"] = writer.count(col.name) ? writer[col.name] : std::string("file");
        columns.append(meta);
        const std::size_t n = table.size();
        if (col.type == out::Column::Type::str) {
            pyb::list v;
            for (std::size_t r = 0; r < n; ++r) v.append(table.text(r, c));
            data[col.name.c_str()] = v;
        } else if (col.type == out::Column::Type::i64) {
            pyb::array_t<std::int64_t> v(static_cast<pyb::ssize_t>(n));
            for (std::size_t r = 0; r < n; ++r) v.mutable_data()[r] = static_cast<std::int64_t>(table.number(r, c));
            data[col.name.c_str()] = v;
        } else {
            pyb::array_t<double> v(static_cast<pyb::ssize_t>(n));
            for (std::size_t r = 0; r < n; ++r) v.mutable_data()[r] = table.number(r, c);
            data[col.name.c_str()] = v;
        }
    }
    d["columns"] = columns;
    d["data"] = data;
    const SweepGrid grid = read_sweep_grid(f);
    pyb::list axes;
    for (const auto& [name, values] : grid.axes) axes.append(pyb::make_tuple(name, pyb::array_t<double>(values.size(), values.data())));
    pyb::dict g;
    g["axes"] = axes;
    pyb::array_t<std::int64_t> cells({static_cast<pyb::ssize_t>(grid.cells.size()), pyb::ssize_t{4}});
    for (std::size_t r = 0; r < grid.cells.size(); ++r)
        for (std::size_t c = 0; c < 4; ++c) cells.mutable_data()[r * 4 + c] = grid.cells[r][c];
    g["cells"] = cells;
    g["cell_axes"] = grid.cell_axes;
    d["grid"] = g;
    return d;
}

pyb::dict read_run(const std::string& path, std::int64_t id) {
    const out::H5File f = open_sweep_file(path, false);
    const std::string g = run_group_name(id);
    if (id < 0 || !f.has_run(g)) throw pyb::key_error("no run " + std::to_string(id) + " in " + path);
    const out::Attrs attrs = f.attrs(run_path(id));
    out::RunData run;
    run.id = g;
    run.attrs = attrs;
    // t first (its length fixes every other dataset's rows), each dataset read once
    const std::vector<std::string> names = f.run_datasets(g);
    std::vector<std::string> order;
    if (std::find(names.begin(), names.end(), "t") != names.end()) order.push_back("t");
    for (const std::string& name : names)
        if (name != "t") order.push_back(name);
    std::size_t samples = static_cast<std::size_t>(-1);
    const std::vector<std::string>& tables = run_table_names();
    for (const std::string& name : order) {
        if (std::find(tables.begin(), tables.end(), name) != tables.end()) continue;  // below, of either format
        out::Array a;
        a.name = name;
        const std::string p = run_path(id) + "/" + name;
        a.data = f.read_array(p, &a.rows, &a.cols, run_array_expect(attrs, name, name == "t" ? static_cast<std::size_t>(-1) : samples));
        if (name == "t") samples = a.rows;
        const out::Attrs da = f.attrs(p);
        a.units = out::string_attr(da, "units");
        a.description = out::string_attr(da, "description");
        a.column_names = out::column_names(da);
        if (a.column_names.empty() && a.cols > 1) a.column_names.assign(a.cols, "");
        run.arrays.push_back(std::move(a));
    }
    for (out::Array& a : read_run_tables(f, id, attrs)) run.arrays.push_back(std::move(a));
    return record_dict(run);
}

/// A numpy array (rows x cols, C order) as a row-major vector; cols from its shape (1-D: 1).
std::vector<double> flat(const pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast>& a, std::size_t& rows,
                         std::size_t& cols, const char* what) {
    if (a.ndim() != 1 && a.ndim() != 2)
        throw pyb::value_error(std::string("classify: ") + what + " must be 1-D or 2-D, got " + std::to_string(a.ndim()) + "-D");
    rows = static_cast<std::size_t>(a.shape(0));
    cols = a.ndim() == 1 ? 1 : static_cast<std::size_t>(a.shape(1));
    return std::vector<double>(a.data(), a.data() + rows * cols);
}

}  // namespace

void bind_read(pyb::module_& m) {
    m.def("_open", [](const std::string& path) { return reading([&] { return open_file(path); }); }, pyb::arg("path"),
          "a sweep file's root attributes, summary columns, grid and info");
    m.def("_info", [](const std::string& path) { return reading([&] { return to_json(read_sweep_info(path), path, true); }); },
          pyb::arg("path"), "what `snakesweep info --json` says of the file");
    m.def("_read_run", [](const std::string& path, std::int64_t id) { return reading([&] { return read_run(path, id); }); },
          pyb::arg("path"), pyb::arg("run_id"), "one run's record: arrays, units, descriptions, columns, attributes");
    m.def(
        "_classify",
        [](pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> t,
           pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> omega,
           pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> yaw, const pyb::dict& attrs_in,
           const cls::RobotThresholds& th, bool multivariate) {
            std::size_t T = 0, one = 0, rows = 0, W = 0, yrows = 0, J = 0;
            const std::vector<double> tv = flat(t, T, one, "t");
            const std::vector<double> ov = flat(omega, rows, W, "omega");
            std::vector<double> yv = flat(yaw, yrows, J, "joint_yaw");
            if (one != 1) throw pyb::value_error("classify: t must be 1-D");
            if (rows != T) throw pyb::value_error("classify: omega has " + std::to_string(rows) + " rows, t " + std::to_string(T));
            if (yv.empty()) J = 0;  // a single car: no joints
            else if (yrows != T) throw pyb::value_error("classify: joint_yaw has " + std::to_string(yrows) + " rows, t " + std::to_string(T));
            out::Attrs attrs;
            for (const auto& [k, v] : attrs_in) {
                const std::string key = pyb::str(k);
                if (pyb::isinstance<pyb::bool_>(v)) attrs[key] = static_cast<std::int64_t>(v.cast<bool>());
                else if (pyb::isinstance<pyb::int_>(v)) attrs[key] = v.cast<std::int64_t>();
                else if (pyb::isinstance<pyb::float_>(v)) attrs[key] = v.cast<double>();
                else if (pyb::isinstance<pyb::str>(v)) attrs[key] = v.cast<std::string>();
            }
            std::string unusable;
            LabelValues lv;
            {
                pyb::gil_scoped_release free;
                lv = label_run(tv, ov, W, yv, J, attrs, th, multivariate, &unusable);
            }
            pyb::dict d;
            for (const LabelField& f : label_fields()) {
                if (f.text) d[f.name] = lv.*(f.text);
                else if (f.number) d[f.name] = lv.*(f.number);
                else d[f.name] = lv.*(f.integer);
            }
            if (!unusable.empty()) d["unusable"] = unusable;
            return d;
        },
        pyb::arg("t"), pyb::arg("omega"), pyb::arg("joint_yaw"), pyb::arg("attrs"), pyb::arg("thresholds"),
        pyb::arg("multivariate"), "what `classify` writes for one run");
    pyb::class_<cls::RobotThresholds>(m, "_RobotThresholds")
        .def(pyb::init<>())
        .def_readwrite("still_omega", &cls::RobotThresholds::still_omega)
        .def_readwrite("oscillating_ratio", &cls::RobotThresholds::oscillating_ratio)
        .def_readwrite("sync_ratio", &cls::RobotThresholds::sync_ratio)
        .def_readwrite("swing_share", &cls::RobotThresholds::swing_share);
    m.def("_labels", [] { return cls::robot_label_table_json(); }, "the label table as JSON");
    m.def(
        "_label_columns",
        [] {
            std::vector<std::string> names;
            for (const LabelField& f : label_fields()) names.push_back(f.name);
            return names;
        },
        "the label columns `classify` writes, in their order");
}

}  // namespace snake::py
