// MTL content: strict checking, the PBR keys, clamping and the default material.
#include <gtest/gtest.h>

#include <string>

#include "obj_test_support.hpp"
#include "scene/obj/obj_loader.hpp"

namespace shadelab {
namespace {

using testing_support::allWarnings;
using testing_support::countWarningsContaining;
using testing_support::kQuadVertices;
using testing_support::userErrorOf;

// One quad per material name, in the order given.
std::string quadsUsing(std::initializer_list<const char*> materials) {
    std::string text(kQuadVertices);
    for (const char* material : materials) {
        text += std::string("usemtl ") + material + "\nf 1 2 3 4\n";
    }
    return text;
}

const Material* findMaterial(const Scene& scene, const std::string& name) {
    for (const auto& material : scene.materials) {
        if (material.name == name) {
            return &material;
        }
    }
    return nullptr;
}

TEST(ObjMaterials, ReadsThePbrKeys) {
    const Scene scene = loadObjFromText(quadsUsing({"gold"}),
                                        "newmtl gold\n"
                                        "Kd 0.9 0.6 0.2\n"
                                        "Ks 0.95 0.8 0.4\n"
                                        "Ke 0.1 0.2 0.3\n"
                                        "Pr 64\n"
                                        "Pm 0.75\n"
                                        "Ns 10\n",
                                        "pbr");
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& gold = scene.materials[0];
    EXPECT_EQ(gold.name, "gold");
    EXPECT_EQ(gold.diffuse, glm::vec3(0.9f, 0.6f, 0.2f));
    EXPECT_EQ(gold.specular, glm::vec3(0.95f, 0.8f, 0.4f));
    EXPECT_EQ(gold.emissive, glm::vec3(0.1f, 0.2f, 0.3f));
    EXPECT_FLOAT_EQ(gold.shininess, 64.0f) << "Pr wins over Ns";
    EXPECT_FLOAT_EQ(gold.metalness, 0.75f);
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

TEST(ObjMaterials, ShininessFallsBackToNsThenToTheDefault) {
    const Scene scene = loadObjFromText(quadsUsing({"classic", "plain", "zeroPr"}),
                                        "newmtl classic\nNs 250\n"
                                        "newmtl plain\nKd 0.1 0.2 0.3\n"
                                        "newmtl zeroPr\nPr 0\nNs 99\n",
                                        "shininess");
    ASSERT_EQ(scene.materials.size(), 3u);
    EXPECT_FLOAT_EQ(findMaterial(scene, "classic")->shininess, 250.0f);
    EXPECT_FLOAT_EQ(findMaterial(scene, "plain")->shininess, 32.0f);
    EXPECT_FLOAT_EQ(findMaterial(scene, "zeroPr")->shininess, 0.0f) << "a present Pr 0 is still Pr";
}

TEST(ObjMaterials, KeysAMaterialDoesNotSetKeepTheDefaults) {
    const Scene scene = loadObjFromText(quadsUsing({"bare"}), "newmtl bare\n", "defaults");
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material expected = defaultMaterial();
    EXPECT_EQ(scene.materials[0].diffuse, expected.diffuse);
    EXPECT_EQ(scene.materials[0].specular, expected.specular);
    EXPECT_EQ(scene.materials[0].emissive, expected.emissive);
    EXPECT_FLOAT_EQ(scene.materials[0].metalness, expected.metalness);
}

TEST(ObjMaterials, OneNumberColoursAreGrey) {
    const Scene scene =
        loadObjFromText(quadsUsing({"grey"}), "newmtl grey\nKd 0.5\nKs 0.25\nKe 2\n", "grey");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0.5f));
    EXPECT_EQ(scene.materials[0].specular, glm::vec3(0.25f));
    EXPECT_EQ(scene.materials[0].emissive, glm::vec3(2.0f));
}

TEST(ObjMaterials, ClampsOutOfRangeValuesWithOneWarningEach) {
    const Scene scene = loadObjFromText(quadsUsing({"wild", "wilder"}),
                                        "newmtl wild\n"    // 1
                                        "Kd -0.5 0.5 2\n"  // 2
                                        "Ks 0.1 -1 0.1\n"  // 3
                                        "Ke -1\n"          // 4
                                        "Pm 1.5\n"         // 5
                                        "Pr -3\n"          // 6
                                        "newmtl wilder\n"  // 7
                                        "Pm -0.25\n"       // 8
                                        "Ns -7\n",         // 9
                                        "clamp");
    ASSERT_EQ(scene.materials.size(), 2u);
    const Material& wild = *findMaterial(scene, "wild");
    EXPECT_EQ(wild.diffuse, glm::vec3(0.0f, 0.5f, 2.0f)) << "only negatives are clamped";
    EXPECT_EQ(wild.specular, glm::vec3(0.1f, 0.0f, 0.1f));
    EXPECT_EQ(wild.emissive, glm::vec3(0.0f));
    EXPECT_FLOAT_EQ(wild.metalness, 1.0f);
    EXPECT_FLOAT_EQ(wild.shininess, 0.0f);
    const Material& wilder = *findMaterial(scene, "wilder");
    EXPECT_FLOAT_EQ(wilder.metalness, 0.0f);
    EXPECT_FLOAT_EQ(wilder.shininess, 0.0f);

    const std::string all = allWarnings(scene);
    EXPECT_EQ(scene.warnings.size(), 7u) << all;
    EXPECT_EQ(countWarningsContaining(
                  scene, "clamp.mtl:2: material 'wild': Kd has negative components; clamped to 0"),
              1)
        << all;
    EXPECT_EQ(countWarningsContaining(scene, "clamp.mtl:3: material 'wild': Ks"), 1) << all;
    EXPECT_EQ(countWarningsContaining(scene, "clamp.mtl:4: material 'wild': Ke"), 1) << all;
    EXPECT_EQ(countWarningsContaining(
                  scene, "clamp.mtl:5: material 'wild': Pm 1.5 is outside [0, 1]; clamped to 1"),
              1)
        << all;
    EXPECT_EQ(countWarningsContaining(
                  scene, "clamp.mtl:6: material 'wild': Pr -3 is negative; clamped to 0"),
              1)
        << all;
    EXPECT_EQ(countWarningsContaining(scene, "clamp.mtl:8: material 'wilder': Pm -0.25"), 1) << all;
    EXPECT_EQ(countWarningsContaining(scene, "clamp.mtl:9: material 'wilder': Ns -7"), 1) << all;
}

TEST(ObjMaterials, UnusedMaterialsAreLeftOutAndDoNotWarn) {
    const Scene scene = loadObjFromText(quadsUsing({"b", "a", "b"}),
                                        "newmtl a\nKd 1 0 0\nnewmtl unused\nKd -1 0 0\n"
                                        "newmtl b\nKd 0 1 0\n",
                                        "used");
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.materials[0].name, "b") << "order of first use";
    EXPECT_EQ(scene.materials[1].name, "a");
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

TEST(ObjMaterials, FacesWithoutAKnownMaterialGetTheDefault) {
    std::string obj(kQuadVertices);
    obj += "f 1 2 3\n";                // 5: before any usemtl
    obj += "usemtl red\nf 1 3 4\n";    // 6
    obj += "usemtl nope\nf 1 2 4\n";   // 8
    obj += "usemtl nope\nf 2 3 4\n";   // 10
    obj += "usemtl other\nf 2 3 4\n";  // 12
    const Scene scene = loadObjFromText(obj, "newmtl red\nKd 1 0 0\n", "model.obj");
    ASSERT_EQ(scene.materials.size(), 2u);
    EXPECT_EQ(scene.materials[0].name, defaultMaterial().name);
    EXPECT_EQ(scene.materials[0].diffuse, defaultMaterial().diffuse);
    EXPECT_EQ(scene.materials[1].name, "red");
    ASSERT_EQ(scene.draws.size(), 2u);
    EXPECT_EQ(scene.draws[0].indexCount, 3u * 4) << "no usemtl + the two unknown names";
    EXPECT_EQ(scene.draws[1].indexCount, 3u);
    EXPECT_EQ(countWarningsContaining(
                  scene,
                  "model.obj:8: usemtl names unknown material 'nope'; using the default "
                  "material"),
              1)
        << allWarnings(scene);
    EXPECT_EQ(countWarningsContaining(scene, "model.obj:12: usemtl names unknown material 'other'"),
              1)
        << allWarnings(scene);
    EXPECT_EQ(scene.warnings.size(), 2u) << allWarnings(scene);
}

TEST(ObjMaterials, NamesWithSpacesAndTrailingBlanksMatch) {
    const Scene scene = loadObjFromText(std::string(kQuadVertices) +
                                            "usemtl  brushed steel \t\n"
                                            "f 1 2 3 4\n",
                                        "newmtl brushed steel  \nKd 0.3 0.3 0.35\n", "names");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].name, "brushed steel");
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0.3f, 0.3f, 0.35f));
}

