#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

namespace shadelab {

// Gives each distinct 64-bit vertex key a dense index (0, 1, 2, ... in order of first
// appearance). An open-addressing hash table with linear probing: a few cache misses per lookup
// and 4 bytes per slot, much leaner than std::unordered_map for millions of corners.
class VertexDedupe {
  public:
    explicit VertexDedupe(std::size_t expectedKeys);

    // The index of `key`; a new key gets the next index and sets `inserted`.
    std::uint32_t findOrInsert(std::uint64_t key, bool& inserted);

    std::size_t size() const { return keys_.size(); }

  private:
    static constexpr std::uint32_t kEmpty = 0xFFFFFFFFu;

    std::size_t slotOf(std::uint64_t key) const {
        // Fibonacci hashing: the top bits of key * 2^64/phi are well mixed.
        return static_cast<std::size_t>((key * 0x9E3779B97F4A7C15ull) >> shift_);
    }
    void grow();

    std::vector<std::uint32_t> slots_;  // an index into keys_, or kEmpty
    std::vector<std::uint64_t> keys_;   // the key of each index
    unsigned shift_ = 0;                // 64 - log2(slots_.size())
};

}  // namespace shadelab
