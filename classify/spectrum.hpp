// Spectra with FFTW: Welch power spectral density (Hann window, 50 % overlap, linear detrend
// per segment), dominant frequencies with their harmonics, spectral entropy, the share of
// power outside the spectral lines, and the cross-spectral phase of two series.
//
// Errors: throws nothing but std::bad_alloc (fft.hpp's errors cannot arise from a checked series).
#pragma once

#include <cstddef>
#include <vector>

namespace snake::cls {

struct Psd {
    std::vector<double> freq;   ///< cycles per time unit
    std::vector<double> power;  ///< one-sided density
    double df = 0;
};

/// Welch estimate with segments of `segment` samples (0: N/8 rounded down to a power of 2,
/// at least 64 and at most N).
Psd welch(const std::vector<double>& x, double dt, std::size_t segment = 0);

struct Peak {
    double freq = 0;
    double power = 0;          ///< integrated over the line (+-2 bins)
    int harmonic_of = -1;      ///< index of the peak it is a harmonic of, or -1 (a fundamental)
    int harmonic = 1;          ///< n for the n-th harmonic
};

struct SpectralSummary {
    std::vector<Peak> peaks;   ///< strongest first (lines above the median background x 100)
    double entropy = 0;        ///< normalized Shannon entropy of the PSD in [0, 1] (1: white)
    double line_share = 0;     ///< share of the power in the peaks' lines
    int independent = 0;       ///< fundamentals: peaks that are not harmonics (or sums) of others
    double dominant = 0;       ///< frequency of the strongest peak (0 if none)
};

SpectralSummary summarize(const Psd& p, std::size_t max_peaks = 12);

/// Cross-spectrum of two series at the frequency f: the phase of b relative to a (rad, in
/// (-pi, pi]) and the coherence there in [0, 1].
void cross_phase(const std::vector<double>& a, const std::vector<double>& b, double dt, double f, double* phase,
                 double* coherence, std::size_t segment = 0);

}  // namespace snake::cls
