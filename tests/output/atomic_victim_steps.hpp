// The deterministic changes that tests/output/atomic_file_victim.cpp commits one by one and
// that test_atomic_file.cpp replays on a plain byte vector to know every committed state.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

namespace snake_test {

/// A file as a byte vector, with the writer interface of AtomicFile.
struct ByteModel {
    std::vector<unsigned char> bytes;
    std::uint64_t size() const { return bytes.size(); }
    void write(std::uint64_t off, std::size_t n, const void* data) {
        if (off + n > bytes.size()) bytes.resize(off + n, 0);
        const auto* p = static_cast<const unsigned char*>(data);
        std::copy(p, p + n, bytes.begin() + static_cast<long>(off));
    }
    void truncate(std::uint64_t n) { bytes.resize(n, 0); }
};

/// Step i's changes: writes over, beyond and across the end, and truncations.
template <class File>
void victim_step(int i, File& f) {
    std::mt19937_64 rng(1000 + static_cast<unsigned>(i));
    const int ops = 2 + static_cast<int>(rng() % 6);
    std::vector<unsigned char> data;
    for (int k = 0; k < ops; ++k) {
        if (rng() % 5 == 0 && f.size() > 0) {
            f.truncate(rng() % f.size());
            continue;
        }
        const std::uint64_t off = rng() % (f.size() + 3000);
        data.resize(1 + rng() % 12000);
        for (auto& b : data) b = static_cast<unsigned char>(rng());
        f.write(off, data.size(), data.data());
    }
}

}  // namespace snake_test
