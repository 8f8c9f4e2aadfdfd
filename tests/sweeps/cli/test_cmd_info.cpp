// snakesweep info: config, ranges of the swept parameters, counts by status and label,
// complete or what --resume would still do, the file's size.
#include "output/h5_file.hpp"

#include <catch2/catch.hpp>

#include "tests/command.hpp"

#include <cstdio>
#include <fstream>
#include <sys/wait.h>

namespace {
using snake_test::slurp;
using snake_test::tmp;
using Result = snake_test::CommandResult;
Result snakesweep(const std::string& args) { return snake_test::run_snakesweep(args, "info"); }
const char* kConfig = "name = \"info\"\n[fixed]\ncars = 1\nduration = 1\ntransient = 0.5\n[vary]\nk = [0.2, 1, 2]\na = [1, 1.5]\n";
}  // namespace

TEST_CASE("info shows the config, the swept ranges, the counts and the size of a complete sweep", "[cli]") {
    const std::string cfg = tmp("info.toml"), out = tmp("info.h5");
    std::ofstream(cfg) << kConfig;
    std::remove(out.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q").status == 0);
    Result r = snakesweep("info " + out);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("ranges    k 0.2..2 N (3 values)\n          a 1..1.5 (2 values)"));
    CHECK_THAT(r.out, Catch::Contains("runs      6 finished of 6, complete"));
    CHECK_THAT(r.out, Catch::Contains("status    ok 6"));
    CHECK_THAT(r.out, Catch::Contains("labels    "));
    CHECK_THAT(r.out, Catch::Contains(" kB\n"));
    CHECK_THAT(r.out, !Catch::Contains("resume"));
    CHECK_THAT(r.out, !Catch::Contains("[vary]"));
    r = snakesweep("info " + out + " --config");
    CHECK_THAT(r.out, Catch::Contains("# config the file was made from\n" + std::string(kConfig)));
    r = snakesweep("info " + out + " --json --config");
    CHECK_THAT(r.out, Catch::Contains("\"ranges\": [{\"name\": \"k\", \"units\": \"N\", \"min\": 0.2, \"max\": 2, \"values\": 3}"));
    CHECK_THAT(r.out, Catch::Contains("\"resume\": \"\""));
    CHECK_THAT(r.out, Catch::Contains("\"config\": \"name = \\\"info\\\"\\n[fixed]"));
    std::FILE* f = std::fopen(out.c_str(), "rb");
    std::fseek(f, 0, SEEK_END);
    const long size = std::ftell(f);
    std::fclose(f);
    CHECK_THAT(r.out, Catch::Contains("\"file_bytes\": " + std::to_string(size) + ","));
}

