#include "mesh_cache_fuzz_case.hpp"

#include <cstdint>
#include <fstream>
#include <vector>

#include "scene/mesh_cache.hpp"
#include "util/hash.hpp"

namespace shadelab::fuzz {

namespace {

constexpr std::string_view kObjText = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

}  // namespace

MeshCacheFuzzResult runMeshCacheFuzzCase(std::string_view entry,
                                         const std::filesystem::path& folder) {
    const std::filesystem::path obj = folder / "model.obj";
    if (!std::filesystem::exists(obj)) {
        std::filesystem::create_directories(folder);
        std::ofstream(obj, std::ios::binary) << kObjText;
    }
    const std::uint64_t objHash = hash64(kObjText);
    std::vector<char> bytes(entry.begin(), entry.end());
    MeshCache::sealEntry(bytes, objHash, kObjText.size());
    const MeshCache cache(folder);
    {
        std::ofstream out(cache.entryPath(obj, objHash), std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
    }
    MeshCacheFuzzResult result;
    const auto scene = cache.load(obj, objHash, kObjText.size(), result.problem);
    result.loaded = scene.has_value();
    if (!scene) {
        if (!bytes.empty() && result.problem.empty()) {
            result.violation = "an unusable entry without a reason";
        } else if (result.problem.find('\n') != std::string::npos) {
            result.violation = "a reason of more than one line";
        }
        return result;
    }
    for (const std::uint32_t index : scene->indices) {
        if (index >= scene->vertices.size()) {
            result.violation = "index out of range";
            return result;
        }
    }
    for (const auto& draw : scene->draws) {
        if (std::uint64_t(draw.firstIndex) + draw.indexCount > scene->indices.size() ||
            draw.materialIndex >= scene->materials.size()) {
            result.violation = "draw out of range";
            return result;
        }
    }
    return result;
}

}  // namespace shadelab::fuzz
