// Delay embedding with the lag and the dimension chosen from the data: the lag is the first
// minimum of the auto mutual information (first 1/e decay of the autocorrelation when the
// AMI has none), the dimension the smallest with under 1 % false nearest neighbours (Kennel).
//
// Errors: throws nothing but std::bad_alloc; the series are those classify_series has checked
// (finite, long enough).
#pragma once

#include <cstddef>
#include <vector>

namespace snake::cls {

/// Row-major (N - (m-1) lag) x m delay vectors of x.
struct Embedding {
    std::vector<double> points;
    std::size_t n = 0, m = 0, lag = 0;
};

Embedding embed(const std::vector<double>& x, std::size_t m, std::size_t lag);

/// Equal-probability bins of the auto mutual information (choose_lag's).
constexpr std::size_t kMutualInformationBins = 16;
/// Auto mutual information I(x_t; x_{t+lag}) in nats (equal-probability bins).
double mutual_information(const std::vector<double>& x, std::size_t lag, std::size_t bins = kMutualInformationBins);
std::size_t choose_lag(const std::vector<double>& x, std::size_t max_lag = 0);
/// Fraction of false nearest neighbours going from dimension m to m + 1.
double false_neighbours(const std::vector<double>& x, std::size_t m, std::size_t lag, std::size_t theiler);
std::size_t choose_dimension(const std::vector<double>& x, std::size_t lag, std::size_t theiler, std::size_t max_m = 10);

}  // namespace snake::cls
