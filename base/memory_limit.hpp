// What one read or one run may take of the machine's memory, once for the project: half its
// physical memory (bytes). The HDF5 reading layer refuses a dataset larger than this, a run
// whose record would be larger is refused before it starts (SimSpec::validate), and a journal
// larger than this is not one snakesweep wrote.
//
// Errors: throws nothing; an unknown physical memory gives a conservative limit.
#pragma once

#include <unistd.h>

#include <cstdint>

namespace snake {

inline std::uint64_t memory_limit_bytes() {
    // asked once per process: sysconf(_SC_PHYS_PAGES) is a system call, and validating the runs
    // of a large grid asked it a million times (more than half of the config check's time)
    static const std::uint64_t limit = [] {
        const long pages = ::sysconf(_SC_PHYS_PAGES), page = ::sysconf(_SC_PAGE_SIZE);
        if (pages <= 0 || page <= 0) return std::uint64_t{4} << 30;  // not known: 4 GiB
        return static_cast<std::uint64_t>(pages) * static_cast<std::uint64_t>(page) / 2;
    }();
    return limit;
}

}  // namespace snake
