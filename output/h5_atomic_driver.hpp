// The HDF5 virtual file driver of every file snakesweep opens: HDF5's bytes go through an
// AtomicFile (output/atomic_file.hpp), so each H5Fflush is one atomic, durable commit, and
// a file killed at any instant opens as it was at its last flush. The files are plain
// HDF5 (no driver information in the superblock): h5py and h5dump read them as usual.
//
// Errors: reports through HDF5's error stack and atomic_driver_error(); throws nothing
// across the C driver callbacks.
#pragma once

#include <string>

namespace snake::out {

class AtomicFile;

/// What an open file's driver shares with its H5File.
struct AtomicHandle {
    AtomicFile* file = nullptr;
    /// H5Fflush waits for readers to close the file (else the commit is deferred to the
    /// next flush while a reader holds it). Closing the file always waits.
    bool wait_for_readers = true;
    /// The last flush was deferred (a reader held the file).
    bool deferred = false;
};

/// A new file-access list with the atomic driver (the caller closes it).
long long atomic_fapl();  // hid_t

/// The driver's handle of an open HDF5 file (nullptr if the file uses another driver).
AtomicHandle* atomic_handle_of(long long file);  // hid_t

/// The driver's last error message on this thread ("" if none): what and where, for
/// messages that HDF5's own error stack would bury.
std::string atomic_driver_error();

}  // namespace snake::out
