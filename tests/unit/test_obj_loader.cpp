// Loading OBJ files end to end: paths, vertex sharing, draw ranges, bounds.
#include <gtest/gtest.h>

#include <filesystem>
#include <set>
#include <string>

#include "file_permissions.hpp"
#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"

namespace shadelab {
namespace {

using testing_support::allWarnings;
using testing_support::kQuadVertices;
using testing_support::makeTempFolder;
using testing_support::userErrorOf;
using testing_support::writeFile;

constexpr const char* kCube =
    "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n";
constexpr const char* kCubeFaces =
    "f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

// --- paths ---------------------------------------------------------------------------------

TEST(ObjLoader, MissingFile) {
    const auto folder = makeTempFolder("missing");
    const auto path = folder / "model.obj";
    EXPECT_EQ(userErrorOf([&] { loadObjFile(path); }), path.string() + ": no such file");
}

TEST(ObjLoader, Directory) {
    const auto folder = makeTempFolder("dir");
    std::filesystem::create_directories(folder / "model.obj");
    EXPECT_EQ(userErrorOf([&] { loadObjFile(folder / "model.obj"); }),
              (folder / "model.obj").string() + ": is a directory");
}

TEST(ObjLoader, EmptyFile) {
    const auto folder = makeTempFolder("empty");
    writeFile(folder / "model.obj", "");
    EXPECT_EQ(userErrorOf([&] { loadObjFile(folder / "model.obj"); }),
              (folder / "model.obj").string() + ": is empty, no faces to render");
}

TEST(ObjLoader, UnreadableFile) {
    if (!testing_support::readPermissionIsEnforced()) {
        GTEST_SKIP() << "this process can read files without read permission (root, Windows)";
    }
    const auto folder = makeTempFolder("locked");
    const auto path = folder / "model.obj";
    writeFile(path, std::string(kQuadVertices) + "f 1 2 3\n");
    std::filesystem::permissions(path, std::filesystem::perms::none);
    const std::string message = userErrorOf([&] { loadObjFile(path); });
    std::filesystem::permissions(path, std::filesystem::perms::owner_all);
    EXPECT_EQ(message, path.string() + ": cannot be read: Permission denied");
}

TEST(ObjLoader, Utf8AndSpacesInNames) {
    const auto folder = makeTempFolder("names");
    const std::filesystem::path path = folder / "mödel wïth späces" / "Ünïcode model.obj";
    writeFile(path.parent_path() / "matériaux 1.mtl", "newmtl rouge\nKd 1 0 0\n");
    writeFile(path, "mtllib matériaux\\ 1.mtl\n" + std::string(kQuadVertices) +
                        "usemtl rouge\nf 1 2 3 4\n");
    const Scene scene = loadObjFile(path);
    EXPECT_EQ(scene.name, "Ünïcode model");
    EXPECT_EQ(scene.triangleCount(), 2u);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "rouge");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);

    const std::string message = userErrorOf([&] { loadObjFile(folder / "nö such.obj"); });
    EXPECT_EQ(message, (folder / "nö such.obj").string() + ": no such file");
}

TEST(ObjLoader, ErrorsInFilesNameThePathAndLine) {
    const auto folder = makeTempFolder("errors");
    const auto path = folder / "model.obj";
    writeFile(path, "\xEF\xBB\xBFv 0 0 0\r\nv 1 0 0\r\nv 0 1 0\r\nf 1 2 4\r\n");
    EXPECT_EQ(userErrorOf([&] { loadObjFile(path); }),
              path.string() +
                  ":4: face refers to vertex 4, but only 3 vertices are defined before this line");
}

// --- mesh ----------------------------------------------------------------------------------

TEST(ObjLoader, SharesVerticesByPositionWhenNormalsAreGenerated) {
    const Scene scene = loadObjFromText(std::string(kCube) + kCubeFaces, "", "cube");
    EXPECT_EQ(scene.vertices.size(), 8u);
    EXPECT_EQ(scene.indices.size(), 36u);
    EXPECT_EQ(scene.triangleCount(), 12u);
    for (const std::uint32_t index : scene.indices) {
        EXPECT_LT(index, scene.vertices.size());
    }
    EXPECT_EQ(scene.bounds.min, glm::vec3(-1));
    EXPECT_EQ(scene.bounds.max, glm::vec3(1));
    EXPECT_EQ(scene.name, "cube");
}

