// The one output helper (output/output_file.hpp): never over an input, side files created
// exclusively, write errors seen, nothing half-written, nothing deleted that it did not make.
#include "output/output_file.hpp"

#include "output/h5_file.hpp"
#include "tests/test_tmp.hpp"

#include <catch2/catch.hpp>

#include <dirent.h>
#include <sys/resource.h>
#include <unistd.h>

#include <csignal>
#include <filesystem>
#include <fstream>

using namespace snake::out;
using snake_test::exists;
using snake_test::slurp;
using snake_test::tmp;
namespace fs = std::filesystem;

namespace {

void put(const std::string& path, const std::string& text) { std::ofstream(path) << text; }

// Names in `dir` that start with '.' (the helper's temporaries).
std::vector<std::string> hidden_in(const std::string& dir) {
    std::vector<std::string> out;
    for (const auto& e : fs::directory_iterator(dir))
        if (e.path().filename().string()[0] == '.') out.push_back(e.path().filename().string());
    return out;
}

std::string fresh_dir(const std::string& name) {
    const std::string d = tmp(name);
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
}

}  // namespace

TEST_CASE("an output file appears whole on commit and not at all without it", "[output]") {
    const std::string d = fresh_dir("of_whole"), out = d + "/table.csv";
    {
        OutputFile f(out, {});
        f.stream() << "a,b\n1,2\n";
        CHECK(exists(f.temp()));
        CHECK(f.temp() != out + ".partial");  // a fresh random name, never a guessable one
        CHECK(!exists(out));
    }  // not committed: its temporary goes, nothing else appears
    CHECK(!exists(out));
    CHECK(hidden_in(d).empty());
    {
        OutputFile f(out, {});
        f.stream() << "a,b\n1,2\n";
        f.commit();
    }
    CHECK(slurp(out) == "a,b\n1,2\n");
    CHECK(hidden_in(d).empty());
}

TEST_CASE("an output that is an input is refused, by name, symlink or hard link", "[output]") {
    const std::string d = fresh_dir("of_input"), in = d + "/in.h5";
    put(in, "precious");
    fs::create_symlink(in, d + "/link.h5");
    fs::create_hard_link(in, d + "/hard.h5");
    for (const std::string& out : {in, d + "/link.h5", d + "/hard.h5", d + "/./in.h5"}) {
        CHECK_THROWS_AS(OutputFile(out, {in}), OutputRefused);
        CHECK_THAT(output_problem(out, {in}), Catch::Contains("is the input"));
    }
    CHECK(slurp(in) == "precious");
    CHECK(hidden_in(d).empty());
}

TEST_CASE("outputs that are no file to write are refused", "[output]") {
    const std::string d = fresh_dir("of_kinds");
    CHECK_THAT(output_problem("", {}), Catch::Contains("empty"));
    CHECK_THAT(output_problem("-", {}), Catch::Contains("standard output"));
    CHECK_THAT(output_problem("/dev/null", {}), Catch::Contains("not a regular file"));
    CHECK_THAT(output_problem(d, {}), Catch::Contains("is a directory"));
    CHECK_THAT(output_problem(d + "/no/such/x.csv", {}), Catch::Contains("does not exist"));
    CHECK(output_problem(d + "/new.csv", {}).empty());
}

TEST_CASE("a symlink at the output is replaced and its target left alone", "[output]") {
    const std::string d = fresh_dir("of_symlink"), victim = d + "/victim.txt", out = d + "/out.csv";
    put(victim, "the user's file");
    fs::create_symlink(victim, out);
    // and a side-file name a careless tool would use, planted as a symlink to the victim
    fs::create_symlink(victim, out + ".partial");
    OutputFile f(out, {});
    f.stream() << "new\n";
    f.commit();
    CHECK(slurp(victim) == "the user's file");
    CHECK(!fs::is_symlink(out));
    CHECK(slurp(out) == "new\n");
    CHECK(fs::is_symlink(out + ".partial"));  // not ours: left as it was
}

