#include "scene/scene_loader.hpp"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <chrono>
#include <cmath>
#include <span>

#include "scene/closed_surfaces.hpp"
#include "scene/gltf/gltf_loader.hpp"
#include "scene/materialtest.hpp"
#include "scene/mesh_cache.hpp"
#include "scene/mesh_optimize.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/scene_textures.hpp"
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
    // After the optimisation, which merges vertices: fewer to weld. Stored in the mesh cache.
    const auto closedStart = Clock::now();
    markClosedDraws(scene);
    scene.load.closedCheckMs = millisecondsSince(closedStart);
    scene.load.readMs = parsedMs - scene.load.processMs;
    scene.load.processMs += millisecondsSince(optimizeStart);
}

// The loader accepts any coordinate a float holds, but framing, the light rig and the shaders
// work in single precision and square distances (lengths, normalize): beyond about 1e19 those
// overflow, the camera turns NaN and the image comes out silently empty. The camera may stand
// some hundred model sizes away (at a 1 degree field of view), hence the margin.
constexpr float kMaxCoordinate = 1e16f;

void checkCoordinateRange(const Scene& scene, const std::string& label) {
    float reach = 0.0f;
    for (int axis = 0; axis < 3; ++axis) {
        reach =
            std::max({reach, std::abs(scene.bounds.min[axis]), std::abs(scene.bounds.max[axis])});
    }
    if (reach <= kMaxCoordinate) {
        return;
    }
    char number[32];
    const auto end = std::to_chars(number, number + sizeof(number), reach).ptr;
    throw UserError(label + ": coordinates reach " + std::string(number, end) +
                    "; shadelab renders models within 1e16 units of the origin");
}

bool isGltfPath(const std::string& path) {
    std::string extension = std::filesystem::path(path).extension().string();
    std::transform(extension.begin(), extension.end(), extension.begin(),
                   [](unsigned char c) { return char(std::tolower(c)); });
    return extension == ".gltf" || extension == ".glb";
}

// Parses the model in `text` by its format (told by the file name's extension).
Scene parseModel(const std::string& path, std::string_view text) {
    if (isGltfPath(path)) {
        return loadGltfBytes(
            path, std::span(reinterpret_cast<const std::uint8_t*>(text.data()), text.size()));
    }
    return loadObjFileText(path, text);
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

    // hashFile refuses anything but a regular file (openInputFile), before reading a byte.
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
            checkCoordinateRange(*cached, path);
            decodeSceneTextures(*cached);
            return std::move(*cached);
        }
    }

    const MappedText file(path, path);
    Scene scene = parseModel(path, file.text());
    checkCoordinateRange(scene, path);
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
    // Decoded images are not cached: the entry holds where they are, decoded on every load.
    decodeSceneTextures(scene);
    return scene;
}

}  // namespace shadelab
