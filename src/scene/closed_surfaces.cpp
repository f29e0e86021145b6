#include "scene/closed_surfaces.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <numeric>

namespace shadelab {

namespace {

// A float's bits with -0 turned into +0, so that the two zeros weld.
std::uint32_t positionBits(float value) {
    return value == 0.0f ? 0u : std::bit_cast<std::uint32_t>(value);
}

// An edge a -> b between welded positions as one sortable 64-bit key.
std::uint64_t edgeKey(std::uint32_t a, std::uint32_t b) {
    return (std::uint64_t(a) << 32) | b;
}

// Union-find over the draw's local vertex numbers, with path halving.
std::uint32_t findRoot(std::vector<std::uint32_t>& parent, std::uint32_t v) {
    while (parent[v] != v) {
        parent[v] = parent[parent[v]];
        v = parent[v];
    }
    return v;
}

}  // namespace

std::vector<std::uint32_t> weldByPosition(std::span<const Vertex> vertices) {
    struct Key {
        std::array<std::uint32_t, 3> bits;
        std::uint32_t vertex;
    };
    std::vector<Key> keys(vertices.size());
    for (std::size_t v = 0; v < vertices.size(); ++v) {
        const glm::vec3& p = vertices[v].position;
        keys[v] = {{positionBits(p.x), positionBits(p.y), positionBits(p.z)}, std::uint32_t(v)};
    }
    std::sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) { return a.bits < b.bits; });
    std::vector<std::uint32_t> welded(vertices.size());
    for (std::size_t i = 0; i < keys.size(); ++i) {
        // Each run of equal positions takes its first vertex's number.
        const bool sameAsPrevious = i > 0 && keys[i].bits == keys[i - 1].bits;
        welded[keys[i].vertex] = sameAsPrevious ? welded[keys[i - 1].vertex] : keys[i].vertex;
    }
    return welded;
}

namespace {

// formsClosedOutwardSurfaces with `localOf` (one entry per vertex, all kNoLocal) as scratch:
// each draw's welded positions get numbers of their own through it, without a search, and are
// reset afterwards, so one scratch array serves every draw of a scene.
constexpr std::uint32_t kNoLocal = ~0u;

bool closedWithScratch(std::span<const Vertex> vertices, std::span<const std::uint32_t> welded,
                       std::span<const std::uint32_t> indices,
                       std::vector<std::uint32_t>& localOf) {
    if (indices.empty() || indices.size() % 3 != 0) {
        return false;
    }
    const std::size_t triangleCount = indices.size() / 3;
    // Edges used from the lower welded number to the higher, and (reversed) those used from the
    // higher to the lower. The surfaces are closed and consistently oriented exactly when the
    // two sorted lists are equal and hold no edge twice: every edge is used once each way.
    std::vector<std::uint64_t> ascending;
    std::vector<std::uint64_t> descending;
    ascending.reserve(indices.size());
    descending.reserve(indices.size());
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::array<std::uint32_t, 3> w{welded[indices[3 * t]], welded[indices[3 * t + 1]],
                                             welded[indices[3 * t + 2]]};
        if (w[0] == w[1] || w[1] == w[2] || w[2] == w[0]) {
            return false;  // a repeated position: a degenerate triangle
        }
        const glm::vec3& p0 = vertices[w[0]].position;
        const glm::vec3 normal =
            glm::cross(vertices[w[1]].position - p0, vertices[w[2]].position - p0);
        if (normal == glm::vec3(0.0f)) {
            return false;  // zero area
        }
        for (int e = 0; e < 3; ++e) {
            const std::uint32_t a = w[e];
            const std::uint32_t b = w[(e + 1) % 3];
            (a < b ? ascending : descending).push_back(a < b ? edgeKey(a, b) : edgeKey(b, a));
        }
    }
    if (ascending.size() != descending.size()) {
        return false;
    }
    std::sort(ascending.begin(), ascending.end());
    std::sort(descending.begin(), descending.end());
    if (ascending != descending ||
        std::adjacent_find(ascending.begin(), ascending.end()) != ascending.end()) {
        return false;
    }

    // Components, over the draw's own numbering of its welded positions (the sorted edge list
    // holds each used position as an endpoint, so it gives that numbering).
    std::vector<std::uint32_t> used;
    used.reserve(ascending.size());
    for (const std::uint64_t key : ascending) {
        used.push_back(std::uint32_t(key >> 32));
        used.push_back(std::uint32_t(key));
    }
    std::sort(used.begin(), used.end());
    used.erase(std::unique(used.begin(), used.end()), used.end());
    for (std::uint32_t i = 0; i < used.size(); ++i) {
        localOf[used[i]] = i;
    }
    const auto local = [&](std::uint32_t w) { return localOf[w]; };
    std::vector<std::uint32_t> parent(used.size());
    std::iota(parent.begin(), parent.end(), 0u);
    for (const std::uint64_t key : ascending) {
        const std::uint32_t a = findRoot(parent, local(std::uint32_t(key >> 32)));
        const std::uint32_t b = findRoot(parent, local(std::uint32_t(key)));
        parent[std::max(a, b)] = std::min(a, b);
    }
    // Signed volume of each component: the sum over its triangles of dot(p0, cross(p1, p2)) / 6
    // (the divergence theorem), positive for counter-clockwise front faces facing outward.
    // Doubles, so that a large component's small terms are not lost.
    std::vector<double> volume(used.size(), 0.0);
    for (std::size_t t = 0; t < triangleCount; ++t) {
        const std::uint32_t w0 = welded[indices[3 * t]];
        const glm::dvec3 p0(vertices[w0].position);
        const glm::dvec3 p1(vertices[welded[indices[3 * t + 1]]].position);
        const glm::dvec3 p2(vertices[welded[indices[3 * t + 2]]].position);
        volume[findRoot(parent, local(w0))] += glm::dot(p0, glm::cross(p1, p2)) / 6.0;
    }
    bool outward = true;
    for (std::uint32_t v = 0; v < used.size(); ++v) {
        outward = outward && !(parent[v] == v && !(volume[v] > 0.0));
        localOf[used[v]] = kNoLocal;
    }
    return outward;
}

}  // namespace

bool formsClosedOutwardSurfaces(std::span<const Vertex> vertices,
                                std::span<const std::uint32_t> welded,
                                std::span<const std::uint32_t> indices) {
    std::vector<std::uint32_t> localOf(vertices.size(), kNoLocal);
    return closedWithScratch(vertices, welded, indices, localOf);
}

void markClosedDraws(Scene& scene) {
    const std::vector<std::uint32_t> welded = weldByPosition(scene.vertices);
    std::vector<std::uint32_t> localOf(scene.vertices.size(), kNoLocal);
    const std::span<const std::uint32_t> indices(scene.indices);
    for (DrawRange& draw : scene.draws) {
        draw.closed = closedWithScratch(scene.vertices, welded,
                                        indices.subspan(draw.firstIndex, draw.indexCount), localOf);
    }
}

}  // namespace shadelab
