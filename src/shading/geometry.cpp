#include "shading/geometry.hpp"

#include <cmath>

namespace shadelab::reference {

glm::dvec3 safeNormalize(const glm::dvec3& v, const glm::dvec3& fallback) {
    const double lengthSquared = glm::dot(v, v);
    return lengthSquared > 1e-30 ? v / std::sqrt(lengthSquared) : fallback;
}

glm::dvec3 halfVector(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    return safeNormalize(l + v, n);
}

Dots dotProducts(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l) {
    const glm::dvec3 h = halfVector(n, v, l);
    return {.nDotL = glm::dot(n, l),
            .nDotV = glm::dot(n, v),
            .nDotH = glm::dot(n, h),
            .hDotV = glm::dot(h, v),
            .lDotH = glm::dot(l, h)};
}

}  // namespace shadelab::reference
