// Plain data handed to the HDF5 writer. The output library knows nothing of Bullet or
// of the robot: a run is named arrays with units, and attributes; the summary is a table.
//
// Errors: plain data; throws nothing but std::bad_alloc.
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <variant>
#include <vector>

namespace snake::out {

using AttrValue = std::variant<double, std::int64_t, std::string>;
using Attrs = std::map<std::string, AttrValue>;

/// A row-major array of rows x cols numbers (cols = 1 for a series).
struct Array {
    std::string name;
    std::vector<double> data;
    std::size_t rows = 0, cols = 1;
    bool float32 = false;      ///< stored as 32-bit floats (large per-wheel series)
    std::string units;         ///< written as attribute "units"
    std::string description;   ///< written as attribute "description"
    std::vector<std::string> column_names;  ///< optional, attribute "columns"
    /// The dataset's chunks as stored (shuffled, deflated: output/chunk_pack.hpp), made by the
    /// run's thread so that the writer only places them; empty: the writer compresses `data`.
    std::vector<std::vector<unsigned char>> packed = {};
    /// 1 for a series (one column, no column names: a 1-D dataset), else 2.
    int rank() const { return cols == 1 && column_names.empty() ? 1 : 2; }
};

struct RunData {
    std::string id;            ///< group name under /runs
    std::vector<Array> arrays;
    Attrs attrs;
};

/// Column of the /summary table.
struct Column {
    enum class Type { f64, i64, str };
    std::string name;
    Type type = Type::f64;
    std::string units;         ///< the attribute "units.<name>"; "" for none (a number column is then written "1": dimensionless)
    std::string description;   ///< what the column holds: the attribute "description.<name>"
};

/// A summary row: one value per column, in column order.
using Row = std::vector<AttrValue>;

/// Length of fixed-size string cells in the summary table.
constexpr std::size_t kSummaryStringLength = 32;

/// FNV-1a of a run's arrays as stored and read back (float32 arrays rounded to float): name,
/// rows, columns and values of each array in name order. As 16 hex digits.
std::string stored_data_hash(const std::vector<Array>& arrays);

/// Checks an Array's shape; returns an empty string or what is wrong.
std::string check_array(const Array& a);

/// A dataset's column names: its attribute "columns" (the names joined by ',', as the writer
/// stores them: h5_file.hpp), or none.
std::vector<std::string> column_names(const Attrs& dataset_attrs);
/// The string attribute `key`, or "" if it is missing or not a string.
std::string string_attr(const Attrs& attrs, const std::string& key);
/// An attribute or summary cell as JSON: a number (the shortest text that reads back the same;
/// null for NaN and infinities, which JSON lacks), an integer, or a quoted string.
std::string attr_json(const AttrValue& v);
/// An attribute or summary cell as a CSV cell: a number as exact() writes it (nan, inf as
/// such), an integer, or a string (quoted, its quotes doubled, when it holds , " or a newline).
std::string attr_csv(const AttrValue& v);
/// A summary table as CSV (a header of the column names, one line per row) and as JSON (an
/// array with one object per row).
std::string summary_csv(const std::vector<Column>& columns, const std::vector<Row>& rows);
std::string summary_json(const std::vector<Column>& columns, const std::vector<Row>& rows);
/// The number attribute `key` (a float or an integer), or `fallback` if it is missing or a string.
double number_attr(const Attrs& attrs, const std::string& key, double fallback);

/// True if something exists at `path`.
bool file_exists(const std::string& path);

}  // namespace snake::out
