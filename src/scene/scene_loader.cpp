#include "scene/scene_loader.hpp"

#include <chrono>

#include "scene/materialtest.hpp"
#include "scene/mesh_cache.hpp"
#include "scene/mesh_optimize.hpp"
#include "scene/obj_loader.hpp"
#include "scene/text_input.hpp"
#include "util/errors.hpp"
#include "util/hash.hpp"

namespace shadelab {

namespace {

using Clock = std::chrono::steady_clock;

double millisecondsSince(Clock::time_point start) {
    return std::chrono::duration<double, std::milli>(Clock::now() - start).count();
}

// Parsing and building (timed inside the loader) count as reading and processing; the GPU
// optimisation is processing too.
void optimizeTimed(Scene& scene, Clock::time_point start) {
    const double parsedMs = millisecondsSince(start);
    const auto optimizeStart = Clock::now();
    optimizeForGpu(scene);
    scene.load.readMs = parsedMs - scene.load.processMs;
    scene.load.processMs += millisecondsSince(optimizeStart);
}

}  // namespace

Scene loadScene(const std::string& path, const SceneLoadOptions& options) {
    const auto start = Clock::now();
    if (path.empty()) {
        const GeneratedModel model = generateMaterialTest();
        Scene scene = loadObjFromText(model.obj, model.mtl, kMaterialTestName);
        optimizeTimed(scene, start);
        return scene;
    }

    // The cache check streams the file through a small buffer; only a cache miss maps it
    // whole for parsing. Peak memory on a hit stays close to the scene itself.
    const FileDigest digest = hashFile(path, path);
    std::optional<MeshCache> cache;
    if (options.useCache) {
        if (auto directory =
                options.cacheDirectory ? options.cacheDirectory : MeshCache::defaultDirectory()) {
            cache.emplace(*directory);
        }
    }
    std::string cacheProblem;
    if (cache) {
        if (std::optional<Scene> cached =
                cache->load(path, digest.hash, digest.size, cacheProblem)) {
            cached->load = {true, millisecondsSince(start), 0.0};
            return std::move(*cached);
        }
    }

    const MappedText file(path, path);
    Scene scene = loadObjFileText(path, file.text());
    optimizeTimed(scene, start);
    if (cache) {
        try {
            // The digest of what was parsed: the file may have changed since it was hashed.
            cache->store(path, hash64(file.text()), file.text().size(), scene);
        } catch (const UserError& error) {
            scene.warnings.push_back(std::string(error.what()) + "; continuing without it");
        }
    }
    // Reported for this load only, not stored with the entry.
    if (!cacheProblem.empty()) {
        scene.warnings.push_back(cacheProblem);
    }
    return scene;
}

}  // namespace shadelab
