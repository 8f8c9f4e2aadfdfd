// _simulate(text): one run as `snakesweep simulate` makes it (the record of
// sweeps/file/run_to_h5.hpp: the same arrays, attributes and record hash as the file's run).
#include "python/bindings.hpp"

#include "engine/simulation.hpp"
#include "sweeps/run/early_stop.hpp"
#include "sweeps/file/run_to_h5.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace snake::py {

namespace {

/// An array of the record as numpy: float32 where the file stores float32, the file's shape.
pyb::array to_numpy(const out::Array& a) {
    std::vector<pyb::ssize_t> shape = {static_cast<pyb::ssize_t>(a.rows)};
    if (a.rank() == 2) shape.push_back(static_cast<pyb::ssize_t>(a.cols));
    if (a.float32) {
        pyb::array_t<float> out(shape);
        float* p = out.mutable_data();
        for (std::size_t i = 0; i < a.data.size(); ++i) p[i] = static_cast<float>(a.data[i]);
        return std::move(out);
    }
    pyb::array_t<double> out(shape);
    std::copy(a.data.begin(), a.data.end(), out.mutable_data());
    return std::move(out);
}

}  // namespace

pyb::object attr_value(const out::AttrValue& v) {
    if (const double* d = std::get_if<double>(&v)) return pyb::float_(*d);
    if (const std::int64_t* n = std::get_if<std::int64_t>(&v)) return pyb::int_(*n);
    return pyb::str(std::get<std::string>(v));
}

pyb::dict record_dict(const out::RunData& run) {
    pyb::dict arrays, units, descriptions, columns, attrs;
    for (const out::Array& a : run.arrays) {
        arrays[a.name.c_str()] = to_numpy(a);
        units[a.name.c_str()] = a.units;
        descriptions[a.name.c_str()] = a.description;
        columns[a.name.c_str()] = a.column_names;
    }
    for (const auto& [key, value] : run.attrs) attrs[key.c_str()] = attr_value(value);
    pyb::dict d;
    d["arrays"] = arrays;
    d["units"] = units;
    d["descriptions"] = descriptions;
    d["columns"] = columns;
    d["attrs"] = attrs;
    return d;
}

void bind_simulate(pyb::module_& m) {
    m.def(
        "_simulate",
        [](const std::string& text) {
            const SimSpec spec = spec_of(text);
            RunRecord rec;
            {
                pyb::gil_scoped_release free;
                Interrupts guard;
                Simulation sim(spec);
                RunControl control = early_stop_control(spec);  // early_stop = True: as a sweep's run
                control.interrupt = [] { return Interrupts::requested(); };
                rec = sim.run(control);
            }
            pyb::dict d = record_dict(to_run_data(0, spec, rec));
            pyb::dict summary;  // the run's row of /summary: parameters, status, statistics
            const std::vector<out::Column> cols = summary_columns();
            const out::Row row = to_summary_row(0, spec, rec);
            for (std::size_t c = 0; c < cols.size(); ++c) summary[cols[c].name.c_str()] = attr_value(row[c]);
            d["summary"] = summary;
            return d;
        },
        pyb::arg("text"), "one run of the spec a config text gives: its record (arrays, units, attributes)");
    m.def("_default_transient", &default_transient, pyb::arg("duration"),
          "the transient `simulate` leaves out of the statistics when none is given: 2/3 of the duration");
}

}  // namespace snake::py
