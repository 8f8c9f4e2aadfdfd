// Real FFTs with FFTW. Each thread keeps the plans of the last lengths it used (planning is
// not thread-safe in FFTW, so plans are made and destroyed under one mutex; executing is), on
// buffers of its own with FFTW's alignment, so the results do not depend on the thread or on
// where the caller's arrays lie.
//
// Errors: std::invalid_argument for an empty series (or coefficients that do not fit the
// samples asked for), std::bad_alloc when FFTW's buffers cannot be had.
#pragma once

#include <complex>
#include <vector>

namespace snake::cls {

/// Spectrum of a real series: n/2 + 1 complex coefficients (unnormalized); n >= 1
/// (std::invalid_argument otherwise).
std::vector<std::complex<double>> rfft(const std::vector<double>& x);
/// Inverse of rfft for a series of length n (normalized: irfft(rfft(x), n) == x); X needs at
/// least n/2 + 1 coefficients and n >= 1 (std::invalid_argument otherwise).
std::vector<double> irfft(const std::vector<std::complex<double>>& X, std::size_t n);

}  // namespace snake::cls
