#pragma once

#include <string>
#include <string_view>

namespace shadelab::fuzz {

// The name the glTF fuzz cases load under, in a folder that does not exist (external files
// are never found): messages start with "fuzz.gltf:".
inline constexpr const char* kGltfFuzzFolder = "/nonexistent-shadelab-fuzz/";
inline constexpr const char* kGltfFuzzPath = "/nonexistent-shadelab-fuzz/fuzz.gltf";

struct GltfFuzzResult {
    bool loaded = false;
    std::string error;
    std::string violation;  // empty when the loader kept its contract
};

// Loads one input (JSON glTF or GLB, told apart by its first bytes) with loadGltfBytes, then
// decodes its images with decodeSceneTextures, and checks the contract: a one-line UserError
// naming the file, or a scene the renderer can use (sceneViolation) whose texture slots,
// textures and images are consistent and decoded within ImageLimits.
GltfFuzzResult runGltfFuzzCase(std::string_view data);

// Decodes one input with decodeImage; the contract: refused with a problem phrase, or an image
// within ImageLimits with exactly width * height * 4 channels of pixels.
std::string runImageFuzzCase(std::string_view data);

}  // namespace shadelab::fuzz
