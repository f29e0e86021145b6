#include "scene/obj/mesh_builder.hpp"

#include <algorithm>
#include <limits>
#include <stdexcept>

#include "scene/obj/vertex_dedupe.hpp"
#include "util/errors.hpp"

namespace shadelab {

void MeshBuilder::addPosition(const glm::vec3& position) {
    positions_.push_back(position);
}

void MeshBuilder::addNormal(const glm::vec3& normal) {
    // Doubles, so that components near FLT_MAX do not overflow the length.
    const glm::dvec3 n(normal);
    const double length = glm::length(n);
    normals_.push_back(length > 0.0 ? glm::vec3(n / length) : glm::vec3(0.0f));
}

void MeshBuilder::addTexcoord(const glm::vec2& uv) {
    texcoords_.push_back({uv.x, 1.0f - uv.y});
}

std::uint32_t MeshBuilder::resolve(int index, std::size_t defined, const char* what) const {
    const long long resolved =
        index > 0 ? static_cast<long long>(index) - 1 : static_cast<long long>(defined) + index;
    if (index == 0 || resolved < 0 || static_cast<std::size_t>(resolved) >= defined) {
        // The text check rejects these, so reaching this is a bug, not bad input.
        throw std::logic_error(std::string("face ") + what + " index " + std::to_string(index) +
                               " out of range after the text check");
    }
    return static_cast<std::uint32_t>(resolved);
}

void MeshBuilder::addFace(std::span<const ObjCorner> corners) {
    if (corners.size() < 3) {
        return;
    }
    faceCorners_.clear();
    facePoints_.clear();
    for (const ObjCorner& corner : corners) {
        const std::uint32_t position = resolve(corner.position, positions_.size(), "vertex");
        std::int32_t normal = -1;
        if (corner.normal != 0) {
            const std::uint32_t n = resolve(corner.normal, normals_.size(), "normal");
            // A zero-length file normal says nothing; generate one instead.
            if (normals_[n] != glm::vec3(0.0f)) {
                normal = static_cast<std::int32_t>(n);
            }
        }
        std::int32_t texcoord = -1;
        if (corner.texcoord != 0) {
            texcoord = static_cast<std::int32_t>(
                resolve(corner.texcoord, texcoords_.size(), "texture coordinate"));
        }
        faceCorners_.push_back({position, normal, texcoord});
        facePoints_.push_back(positions_[position]);
    }

    faceTriangles_.clear();
    triangulator_.triangulate(facePoints_, faceTriangles_);

    smoothNormals_.resize(positions_.size());
    for (std::size_t i = 0; i < faceTriangles_.size(); i += 3) {
        const Corner& a = faceCorners_[faceTriangles_[i]];
        const Corner& b = faceCorners_[faceTriangles_[i + 1]];
        const Corner& c = faceCorners_[faceTriangles_[i + 2]];
        corners_.push_back(a);
        corners_.push_back(b);
        corners_.push_back(c);
        triangleMaterial_.push_back(material_);
        smoothNormals_.addTriangle(positions_[a.position], positions_[b.position],
                                   positions_[c.position], a.position, b.position, c.position);
    }
    materialLimit_ = std::max(materialLimit_, material_ + 1);
}

// Counting sort of triangles by material, materials in order of first use: linear time and
// stable, so triangles keep their file order within a draw.
void MeshBuilder::sortByMaterial(std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& ids,
                                 std::vector<std::uint32_t>& drawSizes) const {
    constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
    std::vector<std::uint32_t> drawOfMaterial(materialLimit_, kUnused);
    for (const std::uint32_t material : triangleMaterial_) {
        if (drawOfMaterial[material] == kUnused) {
            drawOfMaterial[material] = static_cast<std::uint32_t>(ids.size());
            ids.push_back(material);
            drawSizes.push_back(0);
        }
        ++drawSizes[drawOfMaterial[material]];
    }
    std::vector<std::uint32_t> next(ids.size(), 0);
    for (std::size_t d = 1; d < ids.size(); ++d) {
        next[d] = next[d - 1] + drawSizes[d - 1];
    }
    order.resize(triangleMaterial_.size());
    for (std::uint32_t t = 0; t < triangleMaterial_.size(); ++t) {
        order[next[drawOfMaterial[triangleMaterial_[t]]]++] = t;
    }
}

glm::vec3 MeshBuilder::generatedNormal(std::uint32_t position, std::size_t triangle) const {
    const Corner* corner = &corners_[3 * triangle];
    glm::vec3 fallback =
        triangleNormal(positions_[corner[0].position], positions_[corner[1].position],
                       positions_[corner[2].position]);
    if (fallback == glm::vec3(0.0f)) {
        fallback = glm::vec3(0.0f, 1.0f, 0.0f);
    }
    return smoothNormals_.normalAt(position, fallback);
}

std::vector<std::uint32_t> MeshBuilder::build(Scene& scene) {
    const std::size_t triangleCount = triangleMaterial_.size();
    if (triangleCount > std::numeric_limits<std::uint32_t>::max() / 3) {
        throw UserError(label_ + ": too many triangles for 32-bit indices");
    }
    std::vector<std::uint32_t> order;
    std::vector<std::uint32_t> ids;
    std::vector<std::uint32_t> drawSizes;
    sortByMaterial(order, ids, drawSizes);

    scene.vertices.clear();
    scene.indices.clear();
    scene.draws.clear();
    scene.indices.reserve(3 * triangleCount);
    VertexDedupe dedupe(positions_.size());
    // With texture coordinates a vertex is (position, normal, texcoord): the (normal, texcoord)
    // pair gets a dense number of its own first, so the key still fits 64 bits.
    const bool textured = !texcoords_.empty();
    VertexDedupe attributePairs(textured ? normals_.size() + texcoords_.size() : 1);
    smoothNormals_.resize(positions_.size());
    for (const std::uint32_t triangle : order) {
        for (std::size_t k = 0; k < 3; ++k) {
            const Corner& corner = corners_[3 * triangle + k];
            // Generated normals are per position, so the position alone identifies the vertex.
            std::uint32_t attributes = static_cast<std::uint32_t>(corner.normal + 1);
            if (textured) {
                bool newPair = false;
                attributes =
                    attributePairs.findOrInsert((std::uint64_t{attributes} << 32) |
                                                    static_cast<std::uint32_t>(corner.texcoord + 1),
                                                newPair);
            }
            const std::uint64_t key = (std::uint64_t{corner.position} << 32) | attributes;
            bool inserted = false;
            const std::uint32_t index = dedupe.findOrInsert(key, inserted);
            if (inserted) {
                const glm::vec3 normal = corner.normal >= 0
                                             ? normals_[corner.normal]
                                             : generatedNormal(corner.position, triangle);
                Vertex vertex{positions_[corner.position], normal};
                if (corner.texcoord >= 0) {
                    vertex.uv = texcoords_[std::size_t(corner.texcoord)];
                }
                scene.vertices.push_back(vertex);
            }
            scene.indices.push_back(index);
        }
    }

    std::uint32_t first = 0;
    for (std::uint32_t d = 0; d < ids.size(); ++d) {
        scene.draws.push_back({first, 3 * drawSizes[d], d});
        first += 3 * drawSizes[d];
    }
    return ids;
}

}  // namespace shadelab
