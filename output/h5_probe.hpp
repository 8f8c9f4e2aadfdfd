// Private to output/: a damaged file's metadata read first in a child process. The HDF5
// library (Debian 12: 1.10.8) has bugs that crash it on some byte-damaged files, below
// anything the reading layer can check (a fuzzer finds them: docs/validation/fuzzing.md; e.g. a global
// heap object whose length runs past its collection, read by H5HG_read when a
// variable-length string attribute is read). The probe forks, opens the file read-only and
// reads the attributes of the root and of /summary, then of every object in name order up to
// 8,000 objects (about 570 runs of a sweep; 0.6 s), and every dataset's type and shape; a
// crash (or a hang) is then the child's, and the file is refused as damaged instead of
// killing the command. Data chunks are not read by the probe, nor a larger file's later runs.
//
// Errors: throws nothing: a file the probe cannot read is the returned reason; a probe that
// cannot fork reads nothing and returns "".
#pragma once

#include <string>

namespace snake::out {

/// "" if a child process could read every attribute, type and shape of `path` (or could not
/// open it at all: the parent's checks then speak), else what happened to it ("the HDF5
/// library crashed reading its metadata (signal 11)"). Skipped ("") in a process started by
/// mpirun (fork is not for MPI processes) and when SNAKESWEEP_NO_PROBE is set (to fuzz the
/// reading layer itself). A file this process probed before and that has not changed since
/// (device, inode, size, modification and change times) is not probed again.
std::string probe_metadata(const std::string& path);

/// probe_metadata with the child given at most `limit_ms` milliseconds (probe_metadata: 30 s)
/// before it is killed and the file taken as one that hangs the library.
std::string probe_metadata_within(const std::string& path, long limit_ms);

/// `path` was just written and closed by this process (output/h5_file.cpp: a file it created,
/// or opened for writing after probing it): its metadata is the library's own writing, so
/// probe_metadata does not probe it again while it is unchanged.
void remember_written(const std::string& path);

/// How many child processes probe_metadata has started in this process (for its tests).
long probes_started();

}  // namespace snake::out
