#include "classify/signal/ranks.hpp"

#include <cstring>

namespace snake::cls {

namespace {

/// An unsigned key with the order of the double v (-0 taken as +0; no NaN).
std::uint64_t order_key(double v) {
    if (v == 0) v = 0;  // -0 == +0, as a comparison sees them
    std::uint64_t u;
    std::memcpy(&u, &v, sizeof u);
    return (u & 0x8000000000000000ULL) ? ~u : (u | 0x8000000000000000ULL);
}

}  // namespace

void rank_order(const std::vector<double>& v, RankBuffers& work, std::vector<std::size_t>& out) {
    const std::size_t n = v.size();
    std::vector<std::uint64_t>& key = work.key;
    std::vector<std::size_t>& tmp = work.tmp;
    key.resize(n);
    tmp.resize(n);
    out.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
        key[i] = order_key(v[i]);
        out[i] = i;
    }
    // 8-bit digits, least significant first; a pass where every key has the same digit is skipped
    for (int shift = 0; shift < 64; shift += 8) {
        std::size_t count[257] = {};
        for (std::size_t i = 0; i < n; ++i) ++count[((key[i] >> shift) & 0xFF) + 1];
        if (n && count[((key[0] >> shift) & 0xFF) + 1] == n) continue;
        for (int d = 0; d < 256; ++d) count[d + 1] += count[d];
        for (std::size_t r = 0; r < n; ++r) {
            const std::size_t i = out[r];
            tmp[count[(key[i] >> shift) & 0xFF]++] = i;
        }
        out.swap(tmp);
    }
}

std::vector<std::size_t> rank_order(const std::vector<double>& v) {
    RankBuffers work;
    std::vector<std::size_t> out;
    rank_order(v, work, out);
    return out;
}

}  // namespace snake::cls
