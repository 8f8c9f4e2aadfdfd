#include "classify/signal/spectrum.hpp"

#include "base/constants.hpp"

#include "classify/signal/fft.hpp"

#include <algorithm>
#include <cmath>
#include <complex>

namespace snake::cls {

namespace {


std::size_t segment_length(std::size_t n, std::size_t want) {
    if (want) return std::min(want, n);
    std::size_t s = 64;
    while (s * 2 <= n / 8) s *= 2;
    return std::min(s, n);
}

// Hann-windowed, linearly detrended segment starting at `start`.
std::vector<double> prepared(const std::vector<double>& x, std::size_t start, std::size_t len, const std::vector<double>& w) {
    double st = 0, sx = 0, stt = 0, stx = 0;
    for (std::size_t i = 0; i < len; ++i) {
        const double t = static_cast<double>(i);
        st += t;
        sx += x[start + i];
        stt += t * t;
        stx += t * x[start + i];
    }
    const double n = static_cast<double>(len);
    const double slope = (n * stx - st * sx) / (n * stt - st * st), icept = (sx - slope * st) / n;
    std::vector<double> seg(len);
    for (std::size_t i = 0; i < len; ++i) seg[i] = (x[start + i] - (icept + slope * static_cast<double>(i))) * w[i];
    return seg;
}

std::vector<double> hann(std::size_t len) {
    std::vector<double> w(len);
    for (std::size_t i = 0; i < len; ++i) w[i] = 0.5 - 0.5 * std::cos(2 * kPi * static_cast<double>(i) / static_cast<double>(len));
    return w;
}

}  // namespace

std::vector<double> windowed_segment(const std::vector<double>& x, std::size_t start, std::size_t len) {
    return prepared(x, start, len, hann(len));
}

Psd welch(const std::vector<double>& x, double dt, std::size_t segment) {
    Psd p;
    const std::size_t len = segment_length(x.size(), segment), hop = std::max<std::size_t>(1, len / 2);
    const std::vector<double> w = hann(len);
    double wss = 0;
    for (double v : w) wss += v * v;
    std::vector<double> acc(len / 2 + 1, 0.0);
    std::size_t count = 0;
    for (std::size_t start = 0; start + len <= x.size(); start += hop, ++count) {
        const auto X = rfft(prepared(x, start, len, w));
        for (std::size_t k = 0; k < X.size(); ++k) acc[k] += std::norm(X[k]);
    }
    p.df = 1.0 / (static_cast<double>(len) * dt);
    for (std::size_t k = 0; k < acc.size(); ++k) {
        double v = acc[k] / count * dt / wss;
        if (k != 0 && !(len % 2 == 0 && k == len / 2)) v *= 2;
        p.freq.push_back(static_cast<double>(k) * p.df);
        p.power.push_back(v);
    }
    return p;
}

SpectralSummary summarize(const Psd& p, std::size_t max_peaks) {
    SpectralSummary s;
    const std::size_t n = p.power.size();
    double total = 0;
    for (std::size_t k = 1; k < n; ++k) total += p.power[k];  // without the mean
    if (total <= 0 || n < 5) return s;
    double h = 0;
    for (std::size_t k = 1; k < n; ++k)
        if (p.power[k] > 0) {
            const double q = p.power[k] / total;
            h -= q * std::log(q);
        }
    s.entropy = h / std::log(static_cast<double>(n - 1));
    std::vector<double> sorted(p.power.begin() + 1, p.power.end());
    std::nth_element(sorted.begin(), sorted.begin() + static_cast<long>(sorted.size() / 2), sorted.end());
    const double background = sorted[sorted.size() / 2];
    // local maxima well above the background, strongest first
    // A line is sharp: a Hann-windowed sinusoid falls by ~30 dB three bins from its centre,
    // while a broad hump (narrow-band chaos, noise) does not.
    auto sharp = [&](std::size_t k) {
        const double left = k >= 3 ? p.power[k - 3] : 0.0, right = k + 3 < n ? p.power[k + 3] : 0.0;
        return p.power[k] > 20 * std::min(left, right);  // one flank may hold a neighbouring line
    };
    // (bins 0 and 1 hold the mean and the leakage of the detrended window: no lines there;
    // the last bin, the Nyquist frequency, is a line if it tops its neighbour)
    std::vector<std::size_t> cand;
    for (std::size_t k = 2; k < n; ++k)
        if (p.power[k] >= p.power[k - 1] && (k + 1 == n || p.power[k] > p.power[k + 1]) &&
            p.power[k] > 100 * background && p.power[k] > 1e-6 * total && sharp(k))
            cand.push_back(k);
    std::sort(cand.begin(), cand.end(), [&](std::size_t a, std::size_t b) { return p.power[a] > p.power[b]; });
    // a line must carry at least 1e-3 of the strongest one
    while (!cand.empty() && p.power[cand.back()] < 1e-3 * p.power[cand.front()]) cand.pop_back();
    std::vector<char> used(n, 0);
    double in_lines = 0;
    for (std::size_t k : cand) {
        if (s.peaks.size() >= max_peaks) break;
        if (used[k]) continue;
        Peak pk;
        double sw = 0, swf = 0;
        for (std::size_t j = (k >= 3 ? k - 2 : 1); j <= std::min(n - 1, k + 2); ++j) {  // never bin 0, the mean
            if (!used[j]) {
                pk.power += p.power[j];
                used[j] = 1;
            }
            sw += p.power[j];
            swf += p.power[j] * p.freq[j];
        }
        pk.freq = swf / sw;  // power-weighted centre of the line
        in_lines += pk.power;
        s.peaks.push_back(pk);
    }
    s.line_share = in_lines / total;
    s.sharp_share = s.line_share;
    for (Peak& pk : s.peaks) pk.uncertainty = 0.5 * p.df;
    mark_harmonics(s);
    if (!s.peaks.empty()) s.dominant = s.peaks.front().freq;
    return s;
}

void mark_harmonics(SpectralSummary& s) {
    auto& pk = s.peaks;
    for (Peak& q : pk) {
        q.harmonic_of = -1;
        q.harmonic = 1;
    }
    const auto within = [](double d, double u2) { return std::fabs(d) <= 3 * std::sqrt(u2); };
    for (std::size_t i = 0; i < pk.size(); ++i) {
        const double ui2 = pk[i].uncertainty * pk[i].uncertainty;
        for (std::size_t j = 0; j < i && pk[i].harmonic_of < 0; ++j) {
            // a sharp line is no harmonic of a broad one (the harmonics of a broadened line
            // are broader still), and the width of a broad line is no tolerance for a sharp one
            if (pk[i].broad != pk[j].broad) continue;
            const double uj2 = pk[j].uncertainty * pk[j].uncertainty;
            const double m = std::round(pk[i].freq / pk[j].freq);
            if (m >= 2 && m <= 20 && within(pk[i].freq - m * pk[j].freq, ui2 + m * m * uj2)) {
                pk[i].harmonic_of = static_cast<int>(j);
                pk[i].harmonic = static_cast<int>(m);
            }
            // a sub-harmonic of a stronger peak (the stronger one is then its harmonic)
            const double mi = std::round(pk[j].freq / pk[i].freq);
            if (pk[i].harmonic_of < 0 && pk[j].harmonic_of < 0 && mi >= 2 && mi <= 20 &&
                within(pk[j].freq - mi * pk[i].freq, uj2 + mi * mi * ui2)) {
                pk[j].harmonic_of = static_cast<int>(i);
                pk[j].harmonic = static_cast<int>(mi);
            }
        }
        for (std::size_t a = 0; a < i && pk[i].harmonic_of < 0; ++a)
            for (std::size_t b = a + 1; b < i && pk[i].harmonic_of < 0; ++b) {
                if (pk[a].broad != pk[i].broad || pk[b].broad != pk[i].broad) continue;
                const double u2 = ui2 + pk[a].uncertainty * pk[a].uncertainty + pk[b].uncertainty * pk[b].uncertainty;
                for (double c : {pk[a].freq + pk[b].freq, std::fabs(pk[a].freq - pk[b].freq)})
                    if (pk[i].harmonic_of < 0 && within(pk[i].freq - c, u2)) {
                        pk[i].harmonic_of = static_cast<int>(a);
                        pk[i].harmonic = 0;
                    }
            }
    }
    s.independent = 0;
    s.broad = 0;
    for (const Peak& q : pk) {
        s.independent += q.harmonic_of < 0;
        s.broad += q.broad;
    }
}

void cross_phase(const std::vector<double>& a, const std::vector<double>& b, double dt, double f, double* phase,
                 double* coherence, std::size_t segment) {
    const std::size_t n = std::min(a.size(), b.size());
    const std::size_t len = segment_length(n, segment), hop = std::max<std::size_t>(1, len / 2);
    const std::vector<double> w = hann(len);
    const std::size_t k = std::min(len / 2, static_cast<std::size_t>(std::llround(f * len * dt)));
    std::complex<double> sab = 0;
    double saa = 0, sbb = 0;
    for (std::size_t start = 0; start + len <= n; start += hop) {
        const auto A = rfft(prepared(a, start, len, w)), B = rfft(prepared(b, start, len, w));
        sab += std::conj(A[k]) * B[k];
        saa += std::norm(A[k]);
        sbb += std::norm(B[k]);
    }
    if (phase) *phase = std::arg(sab);
    if (coherence) *coherence = saa > 0 && sbb > 0 ? std::norm(sab) / (saa * sbb) : 0.0;
}

}  // namespace snake::cls
