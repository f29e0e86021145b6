#pragma once

#include <cstddef>
#include <cstdint>
#include <string_view>

namespace shadelab {

// A fast non-cryptographic 64-bit hash (the xxHash64 construction: four independent
// multiply-rotate lanes over 32-byte stripes, then an avalanche). Several GB/s, so hashing a
// 60 MB model costs a few milliseconds; used for mesh-cache keys and payload checksums.
// Feeding the same bytes in any number of update() calls gives the same hash as hash64().
class Hasher {
  public:
    explicit Hasher(std::uint64_t seed = 0);
    void update(const void* data, std::size_t size);
    std::uint64_t finish() const;

  private:
    std::uint64_t seed_;
    std::uint64_t lanes_[4];
    unsigned char buffer_[32];  // the bytes of an incomplete stripe
    std::size_t buffered_ = 0;
    std::uint64_t total_ = 0;
};

std::uint64_t hash64(const void* data, std::size_t size, std::uint64_t seed = 0);

inline std::uint64_t hash64(std::string_view text, std::uint64_t seed = 0) {
    return hash64(text.data(), text.size(), seed);
}

}  // namespace shadelab
