// The evidence of classify_series and classify_multivariate as `snakesweep series` prints it:
// text (aligned lines for a reader) and JSON (one object; a non-finite number is null; the
// exponent only for a chaotic label, else null with lyapunov_note and the computed values
// under diagnostic_* names), and the divergence curves as CSV (`--curve`).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include "classify/labels/classify.hpp"
#include "classify/labels/multivariate.hpp"

#include <string>
#include <vector>

namespace snake::cls {

/// `name`: the series' name (a CSV column, an HDF5 dataset), printed as given (JSON-escaped,
/// or terminal-safe in text).
std::string to_json(const Evidence& evidence, const std::string& name);
std::string to_text(const Evidence& evidence, const std::string& name);

/// `names`: the columns, in the order of the evidence's columns.
std::string to_json(const MultivariateEvidence& evidence, const std::vector<std::string>& names);
std::string to_text(const MultivariateEvidence& evidence, const std::vector<std::string>& names);

/// step,time,rosenstein,in_fit,kantz: the mean log distance of neighbours against time
/// (Rosenstein's and Kantz's), with the fit region marked; a '#' line names the series.
std::string divergence_curves_csv(const Evidence& evidence, const std::string& name);

}  // namespace snake::cls
