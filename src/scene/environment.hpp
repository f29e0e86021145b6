#pragma once

#include <cstdint>
#include <filesystem>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

// What lights the scene besides the point lights. `None` is the specification's constant
// ambient term; every other kind replaces it with image-based lighting of an
// equirectangular radiance map.
enum class EnvironmentKind { None, Sky, Uniform, File };

struct EnvironmentSettings {
    EnvironmentKind kind = EnvironmentKind::None;
    glm::vec3 uniformRadiance{1.0f};              // uniform:R,G,B
    std::filesystem::path file;                   // FILE.hdr / FILE.exr
    glm::vec3 sunDirection{0.35f, 0.6f, -0.72f};  // towards the sun; normalised on use, y > 0
    float rotationDegrees = 0.0f;                 // about +Y, applied when the map is looked up
    float intensity = 1.0f;                       // scales the map's radiance
    bool skybox = true;                           // draw the map behind the scene
};

// Equirectangular radiance map of kEnvironmentWidth x kEnvironmentHeight texels, RGBA32F
// (alpha unused), rows from the zenith (+Y) down. Direction d maps to
// u = 0.5 + atan2(d.x, -d.z) / (2 pi), v = acos(d.y) / pi: the image centre looks along -Z.
// Every environment is resampled to this one size, so the GPU's mip chain halves exactly and
// the CPU reference reads the very texels the GPU samples.
inline constexpr std::uint32_t kEnvironmentWidth = 1024;
inline constexpr std::uint32_t kEnvironmentHeight = 512;

struct EnvironmentMap {
    std::vector<glm::vec4> texels;  // kEnvironmentWidth * kEnvironmentHeight
};

// Builds the map the settings describe, without rotation or intensity (applied at lookup).
// Throws UserError for an unreadable file (see readEnvironmentFile). Not for `None`.
EnvironmentMap buildEnvironmentMap(const EnvironmentSettings& settings);

// The procedural sky: Preetham, Shirley, Smits, "A Practical Analytic Model for Daylight",
// SIGGRAPH 1999, turbidity 2.5, with a sun disk; zenith luminance 0.2. See environment.cpp
// for the sun and the ground.
EnvironmentMap makeSky(const glm::vec3& sunDirection);

// Equirectangular coordinates of a direction in the map's own frame, and back.
glm::dvec2 equirectUv(const glm::dvec3& direction);
glm::dvec3 equirectDirection(const glm::dvec2& uv);

// Rotating the environment by `degrees` about +Y: world direction -> map frame.
glm::dvec3 toMapFrame(const glm::dvec3& worldDirection, double degrees);

// The map's radiance towards `direction` (map frame), filtered as the GPU's linear sampler
// does at mip level 0: bilinear, wrapping in u, clamped in v.
glm::dvec3 sampleBilinear(const EnvironmentMap& map, const glm::dvec3& direction);

}  // namespace shadelab
