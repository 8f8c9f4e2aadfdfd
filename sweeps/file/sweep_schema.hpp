// The sweep file's schema: one object that every reader and writer of a sweep file goes
// through (the layout is documented in docs/output.md, "The sweep file"):
//
//   run groups     /runs/<id> with id = 6-digit run id ("000042"): run_group_name()
//   /summary       the run's columns (summary_fields(): name, type, units, description, and
//                  who writes it), then the label columns that `classify` adds (label_fields():
//                  the columns and each row's values from one list); SummaryTable finds a
//                  column by name (an error naming the file and the column when absent)
//   arrays         the run's arena and cars as datasets (format 2): walls, boxes, ramps
//                  (objects x fields), cars (cars x car fields), their field names in
//                  "columns"; a file of format 1 holds them as text attributes, which
//                  run_tables() reads into the same arrays (the one place that parses them)
//   /grid          the swept axes' values, one dataset per parameter, and an adaptive sweep's
//                  kept cells (format 2; format 1: root attributes grid.<axis>, adaptive_cells)
//   attributes     the kind of every attribute this program writes (sweep_schema(), checked as
//                  a file is read); integer_attr / number_attr / string_attr read them typed
//
// Errors: out::H5Error naming the file and the object for a file that is not as the schema
// says (a missing column, a damaged array); the builders throw nothing but std::bad_alloc.
#pragma once

