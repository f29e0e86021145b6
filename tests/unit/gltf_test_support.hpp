#pragma once

#include <cstdint>
#include <vector>

#include "gltf_writer.hpp"

namespace shadelab::testing {

// Component types and modes as glTF numbers them.
inline constexpr int kFloat = 5126;
inline constexpr int kUnsignedByte = 5121;
inline constexpr int kUnsignedShort = 5123;
inline constexpr int kByte = 5120;
inline constexpr int kNearest = 9728;
inline constexpr int kLinear = 9729;

// A unit quad in the xy plane facing +z, uv (0, 0) at its top-left corner (x = 0, y = 1), as a
// glTF mesh; `mirrorU` runs u from right to left. Returns the mesh index.
inline int addQuad(GltfWriter& writer, int material, bool mirrorU = false, bool normals = true) {
    const std::vector<float> positions = {0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0};
    std::vector<float> uvs = {0, 1, 1, 1, 1, 0, 0, 0};
    if (mirrorU) {
        for (std::size_t i = 0; i < uvs.size(); i += 2) {
            uvs[i] = 1.0f - uvs[i];
        }
    }
    nlohmann::json attributes = {{"POSITION", writer.addFloats(positions, 3)},
                                 {"TEXCOORD_0", writer.addFloats(uvs, 2)}};
    if (normals) {
        attributes["NORMAL"] = writer.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, 3);
    }
    const int indices = writer.addIndices16({0, 1, 2, 0, 2, 3});
    return writer.addMesh(attributes, indices, material);
}

// 2 x 2 RGBA texels: red, green / blue, white (top row first).
inline std::vector<std::uint8_t> checker2x2() {
    return {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255};
}

}  // namespace shadelab::testing
