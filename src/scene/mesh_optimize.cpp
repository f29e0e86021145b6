#include "scene/mesh_optimize.hpp"

#include <algorithm>
#include <vector>

#include <meshoptimizer.h>

namespace shadelab {

namespace {

// Vertices in order of first use by the index buffer; updates the indices to match.
void orderVerticesByFirstUse(Scene& scene) {
    std::vector<Vertex> ordered(scene.vertices.size());
    const std::size_t used =
        meshopt_optimizeVertexFetch(ordered.data(), scene.indices.data(), scene.indices.size(),
                                    scene.vertices.data(), scene.vertices.size(), sizeof(Vertex));
    ordered.resize(used);  // vertices no triangle uses are dropped
    scene.vertices = std::move(ordered);
}

}  // namespace

void optimizeForGpu(Scene& scene) {
    if (scene.indices.empty() || scene.vertices.empty()) {
        return;
    }
    // Merge vertices whose bytes are identical.
    std::vector<unsigned int> remap(scene.vertices.size());
    const std::size_t unique =
        meshopt_generateVertexRemap(remap.data(), scene.indices.data(), scene.indices.size(),
                                    scene.vertices.data(), scene.vertices.size(), sizeof(Vertex));
    if (unique < scene.vertices.size()) {
        std::vector<Vertex> merged(unique);
        meshopt_remapVertexBuffer(merged.data(), scene.vertices.data(), scene.vertices.size(),
                                  sizeof(Vertex), remap.data());
        meshopt_remapIndexBuffer(scene.indices.data(), scene.indices.data(), scene.indices.size(),
                                 remap.data());
        scene.vertices = std::move(merged);
    }
    remap = {};

    // After ordering by first use, each draw's vertices occupy a compact index range, so
    // the per-draw cache optimisation works on that range alone; its cost stays linear in
    // the draw's size rather than the whole mesh's.
    orderVerticesByFirstUse(scene);
    std::vector<unsigned int> local;
    for (const DrawRange& draw : scene.draws) {
        if (draw.indexCount == 0) {
            continue;
        }
        auto first = scene.indices.begin() + draw.firstIndex;
        auto last = first + draw.indexCount;
        const auto [low, high] = std::minmax_element(first, last);
        const unsigned int base = *low;
        local.assign(first, last);
        for (unsigned int& index : local) {
            index -= base;
        }
        meshopt_optimizeVertexCache(local.data(), local.data(), local.size(), *high - base + 1);
        std::transform(local.begin(), local.end(), first,
                       [base](unsigned int index) { return index + base; });
    }
    // The triangle order changed: order the vertices by first use again.
    orderVerticesByFirstUse(scene);
}

}  // namespace shadelab
