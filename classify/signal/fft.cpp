#include "classify/signal/fft.hpp"

#include <fftw3.h>

#include <algorithm>
#include <memory>
#include <mutex>
#include <new>
#include <stdexcept>
#include <string>

namespace snake::cls {

namespace {
std::mutex& planner_mutex() {
    static std::mutex m;
    return m;
}

/// The plans of one length, made once on their own buffers from fftw_malloc (aligned for
/// FFTW's SIMD codelets, so every thread gets the same plan and the same results to the bit,
/// whatever the alignment of the callers' arrays) and executed on those buffers only.
struct SizedPlans {
    std::size_t n = 0;
    double* real = nullptr;
    fftw_complex* spectrum = nullptr;
    fftw_plan forward = nullptr, backward = nullptr;

    explicit SizedPlans(std::size_t size) : n(size) {
        const int len = static_cast<int>(size);
        std::lock_guard<std::mutex> lock(planner_mutex());
        real = fftw_alloc_real(size);
        spectrum = fftw_alloc_complex(size / 2 + 1);
        if (!real || !spectrum) throw std::bad_alloc();
        forward = fftw_plan_dft_r2c_1d(len, real, spectrum, FFTW_ESTIMATE);
        backward = fftw_plan_dft_c2r_1d(len, spectrum, real, FFTW_ESTIMATE);
    }
    ~SizedPlans() {
        std::lock_guard<std::mutex> lock(planner_mutex());
        fftw_destroy_plan(forward);
        fftw_destroy_plan(backward);
        fftw_free(real);
        fftw_free(spectrum);
    }
    SizedPlans(const SizedPlans&) = delete;
    SizedPlans& operator=(const SizedPlans&) = delete;
};

/// Every thread keeps the plans of the last few lengths it used (a classification uses a
/// handful: the surrogates' length, the spectrum's segments): a plan per call cost a tenth of
/// a classification (about 1900 plans for the 19 IAAFT surrogates).
constexpr std::size_t kCachedLengths = 8;

SizedPlans& plans_for(std::size_t n) {
    thread_local std::vector<std::unique_ptr<SizedPlans>> cache;  // most recently used last
    for (std::size_t i = cache.size(); i-- > 0;)
        if (cache[i]->n == n) {
            if (i + 1 != cache.size()) {
                auto hit = std::move(cache[i]);
                cache.erase(cache.begin() + static_cast<long>(i));
                cache.push_back(std::move(hit));
            }
            return *cache.back();
        }
    if (cache.size() == kCachedLengths) cache.erase(cache.begin());
    cache.push_back(std::make_unique<SizedPlans>(n));
    return *cache.back();
}
}  // namespace

std::vector<std::complex<double>> rfft(const std::vector<double>& x) {
    if (x.empty()) throw std::invalid_argument("rfft: an empty series");
    SizedPlans& p = plans_for(x.size());
    std::copy(x.begin(), x.end(), p.real);
    fftw_execute(p.forward);
    const auto* spec = reinterpret_cast<const std::complex<double>*>(p.spectrum);
    return std::vector<std::complex<double>>(spec, spec + x.size() / 2 + 1);
}

std::vector<double> irfft(const std::vector<std::complex<double>>& X, std::size_t n) {
    if (n == 0) throw std::invalid_argument("irfft: an empty series");
    if (X.size() < n / 2 + 1)
        throw std::invalid_argument("irfft: " + std::to_string(X.size()) + " coefficients for " + std::to_string(n) + " samples");
    SizedPlans& p = plans_for(n);
    std::copy(X.begin(), X.begin() + static_cast<long>(n / 2 + 1), reinterpret_cast<std::complex<double>*>(p.spectrum));  // c2r overwrites its input
    fftw_execute(p.backward);
    std::vector<double> out(p.real, p.real + n);
    for (double& v : out) v /= static_cast<double>(n);
    return out;
}

}  // namespace snake::cls
