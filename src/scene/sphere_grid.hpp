#pragma once

#include <array>
#include <string>

#include <glm/glm.hpp>

#include "scene/materialtest.hpp"

namespace shadelab {

// A benchmark scene after Sascha Willems' Vulkan example `pbrbasic`: 7 x 7 UV spheres of
// radius 1 and 48 segments x 48 rings (poles as triangle fans: 2 * 48 + 46 * 48 * 2 = 4,512
// triangles each, 221,088 in all), 2.5 units apart, centred on the origin in the plane z = 0,
// facing +Z. One PBR material per sphere, of the example's default base colour (its "Gold"):
// metalness steps from 0.1 (bottom row) to 1 (top row), roughness from 0.05 (left column) to
// 1 (right column), both clamped as the example clamps them. `shadelab generate-spheres`
// writes it; the light set and camera below reproduce the example's view, straight at the
// grid from the front.
inline constexpr const char* kSphereGridName = "spheres";
inline constexpr int kSphereGridDimension = 7;
inline constexpr float kSphereGridSpacing = 2.5f;
inline constexpr float kSphereGridRadius = 1.0f;
inline constexpr int kSphereGridSegments = 48;
inline constexpr int kSphereGridRings = 48;
inline constexpr std::size_t kSphereGridTrianglesPerSphere =
    2 * kSphereGridSegments + std::size_t(kSphereGridRings - 2) * kSphereGridSegments * 2;

GeneratedModel generateSphereGrid();

// The material of the sphere in `row` (0: bottom) and `column` (0: left).
float sphereGridMetalness(int row);
float sphereGridRoughness(int column);

// The example's four white lights, at the corners of a 30 x 30 square 7.5 units in front of
// the grid (its lights at (+-15, 7.5, +-15) over a grid in the XZ plane, turned to face +Z).
// The light rig cannot place white lights here, so they are given as --light options.
std::array<glm::vec3, 4> sphereGridLights();

// A camera on the +Z axis looking at the origin that frames the whole grid at the default
// 50-degree vertical field of view with a margin (any aspect of at least 1).
inline constexpr glm::vec3 kSphereGridCamera{0.0f, 0.0f, 21.0f};

// The options of `shadelab bench` (or render, view) that light and frame the grid as the
// example does: four --light options and --camera-pos / --camera-target.
std::string sphereGridOptions();

}  // namespace shadelab
