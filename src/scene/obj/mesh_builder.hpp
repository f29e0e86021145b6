#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "scene/obj/triangulate.hpp"
#include "scene/scene.hpp"
#include "scene/vertex_normals.hpp"

namespace shadelab {

// One face corner as the OBJ spells it: 1-based, negative = relative to the elements defined so
// far (-1 = last), 0 = absent (normals only).
struct ObjCorner {
    int position = 0;
    int normal = 0;
    int texcoord = 0;
};

// Collects what the OBJ parser streams (positions, normals, faces, material switches),
// triangulating faces as they arrive, and finally builds the indexed, material-sorted mesh.
// Everything is linear in the input except ear clipping of concave polygons.
class MeshBuilder {
  public:
    explicit MeshBuilder(const std::string& label) : label_(label) {}

    void addPosition(const glm::vec3& position);
    void addNormal(const glm::vec3& normal);
    // OBJ's (u, v), v = 0 at the bottom of the image; stored as Vertex::uv's (u, 1 - v).
    void addTexcoord(const glm::vec2& uv);
    void setMaterial(std::uint32_t materialId) { material_ = materialId; }

    // Indices must be in range (the text check guarantees it); faces with fewer than 3 corners
    // are ignored.
    void addFace(std::span<const ObjCorner> corners);

    // Fills scene.vertices, indices and draws. Returns, per draw, the material id it uses: draw i
    // has materialIndex i. Draws are in order of first use.
    std::vector<std::uint32_t> build(Scene& scene);

  private:
    struct Corner {
        std::uint32_t position;
        std::int32_t normal;    // -1: generated
        std::int32_t texcoord;  // -1: none (uv 0, 0)
    };

    std::uint32_t resolve(int index, std::size_t defined, const char* what) const;
    void sortByMaterial(std::vector<std::uint32_t>& order, std::vector<std::uint32_t>& ids,
                        std::vector<std::uint32_t>& drawSizes) const;
    glm::vec3 generatedNormal(std::uint32_t position, std::size_t triangle) const;

    const std::string& label_;
    std::vector<glm::vec3> positions_;
    std::vector<glm::vec3> normals_;    // unit length, or zero where the file's normal was zero
    std::vector<glm::vec2> texcoords_;  // flipped to Vertex::uv's convention
    AngleWeightedNormals smoothNormals_;
    std::vector<Corner> corners_;                  // three per triangle
    std::vector<std::uint32_t> triangleMaterial_;  // one per triangle
    std::uint32_t material_ = 0;
    std::uint32_t materialLimit_ = 1;  // one past the largest material id seen

    // Per-face scratch, reused so that streaming faces does not allocate.
    Triangulator triangulator_;
    std::vector<Corner> faceCorners_;
    std::vector<glm::vec3> facePoints_;
    std::vector<std::uint32_t> faceTriangles_;
};

}  // namespace shadelab
