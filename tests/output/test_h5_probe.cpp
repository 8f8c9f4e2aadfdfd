// The metadata probe (output/h5_probe.hpp): a damaged file's crash stays in a child process,
// and a file is probed once while it is unchanged, never skipped after it changed.
#include "output/h5_probe.hpp"

#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/test_tmp.hpp"

#include <fcntl.h>
#include <sys/stat.h>

#include <chrono>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <string>

using namespace snake::out;
using snake_test::tmp;

namespace {

const std::string kCrash = std::string(SNAKESWEEP_SOURCE_DIR) + "/tests/data/hdf5_global_heap_crash.h5";

std::string bytes_of(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// A small valid sweep file, written (and so remembered) by this process.
std::string good_file(const std::string& name) {
    const std::string path = tmp(name);
    std::remove(path.c_str());
    H5File f = H5File::create(path, {{"config", std::string("k = 2")}},
                              {{"run_id", Column::Type::i64, "", "the run"}});
    f.close();
    return path;
}

// Writes `content` into `path` in place (the same inode), then sets its times back to `st`'s.
void overwrite_keeping_mtime(const std::string& path, const std::string& content, const struct stat& st) {
    std::ofstream(path, std::ios::binary | std::ios::in | std::ios::out) << content;
    const struct timespec times[2] = {st.st_atim, st.st_mtim};
    REQUIRE(::utimensat(AT_FDCWD, path.c_str(), times, 0) == 0);
}

}  // namespace

TEST_CASE("the probe refuses a file that crashes the library, and probes it again after every change", "[output]") {
    REQUIRE_THAT(probe_metadata(kCrash), Catch::Contains("crashed reading its metadata"));
    // the same bytes under another name, again and again: refused each time (a crash is not remembered)
    const std::string copy = tmp("probe_crash_copy.h5");
    std::ofstream(copy, std::ios::binary) << bytes_of(kCrash);
    for (int i = 0; i < 2; ++i) CHECK_THAT(probe_metadata(copy), Catch::Contains("the file is damaged"));

    // a file written by this process is not probed again while unchanged
    const std::string good = good_file("probe_good.h5");
    const long before = probes_started();
    CHECK(probe_metadata(good).empty());
    CHECK(probe_metadata(good).empty());
    CHECK(probes_started() == before);
    CHECK_NOTHROW(H5File::open(good, false));
    CHECK(probes_started() == before);

    // replaced in place by the crashing bytes with its modification time set back: the change
    // time tells, the probe runs and refuses it
    struct stat st;
    REQUIRE(::stat(good.c_str(), &st) == 0);
    overwrite_keeping_mtime(good, bytes_of(kCrash), st);
    CHECK_THAT(probe_metadata(good), Catch::Contains("the file is damaged"));
    CHECK(probes_started() == before + 1);
    CHECK_THROWS_WITH(H5File::open(good, false), Catch::Contains("the HDF5 library crashed"));
}

TEST_CASE("a file this process did not write is probed once while it is unchanged", "[output]") {
    const std::string good = good_file("probe_foreign_src.h5"), foreign = tmp("probe_foreign.h5");
    std::remove(foreign.c_str());
    std::ofstream(foreign, std::ios::binary) << bytes_of(good);  // copied bytes: not written by the library here
    const long before = probes_started();
    CHECK(probe_metadata(foreign).empty());
    CHECK(probes_started() == before + 1);
    CHECK(probe_metadata(foreign).empty());
    CHECK(probes_started() == before + 1);
    std::ofstream(foreign, std::ios::binary | std::ios::app) << '\0';  // one byte more: another file
    CHECK(probe_metadata(foreign).empty());
    CHECK(probes_started() == before + 2);
}

TEST_CASE("a probe that does not finish in its time is killed and the file refused as one that hangs the library", "[output]") {
    // a FIFO nobody writes: the child's open blocks as a looping library would
    const std::string fifo = tmp("probe_hang.fifo");
    std::remove(fifo.c_str());
    REQUIRE(::mkfifo(fifo.c_str(), 0600) == 0);
    const long before = probes_started();
    const auto t0 = std::chrono::steady_clock::now();
    const std::string why = probe_metadata_within(fifo, 300);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    CHECK_THAT(why, Catch::Contains("did not finish reading its metadata in 300 ms"));
    CHECK(probes_started() == before + 1);
    CHECK(seconds >= 0.29);
    CHECK(seconds < 10);  // killed at its limit, not waited for
    // a file that ends in its time: nothing found, and the wait ends with the child
    const std::string good = good_file("probe_in_time_src.h5"), copy = tmp("probe_in_time.h5");
    std::remove(copy.c_str());
    std::ofstream(copy, std::ios::binary) << bytes_of(good);
    CHECK(probe_metadata_within(copy, 10000).empty());
    CHECK(probes_started() == before + 2);
    std::remove(fifo.c_str());
}
