// The sphere grid of pbrbasic (`shadelab generate-spheres`): its geometry, materials, light
// set and camera.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <set>

#include "app/camera.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/sphere_grid.hpp"

namespace shadelab {
namespace {

Scene loadGrid() {
    const GeneratedModel model = generateSphereGrid();
    return loadObjFromText(model.obj, model.mtl, kSphereGridName);
}

// The bounds of the vertices one draw uses.
Bounds drawBounds(const Scene& scene, const DrawRange& draw) {
    Bounds bounds{glm::vec3(INFINITY), glm::vec3(-INFINITY)};
    for (std::uint32_t i = draw.firstIndex; i < draw.firstIndex + draw.indexCount; ++i) {
        const glm::vec3& p = scene.vertices[scene.indices[i]].position;
        bounds.min = glm::min(bounds.min, p);
        bounds.max = glm::max(bounds.max, p);
    }
    return bounds;
}

TEST(SphereGrid, HasFortyNineSpheresOf4512Triangles) {
    static_assert(kSphereGridTrianglesPerSphere == 4512);  // 2 * 48 + 46 * 48 * 2
    const Scene scene = loadGrid();
    EXPECT_EQ(scene.triangleCount(), 49u * 4512u);
    ASSERT_EQ(scene.draws.size(), 49u);
    ASSERT_EQ(scene.materials.size(), 49u);
    for (const DrawRange& draw : scene.draws) {
        EXPECT_EQ(draw.indexCount, 3u * 4512u);
    }
    // Two poles and 47 rings of 48 vertices each, shared by the triangles around them.
    EXPECT_EQ(scene.vertices.size(), 49u * (2u + 47u * 48u));
}

TEST(SphereGrid, IsASevenBySevenGridCentredOnTheOriginFacingPlusZ) {
    const Scene scene = loadGrid();
    std::set<std::pair<int, int>> cells;
    for (const DrawRange& draw : scene.draws) {
        const Bounds bounds = drawBounds(scene, draw);
        const glm::vec3 center = bounds.center();
        // A sphere of radius 1 (its vertices touch the sphere at the poles and the equator).
        EXPECT_NEAR(bounds.size().x, 2.0f, 1e-4f);
        EXPECT_NEAR(bounds.size().y, 2.0f, 1e-4f);
        EXPECT_NEAR(bounds.size().z, 2.0f, 1e-4f);
        EXPECT_NEAR(center.z, 0.0f, 1e-4f);
        // On the 2.5-unit lattice, columns and rows -3 .. 3.
        const float column = center.x / 2.5f;
        const float row = center.y / 2.5f;
        EXPECT_NEAR(column, std::round(column), 1e-4f);
        EXPECT_NEAR(row, std::round(row), 1e-4f);
        cells.insert({int(std::round(column)), int(std::round(row))});
        const Material& material = scene.materials[draw.materialIndex];
        // (The MTL holds four decimals.)
        EXPECT_NEAR(material.metalness, sphereGridMetalness(int(std::round(row)) + 3), 1e-4f);
        const float roughness = sphereGridRoughness(int(std::round(column)) + 3);
        const float r4 = roughness * roughness * roughness * roughness;
        EXPECT_NEAR(material.shininess, 2.0f / r4 - 2.0f, 1e-4f * (1.0f + 2.0f / r4));
    }
    EXPECT_EQ(cells.size(), 49u);
    EXPECT_EQ(cells.begin()->first, -3);
    EXPECT_EQ(cells.rbegin()->first, 3);
    EXPECT_NEAR(scene.bounds.min.x, -8.5f, 1e-4f);
    EXPECT_NEAR(scene.bounds.max.x, 8.5f, 1e-4f);
    EXPECT_NEAR(scene.bounds.min.y, -8.5f, 1e-4f);
    EXPECT_NEAR(scene.bounds.max.y, 8.5f, 1e-4f);
    EXPECT_NEAR(scene.bounds.min.z, -1.0f, 1e-4f);
    EXPECT_NEAR(scene.bounds.max.z, 1.0f, 1e-4f);
}

TEST(SphereGrid, MetalnessByRowAndRoughnessByColumnAsPbrbasicClampsThem) {
    EXPECT_FLOAT_EQ(sphereGridMetalness(0), 0.1f);
    EXPECT_FLOAT_EQ(sphereGridMetalness(3), 0.5f);
    EXPECT_FLOAT_EQ(sphereGridMetalness(6), 1.0f);
    EXPECT_FLOAT_EQ(sphereGridRoughness(0), 0.05f);
    EXPECT_FLOAT_EQ(sphereGridRoughness(3), 0.5f);
    EXPECT_FLOAT_EQ(sphereGridRoughness(6), 1.0f);
    const Scene scene = loadGrid();
    std::set<float> metalness, shininess;
    for (const Material& m : scene.materials) {
        metalness.insert(m.metalness);
        shininess.insert(m.shininess);
        EXPECT_EQ(m.diffuse, scene.materials.front().diffuse);  // one base colour
    }
    EXPECT_EQ(metalness.size(), 7u);
    EXPECT_EQ(shininess.size(), 7u);
    // Roughness r is stored as alpha_p = 2 / r^4 - 2 (MTL Pr, four decimals).
    EXPECT_NEAR(*shininess.begin(), 0.0f, 1e-4f);                    // r = 1
    EXPECT_NEAR(*shininess.rbegin(), 2.0f / 6.25e-6f - 2.0f, 0.1f);  // r = 0.05
}

TEST(SphereGrid, LightsAreWhiteCornersInFrontAndTheCameraSeesEverySphere) {
    const Scene scene = loadGrid();
    for (const glm::vec3& light : sphereGridLights()) {
        EXPECT_EQ(std::abs(light.x), 15.0f);
        EXPECT_EQ(std::abs(light.y), 15.0f);
        EXPECT_EQ(light.z, 7.5f);
    }
    EXPECT_EQ(sphereGridOptions(),
              "--light -15,-15,7.5:1,1,1 --light -15,15,7.5:1,1,1 --light 15,15,7.5:1,1,1 "
              "--light 15,-15,7.5:1,1,1 --camera-pos 0,0,21 --camera-target 0,0,0");
    // As a session places it: framed for the bounds, then moved to the given position.
    FlyCamera camera;
    camera.frame(scene.bounds, glm::radians(50.0f));
    camera.lookAt(kSphereGridCamera, glm::vec3(0.0f));
    EXPECT_NEAR(camera.forward().z, -1.0f, 1e-6f);
    for (const float aspect : {1.0f, 16.0f / 9.0f}) {
        const glm::mat4 viewProjection = camera.projection(aspect) * camera.view();
        float reach = 0.0f;
        for (const Vertex& vertex : scene.vertices) {
            const glm::vec4 clip = viewProjection * glm::vec4(vertex.position, 1.0f);
            ASSERT_GT(clip.w, 0.0f);
            reach = std::max({reach, std::abs(clip.x / clip.w), std::abs(clip.y / clip.w)});
            EXPECT_GT(clip.z / clip.w, 0.0f);
            EXPECT_LT(clip.z / clip.w, 1.0f);
        }
        // The whole grid is in view with a margin, and fills most of the height.
        EXPECT_LT(reach, 0.95f) << aspect;
        EXPECT_GT(reach, 0.8f) << aspect;
    }
}

TEST(SphereGrid, GenerationIsDeterministic) {
    EXPECT_EQ(generateSphereGrid().obj, generateSphereGrid().obj);
    EXPECT_EQ(generateSphereGrid().mtl, generateSphereGrid().mtl);
}

}  // namespace
}  // namespace shadelab
