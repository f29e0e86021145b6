// MTL files named by mtllib: where they are looked for, and what happens when they are not there.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "file_permissions.hpp"
#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"

namespace shadelab {
namespace {

using testing_support::allWarnings;
using testing_support::countWarningsContaining;
using testing_support::kQuadVertices;
using testing_support::makeTempFolder;
using testing_support::userErrorOf;
using testing_support::writeFile;

std::string quadWith(const std::string& mtllib, const std::string& material) {
    return mtllib + "\n" + std::string(kQuadVertices) + "usemtl " + material + "\nf 1 2 3 4\n";
}

TEST(ObjMtlFiles, ResolvesLibrariesRelativeToTheObjFolder) {
    const auto folder = makeTempFolder("relative");
    writeFile(folder / "models" / "lib" / "paint.mtl", "newmtl red\nKd 1 0 0\nPm 0.5\n");
    writeFile(folder / "models" / "car.obj", quadWith("mtllib lib/../lib/paint.mtl", "red"));
    // Loaded from a different working directory than the OBJ's folder.
    const Scene scene = loadObjFile(folder / "models" / "car.obj");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "red");
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_FLOAT_EQ(scene.materials[0].metalness, 0.5f);
    EXPECT_EQ(scene.name, "car");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

TEST(ObjMtlFiles, MissingLibraryIsAWarningAndFacesUseTheDefault) {
    const auto folder = makeTempFolder("missing");
    const auto obj = folder / "model.obj";
    writeFile(obj, quadWith("mtllib absent.mtl", "red"));
    const Scene scene = loadObjFile(obj);
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, defaultMaterial().name);
    const std::string expected = obj.string() + ":1: material library not loaded (" +
                                 (folder / "absent.mtl").string() + ": no such file)";
    EXPECT_EQ(countWarningsContaining(scene, expected), 1) << allWarnings(scene);
    EXPECT_EQ(countWarningsContaining(scene, "unknown material 'red'"), 1) << allWarnings(scene);
}

TEST(ObjMtlFiles, LibrariesOutsideTheObjFolderAreNotRead) {
    const auto folder = makeTempFolder("outside");
    writeFile(folder / "secret.mtl", "newmtl red\nKd 1 0 0\n");
    writeFile(
        folder / "models" / "model.obj",
        quadWith("mtllib ../secret.mtl sub/../../secret.mtl " + (folder / "secret.mtl").string(),
                 "red"));
    const Scene scene = loadObjFile(folder / "models" / "model.obj");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, defaultMaterial().name) << "nothing was read";
    EXPECT_EQ(countWarningsContaining(scene, "is outside the model's folder and is not read"), 3)
        << allWarnings(scene);
    EXPECT_EQ(countWarningsContaining(scene, ":1: material library '../secret.mtl' is outside"), 1)
        << allWarnings(scene);
}

TEST(ObjMtlFiles, ReadsEveryLibraryOnAnMtllibLineIncludingEscapedSpaces) {
    const auto folder = makeTempFolder("several");
    writeFile(folder / "a.mtl", "newmtl red\nKd 1 0 0\n");
    writeFile(folder / "my mats.mtl", "newmtl blue\nKd 0 0 1\n");
    std::string obj = "mtllib a.mtl my\\ mats.mtl\n" + std::string(kQuadVertices) +
                      "usemtl blue\nf 1 2 3\nusemtl red\nf 1 3 4\n";
    writeFile(folder / "model.obj", obj);
    const Scene scene = loadObjFile(folder / "model.obj");
    ASSERT_EQ(scene.materials.size(), 2u) << allWarnings(scene);
    EXPECT_EQ(scene.materials[0].name, "blue");
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0, 0, 1));
    EXPECT_EQ(scene.materials[1].name, "red");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

TEST(ObjMtlFiles, BadLibraryContentRejectsTheModel) {
    const auto folder = makeTempFolder("bad");
    writeFile(folder / "bad.mtl", "newmtl red\nKd 1 0 0\nNs lots\n");
    writeFile(folder / "model.obj", quadWith("mtllib bad.mtl", "red"));
    EXPECT_EQ(userErrorOf([&] { loadObjFile(folder / "model.obj"); }),
              (folder / "bad.mtl").string() + ":3: 'lots' is not a number");
}

TEST(ObjMtlFiles, DirectoryLibraryIsAWarning) {
    const auto folder = makeTempFolder("directory");
    std::filesystem::create_directories(folder / "dir.mtl");
    writeFile(folder / "model.obj", quadWith("mtllib dir.mtl", "red"));
    const Scene scene = loadObjFile(folder / "model.obj");
    EXPECT_EQ(countWarningsContaining(scene, "dir.mtl: is a directory"), 1) << allWarnings(scene);
    EXPECT_EQ(scene.materials[0].name, defaultMaterial().name);
}

TEST(ObjMtlFiles, UnreadableLibraryIsAWarning) {
    if (!testing_support::readPermissionIsEnforced()) {
        GTEST_SKIP() << "this process can read files without read permission (root, Windows)";
    }
    const auto folder = makeTempFolder("unreadable");
    writeFile(folder / "locked.mtl", "newmtl red\nKd 1 0 0\n");
    std::filesystem::permissions(folder / "locked.mtl", std::filesystem::perms::none);
    writeFile(folder / "locked.obj", quadWith("mtllib locked.mtl", "red"));
    const Scene locked = loadObjFile(folder / "locked.obj");
    std::filesystem::permissions(folder / "locked.mtl", std::filesystem::perms::owner_all);
    EXPECT_EQ(countWarningsContaining(locked, "locked.mtl: cannot be read: Permission denied"), 1)
        << allWarnings(locked);
    EXPECT_EQ(locked.materials[0].name, defaultMaterial().name);
}

TEST(ObjMtlFiles, TextLoadingIgnoresMtllibLines) {
    const Scene scene = loadObjFromText(quadWith("mtllib /nonexistent/x.mtl", "red"),
                                        "newmtl red\nKd 1 0 0\n", "builtin");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "red");
    EXPECT_EQ(scene.name, "builtin");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

}  // namespace
}  // namespace shadelab
