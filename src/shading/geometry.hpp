#pragma once

#include <glm/glm.hpp>

// The unit vectors and dot products every shading model is written in.
namespace shadelab::reference {

// (x)+ = max(0, x), the clamped cosine of the README's equations.
inline double positivePart(double x) {
    return x > 0.0 ? x : 0.0;
}

// normalize(v), or `fallback` when v is (numerically) zero. Mirrors safeNormalize() in
// shaders/fragment_common.glsl, threshold included, so degenerate pixels (a light exactly at
// the surface, l = -v) resolve the same way on both sides of the comparison.
glm::dvec3 safeNormalize(const glm::dvec3& v, const glm::dvec3& fallback);

// h = normalize(l + v); for l = -v, where it is undefined, falls back to n like the shaders.
glm::dvec3 halfVector(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);

// The raw (unclamped) dot products of one (n, v, l) configuration.
struct Dots {
    double nDotL = 0.0;
    double nDotV = 0.0;
    double nDotH = 0.0;
    double hDotV = 0.0;
    double lDotH = 0.0;
};

Dots dotProducts(const glm::dvec3& n, const glm::dvec3& v, const glm::dvec3& l);

}  // namespace shadelab::reference
