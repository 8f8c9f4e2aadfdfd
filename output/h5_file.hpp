// The HDF5 file of snakesweep (C API underneath). Layout (format versions: kFormatVersion below):
//
//   /                     attrs: format_version, program, program_version, config, created
//   /summary              1-D extendable compound table, one row per run (h5py: structured
//                         array; pandas.DataFrame(f["summary"][:])); attrs "units.<column>"
//   /runs/<id>/<array>    chunked + deflate-compressed datasets, attrs "units", "description",
//                         "columns"; group attrs: every parameter of the run
//
// Every flush is one atomic, durable commit (output/h5_atomic_driver.hpp): a file killed at
// any instant opens exactly as of its last flush. A run is written whole (its group, then its
// summary row, then a flush); the summary is the list of finished runs.
//
// Errors: H5Error (below) for a file that is not what the caller's schema expects (damaged,
// foreign, crafted: the object, what was expected and what was found), H5WriteError for a
// failed write (a full disk); never a signal (the probe, h5_probe.hpp, reads a file's
// metadata in a child first).
#pragma once

#include "output/run_data.hpp"

#include <functional>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake::out {

class H5Error : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A write that failed while running (a full disk): exit status 1, not 2.
class H5WriteError : public H5Error {
public:
    using H5Error::H5Error;
};

/// The format this program writes; it reads every format from 1 on (docs/output.md, "Formats"):
///   1  arrays of the run's arena and cars as text attributes ("x,y,...;..."), the grid of an
///      adaptive sweep as root attributes grid.<axis> and adaptive_cells
///   2  those as datasets: /runs/<id>/walls, boxes, ramps, cars; /grid/<axis> for every swept
///      axis and /grid/adaptive_cells
constexpr std::int64_t kFormatVersion = 2;

/// What a reader expects of a file beyond the format's own rules, checked as each object is
/// read (the format's own: every attribute a scalar number or string; /summary a 1-D
/// compound of float, integer and fixed-string columns, the first an integer run_id, with
/// string "units.<column>" attributes; /runs a group of groups named by run id; every
/// dataset a 1-D or 2-D numeric array whose size fits in memory and is backed by the file).
struct Schema {
    enum class Kind { number, integer, string };
    /// Attributes of a fixed kind, on any object, by name; a name ending in '.' stands for every
    /// name whose part up to its first '.' it is ("units." matches "units.k"). A number is a
    /// float or an integer.
    std::map<std::string, Kind> attrs;
    /// Inclusive bounds of integer attributes by name (e.g. run_count).
    std::map<std::string, std::pair<std::int64_t, std::int64_t>> bounds;
    /// /summary columns of a fixed type, by name.
    std::map<std::string, Column::Type> columns;
};

/// What read_array expects of a dataset's shape (0 / npos: anything).
struct ArrayExpect {
    int rank = 0;                         ///< 1 or 2; 0: either
    std::size_t rows = static_cast<std::size_t>(-1);  ///< this many rows
    std::size_t min_cols = 0;             ///< at least this many columns
    std::size_t max_rows = static_cast<std::size_t>(-1);  ///< at most this many rows
    std::size_t cols = static_cast<std::size_t>(-1);      ///< exactly this many columns (a 2-D dataset)
    std::string why_rows;                 ///< what fixes the rows, for the message ("t's length")
};

class H5File {
public:
    /// Creates a new file (truncating any file at `path`) with root attributes and an empty
    /// /summary table of the given columns.
    static H5File create(const std::string& path, const Attrs& root, const std::vector<Column>& summary);
    /// Opens an existing snakesweep file: checks its signature, its format_version, /summary
    /// and /runs against the format (Schema) and the caller's `schema` before it is used.
    /// Throws H5Error for a damaged or foreign file.
    static H5File open(const std::string& path, bool writable, const Schema& schema = {});

    H5File(H5File&& other) noexcept;
    H5File& operator=(H5File&& other) noexcept;
    H5File(const H5File&) = delete;
    H5File& operator=(const H5File&) = delete;
    ~H5File();