TEST(ObjLoader, SharesVerticesByPositionAndNormalWhenTheFileHasNormals) {
    std::string obj = std::string(kCube) +
                      "vn 0 0 -1\nvn 0 0 1\nvn 0 -1 0\nvn 0 1 0\nvn -1 0 0\nvn 1 0 0\n"
                      "f 1//1 4//1 3//1 2//1\nf 5//2 6//2 7//2 8//2\nf 1//3 2//3 6//3 5//3\n"
                      "f 4//4 8//4 7//4 3//4\nf 1//5 5//5 8//5 4//5\nf 2//6 3//6 7//6 6//6\n";
    const Scene scene = loadObjFromText(obj, "", "flat cube");
    EXPECT_EQ(scene.vertices.size(), 24u) << "each corner once per face normal";
    EXPECT_EQ(scene.indices.size(), 36u);
    std::set<std::pair<std::uint32_t, std::uint32_t>> seen;
    for (std::size_t t = 0; t < scene.triangleCount(); ++t) {
        // All three corners of a triangle carry the face's normal.
        const glm::vec3 n = scene.vertices[scene.indices[3 * t]].normal;
        EXPECT_EQ(scene.vertices[scene.indices[3 * t + 1]].normal, n);
        EXPECT_EQ(scene.vertices[scene.indices[3 * t + 2]].normal, n);
        const glm::vec3 a = scene.vertices[scene.indices[3 * t]].position;
        const glm::vec3 b = scene.vertices[scene.indices[3 * t + 1]].position;
        const glm::vec3 c = scene.vertices[scene.indices[3 * t + 2]].position;
        EXPECT_GT(glm::dot(glm::cross(b - a, c - a), n), 0.0f) << "outward winding kept";
    }
}

TEST(ObjLoader, DistinctPositionIndicesAreNotMergedEvenAtTheSamePlace) {
    const Scene scene =
        loadObjFromText("v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 0\nf 1 2 3\nf 4 3 2\n", "", "twins");
    EXPECT_EQ(scene.vertices.size(), 4u);
}

TEST(ObjLoader, RelativeIndicesResolveAgainstTheElementsSoFar) {
    const Scene scene = loadObjFromText(
        "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\nv 5 5 5\nv 6 5 5\nv 5 6 5\nf -3 -2 -1\n", "",
        "rel");
    ASSERT_EQ(scene.triangleCount(), 2u);
    EXPECT_EQ(scene.vertices[scene.indices[3]].position, glm::vec3(5, 5, 5));
    EXPECT_EQ(scene.vertices[scene.indices[5]].position, glm::vec3(5, 6, 5));
}

TEST(ObjLoader, DrawRangesAreContiguousPerMaterialInOrderOfFirstUse) {
    // Materials interleaved in the file: b a b a default b.
    std::string obj = std::string(kQuadVertices) +
                      "usemtl b\nf 1 2 3\n"
                      "usemtl a\nf 1 3 4\nf 1 2 4\n"
                      "usemtl b\nf 2 3 4\n"
                      "usemtl a\nf 1 2 3 4\n"
                      "usemtl nothing\nf 4 3 2\n"
                      "usemtl b\nf 3 2 1\n";
    const Scene scene =
        loadObjFromText(obj, "newmtl a\nKd 1 0 0\nnewmtl b\nKd 0 0 1\nnewmtl c\n", "draws");
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_EQ(scene.materials[0].name, "b");
    EXPECT_EQ(scene.materials[1].name, "a");
    EXPECT_EQ(scene.materials[2].name, defaultMaterial().name);
    ASSERT_EQ(scene.draws.size(), 3u);
    const std::uint32_t expectedCounts[] = {3 * 3, 4 * 3, 1 * 3};
    std::uint32_t next = 0;
    for (std::uint32_t d = 0; d < 3; ++d) {
        EXPECT_EQ(scene.draws[d].firstIndex, next);
        EXPECT_EQ(scene.draws[d].indexCount, expectedCounts[d]);
        EXPECT_EQ(scene.draws[d].materialIndex, d);
        next += scene.draws[d].indexCount;
    }
    EXPECT_EQ(next, scene.indices.size());
    // Within material b the triangles keep their file order: (1 2 3), (2 3 4), (3 2 1).
    const auto at = [&](std::size_t i) { return scene.vertices[scene.indices[i]].position; };
    EXPECT_EQ(at(0), glm::vec3(0, 0, 0));
    EXPECT_EQ(at(3), glm::vec3(1, 0, 0));
    EXPECT_EQ(at(6), glm::vec3(1, 1, 0));
    EXPECT_EQ(at(8), glm::vec3(0, 0, 0));
    // The default material draw is the one "usemtl nothing" triangle (4 3 2).
    EXPECT_EQ(at(21), glm::vec3(0, 1, 0));
}

TEST(ObjLoader, WarningsAreCollectedNotPrinted) {
    testing::internal::CaptureStdout();
    testing::internal::CaptureStderr();
    const Scene scene =
        loadObjFromText(std::string(kQuadVertices) + "vp 1\nl 1 2\nf 1 2\nf 1 2 3\n", "", "quiet");
    EXPECT_EQ(testing::internal::GetCapturedStdout(), "");
    EXPECT_EQ(testing::internal::GetCapturedStderr(), "");
    EXPECT_EQ(scene.warnings.size(), 3u) << allWarnings(scene);
    for (const auto& warning : scene.warnings) {
        EXPECT_EQ(warning.rfind("quiet:", 0), 0u) << warning;
        EXPECT_EQ(warning.find('\n'), std::string::npos) << warning;
    }
}

}  // namespace
}  // namespace shadelab
