// A run's arrays compressed as the file stores them, by whoever holds the run (a simulating
// thread, an MPI worker), so that the one writer only places the chunks in the file.
//
// Every array of a run is a chunked dataset with HDF5's shuffle and deflate (level 4)
// filters (h5_file.cpp). Packing an array does that work ahead: its values in the file's
// type (little-endian float32 or float64), cut into the dataset's chunks (the last one
// filled up with zeros, as HDF5 fills a chunk the data does not reach), each chunk
// shuffled (byte k of every value together, k = 0 .. size - 1) and deflated (zlib's
// compress2 at level 4), which is what the two filters do, so H5Dwrite_chunk puts the same
// bytes into the file as H5Dwrite would (tested: tests/output/test_chunk_pack.cpp). The
// deflate, most of a write's time (docs/validation/benchmarks.md), then runs in parallel.
//
// Errors: throws std::runtime_error for an array whose shape does not match its data (a
// programming error, never the user's input), and std::bad_alloc.
#pragma once

#include "output/run_data.hpp"

#include <cstddef>
#include <vector>

namespace snake::out {

/// Deflate level of every run dataset.
constexpr int kDeflateLevel = 4;

/// Rows per chunk of an array's dataset: about 16384 values, at least one row, at most all.
std::size_t chunk_rows(const Array& a);

/// The array's chunks as stored (see above), in row order; empty for an empty array.
std::vector<std::vector<unsigned char>> pack_chunks(const Array& a);

/// Packs every array of the run that is not packed yet (Array::packed).
void pack_arrays(RunData& run);

}  // namespace snake::out
