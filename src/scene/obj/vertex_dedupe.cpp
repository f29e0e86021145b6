#include "scene/obj/vertex_dedupe.hpp"

#include <stdexcept>

namespace shadelab {

VertexDedupe::VertexDedupe(std::size_t expectedKeys) {
    unsigned bits = 4;
    while ((std::size_t{1} << bits) < 2 * expectedKeys) {
        ++bits;
    }
    slots_.assign(std::size_t{1} << bits, kEmpty);
    shift_ = 64 - bits;
    keys_.reserve(expectedKeys);
}

std::uint32_t VertexDedupe::findOrInsert(std::uint64_t key, bool& inserted) {
    const std::size_t mask = slots_.size() - 1;
    for (std::size_t slot = slotOf(key);; slot = (slot + 1) & mask) {
        const std::uint32_t index = slots_[slot];
        if (index == kEmpty) {
            if (keys_.size() >= kEmpty) {
                throw std::length_error("more distinct vertices than 32-bit indices can address");
            }
            const auto added = static_cast<std::uint32_t>(keys_.size());
            slots_[slot] = added;
            keys_.push_back(key);
            inserted = true;
            // Keep the load at or below one half so probes stay short.
            if (2 * keys_.size() > slots_.size()) {
                grow();
            }
            return added;
        }
        if (keys_[index] == key) {
            inserted = false;
            return index;
        }
    }
}

void VertexDedupe::grow() {
    slots_.assign(slots_.size() * 2, kEmpty);
    --shift_;
    const std::size_t mask = slots_.size() - 1;
    for (std::uint32_t index = 0; index < keys_.size(); ++index) {
        std::size_t slot = slotOf(keys_[index]);
        while (slots_[slot] != kEmpty) {
            slot = (slot + 1) & mask;
        }
        slots_[slot] = index;
    }
}

}  // namespace shadelab
