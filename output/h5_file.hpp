// The HDF5 file of snakesweep (C API underneath). Layout, format version 1:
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
#pragma once

#include "output/run_data.hpp"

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

constexpr std::int64_t kFormatVersion = 1;

class H5File {
public:
    /// Creates a new file (truncating any file at `path`) with root attributes and an empty
    /// /summary table of the given columns.
    static H5File create(const std::string& path, const Attrs& root, const std::vector<Column>& summary);
    /// Opens an existing snakesweep file.
    static H5File open(const std::string& path, bool writable);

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
    std::string verify_run(const std::string& id) const;
    bool has_run(const std::string& id) const;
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
    std::vector<Column> summary_columns() const;
    std::vector<Row> read_summary() const;
    /// Reads a dataset as doubles; rows/cols receive its shape (cols = 1 for 1-D).
    std::vector<double> read_array(const std::string& dataset_path, std::size_t* rows = nullptr,
                                   std::size_t* cols = nullptr) const;
    const std::string& path() const { return path_; }

private:
    H5File(long long id, std::string path);
    long long id_ = -1;  // hid_t
    std::string path_;
};

/// Writes to "<path>.partial" and renames it to <path> on commit(); removes the partial
/// file if destroyed uncommitted. Output is thus never half-written under its own name.
class AtomicPath {
public:
    explicit AtomicPath(std::string final_path);
    ~AtomicPath();
    const std::string& temp() const { return temp_; }
    void commit();

private:
    std::string final_, temp_;
    bool committed_ = false;
};

}  // namespace snake::out
