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
    double freq = 0;           ///< cycles per time unit
    double power = 0;          ///< integrated over the line (+-2 bins)
    /// cycles per time unit, one standard deviation of `freq`: half a Welch bin from
    /// summarize(); from line_spectrum() the refinement's own (interpolation, noise, width)
    double uncertainty = 0;
    /// the line is wider than one sinusoid's at the series' full resolution: a broadened line
    /// (narrow-band chaos, a drifting frequency) or lines closer than 1/(N dt) that could not
    /// be separated
    bool broad = false;
    int harmonic_of = -1;      ///< index of the peak it is a harmonic of, or -1 (a fundamental)
    int harmonic = 1;          ///< n for the n-th harmonic (0: a sum or difference of two others)
};

struct SpectralSummary {
    std::vector<Peak> peaks;   ///< strongest first (lines above the median background x 100)
    double entropy = 0;        ///< normalized Shannon entropy of the PSD in [0, 1] (1: white)
    double line_share = 0;     ///< share of the power in the peaks' lines
    /// share of the power in lines that are not broad (line_spectrum; = line_share from
    /// summarize): what makes a line spectrum (classify.hpp)
    double sharp_share = 0;
    int independent = 0;       ///< fundamentals: peaks that are not harmonics (or sums) of others
    int broad = 0;             ///< peaks marked broad
    double dominant = 0;       ///< frequency of the strongest peak (0 if none)
};

/// x[start, start + len) linearly detrended and Hann-windowed: a segment of welch(), or the
/// whole series (line_spectrum).
std::vector<double> windowed_segment(const std::vector<double>& x, std::size_t start, std::size_t len);

/// The lines of a Welch spectrum (frequencies to about half a bin), harmonics marked.
SpectralSummary summarize(const Psd& p, std::size_t max_peaks = 12);

/// The lines of a series: summarize(welch(x, dt)), then every line's frequency refined on the
/// whole series (a Hann-windowed periodogram of all N samples, zero-padded 4x, Gaussian
/// interpolation of the peak) with its own uncertainty (interpolation, the line's signal to
/// noise, its excess width), and a Welch line that holds several lines at the full
/// resolution split into them. Lines closer than about 2/(N dt) stay one, marked broad.
SpectralSummary line_spectrum(const std::vector<double>& x, double dt, std::size_t max_peaks = 12);

/// Marks harmonics and recounts the fundamentals: peak i is the n-th harmonic (n = 2..20) of
/// a stronger peak j when |f_i - n f_j| <= 3 sqrt(u_i^2 + n^2 u_j^2) (u the uncertainties), a
/// stronger peak is i's harmonic the same way (i then stays the fundamental), and i is a
/// sum or difference of two stronger peaks within 3 sqrt(u_i^2 + u_a^2 + u_b^2). Harmonics
/// are sought only between lines of a kind (both sharp or both broad).
void mark_harmonics(SpectralSummary& s);

/// Cross-spectrum of two series at the frequency f: the phase of b relative to a (rad, in
/// (-pi, pi]) and the coherence there in [0, 1].
void cross_phase(const std::vector<double>& a, const std::vector<double>& b, double dt, double f, double* phase,
                 double* coherence, std::size_t segment = 0);

}  // namespace snake::cls
