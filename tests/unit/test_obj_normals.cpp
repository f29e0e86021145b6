// Vertex normals: from the file where it has them, angle-weighted and generated where not.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>

#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"
#include "scene/vertex_normals.hpp"

namespace shadelab {
namespace {

using testing_support::allWarnings;
using testing_support::countWarningsContaining;

void expectNear(const glm::vec3& actual, const glm::vec3& expected, float tolerance = 1e-5f) {
    EXPECT_NEAR(actual.x, expected.x, tolerance) << "x";
    EXPECT_NEAR(actual.y, expected.y, tolerance) << "y";
    EXPECT_NEAR(actual.z, expected.z, tolerance) << "z";
}

const Vertex& vertexAt(const Scene& scene, const glm::vec3& position) {
    for (const auto& vertex : scene.vertices) {
        if (vertex.position == position) {
            return vertex;
        }
    }
    ADD_FAILURE() << "no vertex at the position";
    return scene.vertices.front();
}

// An axis-aligned box with sides 1, 2 and 3, as outward-facing quads. Unequal sides make
// area-weighted normals differ from angle-weighted ones; the quads' diagonals give some corners
// two triangles on a face and others one, which plain averaging would get wrong.
constexpr const char* kBox =
    "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 0 2 0\nv 0 0 3\nv 1 0 3\nv 1 2 3\nv 0 2 3\n"
    "f 1 4 3 2\n"   // z = 0, facing -z
    "f 5 6 7 8\n"   // z = 3, facing +z
    "f 1 2 6 5\n"   // y = 0, facing -y
    "f 4 8 7 3\n"   // y = 2, facing +y
    "f 1 5 8 4\n"   // x = 0, facing -x
    "f 2 3 7 6\n";  // x = 1, facing +x

TEST(ObjNormals, BoxCornersGetTheAngleWeightedDiagonal) {
    const Scene scene = loadObjFromText(kBox, "", "box");
    ASSERT_EQ(scene.triangleCount(), 12u);
    ASSERT_EQ(scene.vertices.size(), 8u) << "one vertex per position with generated normals";
    for (const auto& vertex : scene.vertices) {
        const glm::vec3 centre(0.5f, 1.0f, 1.5f);
        const glm::vec3 expected = glm::normalize(glm::sign(vertex.position - centre));
        expectNear(vertex.normal, expected);
    }
    expectNear(vertexAt(scene, {1, 2, 3}).normal, glm::normalize(glm::vec3(1, 1, 1)));
}

TEST(ObjNormals, AFlatFanGivesThePlaneNormalWhateverTheTriangleSizes) {
    // Centre vertex 1 surrounded by very uneven triangles in the plane x + y + z = 0.
    const glm::vec3 u = glm::normalize(glm::vec3(1, -1, 0));
    const glm::vec3 v = glm::normalize(glm::cross(glm::vec3(1, 1, 1), u));
    std::string obj = "v 0 0 0\n";
    const float radii[] = {1.0f, 25.0f, 0.01f, 3.0f, 100.0f};
    const float angles[] = {0.0f, 0.3f, 2.5f, 3.0f, 5.0f};
    for (int i = 0; i < 5; ++i) {
        const glm::vec3 p = radii[i] * (std::cos(angles[i]) * u + std::sin(angles[i]) * v);
        char line[96];
        std::snprintf(line, sizeof line, "v %.9g %.9g %.9g\n", p.x, p.y, p.z);
        obj += line;
    }
    obj += "f 1 2 3\nf 1 3 4\nf 1 4 5\nf 1 5 6\nf 1 6 2\n";
    const Scene scene = loadObjFromText(obj, "", "fan");
    ASSERT_EQ(scene.triangleCount(), 5u);
    const glm::vec3 expected = glm::normalize(glm::cross(u, v));
    expectNear(vertexAt(scene, {0, 0, 0}).normal, expected, 1e-5f);
}

TEST(ObjNormals, AngleWeightingIgnoresTriangleCountAndSize) {
    // The origin is shared by one large triangle facing +z (a 90 degree corner) and two small
    // ones facing +x (45 degrees each). Angle weighting gives both planes equal say; averaging
    // per triangle would lean towards +x, weighting by area towards +z.
    const Scene scene = loadObjFromText(
        "v 0 0 0\nv 5 0 0\nv 0 5 0\n"
        "v 0 1 0\nv 0 1 1\nv 0 0 1\n"
        "f 1 2 3\nf 1 4 5\nf 1 5 6\n",
        "", "corner");
    expectNear(vertexAt(scene, {0, 0, 0}).normal, glm::normalize(glm::vec3(1, 0, 1)));
}

TEST(ObjNormals, FileNormalsAreUsedAndNormalised) {
    const Scene scene = loadObjFromText(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 5\nvn 3 4 0\nf 1//1 2//1 3//2\n", "", "file");
    ASSERT_EQ(scene.vertices.size(), 3u);
    expectNear(vertexAt(scene, {0, 0, 0}).normal, {0, 0, 1});
    expectNear(vertexAt(scene, {0, 1, 0}).normal, {0.6f, 0.8f, 0});
}

TEST(ObjNormals, ZeroLengthFileNormalsCountAsAbsent) {
    const Scene scene = loadObjFromText(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nvn 0 0 1\nf 1//1 2//2 3//1\n", "", "zero");
    ASSERT_EQ(scene.vertices.size(), 3u);
    expectNear(vertexAt(scene, {0, 0, 0}).normal, {0, 0, 1});  // generated
    expectNear(vertexAt(scene, {0, 1, 0}).normal, {0, 0, 1});  // generated
    EXPECT_EQ(countWarningsContaining(scene, "zero:4: 1 zero-length normal(s)"), 1)
        << allWarnings(scene);
}

TEST(ObjNormals, DegenerateTrianglesContributeNothing) {
    // Triangle 2 has zero area (vertices 1, 2 and 4 are collinear) and would otherwise pull the
    // shared vertices' normals sideways.
    const Scene scene =
        loadObjFromText("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 2 0 0\nf 1 2 3\nf 1 4 2\n", "", "degenerate");
    ASSERT_EQ(scene.triangleCount(), 2u);
    expectNear(vertexAt(scene, {0, 0, 0}).normal, {0, 0, 1});
    expectNear(vertexAt(scene, {1, 0, 0}).normal, {0, 0, 1});
    // Vertex 4 is only in the degenerate triangle: nothing to go on, so the up vector.
    expectNear(vertexAt(scene, {2, 0, 0}).normal, {0, 1, 0});
}

TEST(ObjNormals, CancellingContributionsFallBackToTheFaceNormal) {
    // The same triangle twice with opposite windings: every sum is zero.
    const Scene scene =
        loadObjFromText("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\nf 1 3 2\n", "", "cancel");
    ASSERT_EQ(scene.vertices.size(), 3u);
    for (const auto& vertex : scene.vertices) {
        expectNear(vertex.normal, {0, 0, 1});  // the first triangle to use it faces +z
    }
}

TEST(ObjNormals, TriangleNormalAndAngleWeightsDirectly) {
    expectNear(triangleNormal({0, 0, 0}, {0, 0, 1}, {1, 0, 0}), {0, 1, 0});
    EXPECT_EQ(triangleNormal({0, 0, 0}, {1, 1, 1}, {2, 2, 2}), glm::vec3(0.0f));

    AngleWeightedNormals normals;
    normals.resize(4);
    // Right angle at 0 in the xy plane, and a right angle at 0 in the yz plane.
    normals.addTriangle({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, 0, 1, 2);
    normals.addTriangle({0, 0, 0}, {0, 1, 0}, {0, 0, 1}, 0, 2, 3);
    expectNear(normals.normalAt(0, {9, 9, 9}), glm::normalize(glm::vec3(1, 0, 1)));
    expectNear(normals.normalAt(1, {9, 9, 9}), {0, 0, 1});
    normals.resize(5);
    EXPECT_EQ(normals.normalAt(4, {0, 1, 0}), glm::vec3(0, 1, 0)) << "no triangles";
}

}  // namespace
}  // namespace shadelab
