// Real FFTs with FFTW. Planning is not thread-safe in FFTW, so plans are made under one
// mutex; executing a plan on new arrays (fftw_execute_dft_r2c) is.
#pragma once

#include <complex>
#include <vector>

namespace snake::cls {

/// Spectrum of a real series: n/2 + 1 complex coefficients (unnormalized).
std::vector<std::complex<double>> rfft(const std::vector<double>& x);
/// Inverse of rfft for a series of length n (normalized: irfft(rfft(x), n) == x).
std::vector<double> irfft(const std::vector<std::complex<double>>& X, std::size_t n);

}  // namespace snake::cls
