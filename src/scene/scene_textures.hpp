#pragma once

#include <array>

#include "scene/scene.hpp"

namespace shadelab {

// Reads and decodes the images of `scene` (Scene::imageSources into Scene::images) on all
// cores, one image per task. Images no texture slot uses are dropped without being read. An
// image that cannot be read or decoded (missing, truncated, zero-sized, over ImageLimits) is one
// warning naming the image and the materials that use it; those materials fall back to their
// factors (the slot is cleared) and the image and its textures are removed, indices renumbered.
// Never throws for bad image data. Sets scene.load.textureMs.
void decodeSceneTextures(Scene& scene);

// The slots of `material`, for code that treats them alike.
inline std::array<TextureSlot*, 8> textureSlots(Material& material) {
    return {&material.baseColor,    &material.specularMap,  &material.emissiveMap,
            &material.roughnessMap, &material.metalnessMap, &material.normalMap,
            &material.occlusionMap, &material.opacityMap};
}
inline std::array<const TextureSlot*, 8> textureSlots(const Material& material) {
    return {&material.baseColor,    &material.specularMap,  &material.emissiveMap,
            &material.roughnessMap, &material.metalnessMap, &material.normalMap,
            &material.occlusionMap, &material.opacityMap};
}

}  // namespace shadelab
