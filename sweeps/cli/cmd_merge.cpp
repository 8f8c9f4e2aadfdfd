// snakesweep merge A.h5 B.h5 ... -o OUT.h5: joins the shards of one sweep into one file.
// Refuses shards of different configs and runs present twice; reports missing runs (the
// merged file can then be completed with `snakesweep run CONFIG --resume -o OUT.h5`).
#include "output/h5_file.hpp"
#include "sweeps/cli/cli_checks.hpp"
#include "output/output_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cstdio>
#include <memory>

namespace snake {

namespace {

struct MergeArgs {
    std::vector<std::string> inputs;
    std::string output;
    bool force = false;
};

int merge(const MergeArgs& a) {
    out::check_output(a.output, a.inputs);
    const MergeResult m = merge_sweep_files(a.inputs, a.output, a.force);
    std::fprintf(stderr, "snakesweep merge: %zu runs from %zu files -> %s\n", m.runs, a.inputs.size(), a.output.c_str());
    if (!m.missing.empty()) {
        std::fprintf(stderr, "snakesweep merge: %lld of %lld runs missing:", static_cast<long long>(m.missing_count),
                     static_cast<long long>(m.total));
        for (std::size_t i = 0; i < m.missing.size() && i < 20; ++i)
            std::fprintf(stderr, " %lld", static_cast<long long>(m.missing[i]));
        std::fprintf(stderr, "%s\n  complete them with: snakesweep run CONFIG --resume -o %s\n",
                     m.missing_count > static_cast<std::int64_t>(m.missing.size()) ? " ..." : "", a.output.c_str());
    }
    return 0;
}

}  // namespace

CommandRunner add_merge_command(CLI::App& app) {
    auto args = std::make_shared<MergeArgs>();
    CLI::App* cmd = app.add_subcommand("merge", "join the shards of one sweep into one file");
    cmd->footer("Example: snakesweep merge shard0.h5 shard1.h5 shard2.h5 -o pd.h5   (docs/cluster.md)");
    cmd->add_option("inputs", args->inputs, "shard files")->required()->type_name("A.h5 B.h5 ...");
    cmd->add_option("-o,--output", args->output, "merged file")->required()->type_name("OUT.h5");
    cmd->add_flag("--force", args->force, "overwrite an existing output file");
    return [args]() { return merge(*args); };
}

}  // namespace snake
