#pragma once

#include <array>
#include <optional>

#include <glm/glm.hpp>

#include "scene/scene.hpp"
#include "shading/types.hpp"

// Texture maps as the shaders apply them (README, "Textures, normal maps and alpha"), in
// double precision, for the GPU-vs-reference tests. The reference looks texels up itself.
namespace shadelab::reference {

double srgbToLinear(double encoded);

// The slot's texture coordinate: offset + R(rotation) S(scale) uv.
glm::dvec2 slotCoordinate(const TextureSlot& slot, const glm::dvec2& uv);

// A coordinate in texels' units reduced into [0, size) by the wrap mode, as Vulkan's address
// modes do for NEAREST sampling: the index of the texel (u * size) lies in.
std::uint32_t wrappedTexelIndex(double coordinate, std::uint32_t size, TextureWrap wrap);

// The texel NEAREST sampling at level 0 returns at `uv` (already slot-transformed): linear
// values in [0, 1], the colour channels sRGB-decoded when `srgb`.
glm::dvec4 nearestTexel(const TextureImage& image, bool srgb, const SamplerSettings& sampler,
                        const glm::dvec2& uv);

// alpha_p = 2 / r^4 - 2, with r^4 bounded below by 1e-6 as the shaders bound a = r^2 >= 1e-3.
double shininessFromRoughness(double r);

// The normal-mapped normal: normalize(T x + B y + N z), (x, y, z) = 2 texel - 1 with x, y
// scaled by `scale`. T, B, N unit; B is the map's +y (towards decreasing v).
glm::dvec3 perturbedNormal(const glm::dvec3& n, const glm::dvec3& t, const glm::dvec3& b,
                           const glm::dvec3& texel, double scale);

// Each slot's texel (SL_SLOT_* order) where the material has that map.
using SlotTexels = std::array<std::optional<glm::dvec4>, 8>;

// The texels of every map of `material` at texture coordinate `uv`, NEAREST at level 0.
SlotTexels lookUpTexels(const Scene& scene, const Material& material, const glm::dvec2& uv);

// The material the models shade with at a point: factors times maps (and vertex colour).
struct TexturedInputs {
    MaterialParams params;
    double alpha = 1.0;
};
TexturedInputs applyTextures(const Material& material, const SlotTexels& texels,
                             const glm::dvec4& vertexColor = glm::dvec4(1.0));

}  // namespace shadelab::reference
