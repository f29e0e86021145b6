#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "scene/scene.hpp"

namespace shadelab {

struct SceneLoadOptions {
    bool useCache = true;
    // Where the mesh cache lives; default MeshCache::defaultDirectory().
    std::optional<std::filesystem::path> cacheDirectory;
};

// Loads the model at `path` (the built-in material-test scene when `path` is empty), ready for
// the GPU: an OBJ, or glTF 2.0 when the name ends in .gltf or .glb (any case); parsed and checked,
// or read from the mesh cache when an entry for exactly this content exists, then optimised (see
// optimizeForGpu). Problems with the cache are one warning in Scene::warnings and never fatal: the
// model is parsed instead. Texture images are decoded on every load (decodeSceneTextures), cache
// hit or not. Fills Scene::load.
Scene loadScene(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace shadelab