#include "engine/robot_spec.hpp"
#include "output/h5_file.hpp"

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace snake {

/// Group name of run `id` under /runs ("000042") and its path ("runs/000042").
std::string run_group_name(std::int64_t id);
std::string run_path(std::int64_t id);

/// What a snakesweep file's readers expect of it (output/h5_file.hpp, Schema): the kind of
/// every attribute this program writes (root, run groups, datasets), the bounds of the
/// counts, and the type of every summary column (the run's own and the label columns).
const out::Schema& sweep_schema();
/// The shape dataset `name` of a run group must have, from the run's attributes: 1-D `t` of
/// at most floor(duration x record_rate) + 2 samples, every other dataset of the record
/// `samples` rows (t's length; npos: not known yet; the model tests' datasets have rows of
/// their own) and, for the datasets whose width the train fixes (omega, phi,
/// x: 2 x cars; joint_yaw, joint_pitch: cars - 1; pose: 3 x cars; head_pose, tail_pose: 4;
/// com: 3), that many columns. Checked before a dataset is read: a t of 501 samples beside an
/// omega of 50,000,000 compressed rows is refused, not decompressed.
out::ArrayExpect run_array_expect(const out::Attrs& run, const std::string& name,
                                  std::size_t samples = static_cast<std::size_t>(-1));

/// One column of /summary and who writes it: "run" (every sweep, sweeps/file/run_to_h5.hpp)
/// or "classify" (the label columns).
struct SummaryField {
    out::Column column;
    const char* writer;
};
/// Every column a sweep file's /summary may have, in its order: the run's, then the labels'.
std::vector<SummaryField> summary_fields();

/// What `classify` writes for one run: one member per label column (label_fields()). Every
/// number is NaN and every text "" where it was not computed.
struct LabelValues {
    std::string label;
    double lyapunov, k01, dominant_freq, spectral_entropy, lr_sync, swing_freq, swing_phase;
    double model_lyapunov;
    std::string model_cross, chaos_evidence = "data", mv_label;
    double mv_lyapunov;
    std::int64_t mv_coordinates = 0;
    LabelValues();
};

/// A label column and the member of LabelValues it holds (exactly one of the three is set).
struct LabelField {
    const char* name;
    out::Column::Type type;
    const char* units;
    const char* description;
    std::string LabelValues::*text = nullptr;
    double LabelValues::*number = nullptr;
    std::int64_t LabelValues::*integer = nullptr;
};
/// The label columns, in their order in /summary.
const std::vector<LabelField>& label_fields();
/// The same as columns of /summary.
const std::vector<out::Column>& label_columns();
/// True if `name` is one of the label columns.
bool is_label_column(const std::string& name);
/// Appends the values of `v` to a summary row, one per label column.
void append_label_values(out::Row& row, const LabelValues& v);

/// The index of the column `name` in `cols`, or cols.size() where it has none.
std::size_t column_index(const std::vector<out::Column>& cols, const std::string& name);

/// /summary read whole, its columns found by name.
class SummaryTable {
public:
    SummaryTable(std::string path, std::vector<out::Column> columns, std::vector<out::Row> rows);
    /// read_sweep_summary (sweep_file.hpp): the row count and run ids checked.
    static SummaryTable read(const out::H5File& f, bool check_ids = true);

    const std::string& path() const { return path_; }
    const std::vector<out::Column>& columns() const { return columns_; }
    const std::vector<out::Row>& rows() const { return rows_; }
    std::vector<out::Row>& rows() { return rows_; }
    std::size_t size() const { return rows_.size(); }
    /// The column `name`, if the table has it.
    std::optional<std::size_t> find(const std::string& name) const;
    bool has(const std::string& name) const { return find(name).has_value(); }
    /// The column `name`; throws out::H5Error "FILE: /summary: no column 'NAME'" (and, for a
    /// label column, that `snakesweep classify FILE` adds it).
    std::size_t column(const std::string& name) const;
    /// Row r's run id (the run_id column).
    std::int64_t run_id(std::size_t r) const;
    /// Row r's value in column c as a number (an integer converted; NaN for a text cell).
    double number(std::size_t r, std::size_t c) const;
    /// Row r's text in column c ("" for a number cell).
    const std::string& text(std::size_t r, std::size_t c) const;

private:
    std::string path_;
    std::vector<out::Column> columns_;
    std::vector<out::Row> rows_;
    std::size_t id_col_ = 0;
};

/// The integer attribute `key`, or `fallback` if it is missing or not an integer.
std::int64_t integer_attr(const out::Attrs& attrs, const std::string& key, std::int64_t fallback = 0);

/// The run's arena and car tables as the file stores them (format 2): walls, boxes, ramps (one
/// row per object, a column per field; none where the arena has none) and cars (one row per car,
/// head first, a column per car field).
std::vector<out::Array> run_tables(const SimSpec& spec);
/// Names of those datasets: walls, boxes, ramps, cars.
const std::vector<std::string>& run_table_names();
/// Reads the tables of run `id` of `f` (format 2, a run with a cars dataset: its datasets,
/// shapes checked; format 1: its text attributes `attrs`, parsed). Throws out::H5Error naming the run for a damaged one.
std::vector<out::Array> read_run_tables(const out::H5File& f, std::int64_t id, const out::Attrs& attrs);

/// The swept axes of a sweep file and an adaptive sweep's kept cells (/grid; format 1: the root
/// attributes grid.<axis> and adaptive_cells, parsed here).
struct SweepGrid {
    /// Every swept parameter's values in grid order (format 1: the adaptive axes only).
    std::vector<std::pair<std::string, std::vector<double>>> axes;
    /// An adaptive sweep's kept cells: index ranges [i0, i1] x [j0, j1] (inclusive) into the
    /// grids of cell_axes[0] and cell_axes[1]; empty for a sweep that is not adaptive.
    std::vector<std::array<std::int64_t, 4>> cells;
    std::vector<std::string> cell_axes;
    const std::vector<double>* values(const std::string& name) const;
};
/// Writes /grid: `axes` (every swept parameter and its values) and, if `cell_axes` is not
/// empty, the kept cells.
void write_sweep_grid(out::H5File& f, const SweepGrid& grid);
/// Reads a file's grid (empty for a `simulate` file). Throws out::H5Error for a damaged one.
SweepGrid read_sweep_grid(const out::H5File& f);

}  // namespace snake
