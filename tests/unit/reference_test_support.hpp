#pragma once

// Shared helpers of the shading reference tests.

#include <algorithm>
#include <array>
#include <cmath>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "shading/registry.hpp"
#include "shading/types.hpp"

namespace shadelab::reference::test_support {

// An orthonormal frame around a unit normal, to build directions from their angles to n.
struct Frame {
    glm::dvec3 n;
    glm::dvec3 t;
    glm::dvec3 b;

    explicit Frame(const glm::dvec3& normal) : n(glm::normalize(normal)) {
        const glm::dvec3 helper =
            std::abs(n.x) < 0.9 ? glm::dvec3(1.0, 0.0, 0.0) : glm::dvec3(0.0, 1.0, 0.0);
        t = glm::normalize(glm::cross(helper, n));
        b = glm::cross(n, t);
    }

    // The unit direction at cos theta = cosTheta from n and azimuth phi from t. cosTheta may
    // be negative (below the surface).
    glm::dvec3 direction(double cosTheta, double phi) const {
        const double sinTheta = std::sqrt(std::max(0.0, 1.0 - cosTheta * cosTheta));
        return sinTheta * (std::cos(phi) * t + std::sin(phi) * b) + cosTheta * n;
    }
};

// A normal that is not an axis, so that nothing depends on world-space alignment.
inline glm::dvec3 tiltedNormal() {
    return glm::normalize(glm::dvec3(0.3, 0.8, -0.5));
}

// Every combination of the registry's terms, so a new term is tested like the others.
inline std::vector<PbrTerms> allPbrTerms() {
    std::vector<PbrTerms> all;
    for (const DiffuseRow& diffuse : diffuses()) {
        for (const NdfRow& ndf : ndfs()) {
            for (const MaskingRow& masking : maskings()) {
                all.push_back({ndf.id, masking.id, diffuse.id});
            }
        }
    }
    return all;
}

inline std::string describe(const PbrTerms& terms) {
    return std::string(rowOf(terms.ndf).name) + "/" + std::string(rowOf(terms.masking).name) + "/" +
           std::string(rowOf(terms.diffuse).name);
}

inline bool isFinite(const glm::dvec3& c) {
    return std::isfinite(c.x) && std::isfinite(c.y) && std::isfinite(c.z);
}

// Largest component-wise |a - b|.
// c_diff = c_spec = c_mat = 1: a white metal (metalness 1, F0 = 1) or dielectric.
inline MaterialParams whiteMaterial(double metalness, double shininess) {
    MaterialParams m;
    m.diffuse = glm::dvec3(1.0);
    m.specular = glm::dvec3(1.0);
    m.metalness = metalness;
    m.shininess = shininess;
    return m;
}

inline double maxAbsDifference(const glm::dvec3& a, const glm::dvec3& b) {
    const glm::dvec3 d = glm::abs(a - b);
    return std::max(d.x, std::max(d.y, d.z));
}

inline double maxComponent(const glm::dvec3& c) {
    return std::max(c.x, std::max(c.y, c.z));
}

}  // namespace shadelab::reference::test_support