TEST(ObjMaterials, TheFirstDefinitionOfANameWins) {
    const Scene scene = loadObjFromText(quadsUsing({"twice"}),
                                        "newmtl twice\nKd 1 0 0\nnewmtl twice\nKd 0 0 1\n", "dup");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(1, 0, 0));
    EXPECT_EQ(countWarningsContaining(scene,
                                      "dup.mtl:3: material 'twice' is already defined at "
                                      "dup.mtl:1"),
              1)
        << allWarnings(scene);
}

// --- strict MTL text -----------------------------------------------------------------------

std::string mtlRejectionOf(const std::string& mtl) {
    return userErrorOf([&] { loadObjFromText(quadsUsing({"m"}), mtl, "scene"); });
}

TEST(ObjMaterials, RejectsBadNumbersInMaterials) {
    EXPECT_EQ(mtlRejectionOf("newmtl m\nKd 1 abc 0\n"), "scene.mtl:2: 'abc' is not a number");
    EXPECT_EQ(mtlRejectionOf("newmtl m\n\nNs nan\n"), "scene.mtl:3: 'nan' is not a number");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nPm inf\n"), "scene.mtl:2: 'inf' is not a number");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nPr 1e39\n"), "scene.mtl:2: 1e39 does not fit in a float");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nKe 1.#IND 0 0\n"), "scene.mtl:2: '1.#IND' is not a number");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nKd spectral red.rfl\n"),
              "scene.mtl:2: 'spectral' is not a number");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nd\n"), "scene.mtl:2: d takes 1 number, found 0");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nKs 1 1\n"),
              "scene.mtl:2: Ks takes 1 or 3 numbers, found 2");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nPm 0.5 0.5\n"), "scene.mtl:2: Pm takes 1 number, found 2");
    EXPECT_EQ(mtlRejectionOf("newmtl m\nillum 2.5\n"), "scene.mtl:2: illum takes one integer");
    EXPECT_EQ(mtlRejectionOf("newmtl\n"), "scene.mtl:1: newmtl needs a material name");
    EXPECT_EQ(mtlRejectionOf(std::string("newmtl m\0", 9)),
              "scene.mtl:1: contains a NUL byte; is it a binary file, or UTF-16 text?");
}

