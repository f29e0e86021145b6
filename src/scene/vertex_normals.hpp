#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

namespace shadelab {

// Unit normal of triangle (a, b, c) following its winding; zero if it has no area.
glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c);

// Smooth vertex normals for meshes without (usable) file normals. Each triangle adds its unit
// normal times its interior angle at the corner to the sum of that corner's position. Angle
// weighting makes the result independent of how a surface is cut into triangles: a vertex in a
// flat fan gets the plane normal however uneven the triangles are.
class AngleWeightedNormals {
  public:
    // New positions start with an empty sum.
    void resize(std::size_t positionCount) { sums_.resize(positionCount, glm::vec3(0.0f)); }

    // Degenerate triangles add nothing.
    void addTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c, std::uint32_t ia,
                     std::uint32_t ib, std::uint32_t ic);

    // The normalised sum at `position`, or `fallback` where the contributions cancel out or
    // there were none.
    glm::vec3 normalAt(std::uint32_t position, const glm::vec3& fallback) const;

  private:
    std::vector<glm::vec3> sums_;
};

}  // namespace shadelab
