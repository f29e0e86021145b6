#pragma once

#include <glm/glm.hpp>

#include "scene/scene.hpp"

namespace shadelab::testing {

// An analytic test scene: a UV sphere with exact vertex normals (v - c) / r above a square
// ground plane at y = 0. With exact vertex normals, the interpolated normal at any point of
// a sphere triangle is parallel to (p - c): its normalisation equals normalize(p - c) up to
// float rounding, which makes per-pixel checks tight.
struct SphereAndPlane {
    glm::vec3 center{0.0f, 1.0f, 0.0f};
    float radius = 1.0f;
    float planeHalfSize = 4.0f;
    int segments = 96;
    int rings = 48;
};

// Sphere triangles use material 0, plane triangles material 1 (if `planeMaterial` is given
// the plane gets it, else the sphere's).
Scene makeSphereAndPlane(const SphereAndPlane& shape, const Material& sphereMaterial,
                         const Material& planeMaterial);

}  // namespace shadelab::testing
