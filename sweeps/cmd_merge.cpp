// snakesweep merge A.h5 B.h5 ... -o OUT.h5: joins the shards of one sweep into one file.
// Refuses shards of different configs and runs present twice; reports missing runs (the
// merged file can then be completed with `snakesweep run CONFIG --resume -o OUT.h5`).
#include "output/h5_file.hpp"
#include "sweeps/commands.hpp"

#include <algorithm>
#include <cstdio>
#include <map>
#include <memory>

namespace snake {

namespace {

struct MergeArgs {
    std::vector<std::string> inputs;
    std::string output;
    bool force = false;
};

int merge(const MergeArgs& a) {
    if (out::file_exists(a.output) && !a.force) {
        std::fprintf(stderr, "snakesweep merge: error: %s exists (use --force to overwrite)\n", a.output.c_str());
        return kExitBadInput;
    }
    std::vector<out::H5File> files;
    for (const std::string& p : a.inputs) files.push_back(out::H5File::open(p, false));
    const out::Attrs first = files.front().root_attrs();
    const std::string hash = out::string_attr(first, "config_hash");
    for (std::size_t i = 1; i < files.size(); ++i) {
        const std::string h = out::string_attr(files[i].root_attrs(), "config_hash");
        if (h != hash) {
            std::fprintf(stderr,
                         "snakesweep merge: error: %s and %s were made by different configs (config hash %s vs %s)\n",
                         a.inputs[0].c_str(), a.inputs[i].c_str(), hash.c_str(), h.c_str());
            return kExitBadInput;
        }
    }
    std::map<std::int64_t, std::size_t> owner;  // run id -> input index
    std::vector<out::Row> rows;
    for (std::size_t i = 0; i < files.size(); ++i)
        for (out::Row& r : files[i].read_summary()) {
            const std::int64_t id = std::get<std::int64_t>(r[0]);
            if (owner.count(id)) {
                std::fprintf(stderr, "snakesweep merge: error: run %lld is in both %s and %s\n",
                             static_cast<long long>(id), a.inputs[owner[id]].c_str(), a.inputs[i].c_str());
                return kExitBadInput;
            }
            owner[id] = i;
            rows.push_back(std::move(r));
        }
    std::sort(rows.begin(), rows.end(), [](const out::Row& x, const out::Row& y) {
        return std::get<std::int64_t>(x[0]) < std::get<std::int64_t>(y[0]);
    });
    const auto it = first.find("run_count");
    const std::int64_t total = it != first.end() ? std::get<std::int64_t>(it->second) : static_cast<std::int64_t>(rows.size());
    std::vector<std::int64_t> missing;
    for (std::int64_t id = 0; id < total; ++id)
        if (!owner.count(id)) missing.push_back(id);

    out::Attrs root = first;
    root.erase("format_version");
    root["shard"] = std::string("0/1");
    root["complete"] = static_cast<std::int64_t>(missing.empty() ? 1 : 0);
    std::string from;
    for (const auto& p : a.inputs) from += (from.empty() ? "" : ",") + p;
    root["merged_from"] = from;
    out::AtomicPath path(a.output);
    {
        out::H5File dst = out::H5File::create(path.temp(), root, files.front().summary_columns());
        std::size_t copied = 0;
        for (const auto& [id, i] : owner) {
            char name[32];
            std::snprintf(name, sizeof name, "%06lld", static_cast<long long>(id));
            dst.copy_run_from(files[i], name);
            if (++copied % 20 == 0) dst.reopen();  // keeps the writer's cache bounded
        }
        dst.append_summary(rows);
        dst.flush();
    }
    path.commit();
    std::fprintf(stderr, "snakesweep merge: %zu runs from %zu files -> %s\n", rows.size(), files.size(), a.output.c_str());
    if (!missing.empty()) {
        std::fprintf(stderr, "snakesweep merge: %zu of %lld runs missing:", missing.size(), static_cast<long long>(total));
        for (std::size_t i = 0; i < missing.size() && i < 20; ++i) std::fprintf(stderr, " %lld", static_cast<long long>(missing[i]));
        std::fprintf(stderr, "%s\n  complete them with: snakesweep run CONFIG --resume -o %s\n",
                     missing.size() > 20 ? " ..." : "", a.output.c_str());
    }
    return 0;
}

}  // namespace

CommandRunner add_merge_command(CLI::App& app) {
    auto args = std::make_shared<MergeArgs>();
    CLI::App* cmd = app.add_subcommand("merge", "join the shards of one sweep into one file");
    cmd->add_option("inputs", args->inputs, "shard files")->required()->type_name("A.h5 B.h5 ...");
    cmd->add_option("-o,--output", args->output, "merged file")->required()->type_name("OUT.h5");
    cmd->add_flag("--force", args->force, "overwrite an existing output file");
    return [args]() -> int {
        try {
            return merge(*args);
        } catch (const out::H5Error& e) {
            std::fprintf(stderr, "snakesweep merge: error: %s\n", e.what());
            return kExitBadInput;
        }
    };
}

}  // namespace snake
