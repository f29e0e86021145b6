#include "util/hash.hpp"

#include <algorithm>
#include <cstring>

namespace shadelab {

namespace {

constexpr std::uint64_t kPrime1 = 0x9E3779B185EBCA87ull;
constexpr std::uint64_t kPrime2 = 0xC2B2AE3D27D4EB4Full;
constexpr std::uint64_t kPrime3 = 0x165667B19E3779F9ull;
constexpr std::uint64_t kPrime4 = 0x85EBCA77C2B2AE63ull;
constexpr std::uint64_t kPrime5 = 0x27D4EB2F165667C5ull;

std::uint64_t rotateLeft(std::uint64_t value, int bits) {
    return (value << bits) | (value >> (64 - bits));
}

std::uint64_t load64(const unsigned char* p) {
    std::uint64_t value;
    std::memcpy(&value, p, 8);  // unaligned-safe; little-endian hosts only (x86-64, ARM64)
    return value;
}

std::uint32_t load32(const unsigned char* p) {
    std::uint32_t value;
    std::memcpy(&value, p, 4);
    return value;
}

std::uint64_t round(std::uint64_t accumulator, std::uint64_t input) {
    accumulator += input * kPrime2;
    return rotateLeft(accumulator, 31) * kPrime1;
}

std::uint64_t mergeRound(std::uint64_t hash, std::uint64_t lane) {
    hash ^= round(0, lane);
    return hash * kPrime1 + kPrime4;
}

void stripe(std::uint64_t lanes[4], const unsigned char* p) {
    for (int lane = 0; lane < 4; ++lane) {
        lanes[lane] = round(lanes[lane], load64(p + 8 * lane));
    }
}

}  // namespace

Hasher::Hasher(std::uint64_t seed)
    : seed_(seed), lanes_{seed + kPrime1 + kPrime2, seed + kPrime2, seed, seed - kPrime1} {}

void Hasher::update(const void* data, std::size_t size) {
    if (size == 0) {
        return;  // data may be null then, which memcpy must not see
    }
    const auto* p = static_cast<const unsigned char*>(data);
    total_ += size;
    if (buffered_ > 0) {
        const std::size_t take = std::min(size, sizeof(buffer_) - buffered_);
        std::memcpy(buffer_ + buffered_, p, take);
        buffered_ += take;
        p += take;
        size -= take;
        if (buffered_ < sizeof(buffer_)) {
            return;
        }
        stripe(lanes_, buffer_);
        buffered_ = 0;
    }
    for (; size >= 32; p += 32, size -= 32) {
        stripe(lanes_, p);
    }
    std::memcpy(buffer_, p, size);
    buffered_ = size;
}

std::uint64_t Hasher::finish() const {
    std::uint64_t hash;
    if (total_ >= 32) {
        hash = rotateLeft(lanes_[0], 1) + rotateLeft(lanes_[1], 7) + rotateLeft(lanes_[2], 12) +
               rotateLeft(lanes_[3], 18);
        for (const std::uint64_t lane : lanes_) {
            hash = mergeRound(hash, lane);
        }
    } else {
        hash = seed_ + kPrime5;
    }
    hash += total_;
    const unsigned char* p = buffer_;
    const unsigned char* const end = buffer_ + buffered_;
    for (; p + 8 <= end; p += 8) {
        hash ^= round(0, load64(p));
        hash = rotateLeft(hash, 27) * kPrime1 + kPrime4;
    }
    if (p + 4 <= end) {
        hash ^= std::uint64_t{load32(p)} * kPrime1;
        hash = rotateLeft(hash, 23) * kPrime2 + kPrime3;
        p += 4;
    }
    for (; p < end; ++p) {
        hash ^= std::uint64_t{*p} * kPrime5;
        hash = rotateLeft(hash, 11) * kPrime1;
    }
    // Avalanche: every input bit affects every output bit.
    hash ^= hash >> 33;
    hash *= kPrime2;
    hash ^= hash >> 29;
    hash *= kPrime3;
    hash ^= hash >> 32;
    return hash;
}

std::uint64_t hash64(const void* data, std::size_t size, std::uint64_t seed) {
    Hasher hasher(seed);
    hasher.update(data, size);
    return hasher.finish();
}

}  // namespace shadelab
