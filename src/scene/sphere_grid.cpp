#include "scene/sphere_grid.hpp"

#include <algorithm>
#include <string>
#include <vector>

#include "scene/gltf/gltf_materials.hpp"
#include "scene/obj/obj_writer.hpp"
#include "util/format.hpp"

namespace shadelab {

namespace {

// pbrbasic's default material, "Gold" (Lagarde's table of physically based values).
constexpr glm::vec3 kBaseColor{1.0f, 0.765557f, 0.336057f};

float gridCoordinate(int index) {
    return (float(index) - 0.5f * float(kSphereGridDimension - 1)) * kSphereGridSpacing;
}

std::string vectorText(const glm::vec3& v) {
    return formatNumber(v.x, 2) + "," + formatNumber(v.y, 2) + "," + formatNumber(v.z, 2);
}

}  // namespace

float sphereGridMetalness(int row) {
    return std::clamp(float(row) / float(kSphereGridDimension - 1), 0.1f, 1.0f);
}

float sphereGridRoughness(int column) {
    return std::clamp(float(column) / float(kSphereGridDimension - 1), 0.05f, 1.0f);
}

std::array<glm::vec3, 4> sphereGridLights() {
    const float p = 15.0f;
    return {glm::vec3(-p, -p, 0.5f * p), glm::vec3(-p, p, 0.5f * p), glm::vec3(p, p, 0.5f * p),
            glm::vec3(p, -p, 0.5f * p)};
}

std::string sphereGridOptions() {
    std::string options;
    for (const glm::vec3& light : sphereGridLights()) {
        options += "--light " + vectorText(light) + ":1,1,1 ";
    }
    return options + "--camera-pos " + vectorText(kSphereGridCamera) + " --camera-target 0,0,0";
}

GeneratedModel generateSphereGrid() {
    ObjWriter obj;
    std::vector<Material> materials;
    obj.comment("shadelab sphere grid after Sascha Willems' Vulkan example pbrbasic: generated");
    obj.comment("by `shadelab generate-spheres`. Rows (bottom to top): metalness 0.1 .. 1;");
    obj.comment("columns (left to right): roughness 0.05 .. 1 (Pr = 2 / roughness^4 - 2).");
    obj.comment("Lit and seen as the example: shadelab bench spheres.obj --lights 4 " +
                sphereGridOptions());
    for (int row = 0; row < kSphereGridDimension; ++row) {
        for (int column = 0; column < kSphereGridDimension; ++column) {
            Material m;
            const float metalness = sphereGridMetalness(row);
            const float roughness = sphereGridRoughness(column);
            m.name = "metalness" + formatNumber(metalness, 3) + "_roughness" +
                     formatNumber(roughness, 3);
            m.diffuse = kBaseColor;
            m.specular = glm::vec3(0.04f);
            m.shininess = shininessFromRoughness(roughness);
            m.metalness = metalness;
            materials.push_back(m);
            obj.object(m.name);
            obj.useMaterial(m.name);
            obj.sphere({gridCoordinate(column), gridCoordinate(row), 0.0f}, kSphereGridRadius,
                       kSphereGridSegments, kSphereGridRings);
        }
    }
    return {obj.text(std::string(kSphereGridName) + ".mtl"), writeMtl(materials)};
}

}  // namespace shadelab
