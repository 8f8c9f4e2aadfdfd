// line_spectrum (spectrum.hpp): Welch's lines refined on the whole series.
//
// Welch's segments (N/8 samples) make a smooth spectrum in which lines are found and their
// power integrated, but they resolve frequencies only to 8/(N dt): two lines closer than that
// merge into one at a frequency between them, and a harmonic test within coarse bins calls
// sqrt(5) f the second harmonic of f. The whole series resolves 1/(N dt). Each Welch line's
// neighbourhood is searched in the periodogram of all N samples (detrended, Hann-windowed,
// zero-padded 4x); each local maximum that is a line there (strong against the spectrum's
// median, within 1 % of the neighbourhood's strongest: above the Hann window's side lobes at
// -31 dB, and not a lobe of a stronger line) becomes a line, its frequency from a Gaussian
// interpolation (a parabola through the log power at the maximum and its two neighbours),
// its uncertainty from three parts in resolution bins 1/(N dt):
//   - the interpolation's bias, 0.01 bin (below 0.002 bin for a Hann window padded 4x;
//     tests/classify/signal/test_spectrum.cpp measures it);
//   - noise: the Cramer-Rao bound of a sinusoid's frequency, 0.28 / sqrt(SNR) bins for a
//     rectangular window, 0.4 / sqrt(SNR) for Hann, with SNR the line's periodogram peak over
//     the spectrum's median;
//   - width: a line wider at half power than the window's own main lobe (1.44 bins) is not
//     one sinusoid: half the excess width (its centre is then known no better), and it is
//     marked broad.
#include "classify/signal/spectrum.hpp"

#include "classify/signal/fft.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace snake::cls {

namespace {

constexpr std::size_t kPad = 4;             // zero padding: periodogram samples per resolution bin
constexpr double kInterpolationBias = 0.01; // resolution bins
constexpr double kHannCrlb = 0.4;           // resolution bins x sqrt(SNR)
constexpr double kHannHalfWidth = 1.44;     // resolution bins: the Hann main lobe at half power
constexpr double kBroadExcess = 0.5;        // resolution bins of excess width that make a line broad

struct Periodogram {
    std::vector<double> power;  // |X_k|^2, k = 0..M/2
    double step = 0;            // cycles per time unit between samples of `power`
    double median = 0;
};

Periodogram whole_series(const std::vector<double>& x, double dt) {
    const std::size_t n = x.size();
    std::size_t m = 1;
    while (m < kPad * n) m *= 2;
    // linearly detrended and Hann-windowed over all n samples (as Welch's segments), then zeros
    std::vector<double> y = windowed_segment(x, 0, n);
    y.resize(m, 0.0);
    const auto X = rfft(y);
    Periodogram p;
    p.power.resize(X.size());
    for (std::size_t k = 0; k < X.size(); ++k) p.power[k] = std::norm(X[k]);
    p.step = 1.0 / (static_cast<double>(m) * dt);
    std::vector<double> sorted(p.power.begin() + 1, p.power.end());
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    p.median = std::max(sorted[sorted.size() / 2], 1e-300);
    return p;
}

/// Half-power width of the lobe around k, in samples of the periodogram.
double half_power_width(const std::vector<double>& P, std::size_t k) {
    const double half = 0.5 * P[k];
    auto crossing = [&](int dir) {
        std::size_t j = k;
        while (true) {
            const std::size_t next = dir < 0 ? j - 1 : j + 1;
            if ((dir < 0 && j == 0) || (dir > 0 && next >= P.size())) return static_cast<double>(j);
            if (P[next] < half) {  // log-linear between j and next
                const double a = std::log(P[j]), b = std::log(std::max(P[next], 1e-300)), h = std::log(half);
                const double frac = a > b ? (a - h) / (a - b) : 0.5;
                return static_cast<double>(j) + dir * frac;
            }
            j = next;
        }
    };
    return crossing(+1) - crossing(-1);
}

struct Line {
    double freq, uncertainty, share;
    bool broad;
};

/// The lines at full resolution within [lo, hi] (cycles per time unit); none if the
/// neighbourhood is not made of lines: more than three maxima pass, or the main lobes of
/// those that pass hold less than 80 % of its power (a hump of narrow-band noise or chaos,
/// whose periodogram is a forest of window-wide spikes).
std::vector<Line> lines_in(const Periodogram& p, double lo, double hi, double n_samples, double dt) {
    const std::vector<double>& P = p.power;
    const std::size_t k_lo = std::max<std::size_t>(2, static_cast<std::size_t>(std::floor(std::max(lo, 0.0) / p.step)));
    const std::size_t k_hi = std::min(P.size() - 1, static_cast<std::size_t>(std::ceil(std::max(hi, 0.0) / p.step)));
    if (k_hi <= k_lo) return {};
    std::vector<std::size_t> maxima;
    double top = 0;
    for (std::size_t k = k_lo; k <= k_hi; ++k) {
        top = std::max(top, P[k]);
        if (P[k] >= P[k - 1] && (k + 1 == P.size() || P[k] > P[k + 1])) maxima.push_back(k);  // the Nyquist sample too
    }
    std::sort(maxima.begin(), maxima.end(), [&](std::size_t a, std::size_t b) { return P[a] > P[b]; });
    const double resolution = static_cast<double>(P.size() - 1) * 2 / n_samples;  // samples per 1/(N dt)
    std::vector<std::size_t> kept;
    for (std::size_t k : maxima) {
        if (P[k] < 1e-2 * top || P[k] < 100 * p.median) break;
        const bool lobe_of_kept = std::any_of(kept.begin(), kept.end(), [&](std::size_t j) {
            return std::fabs(static_cast<double>(k) - static_cast<double>(j)) < 2 * resolution;
        });
        if (!lobe_of_kept) kept.push_back(k);
    }
    std::vector<Line> out;
    double region = 0, lobes = 0;
    for (std::size_t k = k_lo; k <= k_hi; ++k) region += P[k];
    std::vector<char> in_lobe(k_hi + 1, 0);
    for (std::size_t k : kept)
        for (std::size_t j = k > 2 * resolution ? k - static_cast<std::size_t>(2 * resolution) : 0;
             j <= std::min(k_hi, k + static_cast<std::size_t>(2 * resolution)); ++j)  // (k_hi < P.size())
            if (j >= k_lo && !in_lobe[j]) {
                in_lobe[j] = 1;
                lobes += P[j];
            }
    if (kept.size() > 3 || lobes < 0.8 * region) return out;
    double total = 0;
    for (std::size_t k : kept) total += P[k];
    for (std::size_t k : kept) {
        double shift = 0;  // at the Nyquist sample the line is there
        if (k + 1 < P.size()) {
            const double l = std::log(std::max(P[k - 1], 1e-300)), c = std::log(P[k]), r = std::log(std::max(P[k + 1], 1e-300));
            const double denom = l - 2 * c + r;
            if (denom < 0) shift = std::clamp(0.5 * (l - r) / denom, -0.5, 0.5);
        }
        const double excess = std::max(0.0, half_power_width(P, k) / resolution - kHannHalfWidth);
        const double snr = P[k] / p.median;
        const double u_bins = std::sqrt(kInterpolationBias * kInterpolationBias + kHannCrlb * kHannCrlb / snr +
                                        0.25 * excess * excess);
        out.push_back({(static_cast<double>(k) + shift) * p.step, u_bins / (n_samples * dt), P[k] / total,
                       excess > kBroadExcess});
    }
    return out;
}

/// Half-power width (cycles per time unit) of the Welch line at f.
double welch_width(const Psd& psd, double f) {
    const auto k = static_cast<std::size_t>(std::llround(f / psd.df));
    if (k == 0 || k >= psd.power.size()) return psd.df;
    return half_power_width(psd.power, k) * psd.df;
}

}  // namespace

