#pragma once

#include <cstdint>
#include <filesystem>
#include <span>

#include "scene/scene.hpp"

namespace shadelab {

// Limits of a flattened glTF scene (instancing can multiply a small file's geometry): more is
// refused with one line rather than allocated. 2^25 vertices are 2 GiB of vertex data.
struct GltfLimits {
    static constexpr std::uint64_t kMaxVertices = std::uint64_t(1) << 25;
    static constexpr std::uint64_t kMaxIndices = std::uint64_t(1) << 27;
    static constexpr std::uint64_t kMaxBufferBytes = std::uint64_t(1) << 31;  // each buffer file
};

// Loads a glTF 2.0 model, `.gltf` (external files or data URIs) or `.glb` (told apart by the
// content, not the name): the default scene (else scene 0), every node's mesh flattened into
// world space, materials mapped onto the lab's (README, "Models and textures"). Images are
// referenced, not decoded (Scene::imageSources; decodeSceneTextures decodes them).
// Throws UserError with one line "<path>: <what is wrong>" for anything that is not a usable
// model; non-fatal problems are one line each in Scene::warnings. External buffers and images
// must lie inside the model's folder and be regular files.
Scene loadGltfFile(const std::filesystem::path& path);

// The same for the file's contents already in memory; `path` labels messages and locates
// external files.
Scene loadGltfBytes(const std::filesystem::path& path, std::span<const std::uint8_t> bytes);

}  // namespace shadelab
