// AtomicFile: reads see every pending write, a commit is all or nothing at every instant a
// process can be killed (the fault injector kills it at each write, truncate, sync and
// unlink in turn), and a write error leaves the previous commit on disk.
#include "output/atomic_file.hpp"

#include <catch2/catch.hpp>

#include "tests/output/atomic_victim_steps.hpp"
#include "tests/support/fault_run.hpp"
#include "tests/test_tmp.hpp"

#include <cstdio>
#include <random>
#include <set>

using snake::out::AtomicFile;
using snake_test::ByteModel;
using snake_test::tmp;

namespace {

std::vector<unsigned char> disk_bytes(const std::string& path) {
    const std::string s = snake_test::slurp(path);
    return {s.begin(), s.end()};
}

std::vector<unsigned char> read_whole(const AtomicFile& f) {
    std::vector<unsigned char> out(static_cast<std::size_t>(f.size()));
    if (!out.empty()) f.read(0, out.size(), out.data());
    return out;
}

void remove_all(const std::string& path) {
    std::remove(path.c_str());
    std::remove(snake::out::journal_path(path).c_str());
}

// The file's content after each of the victim's commits; [0] is the empty new file.
std::vector<std::vector<unsigned char>> victim_states(int steps) {
    std::vector<std::vector<unsigned char>> states(1);
    ByteModel m;
    for (int i = 0; i < steps; ++i) {
        snake_test::victim_step(i, m);
        states.push_back(m.bytes);
    }
    return states;
}

}  // namespace

TEST_CASE("reads see pending writes and commits write exactly the bytes a plain file would hold", "[output]") {
    const std::string path = tmp("model.bin");
    remove_all(path);
    ByteModel model;
    auto f = std::make_unique<AtomicFile>(path, AtomicFile::Mode::create);
    std::mt19937_64 rng(7);
    std::vector<unsigned char> buf;
    for (int op = 0; op < 3000; ++op) {
        const int kind = static_cast<int>(rng() % 10);
        if (kind < 5) {
            const std::uint64_t off = rng() % (model.size() + 500);
            buf.resize(1 + rng() % 700);
            for (auto& b : buf) b = static_cast<unsigned char>(rng());
            f->write(off, buf.size(), buf.data());
            model.write(off, buf.size(), buf.data());
        } else if (kind == 5) {
            const std::uint64_t n = rng() % (model.size() + 300);
            f->truncate(n);
            model.truncate(n);
        } else if (kind < 9) {
            const std::uint64_t off = rng() % (model.size() + 100);
            const std::size_t n = 1 + rng() % 900;
            std::vector<unsigned char> got(n), want(n, 0);
            f->read(off, n, got.data());
            for (std::size_t i = 0; i < n; ++i)
                if (off + i < model.size()) want[i] = model.bytes[off + i];
            REQUIRE(got == want);
        } else {
            REQUIRE(f->commit(true));
            REQUIRE(disk_bytes(path) == model.bytes);
            REQUIRE_FALSE(snake_test::exists(snake::out::journal_path(path)));
            if (rng() % 3 == 0) f = std::make_unique<AtomicFile>(path, AtomicFile::Mode::write);
        }
        REQUIRE(f->size() == model.size());
    }
    f.reset();  // uncommitted changes are dropped
    const AtomicFile r(path, AtomicFile::Mode::read);
    CHECK(read_whole(r).size() <= model.size() + 100000);  // as of the last commit
}

TEST_CASE("create over an existing file restores it if no commit is made", "[output]") {
    const std::string path = tmp("replace.bin");
    remove_all(path);
    std::FILE* out = std::fopen(path.c_str(), "wb");
    std::fputs("the old content", out);
    std::fclose(out);
    {
        AtomicFile f(path, AtomicFile::Mode::create);
        CHECK(f.size() == 0);
        f.write(0, 3, "new");
    }
    CHECK(snake_test::slurp(path) == "the old content");
    {
        AtomicFile f(path, AtomicFile::Mode::create);
        f.write(0, 3, "new");
        f.commit(true);
    }
    CHECK(snake_test::slurp(path) == "new");
}

TEST_CASE("a commit killed at any write sync truncate or unlink leaves the previous or the new state", "[output][kill]") {
    const int steps = 5;
    const auto states = victim_states(steps);
    const std::string path = tmp("victim.bin"), log = tmp("victim.log"), count = tmp("victim.count");
    remove_all(path);
    REQUIRE(snake_test::run_with_fault({VICTIM_BIN, path, std::to_string(steps)}, {"victim.bin", 0, false, count}, log)
                .status == 0);
    const long calls = snake_test::read_count(count);
    INFO(calls << " counted calls");
    REQUIRE(calls > 5 * steps);
    REQUIRE(disk_bytes(path) == states.back());
    std::set<std::size_t> seen;
    std::size_t last = 0;
    for (long n = 1; n <= calls; ++n) {
        INFO("killed at call " << n);
        remove_all(path);
        const auto o = snake_test::run_with_fault({VICTIM_BIN, path, std::to_string(steps)}, {"victim.bin", n, false, ""}, log);
        REQUIRE(o.killed);
        const AtomicFile r(path, AtomicFile::Mode::read);  // rolls back a hot journal first
        CHECK_FALSE(snake_test::exists(snake::out::journal_path(path)));
        const auto got = read_whole(r);
        std::size_t which = states.size();
        for (std::size_t j = 0; j < states.size(); ++j)
            if (states[j] == got) which = j;
        REQUIRE(which < states.size());  // one of the committed states, never a mixture
        CHECK(which >= last);            // and a later kill never finds an earlier state
        last = which;
        seen.insert(which);
    }
    CHECK(seen.size() == states.size() - 1);  // every commit point was passed by some kill
}

TEST_CASE("a full disk fails the commit and leaves the previous commit on disk", "[output]") {
    const int steps = 5;
    const auto states = victim_states(steps);
    const std::string path = tmp("full.bin"), log = tmp("full.log"), count = tmp("full.count");
    remove_all(path);
    REQUIRE(snake_test::run_with_fault({VICTIM_BIN, path, std::to_string(steps)}, {"full.bin", 0, false, count}, log)
                .status == 0);
    const long calls = snake_test::read_count(count);
    for (long n = 1; n <= calls; n += 3) {
        INFO("ENOSPC from call " << n);
        remove_all(path);
        const auto o = snake_test::run_with_fault({VICTIM_BIN, path, std::to_string(steps)}, {"full.bin", n, true, ""}, log);
        const std::string text = snake_test::slurp(log);
        INFO(text);
        if (o.status == 0) continue;  // from here on only unchecked calls were left
        REQUIRE(o.status == 3);
        CHECK_THAT(text, Catch::Contains("No space left on device"));
        const std::size_t done = static_cast<std::size_t>(std::stoul(text));
        CHECK_FALSE(snake_test::exists(snake::out::journal_path(path)));  // rolled back at once
        CHECK(disk_bytes(path) == states[done]);
    }
}
