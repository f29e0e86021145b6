#include "gltf_fuzz_case.hpp"

#include <span>

#include "io/image_decode.hpp"
#include "obj_fuzz_case.hpp"
#include "scene/gltf/gltf_loader.hpp"
#include "scene/scene_textures.hpp"
#include "util/errors.hpp"

namespace shadelab::fuzz {

namespace {

std::string imageViolation(const TextureImage& image) {
    if (image.width == 0 || image.height == 0 || image.width > ImageLimits::kMaxSide ||
        image.height > ImageLimits::kMaxSide ||
        std::uint64_t(image.width) * image.height > ImageLimits::kMaxTexels) {
        return "image of " + std::to_string(image.width) + " x " + std::to_string(image.height) +
               " texels is outside the limits";
    }
    const std::size_t expected =
        std::size_t(image.width) * image.height * 4 * (image.sixteenBit ? 2 : 1);
    if (image.pixels.size() != expected) {
        return "image has " + std::to_string(image.pixels.size()) + " bytes of pixels, not " +
               std::to_string(expected);
    }
    return {};
}

std::string textureViolation(const Scene& scene) {
    for (const Texture& texture : scene.textures) {
        if (texture.image >= scene.images.size()) {
            return "texture names a missing image";
        }
    }
    for (const TextureImage& image : scene.images) {
        if (std::string problem = imageViolation(image); !problem.empty()) {
            return problem;
        }
    }
    for (const Material& material : scene.materials) {
        for (const TextureSlot* slot : textureSlots(material)) {
            if (slot->texture < -1 ||
                (slot->present() && std::size_t(slot->texture) >= scene.textures.size())) {
                return "material '" + material.name + "' has a texture slot out of range";
            }
        }
    }
    return {};
}

}  // namespace

GltfFuzzResult runGltfFuzzCase(std::string_view data) {
    GltfFuzzResult result;
    Scene scene;
    try {
        scene = loadGltfBytes(
            kGltfFuzzPath,
            std::span(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()));
    } catch (const UserError& error) {
        result.error = error.what();
        const std::string prefix = std::string(kGltfFuzzPath) + ": ";
        if (result.error.find_first_of("\r\n") != std::string::npos) {
            result.violation = "error spans several lines: " + result.error;
        } else if (!result.error.starts_with(prefix) || result.error.size() == prefix.size()) {
            result.violation = "error does not name the file and a problem: " + result.error;
        }
        return result;
    }
    decodeSceneTextures(scene);
    result.loaded = true;
    // Warnings name the model or one of its files, all in the model's folder.
    result.violation = sceneViolation(scene, kGltfFuzzFolder);
    if (result.violation.empty()) {
        result.violation = textureViolation(scene);
    }
    return result;
}

std::string runImageFuzzCase(std::string_view data) {
    TextureImage image;
    std::string problem;
    if (!decodeImage(std::span(reinterpret_cast<const std::uint8_t*>(data.data()), data.size()),
                     image, problem)) {
        return problem.empty() ? "refused without a reason" : "";
    }
    return imageViolation(image);
}

}  // namespace shadelab::fuzz
