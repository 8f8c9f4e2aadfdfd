// Private to output/: what an HDF5 object is, checked before a byte of it is read. Every
// read of h5_file.cpp goes through these: an attribute must be a scalar number or string, a
// dataset a numeric array of the expected rank whose declared size fits in memory and is
// backed by the bytes the file stores. Anything else throws H5Error with the file, the
// object and what was found ("f.h5: /runs/000001 attribute 'k': expected a scalar number or
// string attribute, found a float64 array of 8000").
#pragma once

#include "output/run_data.hpp"

#include <hdf5.h>

#include <cstdint>
#include <string>

namespace snake::out::inspect {

/// "float64", "int32", "uint8", "a fixed string of 12 bytes", "a variable-length string",
/// "compound", "enum", ...
std::string type_text(hid_t type);
/// "scalar", "array of 8000", "2-D array of 3 x 4", "empty (null) dataspace".
std::string space_text(hid_t space);
/// "a float64 array of 8000", "a scalar int32", "a compound 2-D array of 3 x 4".
std::string describe(hid_t type, hid_t space);

/// Bytes a single read may bring into memory: half the machine's physical memory.
std::uint64_t read_limit_bytes();

/// Reads a scalar attribute as a number, integer or string. `where` names it for messages
/// ("f.h5: / attribute 'evil'").
AttrValue read_attr(hid_t attr, const std::string& where);

/// Shape of a numeric dataset after its checks: rank 1 (cols = 1) or 2.
struct Shape {
    int rank = 1;
    std::size_t rows = 0, cols = 1;
};

/// Checks that `ds` is a float or integer dataset of rank 1 or 2, whose elements (as
/// doubles) fit in read_limit_bytes() and whose declared size the file's stored bytes can
/// hold (deflate packs at most ~1032:1); returns its shape. `where` names it.
Shape numeric_shape(hid_t ds, const std::string& where);

/// Throws unless `bytes` (what reading `ds` into memory takes) is within read_limit_bytes()
/// and the file stores enough for it (`stored_bytes_per_element` the element's file size).
void check_read_size(hid_t ds, std::uint64_t elements, std::uint64_t memory_bytes, std::uint64_t file_element_bytes,
                     const std::string& where);

}  // namespace snake::out::inspect
