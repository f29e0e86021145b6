#include "scene/scene.hpp"

namespace shadelab {

Material defaultMaterial() {
    Material material;
    material.name = "(default)";
    return material;  // mid-grey dielectric with a moderate highlight
}

void computeBounds(Scene& scene) {
    if (scene.vertices.empty()) {
        scene.bounds = {};
        return;
    }
    scene.bounds.min = scene.bounds.max = scene.vertices.front().position;
    for (const auto& vertex : scene.vertices) {
        scene.bounds.min = glm::min(scene.bounds.min, vertex.position);
        scene.bounds.max = glm::max(scene.bounds.max, vertex.position);
    }
}

}  // namespace shadelab
