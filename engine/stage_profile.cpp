#include "engine/stage_profile.hpp"

#include "engine/detail/profile_hooks.hpp"

#include <LinearMath/btQuickprof.h>

#include <atomic>
#include <chrono>
#include <map>
#include <mutex>

namespace snake {

using namespace detail;  // the engine's own internals (engine/detail/)

namespace {

using Clock = std::chrono::steady_clock;

std::atomic<bool> g_on{false};

struct ThreadProfile {
    std::vector<std::pair<std::string, Clock::time_point>> open;  // path of each open zone, its start
    std::map<std::string, std::size_t> index;                      // path -> entry
    std::vector<StageTime> times;
};
thread_local ThreadProfile t_profile;

void enter(const char* name) {
    if (!g_on.load(std::memory_order_relaxed)) return;
    ThreadProfile& p = t_profile;
    std::string path = p.open.empty() ? std::string(name) : p.open.back().first + "/" + name;
    if (p.index.find(path) == p.index.end()) {  // listed in the order first entered
        p.index.emplace(path, p.times.size());
        p.times.push_back({path, 0.0, 0});
    }
    p.open.emplace_back(std::move(path), Clock::now());
}

void leave() {
    if (!g_on.load(std::memory_order_relaxed)) return;
    ThreadProfile& p = t_profile;
    if (p.open.empty()) return;  // a zone entered before timing started
    const auto now = Clock::now();
    auto [path, start] = std::move(p.open.back());
    p.open.pop_back();
    StageTime& s = p.times[p.index.at(path)];
    s.seconds += std::chrono::duration<double>(now - start).count();
    ++s.calls;
}

}  // namespace

void detail::install_profile_hooks() {
    // Bullet's built-in profiler keeps global per-thread trees and costs time; these hooks
    // replace it, and do nothing unless a benchmark turns the stage profile on.
    static std::once_flag once;
    std::call_once(once, [] {
        btSetCustomEnterProfileZoneFunc(enter);
        btSetCustomLeaveProfileZoneFunc(leave);
    });
}

void enable_stage_profile(bool on) {
    install_profile_hooks();
    t_profile = ThreadProfile{};
    g_on.store(on, std::memory_order_relaxed);
}

std::vector<StageTime> stage_profile() { return t_profile.times; }

}  // namespace snake
