// The rank order of a series: the indices in ascending order of value, ties by index (the
// order a stable sort by value gives, -0 as +0), by a stable LSD radix sort on the values'
// bits. Shared by the IAAFT surrogates (every round), the time-reversal asymmetry's ranks and
// the mutual information's equal-probability bins.
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace snake::cls {

/// Work buffers of rank_order, kept by a caller that ranks many series of one length.
struct RankBuffers {
    std::vector<std::uint64_t> key;
    std::vector<std::size_t> tmp;
};

/// The indices of v in ascending order of value (no NaN), ties by index, into `out`.
void rank_order(const std::vector<double>& v, RankBuffers& work, std::vector<std::size_t>& out);
/// The same with buffers of its own.
std::vector<std::size_t> rank_order(const std::vector<double>& v);

}  // namespace snake::cls
