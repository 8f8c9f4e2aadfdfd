// libFuzzer: any bytes as a sweep file, read as every reader command does through the
// checked reading layer with the sweep schema: the root attributes, the summary, every run's
// attributes and datasets (verify_run_record reads them all, their shapes checked first). out::H5Error and out::IoError are the
// expected answers to a damaged file; anything else is a finding (in snakesweep's layer or
// in the HDF5 library underneath: scripts/fuzz.sh says which from the stack).
#include "output/atomic_file.hpp"
#include "output/h5_file.hpp"
#include "sweeps/file/sweep_file.hpp"

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const std::string path = "/dev/shm/snakesweep_fuzz_" + std::to_string(::getpid()) + ".h5";
    std::FILE* f = std::fopen(path.c_str(), "wb");
    if (!f) return 0;
    std::fwrite(data, 1, size, f);
    std::fclose(f);
    try {
        const snake::out::H5File h = snake::open_sweep_file(path, false);
        (void)h.root_attrs();
        (void)snake::read_sweep_summary(h);  // the row count against the runs, the ids
        for (const std::string& id : h.run_ids()) {
            (void)h.attrs("runs/" + id);
            (void)snake::verify_run_record(h, std::stoll(id));  // shapes against the record, then the hash
        }
    } catch (const snake::out::H5Error&) {
    } catch (const snake::out::IoError&) {
    }
    return 0;
}
