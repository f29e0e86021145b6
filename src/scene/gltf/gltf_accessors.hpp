#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/gltf/tinygltf_config.hpp"

namespace shadelab {

// Reads glTF accessors with every range checked: the buffer view inside its buffer, every
// element (at the view's byte stride) inside the view, sparse indices and values inside theirs
// and the indices below the accessor's count. Any problem throws UserError
// "<label>: accessor N: <what>". Every component type is read; normalized integers map to
// [0, 1] or [-1, 1] as the glTF specification defines, other integers to their values.
class AccessorReader {
  public:
    // Accessors with no buffer view (all zero, perhaps sparse) may hold at most this many
    // elements; others are bounded by their buffer's size.
    static constexpr std::uint64_t kMaxUnbackedElements = std::uint64_t(1) << 24;

    AccessorReader(const tinygltf::Model& model, const std::string& label)
        : model_(model), label_(label) {}

    // Elements of accessor `index` as vec4 (missing components 0), checking that its type has
    // between minComponents and maxComponents components (VEC2 = 2 ... VEC4 = 4, SCALAR = 1).
    std::vector<glm::vec4> readFloats(int index, int minComponents, int maxComponents,
                                      const char* what) const;

    // A SCALAR accessor of unsigned integers (primitive indices).
    std::vector<std::uint32_t> readIndices(int index) const;

    // The element count of accessor `index` (checked to exist).
    std::uint64_t count(int index) const;

  private:
    const tinygltf::Accessor& accessor(int index) const;
    [[noreturn]] void fail(int index, const std::string& what) const;
    // The bytes of a buffer view, checked to lie inside its buffer; `size` set to its length.
    const std::uint8_t* viewBytes(int accessorIndex, int view, std::uint64_t& size) const;
    // Reads `count` elements of `components` components of `componentType` starting at `data`
    // with `stride` bytes between elements, into `out` (converted to float).
    void decode(const std::uint8_t* data, std::uint64_t count, std::uint64_t stride,
                int componentType, int components, bool normalized, glm::vec4* out) const;
    // Checks that `count` elements of `elementBytes` each, `stride` apart, starting at
    // `offset`, fit in `size` bytes.
    void checkRange(int index, std::uint64_t offset, std::uint64_t count, std::uint64_t stride,
                    std::uint64_t elementBytes, std::uint64_t size, const char* what) const;

    const tinygltf::Model& model_;
    const std::string& label_;
};

}  // namespace shadelab
