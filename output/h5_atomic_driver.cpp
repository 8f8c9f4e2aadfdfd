#include "output/h5_atomic_driver.hpp"

#include "output/atomic_file.hpp"
#include "output/run_data.hpp"

#include <hdf5.h>

#include <algorithm>
#include <cstdint>
#include <mutex>
#include <new>

namespace snake::out {

namespace {

// HDF5 asks a driver for its state through a struct that begins with H5FD_t.
struct Driver {
    H5FD_t pub;  // filled by the library; must come first
    AtomicFile* file = nullptr;
    AtomicHandle handle;
    haddr_t eoa = 0;
};

// The driver keeps large pending commits in memory only up to this size; a flush beyond it
// waits for readers rather than deferring (docs/output.md).
constexpr std::size_t kMaxDeferredBytes = std::size_t{256} << 20;

thread_local std::string g_last_error;

herr_t fail(const char* func, H5E_major_t major, H5E_minor_t minor, const std::string& msg) {
    g_last_error = msg;
    H5Epush2(H5E_DEFAULT, __FILE__, func, __LINE__, H5E_ERR_CLS, major, minor, "%s", msg.c_str());
    return -1;
}

Driver* as(H5FD_t* f) { return reinterpret_cast<Driver*>(f); }
const Driver* as(const H5FD_t* f) { return reinterpret_cast<const Driver*>(f); }

H5FD_t* d_open(const char* name, unsigned flags, hid_t, haddr_t maxaddr) {
    if (maxaddr == 0 || maxaddr == HADDR_UNDEF) maxaddr = static_cast<haddr_t>(INT64_MAX);
    try {
        AtomicFile::Mode mode = AtomicFile::Mode::read;
        if (flags & H5F_ACC_RDWR) {
            mode = (flags & (H5F_ACC_TRUNC | H5F_ACC_CREAT)) ? AtomicFile::Mode::create : AtomicFile::Mode::write;
            if ((flags & H5F_ACC_EXCL) && file_exists(name)) {
                fail("atomic_open", H5E_FILE, H5E_FILEEXISTS, std::string(name) + " exists");
                return nullptr;
            }
        }
        auto* d = new Driver;
        try {
            d->file = new AtomicFile(name, mode);
        } catch (...) {
            delete d;
            throw;
        }
        d->handle.file = d->file;
        return &d->pub;
    } catch (const std::exception& e) {
        fail("atomic_open", H5E_FILE, H5E_CANTOPENFILE, e.what());
        return nullptr;
    }
}

herr_t d_close(H5FD_t* f) {
    Driver* d = as(f);
    delete d->file;
    delete d;
    return 0;
}

int d_cmp(const H5FD_t* a, const H5FD_t* b) {
    const AtomicFile &x = *as(a)->file, &y = *as(b)->file;
    if (x.device() != y.device()) return x.device() < y.device() ? -1 : 1;
    if (x.inode() != y.inode()) return x.inode() < y.inode() ? -1 : 1;
    return 0;
}

herr_t d_query(const H5FD_t*, unsigned long* flags) {
    if (flags)
        *flags = H5FD_FEAT_AGGREGATE_METADATA | H5FD_FEAT_ACCUMULATE_METADATA | H5FD_FEAT_DATA_SIEVE |
                 H5FD_FEAT_AGGREGATE_SMALLDATA | H5FD_FEAT_DEFAULT_VFD_COMPATIBLE;
    return 0;
}

haddr_t d_get_eoa(const H5FD_t* f, H5FD_mem_t) { return as(f)->eoa; }
herr_t d_set_eoa(H5FD_t* f, H5FD_mem_t, haddr_t addr) {
    as(f)->eoa = addr;
    return 0;
}
haddr_t d_get_eof(const H5FD_t* f, H5FD_mem_t) { return static_cast<haddr_t>(as(f)->file->size()); }

herr_t d_get_handle(H5FD_t* f, hid_t, void** handle) {
    *handle = &as(f)->handle;
    return 0;
}

herr_t d_read(H5FD_t* f, H5FD_mem_t, hid_t, haddr_t addr, size_t size, void* buf) {
    try {
        as(f)->file->read(addr, size, buf);
        return 0;
    } catch (const std::exception& e) {
        return fail("atomic_read", H5E_IO, H5E_READERROR, e.what());
    }
}

herr_t d_write(H5FD_t* f, H5FD_mem_t, hid_t, haddr_t addr, size_t size, const void* buf) {
    try {
        as(f)->file->write(addr, size, buf);
        return 0;
    } catch (const std::exception& e) {
        return fail("atomic_write", H5E_IO, H5E_WRITEERROR, e.what());
    }
}

// The end of every H5Fflush and of H5Fclose: the commit.
herr_t d_flush(H5FD_t* f, hid_t, hbool_t closing) {
    Driver* d = as(f);
    if (d->file->failed()) return 0;  // reported once; the file stays as at its last commit
    try {
        const bool wait = closing || d->handle.wait_for_readers || d->file->pending_bytes() > kMaxDeferredBytes;
        d->handle.deferred = !d->file->commit(wait);
        return 0;
    } catch (const std::exception& e) {
        return fail("atomic_flush", H5E_IO, H5E_WRITEERROR, e.what());
    }
}

herr_t d_truncate(H5FD_t* f, hid_t, hbool_t) {
    Driver* d = as(f);
    if (d->file->writable() && d->eoa != d->file->size()) d->file->truncate(d->eoa);
    return 0;
}

H5FD_class_t make_class() {
    H5FD_class_t c{};
    c.name = "snakesweep-atomic";
    c.maxaddr = static_cast<haddr_t>(INT64_MAX);
    c.fc_degree = H5F_CLOSE_WEAK;
    c.open = d_open;
    c.close = d_close;
    c.cmp = d_cmp;
    c.query = d_query;
    c.get_eoa = d_get_eoa;
    c.set_eoa = d_set_eoa;
    c.get_eof = d_get_eof;
    c.get_handle = d_get_handle;
    c.read = d_read;
    c.write = d_write;
    c.flush = d_flush;
    c.truncate = d_truncate;
    const H5FD_mem_t map[H5FD_MEM_NTYPES] = H5FD_FLMAP_DICHOTOMY;
    for (int i = 0; i < H5FD_MEM_NTYPES; ++i) c.fl_map[i] = map[i];
    return c;
}

hid_t driver_id() {
    static const H5FD_class_t cls = make_class();
    static hid_t id = -1;
    static std::once_flag once;
    std::call_once(once, [] { id = H5FDregister(&cls); });
    return id;
}

}  // namespace

long long atomic_fapl() {
    g_last_error.clear();
    const hid_t fapl = H5Pcreate(H5P_FILE_ACCESS);
    if (fapl < 0) return -1;
    // HDF5's metadata cache grows to 32 MB by default; a sweep writer touches little at a
    // time, so a small cache keeps its memory flat over any number of runs.
    H5AC_cache_config_t cfg;
    cfg.version = H5AC__CURR_CACHE_CONFIG_VERSION;
    if (H5Pget_mdc_config(fapl, &cfg) >= 0) {
        cfg.set_initial_size = true;
        cfg.initial_size = std::size_t{1} << 20;
        cfg.max_size = std::size_t{4} << 20;
        cfg.min_size = std::min(cfg.min_size, cfg.initial_size);
        H5Pset_mdc_config(fapl, &cfg);
    }
    if (H5Pset_driver(fapl, driver_id(), nullptr) < 0) {
        H5Pclose(fapl);
        return -1;
    }
    return fapl;
}

AtomicHandle* atomic_handle_of(long long file) {
    const hid_t f = static_cast<hid_t>(file);
    const hid_t fapl = H5Fget_access_plist(f);
    if (fapl < 0) return nullptr;
    const bool ours = H5Pget_driver(fapl) == driver_id();
    void* handle = nullptr;
    const herr_t rc = ours ? H5Fget_vfd_handle(f, fapl, &handle) : -1;
    H5Pclose(fapl);
    return rc < 0 ? nullptr : static_cast<AtomicHandle*>(handle);
}

std::string atomic_driver_error() { return g_last_error; }

}  // namespace snake::out