TEST(ObjMaterials, ReadsTextureMapsAndIgnoresUnknownKeysWithOneWarning) {
    const Scene scene = loadObjFromText(quadsUsing({"m"}),
                                        "\xEF\xBB\xBFnewmtl m\r\n"
                                        "Kd 0.2 0.4 0.6\r\n"
                                        "map_Kd -s 1 1 1 diffuse.png\r\n"
                                        "bump -bm 2 bump.png\r\n"
                                        "map_Pr rough.png\r\n"
                                        "norm n.png\r\n"
                                        "Km 1\r\n"
                                        "sharpness 60\r\n"
                                        "illum 2\r\n"
                                        "Tf 1 1 1\r\nNi 1.5\r\nd 1\r\nTr 0\r\nPs 0\r\nPc 0\r\n"
                                        "Pcr 0\r\naniso 0\r\nanisor 0\r\nKa 0",
                                        "scene");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0.2f, 0.4f, 0.6f));
    // The texture maps are ones shadelab reads (from files: MTL text in memory has no folder
    // to find them in), so nothing is reported as ignored.
    EXPECT_EQ(countWarningsContaining(scene, "texture maps are ignored"), 0) << allWarnings(scene);
    EXPECT_EQ(
        countWarningsContaining(
            scene, "scene.mtl:7: ignored 2 line(s) with unsupported statements: Km, sharpness"),
        1)
        << allWarnings(scene);
    EXPECT_EQ(scene.warnings.size(), 1u) << allWarnings(scene);
}

TEST(ObjMaterials, WarnsAboutSettingsBeforeTheFirstNewmtl) {
    const Scene scene =
        loadObjFromText(quadsUsing({"m"}), "Kd 1 0 0\nKs 1 1 1\nnewmtl m\nKd 0 1 0\n", "early");
    ASSERT_EQ(scene.materials.size(), 1u);
    EXPECT_EQ(scene.materials[0].diffuse, glm::vec3(0, 1, 0));
    EXPECT_EQ(countWarningsContaining(scene,
                                      "early.mtl:1: settings before the first newmtl are "
                                      "ignored"),
              1)
        << allWarnings(scene);
}

}  // namespace
}  // namespace shadelab
