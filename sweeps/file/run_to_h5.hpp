// Turns an engine run (SimSpec + RunRecord) into the output library's plain data:
// the datasets of /runs/<id>/, their attributes, and the run's /summary row.
//
// Errors: out::H5WriteError / out::IoError for a failed write, OutputRefused for an output
// that is an input; the conversions themselves throw nothing but std::bad_alloc.
#pragma once

#include "engine/robot_spec.hpp"
#include "engine/run_record.hpp"
#include "output/h5_file.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cstdint>
#include <string>

namespace snake {

/// Columns of /summary: run_id, every parameter of the table (the value the physics used;
/// NaN for a car field whose cars differ), car_<field> for every car field (the cars'
/// values, head first), status, statistics, wall time.
std::vector<out::Column> summary_columns();

/// The run's group: its datasets (those named in `keep`, sweeps/config/record_datasets.hpp;
/// every one where `keep` is null: simulate, continuation) and attributes.
out::RunData to_run_data(std::int64_t id, const SimSpec& spec, const RunRecord& rec,
                         const std::vector<std::string>* keep = nullptr);
out::Row to_summary_row(std::int64_t id, const SimSpec& spec, const RunRecord& rec);

/// Root attributes: program, version, the config text (or command line), creation time.
out::Attrs root_attributes(const std::string& config_text);
/// Writes `path` whole, atomically (out::OutputFile: a fresh temporary, renamed when
/// complete), for a command that makes all its runs at once (simulate, continuation
/// --record-h5): root_attributes with the run count and complete (nothing for --resume to
/// do), every run and its summary row. Throws out::OutputRefused if `path` is one of
/// `inputs` (or no file to write), else on an I/O error (nothing is left at `path`).
void write_whole_file(const std::string& path, const std::string& command_text, const std::vector<out::RunData>& runs,
                      const std::vector<out::Row>& rows, const std::vector<std::string>& inputs = {});

}  // namespace snake