    /// Writes /runs/<run.id> with its arrays and attributes, and the attribute data_hash
    /// (stored_data_hash(run)).
    void write_run(const RunData& run);
    /// Checks /runs/<id> against its data_hash attribute by reading every dataset back.
    /// Returns "" if it matches (or the group predates data_hash), else what is wrong.
    /// `expect(name)` gives each dataset's expected shape, checked before it is read (a crafted
    /// dataset of 50,000,000 compressed rows is refused, not decompressed).
    /// `attrs`, if given, holds the group's data_hash (read once by the caller).
    std::string verify_run(const std::string& id,
                           const std::function<ArrayExpect(const std::string& dataset)>& expect = {},
                           const Attrs* attrs = nullptr) const;
    bool has_run(const std::string& id) const;
    /// True if the object at `path` exists (each link on the way a hard one, else H5Error).
    bool has_object(const std::string& path) const;
    /// The names of /runs/<id>'s datasets, in name order (each a hard link; throws H5Error
    /// for a missing run).
    std::vector<std::string> run_datasets(const std::string& id) const;
    /// True if /runs/<id>/<name> exists.
    bool has_run_dataset(const std::string& id, const std::string& name) const;
    void append_summary(const std::vector<Row>& rows);
    /// Replaces the whole summary table (e.g. with its rows sorted).
    void replace_summary(const std::vector<Row>& rows);
    /// Replaces /summary by a table of other columns (e.g. with label columns added).
    void rewrite_summary(const std::vector<Column>& columns, const std::vector<Row>& rows);
    /// Removes /runs/<id> (a run written without its summary row by a killed writer).
    void delete_run(const std::string& id);
    std::vector<std::string> run_ids() const;
    void set_attr(const std::string& object_path, const std::string& name, const AttrValue& value);
    /// Writes the group /<name> of the root (not runs or summary; replacing one there) with the
    /// datasets `arrays` and the attributes `attrs`: a sweep's /grid.
    void write_group(const std::string& name, const std::vector<Array>& arrays, const Attrs& attrs = {});
    /// Copies the group /<name> of the root with everything below it from another file (replacing one here).
    void copy_group_from(const H5File& source, const std::string& name);
    /// Copies /runs/<id> with everything below it from another file.
    void copy_run_from(const H5File& source, const std::string& id);
    /// Commits every change since the last flush, atomically and durably (the file then
    /// opens as of this flush whatever happens next). wait_for_readers = false: while
    /// another process reads the file, the commit is deferred to the next flush instead of
    /// waiting (flush_deferred() says so). Throws H5Error on a write error (e.g. a full disk);
    /// the file on disk then stays as of the previous flush.
    void flush(bool wait_for_readers = true);
    bool flush_deferred() const;
    void close();

    Attrs root_attrs() const;
    Attrs attrs(const std::string& object_path) const;
    /// Only the attributes named in `only` that the object has (each checked as attrs() checks
    /// it): a run's 80 attributes are not read to find its data hash.
    Attrs attrs(const std::string& object_path, const std::vector<std::string>& only) const;
    std::vector<Column> summary_columns() const;
    std::vector<Row> read_summary() const;
    /// The rows /summary declares (its extent), without reading them.
    std::size_t summary_rows() const;
    /// Reads a dataset as doubles; rows/cols receive its shape (cols = 1 for 1-D). The shape
    /// is checked against `expect` (and the format) before anything is read.
    std::vector<double> read_array(const std::string& dataset_path, std::size_t* rows = nullptr,
                                   std::size_t* cols = nullptr, const ArrayExpect& expect = {}) const;
    const std::string& path() const { return path_; }

private:
    H5File(long long id, std::string path, Schema schema = {});
    /// attrs(): every attribute (only == nullptr) or those of `only` the object has.
    Attrs read_attrs(const std::string& object_path, const std::vector<std::string>* only) const;
    /// "FILE: /object" for messages.
    std::string where(const std::string& object_path) const;
    void check_attr(const std::string& where, const std::string& name, const AttrValue& v) const;
    long long id_ = -1;  // hid_t
    std::string path_;
    std::shared_ptr<const Schema> schema_;
    bool writable_ = false;  ///< created or opened for writing: closed, its metadata is ours
};

}  // namespace snake::out
