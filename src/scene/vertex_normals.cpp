#include "scene/vertex_normals.hpp"

#include <cmath>

namespace shadelab {
namespace {

// Angle between two edges leaving a corner; atan2 stays accurate for very thin triangles where
// acos of a normalised dot product does not. `twiceArea` is |e1 x e2|, the same at every corner.
double cornerAngle(const glm::dvec3& e1, const glm::dvec3& e2, double twiceArea) {
    return std::atan2(twiceArea, glm::dot(e1, e2));
}

}  // namespace

glm::vec3 triangleNormal(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c) {
    // Doubles: edge products of coordinates near FLT_MAX would overflow a float.
    const glm::dvec3 n = glm::cross(glm::dvec3(b) - glm::dvec3(a), glm::dvec3(c) - glm::dvec3(a));
    const double length = glm::length(n);
    if (!(length > 0.0)) {
        return glm::vec3(0.0f);
    }
    return glm::vec3(n / length);
}

void AngleWeightedNormals::addTriangle(const glm::vec3& a, const glm::vec3& b, const glm::vec3& c,
                                       std::uint32_t ia, std::uint32_t ib, std::uint32_t ic) {
    const glm::dvec3 pa(a);
    const glm::dvec3 pb(b);
    const glm::dvec3 pc(c);
    const glm::dvec3 ab = pb - pa;
    const glm::dvec3 ac = pc - pa;
    const glm::dvec3 bc = pc - pb;
    const glm::dvec3 cross = glm::cross(ab, ac);
    const double twiceArea = glm::length(cross);
    if (!(twiceArea > 0.0)) {
        return;
    }
    const glm::dvec3 unit = cross / twiceArea;
    sums_[ia] += glm::vec3(unit * cornerAngle(ab, ac, twiceArea));
    sums_[ib] += glm::vec3(unit * cornerAngle(-ab, bc, twiceArea));
    sums_[ic] += glm::vec3(unit * cornerAngle(-ac, -bc, twiceArea));
}

glm::vec3 AngleWeightedNormals::normalAt(std::uint32_t position, const glm::vec3& fallback) const {
    const glm::vec3& sum = sums_[position];
    const float length = glm::length(sum);
    // Sums are in radians (about 0.1 to 2 pi); anything this small is cancellation noise.
    if (!(length > 1e-6f)) {
        return fallback;
    }
    return sum / length;
}

}  // namespace shadelab
