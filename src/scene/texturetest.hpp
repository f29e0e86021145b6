#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace shadelab {

// One file of a generated model: its name (inside the model's folder) and its bytes.
struct GeneratedFile {
    std::string name;
    std::vector<std::uint8_t> bytes;
};

// The textured material-test scene (`shadelab generate-texturetest`): five UV spheres in a
// row on a ground plane, lit like the material test, with generated textures:
//   checker       base colour (map_Kd, sRGB): an 8 x 8 checker of two colours
//   bumps         normal map (norm): a tangent-space map of round bumps, on a grey sphere
//   rough         roughness map (map_Pr): stripes of r = 0.1 ... 1 along u
//   metal         metalness map (map_Pm): stripes of M = 0 and 1 along u, on gold
//   everything    all of the above together, and the ground plane checkered and bumped
// OBJ + MTL + PNG; the OBJ has texture coordinates (v up, as OBJ has it) and normals.
// `textureSize` is the side of each texture in texels (a power of two, at least 8).
std::vector<GeneratedFile> generateTextureTest(std::uint32_t textureSize = 256);

inline constexpr const char* kTextureTestName = "texturetest";

}  // namespace shadelab
