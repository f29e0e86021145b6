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

// Loads the OBJ at `path` (the built-in material-test scene when `path` is empty), ready for
// the GPU: parsed and checked, or read from the mesh cache when an entry for exactly this
// content exists, then optimised (see optimizeForGpu). Problems with the cache are one warning
// in Scene::warnings and never fatal: the model is parsed instead. Fills Scene::load.
Scene loadScene(const std::string& path, const SceneLoadOptions& options = {});

}  // namespace shadelab
