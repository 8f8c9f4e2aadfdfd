#include "output/h5_file.hpp"

#include "output/atomic_file.hpp"
#include "output/chunk_pack.hpp"
#include "output/h5_atomic_driver.hpp"
#include "output/h5_inspect.hpp"
#include "output/h5_probe.hpp"
#include "output/input_file.hpp"

#include <hdf5.h>
#include <sys/stat.h>

#include <algorithm>
#include <cstdio>
#include <cstring>
#include <mutex>

namespace snake::out {

namespace {

// The signature HDF5 writes at the start of a file (snakesweep files have no user block).
bool has_hdf5_signature(const std::string& path) {
    static const unsigned char sig[8] = {0x89, 'H', 'D', 'F', '\r', '\n', 0x1a, '\n'};
    unsigned char head[8] = {};
    std::FILE* f = std::fopen(path.c_str(), "rb");
    if (!f) return false;
    const std::size_t n = std::fread(head, 1, 8, f);
    std::fclose(f);
    return n == 8 && std::memcmp(head, sig, 8) == 0;
}

// The innermost message of HDF5's error stack (e.g. "truncated file: eof = 3000, ..."),
// or "" if there is none; the stack itself is never printed.
std::string hdf5_reason() {
    std::string reason;
    H5Ewalk2(
        H5E_DEFAULT, H5E_WALK_UPWARD,
        [](unsigned n, const H5E_error2_t* e, void* out) -> herr_t {
            if (n == 0 && e->desc) *static_cast<std::string*>(out) = e->desc;
            return 0;
        },
        &reason);
    return reason;
}

// The driver's message if it has one, else HDF5's innermost one after `fallback`.
std::string why(const std::string& fallback) {
    const std::string e = atomic_driver_error();
    if (!e.empty()) return e;
    const std::string r = hdf5_reason();
    return r.empty() ? fallback : fallback + " (" + r + ")";
}

// No HDF5 diagnostic stack on a user's terminal: the library's automatic error printing is
// turned off in every thread that calls it (a thread-safe build keeps the setting per thread:
// the writer thread of a sweep printed the whole stack of a full disk). Called first in every
// H5File member; every failure is reported through H5Error with why()'s reason instead.
void quiet_hdf5() {
    thread_local bool quiet = false;
    if (quiet) return;
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    quiet = true;
}

// RAII for any hid_t with its close function.
class Hid {
public:
    Hid(hid_t id, herr_t (*close)(hid_t), const std::string& what) : id_(id), close_(close) {
        if (id_ < 0) throw H5Error("HDF5: cannot " + what);
    }
    ~Hid() {
        if (id_ >= 0) close_(id_);
    }
    Hid(const Hid&) = delete;
    Hid& operator=(const Hid&) = delete;
    operator hid_t() const { return id_; }

private:
    hid_t id_;
    herr_t (*close_)(hid_t);
};

void check(herr_t status, const std::string& what) {
    if (status < 0) throw H5Error("HDF5: cannot " + what);
}

hid_t string_type(std::size_t n) {
    hid_t t = H5Tcopy(H5T_C_S1);
    H5Tset_size(t, n);
    H5Tset_strpad(t, H5T_STR_NULLTERM);
    return t;
}

void write_attr(hid_t obj, const std::string& name, const AttrValue& v) {
    if (H5Aexists(obj, name.c_str()) > 0) check(H5Adelete(obj, name.c_str()), "replace attribute " + name);
    Hid space(H5Screate(H5S_SCALAR), H5Sclose, "create dataspace");
    if (const double* d = std::get_if<double>(&v)) {
        Hid a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_DOUBLE, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
        check(H5Awrite(a, H5T_NATIVE_DOUBLE, d), "write attribute " + name);
    } else if (const std::int64_t* i = std::get_if<std::int64_t>(&v)) {
        Hid a(H5Acreate2(obj, name.c_str(), H5T_NATIVE_INT64, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose,
              "create attribute " + name);
        check(H5Awrite(a, H5T_NATIVE_INT64, i), "write attribute " + name);
    } else {
        // Variable-length UTF-8: h5py reads it as str, not bytes.
        const std::string& s = std::get<std::string>(v);
        Hid t(H5Tcopy(H5T_C_S1), H5Tclose, "create string type");
        check(H5Tset_size(t, H5T_VARIABLE), "size string type");
        check(H5Tset_cset(t, H5T_CSET_UTF8), "set UTF-8");
        Hid a(H5Acreate2(obj, name.c_str(), t, space, H5P_DEFAULT, H5P_DEFAULT), H5Aclose, "create attribute " + name);
        const char* cstr = s.c_str();
        check(H5Awrite(a, t, &cstr), "write attribute " + name);
    }
}

struct Layout {
    std::vector<std::size_t> offsets;
    std::size_t size = 0;
};

Layout layout_of(const std::vector<Column>& cols) {
    Layout l;
    for (const Column& c : cols) {
        l.offsets.push_back(l.size);
        l.size += c.type == Column::Type::str ? kSummaryStringLength : 8;
    }
    return l;
}

hid_t compound_type(const std::vector<Column>& cols) {
    const Layout l = layout_of(cols);
    hid_t t = H5Tcreate(H5T_COMPOUND, l.size);
    Hid s(string_type(kSummaryStringLength), H5Tclose, "create string type");
    for (std::size_t i = 0; i < cols.size(); ++i) {
        const Column& c = cols[i];
        const hid_t mt = c.type == Column::Type::f64 ? H5T_NATIVE_DOUBLE
                         : c.type == Column::Type::i64 ? H5T_NATIVE_INT64
                                                       : static_cast<hid_t>(s);
        check(H5Tinsert(t, c.name.c_str(), l.offsets[i], mt), "define summary column " + c.name);
    }
    return t;
}

// An empty, extendable, chunked /summary table of the given columns, with their units and
// descriptions (a number column without units is dimensionless: "1").
void create_summary(hid_t f, const std::vector<Column>& columns) {
    Hid type(compound_type(columns), H5Tclose, "create summary type");
    hsize_t dims[1] = {0}, maxdims[1] = {H5S_UNLIMITED}, chunk[1] = {256};
    Hid space(H5Screate_simple(1, dims, maxdims), H5Sclose, "create summary space");
    Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create property list");
    check(H5Pset_chunk(dcpl, 1, chunk), "chunk summary");
    Hid ds(H5Dcreate2(f, "summary", type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose, "create /summary");
    for (const Column& c : columns) {
        if (c.type != Column::Type::str || !c.units.empty())
            write_attr(ds, "units." + c.name, c.units.empty() ? std::string("1") : c.units);
        if (!c.description.empty()) write_attr(ds, "description." + c.name, c.description);
    }
}

// The file's own objects only: a link that is not hard (a soft link, an external link into
// another file, a user-defined one) is refused before anything follows it; an external link
// in place of /runs made `run --resume` write into another file, without its lock or journal.
// `at` names the link for messages.
void require_hard_link(hid_t loc, const char* name, const std::string& at) {
    H5L_info_t li;
    if (H5Lget_info(loc, name, &li, H5P_DEFAULT) < 0) throw H5Error(at + ": cannot read the link");
    if (li.type == H5L_TYPE_HARD) return;
    std::string target;
    if (li.type == H5L_TYPE_SOFT && li.u.val_size > 0 && li.u.val_size < 4096) {
        std::string v(li.u.val_size, '\0');
        if (H5Lget_val(loc, name, v.data(), v.size(), H5P_DEFAULT) >= 0) target = " to '" + std::string(v.c_str()) + "'";
    }
    const char* kind = li.type == H5L_TYPE_SOFT ? "a soft link" : li.type == H5L_TYPE_EXTERNAL ? "an external link (into another file)"
                                                                                               : "a user-defined link";
    throw H5Error(at + ": is " + kind + target + ", not an object of this file; snakesweep follows no links");
}

// True if every component of `path` exists, each a hard link (require_hard_link, checked one
// component at a time so that no link is followed before it is checked).
bool local_exists(hid_t f, const std::string& path, const std::string& file) {
    std::string prefix;
    std::size_t from = 0;
    while (from <= path.size()) {
        const std::size_t slash = std::min(path.find('/', from), path.size());
        if (slash > from) {
            prefix += (prefix.empty() ? "" : "/") + path.substr(from, slash - from);
            if (H5Lexists(f, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
            require_hard_link(f, prefix.c_str(), file + ": /" + prefix);
        }
        from = slash + 1;
    }
    return true;
}

// The names of a group's links, in name order, each a hard link; `at` names the group for messages.
std::vector<std::string> link_names(hid_t g, const std::string& at) {
    H5G_info_t info;
    if (H5Gget_info(g, &info) < 0) throw H5Error(at + ": cannot list the group");
    std::vector<std::string> names;
    for (hsize_t i = 0; i < info.nlinks; ++i) {
        const ssize_t len = H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
        if (len < 0 || len > 4096) throw H5Error(at + ": cannot read the name of its link " + std::to_string(i));
        std::string name(static_cast<std::size_t>(len) + 1, '\0');
        if (H5Lget_name_by_idx(g, ".", H5_INDEX_NAME, H5_ITER_INC, i, name.data(), name.size(), H5P_DEFAULT) < 0)
            throw H5Error(at + ": cannot read the name of its link " + std::to_string(i));
        name.resize(static_cast<std::size_t>(len));
        require_hard_link(g, name.c_str(), at + "/" + name.substr(0, 80));
        names.push_back(std::move(name));
    }
    return names;
}

}  // namespace

H5File::H5File(long long id, std::string path, Schema schema)
    : id_(id), path_(std::move(path)), schema_(std::make_shared<const Schema>(std::move(schema))) {}

H5File::H5File(H5File&& o) noexcept
    : id_(o.id_), path_(std::move(o.path_)), schema_(std::move(o.schema_)), writable_(o.writable_) {
    o.id_ = -1;
}
H5File& H5File::operator=(H5File&& o) noexcept {
    if (this != &o) {
        close();
        id_ = o.id_;
        path_ = std::move(o.path_);
        schema_ = std::move(o.schema_);
        writable_ = o.writable_;
        o.id_ = -1;
    }
    return *this;
}
H5File::~H5File() { close(); }

void H5File::close() {
    quiet_hdf5();
    // A file this process wrote (after it probed what it opened) need not be probed again.
    if (id_ >= 0 && H5Fclose(static_cast<hid_t>(id_)) >= 0 && writable_) remember_written(path_);
    id_ = -1;
}

/// Writes `a` as a dataset of group `g` (its chunks compressed, or placed as packed), with its
/// units, description and column names as attributes. `who` names the group in messages.
void write_dataset(hid_t g, const Array& a, const std::string& who) {
    const int rank = a.rank();  // a 2-D array may have 0 columns
    hsize_t dims[2] = {a.rows, a.cols};
    Hid space(H5Screate_simple(rank, dims, nullptr), H5Sclose, "create dataspace");
    Hid dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose, "create property list");
    const bool empty = a.rows * a.cols == 0;
    const hsize_t per = chunk_rows(a);
    if (!empty) {
        hsize_t chunk[2] = {per, a.cols};
        check(H5Pset_chunk(dcpl, rank, chunk), "chunk " + a.name);
        check(H5Pset_shuffle(dcpl), "shuffle " + a.name);
        check(H5Pset_deflate(dcpl, kDeflateLevel), "compress " + a.name);
    }
    const hid_t file_type = a.float32 ? H5T_IEEE_F32LE : H5T_IEEE_F64LE;
    Hid ds(H5Dcreate2(g, a.name.c_str(), file_type, space, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose,
           "create dataset " + a.name);
    if (!empty && a.packed.empty()) {
        check(H5Dwrite(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, a.data.data()), "write " + a.name);
    } else if (!empty) {  // compressed already (chunk_pack.hpp): placed as they are
        if (a.packed.size() != (a.rows + per - 1) / per)
            throw H5Error(who + ": " + a.name + " has " + std::to_string(a.packed.size()) +
                          " packed chunks for " + std::to_string(a.rows) + " rows");
        for (std::size_t c = 0; c < a.packed.size(); ++c) {
            const hsize_t offset[2] = {c * per, 0};
            check(H5Dwrite_chunk(ds, H5P_DEFAULT, 0, offset, a.packed[c].size(), a.packed[c].data()),
                  "write chunk of " + a.name);
        }
    }
    if (!a.units.empty()) write_attr(ds, "units", a.units);
    if (!a.description.empty()) write_attr(ds, "description", a.description);
    if (!a.column_names.empty()) {
        std::string joined;
        for (const auto& c : a.column_names) joined += (joined.empty() ? "" : ",") + c;
        write_attr(ds, "columns", joined);
    }
}

H5File H5File::create(const std::string& path, const Attrs& root, const std::vector<Column>& summary) {
    quiet_hdf5();
    Hid fapl(atomic_fapl(), H5Pclose, "create file access list");
    const hid_t f = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl);
    if (f < 0) throw H5Error(why("cannot create HDF5 file " + path) + " (is the directory writable?)");
    H5File file(f, path);
    file.writable_ = true;
    write_attr(f, "format_version", kFormatVersion);
    for (const auto& [k, v] : root) write_attr(f, k, v);
    Hid runs(H5Gcreate2(f, "runs", H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create /runs");

    create_summary(f, summary);
    file.flush();
    return file;
}

H5File H5File::open(const std::string& path, bool writable, const Schema& schema) {
    quiet_hdf5();
    // a FIFO would block the journal check and the signature read; /dev/null read as empty
    if (const std::string why = input_file_problem(path); !why.empty()) throw H5Error(why);
    // A hot journal (a writer killed inside a commit) is rolled back before the signature
    // is looked at: a file killed in its first commit has none yet.
    try {
        recover_journal(path);
    } catch (const IoError& e) {
        throw H5Error(e.what());
    }
    struct stat st;
    if (::stat(path.c_str(), &st) == 0 && st.st_size == 0)
        throw H5Error(path + " is empty (its writer has committed nothing yet, or was killed before it did)");
    if (!has_hdf5_signature(path)) throw H5Error(path + " is not an HDF5 file (or cannot be read)");
    // The library's own crashes on a damaged file stay in a child process (output/h5_probe.hpp).
    if (const std::string crash = probe_metadata(path); !crash.empty()) throw H5Error(path + ": " + crash);
    Hid fapl(atomic_fapl(), H5Pclose, "create file access list");
    const hid_t f = H5Fopen(path.c_str(), writable ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl);
    if (f < 0) throw H5Error(why("cannot open HDF5 file " + path) + (writable ? " for writing" : ""));
    H5File file(f, path, schema);
    file.writable_ = writable;
    if (H5Aexists(f, "format_version") <= 0 || !local_exists(f, "summary", path))
        throw H5Error(path + " is not a snakesweep file (no format_version or /summary)");
    // The format's invariants before any caller relies on them: every root attribute,
    // format_version an integer, /summary's type (and so its run_id column), /runs a group.
    const Attrs root = file.root_attrs();
    if (!std::holds_alternative<std::int64_t>(root.at("format_version")))
        throw H5Error(file.where("/") + " attribute 'format_version': expected a scalar integer");
    file.summary_columns();
    if (local_exists(f, "runs", path)) {
        H5O_info_t info;
        if (H5Oget_info_by_name(f, "runs", &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_GROUP)
            throw H5Error(file.where("/runs") + ": expected a group");
    }
    return file;
}

void H5File::write_run(const RunData& run) {
    quiet_hdf5();
    const hid_t f = static_cast<hid_t>(id_);
    const std::string gpath = "runs/" + run.id;
    if (local_exists(f, gpath, path_)) throw H5Error("run " + run.id + " exists already in " + path_);
    for (const Array& a : run.arrays) {
        const std::string why = check_array(a);
        if (!why.empty()) throw H5Error("run " + run.id + ": " + why);
    }
    Hid g(H5Gcreate2(f, gpath.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group " + gpath);
    for (const auto& [k, v] : run.attrs) write_attr(g, k, v);
    write_attr(g, "data_hash", stored_data_hash(run.arrays));
    for (const Array& a : run.arrays) write_dataset(g, a, "run " + run.id);
}

std::string H5File::verify_run(const std::string& id, const std::function<ArrayExpect(const std::string&)>& expect,
                               const Attrs* known) const {
    quiet_hdf5();
    const hid_t f = static_cast<hid_t>(id_);
    const std::string gpath = "runs/" + id;
    std::string want;
    std::vector<Array> arrays;
    try {  // a damaged group is a run to simulate again, not a reason to stop
        if (!local_exists(f, gpath, path_)) return "no group " + gpath;
        want = string_attr(known ? *known : attrs(gpath, {"data_hash"}), "data_hash");
        if (want.empty()) return gpath + ": no data hash (not a run snakesweep finished)";
        Hid g(H5Gopen2(f, gpath.c_str(), H5P_DEFAULT), H5Gclose, "open " + gpath);
        for (const std::string& name : link_names(g, where(gpath))) {
            Array a;
            a.name = name;
            a.data = read_array(gpath + "/" + name, &a.rows, &a.cols, expect ? expect(name) : ArrayExpect{});
            arrays.push_back(std::move(a));
        }
    } catch (const H5Error& e) {
        return e.what();
    }
    const std::string got = stored_data_hash(arrays);
    return got == want ? std::string() : gpath + ": its data hash " + got + " is not the recorded " + want;
}

bool H5File::has_object(const std::string& path) const {
    quiet_hdf5();
    return path.find_first_not_of('/') == std::string::npos || local_exists(static_cast<hid_t>(id_), path, path_);
}

bool H5File::has_run(const std::string& id) const {
    quiet_hdf5();
    return local_exists(static_cast<hid_t>(id_), "runs/" + id, path_);
}

std::vector<std::string> H5File::run_datasets(const std::string& id) const {
    quiet_hdf5();
    const std::string gpath = "runs/" + id;
    if (!local_exists(static_cast<hid_t>(id_), gpath, path_)) throw H5Error(where(gpath) + ": no such run");
    Hid g(H5Gopen2(static_cast<hid_t>(id_), gpath.c_str(), H5P_DEFAULT), H5Gclose, "open " + gpath);
    return link_names(g, where(gpath));
}

bool H5File::has_run_dataset(const std::string& id, const std::string& name) const {
    quiet_hdf5();
    return local_exists(static_cast<hid_t>(id_), "runs/" + id + "/" + name, path_);
}

std::string H5File::where(const std::string& object_path) const {
    quiet_hdf5();
    std::string p = object_path.empty() || object_path[0] != '/' ? "/" + object_path : object_path;
    return path_ + ": " + p;
}

void H5File::check_attr(const std::string& at, const std::string& name, const AttrValue& v) const {
    quiet_hdf5();
    // The name itself, else its prefix up to the first '.' ("units." for "units.k").
    auto it = schema_->attrs.find(name);
    if (const std::size_t dot = name.find('.'); it == schema_->attrs.end() && dot != std::string::npos)
        it = schema_->attrs.find(name.substr(0, dot + 1));
    const Schema::Kind* kind = it == schema_->attrs.end() ? nullptr : &it->second;
    if (kind) {
        const bool ok = *kind == Schema::Kind::string    ? std::holds_alternative<std::string>(v)
                        : *kind == Schema::Kind::integer ? std::holds_alternative<std::int64_t>(v)
                                                         : !std::holds_alternative<std::string>(v);
        const char* want = *kind == Schema::Kind::string ? "a scalar string" : *kind == Schema::Kind::integer
                                                                                   ? "a scalar integer"
                                                                                   : "a scalar number";
        const char* found = std::holds_alternative<std::string>(v) ? "a string" : std::holds_alternative<double>(v)
                                                                                     ? "a float"
                                                                                     : "an integer";
        if (!ok) throw H5Error(at + " attribute '" + name + "': expected " + want + ", found " + found);
    }
    const auto b = schema_->bounds.find(name);
    if (b != schema_->bounds.end())
        if (const std::int64_t* i = std::get_if<std::int64_t>(&v); i && (*i < b->second.first || *i > b->second.second))
            throw H5Error(at + " attribute '" + name + "': expected an integer in " + std::to_string(b->second.first) +
                          ".." + std::to_string(b->second.second) + ", found " + std::to_string(*i));
}

std::vector<Column> H5File::summary_columns() const {
    quiet_hdf5();
    const std::string at = where("/summary");
    H5O_info_t info;
    if (H5Oget_info_by_name(static_cast<hid_t>(id_), "summary", &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_DATASET)
        throw H5Error(at + ": expected a dataset (the summary table)");
    Hid ds(H5Dopen2(static_cast<hid_t>(id_), "summary", H5P_DEFAULT), H5Dclose, "open /summary");
    Hid type(H5Dget_type(ds), H5Tclose, "read summary type");
    Hid space(H5Dget_space(ds), H5Sclose, "read summary space");
    if (H5Tget_class(type) != H5T_COMPOUND || H5Sget_simple_extent_type(space) != H5S_SIMPLE ||
        H5Sget_simple_extent_ndims(space) != 1)
        throw H5Error(at + ": expected a 1-D compound table, found " + inspect::describe(type, space));
    std::vector<Column> cols;
    const int n = H5Tget_nmembers(type);
    if (n < 1) throw H5Error(at + ": the table has no columns");
    for (int i = 0; i < n; ++i) {
        char* name = H5Tget_member_name(type, static_cast<unsigned>(i));
        if (!name) throw H5Error(at + ": cannot read the name of column " + std::to_string(i));
        Column c;
        c.name = name;
        H5free_memory(name);
        Hid mt(H5Tget_member_type(type, static_cast<unsigned>(i)), H5Tclose, "read summary column type");
        const H5T_class_t cls = H5Tget_class(mt);
        if (cls == H5T_FLOAT) c.type = Column::Type::f64;
        else if (cls == H5T_INTEGER) c.type = Column::Type::i64;
        else if (cls == H5T_STRING && H5Tis_variable_str(mt) <= 0) c.type = Column::Type::str;
        else
            throw H5Error(at + ": column '" + c.name + "': expected a float, integer or fixed string column, found a " +
                          inspect::type_text(mt));
        if (i == 0 && (c.name != "run_id" || c.type != Column::Type::i64))
            throw H5Error(at + ": expected an integer run_id as the first column, found '" + c.name + "' (" +
                          inspect::type_text(mt) + ")");
        const auto want = schema_->columns.find(c.name);
        if (want != schema_->columns.end() && want->second != c.type)
            throw H5Error(at + ": column '" + c.name + "': expected " +
                          (want->second == Column::Type::str ? "a string" : want->second == Column::Type::i64 ? "an integer"
                                                                                                              : "a float") +
                          " column, found a " + inspect::type_text(mt));
        for (auto [prefix, field] : {std::pair{"units.", &Column::units}, std::pair{"description.", &Column::description}}) {
            const std::string an = prefix + c.name;
            if (H5Aexists(ds, an.c_str()) <= 0) continue;
            Hid a(H5Aopen(ds, an.c_str(), H5P_DEFAULT), H5Aclose, "open attribute");
            const AttrValue u = inspect::read_attr(a, at + " attribute '" + an + "'");
            if (!std::holds_alternative<std::string>(u))
                throw H5Error(at + " attribute '" + an + "': expected a scalar string, found a number");
            c.*field = std::get<std::string>(u);
        }
        cols.push_back(c);
    }
    return cols;
}

void H5File::append_summary(const std::vector<Row>& rows) {
    quiet_hdf5();
    if (rows.empty()) return;
    const std::vector<Column> cols = summary_columns();
    const Layout l = layout_of(cols);
    std::vector<unsigned char> buf(l.size * rows.size(), 0);
    for (std::size_t r = 0; r < rows.size(); ++r) {
        if (rows[r].size() != cols.size()) throw H5Error("summary row has the wrong number of values");
        for (std::size_t c = 0; c < cols.size(); ++c) {
            unsigned char* dst = buf.data() + r * l.size + l.offsets[c];
            const AttrValue& v = rows[r][c];
            switch (cols[c].type) {
                case Column::Type::f64: {
                    const double d = std::holds_alternative<double>(v) ? std::get<double>(v)
                                     : std::holds_alternative<std::int64_t>(v)
                                         ? static_cast<double>(std::get<std::int64_t>(v))
                                         : throw H5Error("summary column " + cols[c].name + " takes a number");
                    std::memcpy(dst, &d, 8);
                    break;
                }
                case Column::Type::i64: {
                    if (!std::holds_alternative<std::int64_t>(v))
                        throw H5Error("summary column " + cols[c].name + " takes an integer");
                    std::memcpy(dst, &std::get<std::int64_t>(v), 8);
                    break;
                }
                case Column::Type::str: {
                    if (!std::holds_alternative<std::string>(v))
                        throw H5Error("summary column " + cols[c].name + " takes a string");
                    const std::string& s = std::get<std::string>(v);
                    std::memcpy(dst, s.data(), std::min(s.size(), kSummaryStringLength - 1));
                    break;
                }
            }
        }
    }
    Hid ds(H5Dopen2(static_cast<hid_t>(id_), "summary", H5P_DEFAULT), H5Dclose, "open /summary");
    hsize_t old = 0;
    {
        Hid space(H5Dget_space(ds), H5Sclose, "read summary space");
        H5Sget_simple_extent_dims(space, &old, nullptr);
    }
    hsize_t newsize[1] = {old + rows.size()};
    check(H5Dset_extent(ds, newsize), "extend /summary");
    Hid fspace(H5Dget_space(ds), H5Sclose, "read summary space");
    hsize_t start[1] = {old}, count[1] = {rows.size()};
    check(H5Sselect_hyperslab(fspace, H5S_SELECT_SET, start, nullptr, count, nullptr), "select summary rows");
    Hid mspace(H5Screate_simple(1, count, nullptr), H5Sclose, "create memory space");
    Hid type(compound_type(cols), H5Tclose, "create summary type");
    check(H5Dwrite(ds, type, mspace, fspace, H5P_DEFAULT, buf.data()), "write summary rows");
}

void H5File::replace_summary(const std::vector<Row>& rows) {
    quiet_hdf5();
    {
        Hid ds(H5Dopen2(static_cast<hid_t>(id_), "summary", H5P_DEFAULT), H5Dclose, "open /summary");
        hsize_t zero[1] = {0};
        check(H5Dset_extent(ds, zero), "truncate /summary");
    }
    append_summary(rows);
}

void H5File::rewrite_summary(const std::vector<Column>& columns, const std::vector<Row>& rows) {
    quiet_hdf5();
    const hid_t f = static_cast<hid_t>(id_);
    check(H5Ldelete(f, "summary", H5P_DEFAULT), "remove /summary");
    create_summary(f, columns);
    append_summary(rows);
}

void H5File::delete_run(const std::string& id) {
    quiet_hdf5();
    check(H5Ldelete(static_cast<hid_t>(id_), ("runs/" + id).c_str(), H5P_DEFAULT), "delete run " + id);
}


std::vector<std::string> H5File::run_ids() const {
    quiet_hdf5();
    if (!local_exists(static_cast<hid_t>(id_), "runs", path_)) return {};
    Hid g(H5Gopen2(static_cast<hid_t>(id_), "runs", H5P_DEFAULT), H5Gclose, "open /runs");
    std::vector<std::string> ids = link_names(g, where("/runs"));
    for (const std::string& name : ids) {
        const bool digits = !name.empty() && name.size() <= 18 &&
                            name.find_first_not_of("0123456789") == std::string::npos;
        H5O_info_t info;
        if (!digits)
            throw H5Error(where("/runs/" + name) + ": expected a run group named by its run id (digits), found '" +
                          name.substr(0, 80) + "'");
        if (H5Oget_info_by_name(g, name.c_str(), &info, H5P_DEFAULT) < 0 || info.type != H5O_TYPE_GROUP)
            throw H5Error(where("/runs/" + name) + ": expected a run group");
    }
    return ids;
}

void H5File::set_attr(const std::string& object_path, const std::string& name, const AttrValue& value) {
    quiet_hdf5();
    if (object_path != "/" && !local_exists(static_cast<hid_t>(id_), object_path, path_))
        throw H5Error(where(object_path) + ": no such object");
    Hid obj(H5Oopen(static_cast<hid_t>(id_), object_path.c_str(), H5P_DEFAULT), H5Oclose, "open " + object_path);
    write_attr(obj, name, value);
}

void H5File::write_group(const std::string& name, const std::vector<Array>& arrays, const Attrs& attrs) {
    quiet_hdf5();
    const hid_t f = static_cast<hid_t>(id_);
    if (name.empty() || name == "runs" || name == "summary" || name.find('/') != std::string::npos)
        throw H5Error(where("/" + name) + ": not a name for a group of the root");
    for (const Array& a : arrays)
        if (const std::string why = check_array(a); !why.empty()) throw H5Error(where("/" + name) + ": " + why);
    if (local_exists(f, name, path_)) check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), "replace /" + name);
    Hid g(H5Gcreate2(f, name.c_str(), H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Gclose, "create group /" + name);
    for (const auto& [k, v] : attrs) write_attr(g, k, v);
    for (const Array& a : arrays) write_dataset(g, a, "/" + name);
}

void H5File::copy_group_from(const H5File& source, const std::string& name) {
    quiet_hdf5();
    if (!source.has_object(name)) throw H5Error(source.where("/" + name) + ": no such object");
    {  // the group's own links only: H5Ocopy would copy a soft or external link as it is
        Hid g(H5Gopen2(static_cast<hid_t>(source.id_), name.c_str(), H5P_DEFAULT), H5Gclose, "open /" + name);
        (void)link_names(g, source.where("/" + name));
    }
    const hid_t f = static_cast<hid_t>(id_);
    if (local_exists(f, name, path_)) check(H5Ldelete(f, name.c_str(), H5P_DEFAULT), "replace /" + name);
    check(H5Ocopy(static_cast<hid_t>(source.id_), name.c_str(), f, name.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          "copy /" + name + " from " + source.path_);
}

void H5File::copy_run_from(const H5File& source, const std::string& id) {
    quiet_hdf5();
    const std::string p = "runs/" + id;
    if (has_run(id)) throw H5Error("run " + id + " exists already in " + path_);
    if (!source.has_run(id)) throw H5Error(source.where(p) + ": no such run");
    {  // the group's own links only: H5Ocopy would copy a soft or external link as it is
        Hid g(H5Gopen2(static_cast<hid_t>(source.id_), p.c_str(), H5P_DEFAULT), H5Gclose, "open " + p);
        (void)link_names(g, source.where(p));
    }
    check(H5Ocopy(static_cast<hid_t>(source.id_), p.c_str(), static_cast<hid_t>(id_), p.c_str(), H5P_DEFAULT, H5P_DEFAULT),
          "copy run " + id + " from " + source.path_);
}

std::size_t H5File::summary_rows() const {
    quiet_hdf5();
    (void)summary_columns();  // its type and rank checked
    Hid ds(H5Dopen2(static_cast<hid_t>(id_), "summary", H5P_DEFAULT), H5Dclose, "open /summary");
    Hid space(H5Dget_space(ds), H5Sclose, "read summary space");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    return static_cast<std::size_t>(n);
}

std::vector<Row> H5File::read_summary() const {
    quiet_hdf5();
    const std::vector<Column> cols = summary_columns();
    const Layout l = layout_of(cols);
    Hid ds(H5Dopen2(static_cast<hid_t>(id_), "summary", H5P_DEFAULT), H5Dclose, "open /summary");
    Hid space(H5Dget_space(ds), H5Sclose, "read summary space");
    Hid file_type(H5Dget_type(ds), H5Tclose, "read summary type");
    hsize_t n = 0;
    H5Sget_simple_extent_dims(space, &n, nullptr);
    const std::uint64_t row_bytes = std::max<std::uint64_t>(1, H5Tget_size(file_type));
    // A Row holds a variant and a string per cell: reading n rows takes about this much.
    const std::uint64_t per_row = l.size + cols.size() * (sizeof(AttrValue) + 16);
    inspect::check_read_size(ds, n, n > UINT64_MAX / per_row ? UINT64_MAX : n * per_row, row_bytes, where("/summary"));
    std::vector<unsigned char> buf(l.size * n);
    Hid type(compound_type(cols), H5Tclose, "create summary type");
    if (n > 0 && H5Dread(ds, type, H5S_ALL, H5S_ALL, H5P_DEFAULT, buf.data()) < 0)
        throw H5Error(why(where("/summary") + ": cannot read the table"));
    std::vector<Row> rows(n);
    for (hsize_t r = 0; r < n; ++r)
        for (std::size_t c = 0; c < cols.size(); ++c) {
            const unsigned char* src = buf.data() + r * l.size + l.offsets[c];
            if (cols[c].type == Column::Type::f64) {
                double d;
                std::memcpy(&d, src, 8);
                rows[r].emplace_back(std::in_place_type<double>, d);
            } else if (cols[c].type == Column::Type::i64) {
                std::int64_t i;
                std::memcpy(&i, src, 8);
                rows[r].emplace_back(std::in_place_type<std::int64_t>, i);
            } else {
                const char* cs = reinterpret_cast<const char*>(src);
                rows[r].emplace_back(std::in_place_type<std::string>, cs, strnlen(cs, kSummaryStringLength));
            }
        }
    return rows;
}

void H5File::flush(bool wait_for_readers) {
    quiet_hdf5();
    const hid_t f = static_cast<hid_t>(id_);
    AtomicHandle* h = atomic_handle_of(f);
    if (h) h->wait_for_readers = wait_for_readers;
    const herr_t rc = H5Fflush(f, H5F_SCOPE_GLOBAL);
    if (h) h->wait_for_readers = true;
    if (h && h->file->failed())
        throw H5WriteError(h->file->error() + " (" + path_ + " keeps what its last complete flush wrote)");
    check(rc, "flush " + path_);
}

bool H5File::flush_deferred() const {
    quiet_hdf5();
    const AtomicHandle* h = atomic_handle_of(static_cast<hid_t>(id_));
    return h && h->deferred;
}

Attrs H5File::root_attrs() const { return attrs("/"); }

Attrs H5File::attrs(const std::string& object_path) const { return read_attrs(object_path, nullptr); }

Attrs H5File::attrs(const std::string& object_path, const std::vector<std::string>& only) const {
    return read_attrs(object_path, &only);
}

Attrs H5File::read_attrs(const std::string& object_path, const std::vector<std::string>* only) const {
    quiet_hdf5();
    const std::string at = where(object_path);
    if (object_path != "/" && !local_exists(static_cast<hid_t>(id_), object_path, path_))
        throw H5Error(at + ": no such object");
    const hid_t id = H5Oopen(static_cast<hid_t>(id_), object_path.c_str(), H5P_DEFAULT);
    if (id < 0) throw H5Error(why(at + ": cannot open it"));
    Hid obj(id, H5Oclose, "open " + object_path);
    std::vector<std::string> names;
    if (only) {
        for (const std::string& name : *only)
            if (H5Aexists(obj, name.c_str()) > 0) names.push_back(name);
    } else {
        // The names in the library's own order (H5Aiterate2, native order): opening them by
        // index on the name index sorted the attributes again for every one, most of the cost
        // of reading a run's 80 attributes. Their values are read after the walk.
        hsize_t next = 0;
        const auto collect = [](hid_t, const char* name, const H5A_info_t*, void* data) -> herr_t {
            auto& v = *static_cast<std::vector<std::string>*>(data);
            if (v.size() >= 100000) return 1;  // enough: no object of this program has so many
            v.emplace_back(name);
            return 0;
        };
        if (H5Aiterate2(obj, H5_INDEX_NAME, H5_ITER_NATIVE, &next, collect, &names) < 0)
            throw H5Error(why(at + ": cannot list its attributes"));
    }
    Attrs out;
    for (const std::string& name : names) {
        if (name.size() > 4096) throw H5Error(at + ": an attribute name of " + std::to_string(name.size()) + " bytes");
        Hid a(H5Aopen(obj, name.c_str(), H5P_DEFAULT), H5Aclose, "open attribute");
        AttrValue v = inspect::read_attr(a, at + " attribute '" + name + "'");
        check_attr(at, name, v);
        out[name] = std::move(v);
    }
    return out;
}

std::vector<double> H5File::read_array(const std::string& p, std::size_t* rows, std::size_t* cols,
                                       const ArrayExpect& expect) const {
    quiet_hdf5();
    const std::string at = where(p);
    H5O_info_t info;
    if (!local_exists(static_cast<hid_t>(id_), p, path_) ||
        H5Oget_info_by_name(static_cast<hid_t>(id_), p.c_str(), &info, H5P_DEFAULT) < 0)
        throw H5Error(at + ": no such dataset");
    if (info.type != H5O_TYPE_DATASET) throw H5Error(at + ": expected a dataset, found a group or another object");
    Hid ds(H5Dopen2(static_cast<hid_t>(id_), p.c_str(), H5P_DEFAULT), H5Dclose, "open dataset " + p);
    const inspect::Shape sh = inspect::numeric_shape(ds, at);
    const auto shape = [&] {
        return sh.rank == 1 ? "a 1-D array of " + std::to_string(sh.rows)
                            : "a 2-D array of " + std::to_string(sh.rows) + " x " + std::to_string(sh.cols);
    };
    if (expect.rank != 0 && expect.rank != sh.rank)
        throw H5Error(at + ": expected a " + std::to_string(expect.rank) + "-D dataset, found " + shape());
    const std::string because = expect.why_rows.empty() ? "one per sample time" : expect.why_rows;
    if (expect.rows != static_cast<std::size_t>(-1) && expect.rows != sh.rows)
        throw H5Error(at + ": expected " + std::to_string(expect.rows) + " rows (" + because + "), found " + shape());
    if (expect.max_rows != static_cast<std::size_t>(-1) && sh.rows > expect.max_rows)
        throw H5Error(at + ": expected at most " + std::to_string(expect.max_rows) + " rows (" + because + "), found " +
                      shape());
    if (expect.cols != static_cast<std::size_t>(-1) && sh.rank == 2 && sh.cols != expect.cols)
        throw H5Error(at + ": expected " + std::to_string(expect.cols) + " columns, found " + shape());
    if (sh.cols < expect.min_cols)
        throw H5Error(at + ": expected at least " + std::to_string(expect.min_cols) + " column(s), found " + shape());
    std::vector<double> data(sh.rows * sh.cols);
    if (!data.empty() && H5Dread(ds, H5T_NATIVE_DOUBLE, H5S_ALL, H5S_ALL, H5P_DEFAULT, data.data()) < 0)
        throw H5Error(why(at + ": cannot read it"));
    if (rows) *rows = sh.rows;
    if (cols) *cols = sh.cols;
    return data;
}

}  // namespace snake::out
