#include "test_scenes.hpp"

#include <cmath>
#include <numbers>

namespace shadelab::testing {

Scene makeSphereAndPlane(const SphereAndPlane& shape, const Material& sphereMaterial,
                         const Material& planeMaterial) {
    Scene scene;
    scene.name = "sphere-and-plane";
    scene.materials = {sphereMaterial, planeMaterial};

    for (int ring = 0; ring <= shape.rings; ++ring) {
        const double theta = std::numbers::pi * ring / shape.rings;
        for (int segment = 0; segment <= shape.segments; ++segment) {
            const double phi = 2.0 * std::numbers::pi * segment / shape.segments;
            const glm::dvec3 d(std::sin(theta) * std::cos(phi), std::cos(theta),
                               std::sin(theta) * std::sin(phi));
            Vertex v;
            v.position = glm::vec3(glm::dvec3(shape.center) + double(shape.radius) * d);
            v.normal = glm::vec3(d);
            scene.vertices.push_back(v);
        }
    }
    const auto index = [&](int ring, int segment) {
        return std::uint32_t(ring * (shape.segments + 1) + segment);
    };
    for (int ring = 0; ring < shape.rings; ++ring) {
        for (int segment = 0; segment < shape.segments; ++segment) {
            const std::uint32_t a = index(ring, segment), b = index(ring + 1, segment),
                                c = index(ring + 1, segment + 1), d = index(ring, segment + 1);
            scene.indices.insert(scene.indices.end(), {a, c, b, a, d, c});
        }
    }
    scene.draws.push_back({0, std::uint32_t(scene.indices.size()), 0});

    const std::uint32_t first = std::uint32_t(scene.vertices.size());
    const float h = shape.planeHalfSize;
    for (const glm::vec2 corner :
         {glm::vec2(-h, -h), glm::vec2(h, -h), glm::vec2(h, h), glm::vec2(-h, h)}) {
        scene.vertices.push_back({{corner.x, 0.0f, corner.y}, {0.0f, 1.0f, 0.0f}});
    }
    const std::uint32_t planeStart = std::uint32_t(scene.indices.size());
    scene.indices.insert(scene.indices.end(),
                         {first, first + 2, first + 1, first, first + 3, first + 2});
    scene.draws.push_back({planeStart, 6, 1});
    computeBounds(scene);
    return scene;
}

}  // namespace shadelab::testing
