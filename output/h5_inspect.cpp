#include "output/h5_inspect.hpp"

#include "base/memory_limit.hpp"
#include "output/h5_file.hpp"

#include <algorithm>
#include <cstring>

namespace snake::out::inspect {

namespace {

// Closes any hid_t on scope exit (a failed call's negative id is left alone).
struct Closer {
    hid_t id;
    herr_t (*close)(hid_t);
    ~Closer() {
        if (id >= 0) close(id);
    }
};

// The type and dataspace of an attribute or a dataset, both closed on scope exit; throws if
// either cannot be read.
struct TypeAndSpace {
    hid_t type, space;
    TypeAndSpace(hid_t t, hid_t s, const std::string& where) : type(t), space(s) {
        if (type < 0 || space < 0) {
            close();
            throw H5Error(where + ": cannot read its type or shape");
        }
    }
    ~TypeAndSpace() { close(); }
    TypeAndSpace(const TypeAndSpace&) = delete;
    TypeAndSpace& operator=(const TypeAndSpace&) = delete;
    void close() {
        if (type >= 0) H5Tclose(type);
        if (space >= 0) H5Sclose(space);
        type = space = -1;
    }
};

// Deflate packs at most ~1032:1; a dataset that declares more than this many times its
// stored bytes (plus a margin for small ones) is not one snakesweep wrote.
constexpr std::uint64_t kMaxPackRatio = 2000;
constexpr std::uint64_t kUnbackedSlack = 1u << 20;
// A chunk is decompressed whole, whatever part of it is read: a chunk larger than this is
// refused before any read (snakesweep writes chunks of at most 16,384 values, 128 KiB; h5py's
// automatic chunks are at most 1 MiB).
constexpr std::uint64_t kMaxChunkBytes = std::uint64_t{64} << 20;
// A fixed-length string attribute longer than this is refused (the config text, the
// longest snakesweep writes, is a variable-length string).
constexpr std::size_t kMaxFixedString = 16u << 20;

std::string number_type(hid_t t, const char* kind) {
    return std::string(kind) + std::to_string(8 * H5Tget_size(t));
}

}  // namespace

std::string type_text(hid_t t) {
    switch (H5Tget_class(t)) {
        case H5T_FLOAT: return number_type(t, "float");
        case H5T_INTEGER: return number_type(t, H5Tget_sign(t) == H5T_SGN_NONE ? "uint" : "int");
        case H5T_STRING:
            return H5Tis_variable_str(t) > 0 ? "variable-length string"
                                             : "fixed string of " + std::to_string(H5Tget_size(t)) + " bytes";
        case H5T_COMPOUND: return "compound";
        case H5T_ENUM: return "enum";
        case H5T_ARRAY: return "array-typed";
        case H5T_VLEN: return "variable-length sequence";
        case H5T_OPAQUE: return "opaque";
        case H5T_REFERENCE: return "reference";
        case H5T_BITFIELD: return "bitfield";
        case H5T_TIME: return "time";
        default: return "unknown-typed";
    }
}

std::string space_text(hid_t s) {
    const H5S_class_t c = H5Sget_simple_extent_type(s);
    if (c == H5S_SCALAR) return "scalar";
    if (c == H5S_NULL) return "empty (null) dataspace";
    if (c != H5S_SIMPLE) return "dataspace of unknown kind";
    const int rank = H5Sget_simple_extent_ndims(s);
    if (rank < 0 || rank > H5S_MAX_RANK) return "dataspace of unreadable rank";
    hsize_t dims[H5S_MAX_RANK] = {};
    H5Sget_simple_extent_dims(s, dims, nullptr);
    std::string d;
    for (int i = 0; i < rank; ++i) d += (i ? " x " : "") + std::to_string(dims[i]);
    if (rank == 1) return "array of " + d;
    return std::to_string(rank) + "-D array of " + (rank == 0 ? std::string("no dimensions") : d);
}

std::string describe(hid_t type, hid_t space) {
    const std::string s = space_text(space), t = type_text(type);
    if (s == "scalar") return "a scalar " + t;
    const bool vowel = std::strchr("aeiou", t[0]) != nullptr;
    return std::string(vowel ? "an " : "a ") + t + " " + s;
}

std::uint64_t read_limit_bytes() { return memory_limit_bytes(); }

AttrValue read_attr(hid_t attr, const std::string& where) {
    const TypeAndSpace ts(H5Aget_type(attr), H5Aget_space(attr), where);
    const hid_t type = ts.type, space = ts.space;
    const H5T_class_t cls = H5Tget_class(type);
    const bool scalar = H5Sget_simple_extent_type(space) == H5S_SCALAR;
    const bool known = cls == H5T_FLOAT || cls == H5T_INTEGER || cls == H5T_STRING;
    if (!scalar || !known)
        throw H5Error(where + ": expected a scalar number or string attribute, found " + describe(type, space));
    if (cls == H5T_FLOAT) {
        double d = 0;
        if (H5Aread(attr, H5T_NATIVE_DOUBLE, &d) < 0) throw H5Error(where + ": cannot read it as a float64");
        return d;
    }
    if (cls == H5T_INTEGER) {
        std::int64_t i = 0;
        if (H5Aread(attr, H5T_NATIVE_INT64, &i) < 0) throw H5Error(where + ": cannot read it as an int64");
        return i;
    }
    if (H5Tis_variable_str(type) > 0) {
        const hid_t mem = H5Tcopy(H5T_C_S1);
        Closer cm{mem, H5Tclose};
        char* cstr = nullptr;
        if (mem < 0 || H5Tset_size(mem, H5T_VARIABLE) < 0 || H5Tset_cset(mem, H5Tget_cset(type)) < 0 ||
            H5Aread(attr, mem, &cstr) < 0)
            throw H5Error(where + ": cannot read its string");
        std::string s = cstr ? cstr : "";
        H5free_memory(cstr);
        return s;
    }
    const std::size_t n = H5Tget_size(type);
    if (n == 0 || n > kMaxFixedString)
        throw H5Error(where + ": expected a string of at most " + std::to_string(kMaxFixedString) + " bytes, found " +
                      describe(type, space));
    // Read as a fixed string of n + 1 bytes, NUL-terminated whatever the stored padding.
    const hid_t mem = H5Tcopy(H5T_C_S1);
    Closer cm{mem, H5Tclose};
    std::string s(n + 1, '\0');
    if (mem < 0 || H5Tset_size(mem, n + 1) < 0 || H5Tset_strpad(mem, H5T_STR_NULLTERM) < 0 ||
        H5Aread(attr, mem, s.data()) < 0)
        throw H5Error(where + ": cannot read its string");
    s.resize(std::strlen(s.c_str()));
    return s;
}

void check_read_size(hid_t ds, std::uint64_t elements, std::uint64_t memory_bytes, std::uint64_t file_element_bytes,
                     const std::string& where) {
    const std::uint64_t limit = read_limit_bytes();
    if (file_element_bytes != 0 && elements > limit / file_element_bytes)
        throw H5Error(where + ": declares " + std::to_string(elements) + " elements, more than this machine's read limit of " +
                      std::to_string(limit >> 20) + " MiB holds");
    if (memory_bytes > limit)
        throw H5Error(where + ": reading it takes " + std::to_string(memory_bytes >> 20) +
                      " MiB, more than this machine's read limit of " + std::to_string(limit >> 20) + " MiB");
    const std::uint64_t declared = elements * file_element_bytes;
    const std::uint64_t stored = H5Dget_storage_size(ds);
    if (declared > kUnbackedSlack && declared / kMaxPackRatio > stored)
        throw H5Error(where + ": declares " + std::to_string(elements) + " elements (" + std::to_string(declared) +
                      " bytes) but the file stores only " + std::to_string(stored) + " bytes of it (damaged or not written "
                      "by snakesweep)");
}

Shape numeric_shape(hid_t ds, const std::string& where) {
    const TypeAndSpace ts(H5Dget_type(ds), H5Dget_space(ds), where);
    const hid_t type = ts.type, space = ts.space;
    const H5T_class_t cls = H5Tget_class(type);
    const int rank = H5Sget_simple_extent_type(space) == H5S_SIMPLE ? H5Sget_simple_extent_ndims(space) : -1;
    if ((cls != H5T_FLOAT && cls != H5T_INTEGER) || rank < 1 || rank > 2)
        throw H5Error(where + ": expected a 1-D or 2-D float dataset, found " + describe(type, space));
    hsize_t dims[2] = {0, 1};
    H5Sget_simple_extent_dims(space, dims, nullptr);
    Shape sh;
    sh.rank = rank;
    sh.rows = static_cast<std::size_t>(dims[0]);
    sh.cols = static_cast<std::size_t>(dims[1]);
    const std::uint64_t elements = dims[1] == 0 ? 0 : (dims[0] > UINT64_MAX / dims[1] ? UINT64_MAX : dims[0] * dims[1]);
    const std::uint64_t esize = std::max<std::uint64_t>(1, H5Tget_size(type));
    check_read_size(ds, elements, elements > UINT64_MAX / 8 ? UINT64_MAX : elements * 8, esize, where);
    const hid_t dcpl = H5Dget_create_plist(ds);
    if (dcpl >= 0) {
        hsize_t chunk[H5S_MAX_RANK] = {};
        const int crank = H5Pget_layout(dcpl) == H5D_CHUNKED ? H5Pget_chunk(dcpl, H5S_MAX_RANK, chunk) : 0;
        H5Pclose(dcpl);
        std::uint64_t bytes = esize;
        for (int i = 0; i < crank; ++i) bytes = chunk[i] != 0 && bytes > UINT64_MAX / chunk[i] ? UINT64_MAX : bytes * chunk[i];
        if (crank > 0 && bytes > kMaxChunkBytes)
            throw H5Error(where + ": stored in chunks of " + std::to_string(bytes) + " bytes each, more than " +
                          std::to_string(kMaxChunkBytes >> 20) + " MiB (each is decompressed whole; not written by snakesweep)");
    }
    return sh;
}

}  // namespace snake::out::inspect
