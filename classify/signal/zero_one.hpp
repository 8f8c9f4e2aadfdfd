// The 0-1 test for chaos (Gottwald & Melbourne 2004, 2009): translation variables
// p_c, q_c of the series, the modified mean-square displacement D_c(n), K_c its correlation
// with n; K = median over random c in (pi/5, 4 pi/5). K ~ 0 regular, K ~ 1 chaotic. Oversampled
// flows are subsampled first (every `subsample`-th point; the authors' advice).
//
// Errors: throws nothing but std::bad_alloc.
#pragma once

#include <cstdint>
#include <vector>

namespace snake::cls {

struct ZeroOneResult {
    double K = 0;
    double K_spread = 0;       ///< interquartile range over the c values
    std::size_t subsample = 1;
};

ZeroOneResult zero_one_test(const std::vector<double>& x, std::size_t subsample, int n_c = 100, std::uint64_t seed = 1);

}  // namespace snake::cls