SpectralSummary line_spectrum(const std::vector<double>& x, double dt, std::size_t max_peaks) {
    const Psd psd = welch(x, dt);
    SpectralSummary s = summarize(psd, max_peaks);
    if (s.peaks.empty() || x.size() < 64) return s;
    const Periodogram whole = whole_series(x, dt);
    const double n = static_cast<double>(x.size());
    std::vector<Peak> refined;
    for (const Peak& w : s.peaks) {
        const std::vector<Line> lines = lines_in(whole, w.freq - 2.5 * psd.df, w.freq + 2.5 * psd.df, n, dt);
        if (lines.empty()) {  // not lines at full resolution (a hump): Welch's estimate, as wide as the hump
            refined.push_back(w);
            refined.back().broad = true;
            refined.back().uncertainty = std::max(w.uncertainty, 0.5 * welch_width(psd, w.freq));
            continue;
        }
        for (const Line& l : lines) {
            // a line already found from a neighbouring Welch line
            const bool seen = std::any_of(refined.begin(), refined.end(), [&](const Peak& q) {
                return std::fabs(q.freq - l.freq) < 2 / (n * dt);
            });
            if (seen) continue;
            Peak q;
            q.freq = l.freq;
            q.uncertainty = l.uncertainty;
            q.broad = l.broad;
            q.power = w.power * l.share;  // Welch's integrated power, shared by peak height
            refined.push_back(q);
        }
    }
    std::stable_sort(refined.begin(), refined.end(), [](const Peak& a, const Peak& b) { return a.power > b.power; });
    if (refined.size() > max_peaks) refined.resize(max_peaks);
    double all = 0, sharp = 0;
    for (const Peak& q : refined) {
        all += q.power;
        if (!q.broad) sharp += q.power;
    }
    s.sharp_share = all > 0 ? s.line_share * sharp / all : 0;
    s.peaks = refined;
    mark_harmonics(s);
    s.dominant = s.peaks.front().freq;
    return s;
}

}  // namespace snake::cls
