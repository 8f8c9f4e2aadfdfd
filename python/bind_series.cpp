// _series(x, dt, names): the classifier on numpy arrays, exactly as `snakesweep series FILE
// --json` on the same numbers (one column: classify_series; several: the mixed embedding of
// classify_multivariate); the JSON text, which the package reads into a dict.
#include "python/bindings.hpp"

#include "classify/labels/evidence_report.hpp"
#include "classify/labels/multivariate.hpp"

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

namespace snake::py {

void bind_series(pyb::module_& m) {
    m.def(
        "_series",
        [](pyb::array_t<double, pyb::array::c_style | pyb::array::forcecast> x, double dt,
           const std::vector<std::string>& names, double fixedpoint_tail, double line_share, double surrogate_margin,
           bool curve) {
            cls::Thresholds th;  // the CLI's --fixedpoint-tail, --line-share, --surrogate-margin (checked by the package)
            th.fixedpoint_tail = fixedpoint_tail;
            th.line_share = line_share;
            th.surrogate_margin = surrogate_margin;
            if (x.ndim() != 1 && x.ndim() != 2)
                throw pyb::value_error("series: expected a 1-D array (one series) or a 2-D array (samples x columns), "
                                       "got " + std::to_string(x.ndim()) + "-D");
            if (!(dt > 0)) throw pyb::value_error("series: dt must be > 0, got " + std::to_string(dt));
            const std::size_t rows = static_cast<std::size_t>(x.shape(0));
            const std::size_t cols = x.ndim() == 1 ? 1 : static_cast<std::size_t>(x.shape(1));
            if (names.size() != cols)
                throw pyb::value_error("series: " + std::to_string(cols) + " columns but " + std::to_string(names.size()) +
                                       " names");
            std::vector<std::vector<double>> columns(cols, std::vector<double>(rows));
            const double* p = x.data();
            for (std::size_t r = 0; r < rows; ++r)
                for (std::size_t c = 0; c < cols; ++c) columns[c][r] = p[r * cols + c];
            pyb::gil_scoped_release free;
            if (x.ndim() == 2 && cols > 1) return std::make_pair(cls::to_json(cls::classify_multivariate(columns, dt, th), names), std::string());
            const cls::Evidence ev = cls::classify_series(columns[0], dt, th);
            // --curve: the divergence curves and the fit region (one column, as the CLI writes them)
            return std::make_pair(cls::to_json(ev, names[0]), curve ? cls::divergence_curves_csv(ev, names[0]) : std::string());
        },
        pyb::arg("x"), pyb::arg("dt"), pyb::arg("names"), pyb::arg("fixedpoint_tail") = cls::Thresholds{}.fixedpoint_tail,
        pyb::arg("line_share") = cls::Thresholds{}.line_share, pyb::arg("surrogate_margin") = cls::Thresholds{}.surrogate_margin, pyb::arg("curve") = false, "the classifier's evidence as `series --json` prints it");
}

}  // namespace snake::py
