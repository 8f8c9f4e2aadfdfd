#include "sweeps/run/progress.hpp"

#include <utility>

#include <string>
#include <unistd.h>

namespace snake {

namespace {
std::string clock_text(double s) {
    if (!(s >= 0) || s > 1e8) return "--:--";
    const long t = static_cast<long>(s + 0.5);
    char b[32];
    if (t >= 3600)
        std::snprintf(b, sizeof b, "%ld:%02ld:%02ld", t / 3600, (t / 60) % 60, t % 60);
    else
        std::snprintf(b, sizeof b, "%02ld:%02ld", t / 60, t % 60);
    return b;
}
}  // namespace

Progress::Progress(std::size_t total, std::size_t already_done, bool enabled, ProgressCallback callback)
    : total_(total), base_(already_done), enabled_(enabled), tty_(::isatty(2) != 0), callback_(std::move(callback)),
      start_(std::chrono::steady_clock::now()), last_(start_) {
    print(true);
}

void Progress::tick(bool failed) {
    ++done_;
    if (failed) ++failed_;
    print(false);
    if (callback_) callback_(base_ + done_, total_, failed);
}

void Progress::print(bool force) {
    if (!enabled_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since_last = std::chrono::duration<double>(now - last_).count();
    if (!force && since_last < (tty_ ? 0.2 : 10.0)) return;
    last_ = now;
    const double elapsed = std::chrono::duration<double>(now - start_).count();
    const std::size_t all_done = base_ + done_;
    const double per_min = elapsed > 0 ? 60.0 * static_cast<double>(done_) / elapsed : 0.0;
    const double eta = done_ > 0 ? elapsed / static_cast<double>(done_) * static_cast<double>(total_ - all_done) : -1;
    const double frac = total_ ? static_cast<double>(all_done) / static_cast<double>(total_) : 1.0;
    if (tty_) {
        const int width = 30, filled = static_cast<int>(frac * width);
        std::string bar(static_cast<std::size_t>(filled), '#');
        bar.resize(width, '.');
        std::fprintf(stderr, "\r[%s] %zu/%zu runs  %.1f runs/min  ETA %s  failed %zu ", bar.c_str(), all_done, total_,
                     per_min, clock_text(eta).c_str(), failed_);
    } else {
        std::fprintf(stderr, "progress: %zu/%zu runs (%.0f%%), %.1f runs/min, ETA %s, failed %zu\n", all_done, total_,
                     100 * frac, per_min, clock_text(eta).c_str(), failed_);
    }
    std::fflush(stderr);
}

void Progress::finish() {
    print(true);
    if (enabled_ && tty_) std::fprintf(stderr, "\n");
}

}  // namespace snake