TEST_CASE("info of a stopped sweep says what --resume would still run", "[cli]") {
    const std::string cfg = tmp("info_cut.toml"), out = tmp("info_cut.h5");
    std::ofstream(cfg) << kConfig;
    std::remove(out.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q --no-classify").status == 0);
    {  // as a sweep killed after its first two runs leaves it
        snake::out::H5File h = snake::out::H5File::open(out, true);
        auto rows = h.read_summary();
        rows.resize(2);
        h.replace_summary(rows);
        for (const char* id : {"000002", "000003", "000004", "000005"}) h.delete_run(id);
        h.set_attr("/", "complete", std::int64_t{0});
        h.flush();
    }
    Result r = snakesweep("info " + out);
    INFO(r.out << r.err);
    CHECK_THAT(r.out, Catch::Contains("runs      2 finished of 6, not complete"));
    CHECK_THAT(r.out, Catch::Contains("resume    --resume would run the 4 runs left of 6\n"));
    CHECK_THAT(r.out, Catch::Contains("not labelled"));
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q --resume").status == 0);
    r = snakesweep("info " + out);
    CHECK_THAT(r.out, Catch::Contains("runs      6 finished of 6, complete"));
    CHECK_THAT(r.out, !Catch::Contains("resume "));
}

TEST_CASE("info of a shard counts the runs of its shard", "[cli]") {
    const std::string cfg = tmp("info_shard.toml"), out = tmp("info_shard.h5");
    std::ofstream(cfg) << kConfig;
    std::remove(out.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q --shard 1/4").status == 0);
    {
        snake::out::H5File h = snake::out::H5File::open(out, true);
        auto rows = h.read_summary();
        REQUIRE(rows.size() == 2);  // runs 1 and 5
        rows.resize(1);
        h.replace_summary(rows);
        h.delete_run("000005");
        h.set_attr("/", "complete", std::int64_t{0});
        h.flush();
    }
    const Result r = snakesweep("info " + out);
    INFO(r.out << r.err);
    CHECK_THAT(r.out, Catch::Contains("resume    --resume would run the 1 runs left of 2 in this shard"));
}

TEST_CASE("info refuses a file that is not a snakesweep file", "[cli]") {
    std::ofstream(tmp("info_not.h5")) << "not hdf5";
    const Result r = snakesweep("info " + tmp("info_not.h5"));
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::StartsWith("snakesweep info: error:"));
}

TEST_CASE("info and export --ensembles count the labels of each cell of an ensemble", "[cli]") {
    const std::string cfg = tmp("info_ens.toml"), out = tmp("info_ens.h5"), csv = tmp("info_ens.csv");
    std::ofstream(cfg) << "name = \"ens\"\n[fixed]\ncars = 1\nduration = 1\ntransient = 0.5\n[vary]\nk = [1, 2]\n"
                          "seed = [0, 1, 2, 3, 4]\n";
    std::remove(out.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q").status == 0);
    {  // labels set by hand: k = 1 four meandering and one straight, k = 2 all chaotic
        snake::out::H5File h = snake::out::H5File::open(out, true);
        const auto cols = h.summary_columns();
        auto rows = h.read_summary();
        std::size_t label = 0, id = 0;
        for (std::size_t c = 0; c < cols.size(); ++c) {
            if (cols[c].name == "label") label = c;
            if (cols[c].name == "run_id") id = c;
        }
        REQUIRE(label > 0);
        for (auto& r : rows) {
            const std::int64_t run = std::get<std::int64_t>(r[id]);
            r[label] = std::string(run < 5 ? (run == 2 ? "straight" : "meandering") : "chaotic");
        }
        h.replace_summary(rows);
        h.flush();
    }
    Result r = snakesweep("info " + out);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("ensembles 2 cells of k, 5 seeds each\n"
                                      "          k 1 N (5 runs): straight 1 (20 %, 95 % 4-62 %), meandering 4 (80 %, 95 % 38-96 %)\n"
                                      "          k 2 N (5 runs): chaotic 5 (100 %, 95 % 57-100 %)\n"));
    r = snakesweep("info " + out + " --json");
    CHECK_THAT(r.out, Catch::Contains("\"ensembles\": [{\"cell\": {\"k\": 1}, \"members\": 5, \"runs\": [0, 1, 2, 3, 4], "
                                      "\"labels\": {\"straight\": 1, \"meandering\": 4, \"chaotic\": 0}"));
    CHECK_THAT(r.out, Catch::Contains("{\"cell\": {\"k\": 2}, \"members\": 5, \"runs\": [5, 6, 7, 8, 9], "
                                      "\"labels\": {\"straight\": 0, \"meandering\": 0, \"chaotic\": 5}"));
    std::remove(csv.c_str());
    r = snakesweep("export " + out + " --ensembles -o " + csv);
    REQUIRE(r.status == 0);
    const std::string table = slurp(csv);
    CHECK_THAT(table, Catch::StartsWith("k,members,count_straight,share_straight,share_straight_low,share_straight_high,"
                                        "count_meandering,"));
    CHECK_THAT(table, Catch::Contains("\n1,5,1,0.2,0.0362"));
    CHECK_THAT(table, Catch::Contains("\n2,5,0,0,0,0.434"));
    r = snakesweep("export " + out + " --ensembles --json");
    CHECK_THAT(r.out, Catch::Contains("\"k\": 1, \"members\": 5, \"count_straight\": 1, \"share_straight\": 0.2"));
    // Not an ensemble: refused, nothing written.
    const std::string plain = tmp("info_ens_plain.h5"), none = tmp("info_none.csv");
    std::remove(none.c_str());
    std::ofstream(tmp("info_ens_plain.toml")) << kConfig;
    std::remove(plain.c_str());
    REQUIRE(snakesweep("run " + tmp("info_ens_plain.toml") + " -o " + plain + " -q --no-classify").status == 0);
    r = snakesweep("export " + plain + " --ensembles -o " + none);
    CHECK(r.status == 2);
    CHECK_THAT(r.err, Catch::Contains("not an ensemble (seed is not a swept parameter"));
    CHECK_FALSE(snake::out::file_exists(none));
    CHECK_THAT(snakesweep("info " + plain + " --json").out, Catch::Contains("\"ensembles\": []"));
    CHECK_THAT(snakesweep("info " + plain).out, !Catch::Contains("ensembles"));
}

TEST_CASE("a run stopped early: info counts the stops and the time saved, export and classify read its window", "[cli][early_stop]") {
    // one car drives straight and settles by about 50 s (the rule's earliest: half the transient)
    const std::string cfg = tmp("info_stop.toml"), out = tmp("info_stop.h5");
    std::ofstream(cfg) << "[fixed]\ncars = 1\nduration = 150\ntransient = 100\nrecord_rate = 50\n"
                          "[vary]\nearly_stop = [true, false]\n";
    std::remove(out.c_str());
    REQUIRE(snakesweep("run " + cfg + " -o " + out + " -q").status == 0);
    Result r = snakesweep("info " + out);
    INFO(r.out << r.err);
    REQUIRE(r.status == 0);
    CHECK_THAT(r.out, Catch::Contains("stops     duration 1, settled: straight 1; simulated "));
    CHECK_THAT(r.out, Catch::Contains(" s of 300 s ("));
    CHECK_THAT(r.out, Catch::Contains("labels    straight 2"));
    r = snakesweep("info " + out + " --json");
    CHECK_THAT(r.out, Catch::Contains("\"stops\": {\"reasons\": {\"duration\": 1, \"settled: straight\": 1}, \"settled\": 1, "));
    r = snakesweep("export " + out);
    CHECK_THAT(r.out, Catch::Contains(",stat_from,stopped_at,stop_reason,"));
    CHECK_THAT(r.out, Catch::Contains(",settled: straight,"));
    CHECK_THAT(r.out, Catch::Contains(",150,duration,"));
    // the default record: what the labels, the report and the plots read
    snake::out::H5File h = snake::out::H5File::open(out, false);
    CHECK(h.has_run_dataset("000000", "pose"));
    CHECK(h.has_run_dataset("000000", "joint_yaw"));
    CHECK_FALSE(h.has_run_dataset("000000", "phi"));
    CHECK_FALSE(h.has_run_dataset("000000", "head_pose"));
}
