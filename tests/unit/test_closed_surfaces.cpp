// The closed-mesh check that lets the renderer cull back faces of double-sided materials.
#include <gtest/gtest.h>

#include <array>
#include <utility>

#include "scene/closed_surfaces.hpp"
#include "scene/scene_loader.hpp"
#include "test_scenes.hpp"

namespace shadelab {
namespace {

using testing::addCube;

bool closed(const Scene& scene) {
    const std::vector<std::uint32_t> welded = weldByPosition(scene.vertices);
    return formsClosedOutwardSurfaces(scene.vertices, welded, scene.indices);
}

TEST(ClosedSurfaces, CubeOfSplitVerticesIsClosed) {
    Scene scene;
    addCube(scene);
    ASSERT_EQ(scene.vertices.size(), 24u);  // no index is shared between faces
    EXPECT_TRUE(closed(scene));
}

TEST(ClosedSurfaces, NegativeZeroWeldsWithZero) {
    Scene scene;
    addCube(scene);
    for (Vertex& vertex : scene.vertices) {
        if (vertex.normal.x < 0.0f) {  // one face's corners at x = -0
            vertex.position.x = -0.0f;
        }
    }
    EXPECT_TRUE(closed(scene));
}

TEST(ClosedSurfaces, OpenBoxIsNotClosed) {
    Scene scene;
    addCube(scene);
    scene.indices.resize(scene.indices.size() - 6);  // no lid
    EXPECT_FALSE(closed(scene));
}

TEST(ClosedSurfaces, OneFlippedTriangleIsNotClosed) {
    Scene scene;
    addCube(scene);
    std::swap(scene.indices[1], scene.indices[2]);
    EXPECT_FALSE(closed(scene));
}

TEST(ClosedSurfaces, InsideOutCubeIsNotClosed) {
    Scene scene;
    addCube(scene);
    for (std::size_t i = 0; i < scene.indices.size(); i += 3) {
        std::swap(scene.indices[i + 1], scene.indices[i + 2]);
    }
    // Every edge is still used once each way: only the volume's sign tells.
    EXPECT_FALSE(closed(scene));
}

TEST(ClosedSurfaces, TwoSeparateCubesAreClosed) {
    Scene scene;
    addCube(scene);
    addCube(scene, glm::vec3(5.0f, 0.0f, 0.0f), 2.0f);
    EXPECT_TRUE(closed(scene));
}

TEST(ClosedSurfaces, ACubeBesideAnInsideOutOneIsNotClosed) {
    Scene scene;
    addCube(scene, glm::vec3(0.0f), 3.0f);  // the larger volume: the sum alone would pass
    const std::size_t first = scene.indices.size();
    addCube(scene, glm::vec3(5.0f, 0.0f, 0.0f));
    for (std::size_t i = first; i < scene.indices.size(); i += 3) {
        std::swap(scene.indices[i + 1], scene.indices[i + 2]);
    }
    EXPECT_FALSE(closed(scene));
}

TEST(ClosedSurfaces, DegenerateTriangleMakesItNotClosed) {
    Scene scene;
    addCube(scene);
    // A sliver with a repeated corner, and one of zero area (three points on a line),
    // each of whose edges is matched by the other's: closed but for the degeneracy.
    const auto a = std::uint32_t(scene.vertices.size());
    scene.vertices.push_back({{3, 0, 0}, {0, 1, 0}});
    scene.vertices.push_back({{4, 0, 0}, {0, 1, 0}});
    scene.vertices.push_back({{5, 0, 0}, {0, 1, 0}});
    Scene zeroArea = scene;
    zeroArea.indices.insert(zeroArea.indices.end(), {a, a + 1, a + 2, a, a + 2, a + 1});
    EXPECT_FALSE(closed(zeroArea));
    Scene repeated = scene;
    repeated.indices.insert(repeated.indices.end(), {a, a + 1, a + 1, a, a + 1, a + 1});
    EXPECT_FALSE(closed(repeated));
}

TEST(ClosedSurfaces, EdgeSharedByFourTrianglesIsNotClosed) {
    // Two cubes touching along an edge: each edge there is used twice each way.
    Scene scene;
    addCube(scene);
    addCube(scene, glm::vec3(1.0f, 1.0f, 0.0f));
    EXPECT_FALSE(closed(scene));
}

TEST(ClosedSurfaces, MarkClosedDrawsJudgesEachDraw) {
    Scene scene;
    addCube(scene);
    addCube(scene, glm::vec3(3.0f, 0.0f, 0.0f));
    scene.indices.resize(scene.indices.size() - 3);  // the second cube loses a triangle
    scene.draws = {{0, 36, 0}, {36, std::uint32_t(scene.indices.size()) - 36, 0}};
    markClosedDraws(scene);
    EXPECT_TRUE(scene.draws[0].closed);
    EXPECT_FALSE(scene.draws[1].closed);
}

// The built-in material test: each sphere is a draw of its own and closed; the ground is an
// open plane.
TEST(ClosedSurfaces, MaterialTestSpheresAreClosed) {
    const Scene scene = loadScene("", {});
    std::size_t closedDraws = 0;
    for (const DrawRange& draw : scene.draws) {
        closedDraws += draw.closed ? 1 : 0;
    }
    EXPECT_EQ(closedDraws, scene.draws.size() - 1);
    std::size_t closedTriangles = 0;
    for (const DrawRange& draw : scene.draws) {
        closedTriangles += draw.closed ? draw.indexCount / 3 : 0;
    }
    EXPECT_GT(closedTriangles, scene.triangleCount() / 2);
}

}  // namespace
}  // namespace shadelab
