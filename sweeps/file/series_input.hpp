// Reading a time series for `snakesweep series` (and anyone's own data): a column of a CSV
// file, or a dataset of a snakesweep HDF5 file ("f.h5:/runs/000000/omega"). Every input is
// untrusted: a line is at most 1 MiB, a bad cell is quoted in at most 80 characters, values
// must be finite and a time column increasing; an HDF5 dataset is read through the checked
// reading layer (output/h5_file.hpp).
//
// Errors: SeriesInputError (below) for an input that is not a series (with the file, line or
// column), out::H5Error for an HDF5 file or dataset that is not what is expected.
#pragma once

#include <istream>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake {

/// The input cannot be read as a series (bad input: exit status 2).
class SeriesInputError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// A CSV line of at most this many bytes (a row of thousands of columns fits).
constexpr std::size_t kMaxCsvLine = 1u << 20;

/// Reads column `want` (by name; "" for the first that is not time) of the CSV text `in`
/// into x, and its time column (t, s, "time", ...) into t (empty if none); `name` gets the
/// column's name. `path` names the input in messages. Throws SeriesInputError.
void read_series_csv(std::istream& in, const std::string& path, const std::string& want, std::vector<double>& x,
                     std::vector<double>& t, std::string& name);
/// The same from the file `path`.
void read_series_csv(const std::string& path, const std::string& want, std::vector<double>& x, std::vector<double>& t,
                     std::string& name);
/// Reads "FILE.h5:/dataset" (column `column`, an index, of a 2-D one) and the sibling "t"
/// if it has as many rows. Throws SeriesInputError or out::H5Error.
void read_series_h5(const std::string& spec, std::vector<double>& x, std::vector<double>& t, std::string& name,
                    const std::string& column);
/// One or several columns of one input, ready to classify.
struct SeriesInput {
    std::vector<std::vector<double>> columns;  ///< the values, one vector per column
    std::vector<std::string> names;            ///< each column's name
    double dt = 1;                             ///< the sampling interval
    std::vector<std::string> warnings;         ///< what was done with the input that the reader should know
};

/// Steps of a time axis that differ from its median step by more than this share: the axis
/// is not uniform (a spectrum and a divergence curve need evenly spaced samples).
constexpr double kMaxStepDeviation = 0.01;

/// Reads `columns` of `input` (a CSV file or FILE.h5:/dataset; none: its first data column)
/// from time `from` on (the samples before it left out; -inf: all). dt is `dt` if > 0, else
/// the median step of the time column, else 1. A time column (CSV: t, time, ...; HDF5: the
/// sibling dataset t) must be finite, increasing, evenly spaced (kMaxStepDeviation) and as long
/// as the data; one that is not is refused, unless `dt` is given: then it is left out with a
/// warning (the rows taken as evenly spaced at dt). A CSV with two time columns is refused (which
/// one is meant?); a UTF-8 byte-order mark before the header is skipped. Throws
/// SeriesInputError (also for a column named twice) or out::H5Error.
SeriesInput read_series(const std::string& input, const std::vector<std::string>& columns, double dt, double from);

/// The file a series is read from: "data.csv", or "f.h5" of "f.h5:/runs/000000/omega".
std::string series_input_file(const std::string& spec);

}  // namespace snake
