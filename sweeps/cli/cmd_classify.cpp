// snakesweep classify OUT.h5: labels every run of a sweep (stationary, oscillating, straight,
// meandering, irregular, chaotic, diverged) from the omega of all wheels after the transient, and writes
// label and evidence columns into /summary. Re-runnable: the columns are replaced.
#include "output/h5_file.hpp"
#include "sweeps/cli/commands.hpp"
#include "sweeps/file/label_sweep.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <cstdio>
#include <map>
#include <memory>

namespace snake {

CommandRunner add_classify_command(CLI::App& app) {
    auto path = std::make_shared<std::string>();
    auto th = std::make_shared<cls::RobotThresholds>();
    auto dry = std::make_shared<bool>(false);
    auto mv = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("classify", "label every run of a sweep file and write the labels into /summary");
    cmd->footer("Example: snakesweep classify pd.h5            (then snakesweep info pd.h5: the labels counted)\n"
                "         snakesweep classify pd.h5 --dry-run  (print the labels, write nothing)\n"
                "         snakesweep classify pd.h5 --multivariate   (and from all wheels and joints together)");
    cmd->add_option("file", *path, "snakesweep HDF5 file")->required()->type_name("OUT.h5");
    // each threshold within what it can mean (a negative ratio would label every moving run irregular)
    cmd->add_option("--still-omega", th->still_omega, "mean |omega| below this: stationary [rad/s], 0 to 1e6")
        ->check(CLI::Range(0.0, 1e6))
        ->capture_default_str();
    cmd->add_option("--oscillating-ratio", th->oscillating_ratio, "|mean omega| / mean |omega| below this: oscillating, 0 to 1")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_option("--sync-ratio", th->sync_ratio, "std(left - right) / mean |omega| below this: straight, 0 to 10")
        ->check(CLI::Range(0.0, 10.0))
        ->capture_default_str();
    cmd->add_option("--swing-share", th->swing_share,
                    "share of the left-right difference in spectral lines above this: meandering, 0 to 1")
        ->check(CLI::Range(0.0, 1.0))
        ->capture_default_str();
    cmd->add_flag("--dry-run", *dry,
                  "print each run's id and label, write nothing (works while the sweep is running)");
    cmd->add_flag("--multivariate", *mv,
                  "also label each moving run from all its wheel speeds and joint yaws together (a mixed embedding; "
                  "columns mv_label, mv_lyapunov, mv_coordinates; seconds per run)");
    return [path, th, dry, mv]() -> int {
        if (*dry) {
            std::map<std::string, std::size_t> counts;
            for (const auto& [id, label] : labels_of_sweep_file(*path, *th, *mv)) {
                std::printf("%lld %s\n", static_cast<long long>(id), label.c_str());
                ++counts[label];
            }
            std::string s;
            for (const auto& [label, n] : counts) s += (s.empty() ? "" : ", ") + label + " " + std::to_string(n);
            note("dry run, nothing written: " + (s.empty() ? std::string("no runs") : s));
            return 0;
        }
        const std::size_t n = label_sweep_file(*path, *th, *mv);
        std::string counts;  // what the file now holds, as `info` counts it
        for (const auto& [label, k] : read_sweep_info(*path).labels)
            counts += (counts.empty() ? ": " : ", ") + label + " " + std::to_string(k);
        note(std::to_string(n) + (n == 1 ? " run" : " runs") + " labelled in " + *path + counts);
        return 0;
    };
}

}  // namespace snake
