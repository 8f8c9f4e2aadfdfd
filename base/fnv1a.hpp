// FNV-1a, 64 bit: the one hash of the project (record hashes, config hashes).
//
// Errors: throws nothing.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>

namespace snake {

class Fnv1a {
public:
    static constexpr std::uint64_t kOffset = 1469598103934665603ULL;
    static constexpr std::uint64_t kPrime = 1099511628211ULL;

    void add(const void* data, std::size_t bytes) {
        const auto* p = static_cast<const unsigned char*>(data);
        for (std::size_t i = 0; i < bytes; ++i) {
            h_ ^= p[i];
            h_ *= kPrime;
        }
    }
    void add(const std::string& s) { add(s.data(), s.size()); }
    std::uint64_t value() const { return h_; }

private:
    std::uint64_t h_ = kOffset;
};

inline std::uint64_t fnv1a(const std::string& s) {
    Fnv1a h;
    h.add(s);
    return h.value();
}

}  // namespace snake