TEST_CASE("a write error leaves the output as it was and says why", "[output]") {
    const std::string d = fresh_dir("of_full"), out = d + "/big.csv";
    put(out, "the earlier table\n");
    // A file-size limit makes writes fail as a full disk does (EFBIG instead of ENOSPC).
    std::signal(SIGXFSZ, SIG_IGN);
    rlimit old{};
    getrlimit(RLIMIT_FSIZE, &old);
    rlimit small = old;
    small.rlim_cur = 4096;
    REQUIRE(setrlimit(RLIMIT_FSIZE, &small) == 0);
    std::string error;
    try {
        OutputFile f(out, {});
        f.stream() << std::string(100000, 'x');
        f.commit();
    } catch (const IoError& e) {
        error = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    CHECK_THAT(error, Catch::Contains("cannot write " + out) && Catch::Contains("large"));
    CHECK(slurp(out) == "the earlier table\n");
    CHECK(hidden_in(d).empty());
}

TEST_CASE("an HDF5 file written through its temporary appears only when committed", "[output]") {
    const std::string d = fresh_dir("of_h5"), out = d + "/run.h5";
    const std::vector<Column> cols = {{"run_id", Column::Type::i64, "", "the run"}};
    {
        OutputFile f(out, {});
        H5File::create(f.temp(), {}, cols);
    }
    CHECK(!exists(out));
    CHECK(hidden_in(d).empty());
    {
        OutputFile f(out, {});
        H5File::create(f.temp(), {}, cols);
        f.commit();
    }
    CHECK_NOTHROW(H5File::open(out, false));
    CHECK(hidden_in(d).empty());
}

TEST_CASE("an output directory replaces only an empty one or an earlier one of its own", "[output]") {
    const std::string d = fresh_dir("of_dir"), rep = d + "/rep", in = d + "/in.h5";
    put(in, "input");
    {
        OutputDir o(rep, {in}, ".marker");
        o.write(".marker", "mine\n");
        o.write("data/a.js", "1");
        o.commit();
    }
    CHECK(slurp(rep + "/data/a.js") == "1");
    {  // an earlier one of its own: replaced whole
        OutputDir o(rep, {in}, ".marker");
        o.write(".marker", "mine\n");
        o.write("b.js", "2");
        o.commit();
    }
    CHECK(!exists(rep + "/data/a.js"));
    CHECK(slurp(rep + "/b.js") == "2");
    CHECK(hidden_in(d).empty());
    // a user's directory: refused, untouched; a user's rep.partial is never looked at
    fs::create_directories(d + "/mine");
    put(d + "/mine/notes.txt", "notes");
    fs::create_directories(rep + ".partial");
    put(rep + ".partial/keep.txt", "keep");
    CHECK_THROWS_AS(OutputDir(d + "/mine", {in}, ".marker"), OutputRefused);
    {
        OutputDir o(rep, {in}, ".marker");
        o.write(".marker", "mine\n");
        o.commit();
    }
    CHECK(slurp(d + "/mine/notes.txt") == "notes");
    CHECK(slurp(rep + ".partial/keep.txt") == "keep");
}

TEST_CASE("an output directory that holds an input or the working directory is refused", "[output]") {
    const std::string d = fresh_dir("of_dir_input"), rep = d + "/rep";
    fs::create_directories(rep);
    put(rep + "/.marker", "mine\n");
    put(rep + "/data.h5", "the input");
    CHECK_THROWS_WITH(OutputDir(rep, {rep + "/data.h5"}, ".marker"), Catch::Contains("holds the input"));
    CHECK_THROWS_WITH(OutputDir(d, {rep + "/data.h5"}, ".marker"), Catch::Contains("holds the input"));
    const fs::path cwd = fs::current_path();
    fs::current_path(rep);
    CHECK_THROWS_WITH(OutputDir(".", {}, ".marker"), Catch::Contains("working directory"));
    fs::current_path(cwd);
    CHECK(slurp(rep + "/data.h5") == "the input");
}
