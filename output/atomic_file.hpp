// A file whose changes become durable all at once or not at all (the storage under every
// HDF5 file snakesweep writes; docs/output.md, "Guarantees").
//
// Writes go to memory (a map of pending extents over the file as it was at the last
// commit). commit() makes them durable with a rollback journal, as SQLite's DELETE mode:
//   1. the original bytes of every region the commit overwrites or truncates away, and the
//      original size, are written to "<path>-journal" with a checksum, and fsynced;
//   2. the pending extents are written to the file, its size set, and the file fsynced;
//   3. the journal is deleted (the commit point), and the directory fsynced.
// A process killed anywhere in 1-3 leaves either no journal (the commit is whole), an
// incomplete journal (the file is untouched), or a complete "hot" journal, which the next
// open rolls back: the file is then exactly as it was at the previous commit.
//
// Readers hold a shared flock on the file while open; a commit writes under an exclusive
// one. A writer never waits for readers unless asked: commit(false) keeps its changes
// pending (they go with the next commit) while a reader holds the file. One writer per
// file is the caller's rule (sweeps/file/writer_lock.hpp).
//
// Errors: IoError (below) for every failed write, fsync or rename, naming the file and the
// reason; the file is then as it was at the last commit.
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake::out {

class IoError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

/// "<path>-journal".
std::string journal_path(const std::string& path);

/// Rolls back the hot journal of `path` if there is one (a writer died inside a commit),
/// or deletes an incomplete one. Returns true if it rolled back. Takes the file's
/// exclusive lock while it does so. Throws IoError if it cannot.
bool recover_journal(const std::string& path);

class AtomicFile {
public:
    enum class Mode {
        read,    ///< read-only; waits for a commit in progress, then holds a shared lock
        write,   ///< an existing file, read-write
        create,  ///< a new file, or an existing one logically emptied (restored if never committed)
    };
    /// Opens `path`, first rolling back a hot journal. Throws IoError.
    AtomicFile(const std::string& path, Mode mode);
    ~AtomicFile();  // uncommitted changes are dropped
    AtomicFile(const AtomicFile&) = delete;
    AtomicFile& operator=(const AtomicFile&) = delete;

    /// Size in bytes, pending changes included.
    std::uint64_t size() const { return size_; }
    void read(std::uint64_t offset, std::size_t bytes, void* out) const;
    void write(std::uint64_t offset, std::size_t bytes, const void* data);
    void truncate(std::uint64_t size);

    /// Makes every pending change durable at once. wait_for_readers = false: if a reader
    /// holds the file, leaves the changes pending and returns false. Returns true when
    /// committed (or nothing was pending). Throws IoError on a write error, after which the
    /// file on disk is as at the previous commit and this object is failed().
    bool commit(bool wait_for_readers);
    /// Bytes held in memory for the next commit.
    std::size_t pending_bytes() const { return pending_bytes_; }

    /// After a failed commit every later write is dropped and error() says why.
    bool failed() const { return !error_.empty(); }
    const std::string& error() const { return error_; }
    const std::string& path() const { return path_; }
    bool writable() const { return mode_ != Mode::read; }
    /// Device and inode (for "is this the same file").
    std::uint64_t device() const { return dev_; }
    std::uint64_t inode() const { return ino_; }

private:
    struct Range {
        std::uint64_t offset, bytes;
    };
    std::vector<Range> regions_to_restore() const;
    void write_journal(const std::vector<Range>& regions);
    void apply();
    void discard_pending();

    std::string path_;
    Mode mode_;
    int fd_ = -1;
    std::uint64_t dev_ = 0, ino_ = 0;
    std::uint64_t disk_size_ = 0;  ///< the file's size at the last commit
    std::uint64_t low_water_ = 0;  ///< disk bytes at or above this are gone (truncated)
    std::uint64_t size_ = 0;       ///< size after the next commit
    std::map<std::uint64_t, std::vector<unsigned char>> pending_;  ///< offset -> bytes, disjoint
    std::size_t pending_bytes_ = 0;
    std::string error_;
};

}  // namespace snake::out
