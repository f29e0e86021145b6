#pragma once

#include <map>
#include <string>
#include <utility>
#include <vector>

#include "scene/gltf/tinygltf_config.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// Largest Blinn-Phong exponent the shaders distinguish: roughnessFromShininess (shaders/brdf.glsl)
// clamps a = sqrt(2 / (alpha_p + 2)) at 1e-3, i.e. alpha_p = 2 / 1e-6 - 2.
inline constexpr float kMaxShininess = 1999998.0f;

// alpha_p = 2 / r^4 - 2, the inverse of pbr-custom's a = sqrt(2 / (alpha_p + 2)) with a = r^2,
// clamped to [0, kMaxShininess].
float shininessFromRoughness(float roughness);

// Maps glTF materials, textures, samplers and images onto the Scene's (README, "Models and
// textures", has the table). Images are only referenced (Scene::imageSources); `usableImage`
// says which images the loader could locate (others leave their slots empty). Each texture is
// created once per (glTF texture, colour space).
class GltfMaterialConverter {
  public:
    GltfMaterialConverter(const tinygltf::Model& model, const std::string& label,
                          const std::vector<bool>& usableImage, Scene& scene)
        : model_(model), label_(label), usableImage_(usableImage), scene_(scene) {}

    // The glTF material `index` (-1: the specification's default material) as a Scene material.
    Material convert(int index);

  private:
    TextureSlot slot(const tinygltf::TextureInfo& info, bool srgb, const std::string& material);
    TextureSlot slot(int textureIndex, int texCoord, const tinygltf::ExtensionMap& extensions,
                     bool srgb, const std::string& material);
    std::int32_t texture(int textureIndex, bool srgb);
    void warnOnce(const std::string& text);

    const tinygltf::Model& model_;
    const std::string& label_;
    const std::vector<bool>& usableImage_;
    Scene& scene_;
    std::map<std::pair<int, bool>, std::int32_t> textures_;
    std::vector<std::string> warned_;
};

}  // namespace shadelab
