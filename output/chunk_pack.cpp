#include "output/chunk_pack.hpp"

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <stdexcept>

namespace snake::out {

namespace {

/// The value v in the file's little-endian layout at `out` (4 bytes: float32, 8: float64).
void put_value(double v, bool float32, unsigned char* out) {
    if (float32) {
        const float f = static_cast<float>(v);
        std::uint32_t u;
        std::memcpy(&u, &f, 4);
        for (int b = 0; b < 4; ++b) out[b] = static_cast<unsigned char>(u >> (8 * b));
    } else {
        std::uint64_t u;
        std::memcpy(&u, &v, 8);
        for (int b = 0; b < 8; ++b) out[b] = static_cast<unsigned char>(u >> (8 * b));
    }
}

}  // namespace

std::size_t chunk_rows(const Array& a) {
    return std::min<std::size_t>(a.rows, std::max<std::size_t>(1, 16384 / std::max<std::size_t>(1, a.cols)));
}

std::vector<std::vector<unsigned char>> pack_chunks(const Array& a) {
    std::vector<std::vector<unsigned char>> chunks;
    if (a.rows * a.cols == 0) return chunks;
    const std::size_t per = chunk_rows(a), values = per * a.cols, size = a.float32 ? 4 : 8;
    std::vector<unsigned char> raw(values * size), shuffled(values * size);
    for (std::size_t first = 0; first < a.rows; first += per) {
        std::fill(raw.begin(), raw.end(), 0);  // the part past the data: zeros (HDF5's fill)
        const std::size_t n = std::min(per, a.rows - first) * a.cols;
        for (std::size_t i = 0; i < n; ++i) put_value(a.data[first * a.cols + i], a.float32, &raw[i * size]);
        for (std::size_t b = 0; b < size; ++b)
            for (std::size_t i = 0; i < values; ++i) shuffled[b * values + i] = raw[i * size + b];
        uLongf out_size = compressBound(static_cast<uLong>(shuffled.size()));
        std::vector<unsigned char> out(out_size);
        if (compress2(out.data(), &out_size, shuffled.data(), static_cast<uLong>(shuffled.size()), kDeflateLevel) != Z_OK)
            throw std::runtime_error("deflate of " + a.name + " failed");
        out.resize(out_size);
        chunks.push_back(std::move(out));
    }
    return chunks;
}

void pack_arrays(RunData& run) {
    for (Array& a : run.arrays)
        if (a.packed.empty()) a.packed = pack_chunks(a);
}

}  // namespace snake::out
