// Every file and directory snakesweep writes goes through here (docs/output.md, "Outputs").
//
//   check_output   an output is refused (bad input, exit 2) before anything is written when
//                  it is "" or "-", its directory is missing or read-only, it exists and is
//                  not a regular file (a directory for a directory output: never a device or
//                  a pipe), it is any input (by device and inode: also through a symlink or
//                  a hard link), or, for a directory, an input or the working directory lies
//                  inside it.
//   OutputFile     a file written whole or not at all: a fresh temporary beside it (created
//                  with O_CREAT|O_EXCL|O_NOFOLLOW under a random name, never one that could
//                  already be a user's file or a symlink), every write checked, fsynced,
//                  then renamed over the output (a symlink there is replaced, not followed).
//                  Destroyed uncommitted, it removes its own temporary and nothing else.
//   OutputDir      a directory likewise: a fresh private temporary directory (mkdtemp), which
//                  replaces the output on commit; an existing output is replaced only if it
//                  is empty or holds the writer's marker file (an earlier report).
//   finish_stdout  standard output flushed and checked before exit.
//
// Errors: OutputRefused (an output that may not be written: bad input, nothing written) and
// IoError (a write that failed: the output as it was before), as each function says.
#pragma once

#include "output/atomic_file.hpp"

#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

namespace snake::out {

/// An output that may not be written: bad input (exit status 2); nothing was written.
class OutputRefused : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

enum class OutputKind { file, directory };

/// "" if `output` may be written, else why not (see the file comment).
std::string output_problem(const std::string& output, const std::vector<std::string>& inputs,
                           OutputKind kind = OutputKind::file);
/// Throws OutputRefused with output_problem() unless it is "".
void check_output(const std::string& output, const std::vector<std::string>& inputs,
                  OutputKind kind = OutputKind::file);

/// check_output, and the one rule of every command's outputs: an existing `output` needs
/// `force` ("X exists (use --force to overwrite)"), and it is none of `others`, the command's
/// other outputs (the same path, or the same file through a link): two outputs are never one
/// file. Throws OutputRefused.
void check_new_output(const std::string& output, const std::vector<std::string>& inputs, bool force,
                      const std::vector<std::string>& others = {});

class OutputFile {
public:
    /// Checks `path` against `inputs` (throws OutputRefused) and creates its temporary
    /// (throws IoError).
    OutputFile(std::string path, const std::vector<std::string>& inputs);
    ~OutputFile();
    OutputFile(const OutputFile&) = delete;
    OutputFile& operator=(const OutputFile&) = delete;

    /// Text for the file, held in memory until commit().
    std::ostream& stream() { return text_; }
    /// The temporary's path, for writers that open it by name (HDF5); it exists, empty.
    const std::string& temp() const { return temp_; }
    const std::string& path() const { return path_; }
    /// Writes the streamed text (if any) with checked writes, fsyncs and closes the
    /// temporary, renames it to path() and fsyncs the directory. Throws IoError (exit 1);
    /// the output is then as it was before.
    void commit();

private:
    std::string path_, temp_;
    int fd_ = -1;
    std::ostringstream text_;
    bool committed_ = false;
};

class OutputDir {
public:
    /// Checks `path` (a directory output) against `inputs`, and that an existing one is empty
    /// or holds `marker`; creates a fresh temporary directory beside it.
    OutputDir(std::string path, const std::vector<std::string>& inputs, std::string marker);
    ~OutputDir();
    OutputDir(const OutputDir&) = delete;
    OutputDir& operator=(const OutputDir&) = delete;

    const std::string& temp() const { return temp_; }
    const std::string& path() const { return path_; }
    /// Writes `text` to temp()/name (name may hold one directory level that exists), checked
    /// and fsynced; returns its size. Throws IoError.
    std::size_t write(const std::string& name, const std::string& text);
    /// Replaces path() by the temporary: an earlier output is moved aside first and removed
    /// after (it held the marker or nothing). Throws IoError / OutputRefused.
    void commit();

private:
    std::string path_, temp_, marker_;
    bool committed_ = false;
};


/// Writes all of `bytes` to `fd` (retrying short writes and EINTR); throws IoError naming `what`.
void write_fully(int fd, const char* bytes, std::size_t n, const std::string& what);

/// Flushes standard output and reports whether everything written to it arrived: "" if so,
/// else the reason ("No space left on device"). A closed pipe (EPIPE) reads as "": the
/// reader stopped, as with `| head`, which Unix tools take quietly.
std::string finish_stdout();

}  // namespace snake::out
