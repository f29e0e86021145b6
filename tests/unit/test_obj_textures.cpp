#include <gtest/gtest.h>

#include <filesystem>

#include "gltf_writer.hpp"
#include "obj_test_support.hpp"
#include "scene/bump_maps.hpp"
#include "scene/scene_loader.hpp"
#include "scene/texturetest.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::pngBytes;
using testing::writeBytes;
using testing_support::allWarnings;
using testing_support::countWarningsContaining;
using testing_support::makeTempFolder;
using testing_support::writeFile;

// A quad with texture coordinates: vt (0, 0) at the bottom-left corner, as OBJ has it.
constexpr std::string_view kTexturedQuad =
    "mtllib m.mtl\n"
    "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
    "vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1\n"
    "vn 0 0 1\n"
    "usemtl m\n"
    "f 1/1/1 2/2/1 3/3/1 4/4/1\n";

std::vector<std::uint8_t> checker() {
    return pngBytes(2, 2, 4, {255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255});
}

Scene loadQuad(const std::string& mtl, const fs::path& folder) {
    writeFile(folder / "quad.obj", kTexturedQuad);
    writeFile(folder / "m.mtl", mtl);
    return loadScene((folder / "quad.obj").string(), {false, {}});
}

TEST(ObjTextures, MapKdWithFlippedTextureCoordinates) {
    const fs::path folder = makeTempFolder("t");
    writeBytes(folder / "tex" / "c.png", checker());
    const Scene scene = loadQuad("newmtl m\nKd 1 1 1\nmap_Kd tex/c.png\n", folder);
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& m = scene.materials[0];
    ASSERT_TRUE(m.baseColor.present()) << allWarnings(scene);
    EXPECT_TRUE(scene.textures[std::size_t(m.baseColor.texture)].srgb);
    EXPECT_EQ(scene.images[0].width, 2u);
    EXPECT_EQ(m.alphaMode, AlphaMode::Opaque);
    EXPECT_TRUE(m.doubleSided);
    // OBJ's v = 0 is the bottom of the image; Vertex::uv's v = 0 is its top.
    for (const Vertex& v : scene.vertices) {
        EXPECT_EQ(v.uv, glm::vec2(v.position.x, 1.0f - v.position.y));
    }
    // Identity transform: offset 0, scale 1 in Vertex::uv's convention too.
    EXPECT_EQ(m.baseColor.offset, glm::vec2(0.0f));
    EXPECT_EQ(m.baseColor.scale, glm::vec2(1.0f));
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
}

TEST(ObjTextures, EveryMapAndTheTextureOptions) {
    const fs::path folder = makeTempFolder("t");
    for (const char* name : {"kd.png", "ks.png", "ke.png", "pr.png", "pm.png", "d.png", "n.png"}) {
        writeBytes(folder / name, checker());
    }
    const Scene scene = loadQuad(
        "newmtl m\nKd 1 1 1\nd 0.5\nmap_Kd -s 2 4 1 -o 0.25 0.5 0 -clamp on kd.png\n"
        "map_Ks ks.png\nmap_Ke ke.png\nmap_Pr pr.png\nmap_Pm pm.png\nmap_d d.png\nnorm n.png\n",
        folder);
    const Material& m = scene.materials[0];
    for (const TextureSlot* slot : {&m.baseColor, &m.specularMap, &m.emissiveMap, &m.roughnessMap,
                                    &m.metalnessMap, &m.opacityMap, &m.normalMap}) {
        EXPECT_TRUE(slot->present()) << allWarnings(scene);
    }
    EXPECT_TRUE(scene.textures[std::size_t(m.specularMap.texture)].srgb);
    EXPECT_TRUE(scene.textures[std::size_t(m.emissiveMap.texture)].srgb);
    EXPECT_FALSE(scene.textures[std::size_t(m.roughnessMap.texture)].srgb);
    EXPECT_FALSE(scene.textures[std::size_t(m.normalMap.texture)].srgb);
    EXPECT_FLOAT_EQ(m.opacity, 0.5f);
    EXPECT_EQ(m.alphaMode, AlphaMode::Blend);
    // -s 2 4, -o 0.25 0.5 in OBJ's (v up) terms: offset (0.25, 1 - 0.5 - 4), scale (2, 4).
    EXPECT_EQ(m.baseColor.scale, glm::vec2(2, 4));
    EXPECT_EQ(m.baseColor.offset, glm::vec2(0.25f, -3.5f));
    const Texture& clamped = scene.textures[std::size_t(m.baseColor.texture)];
    EXPECT_EQ(clamped.sampler.wrapU, TextureWrap::ClampToEdge);
    EXPECT_EQ(clamped.sampler.wrapV, TextureWrap::ClampToEdge);
    // One decoded image per file.
    EXPECT_EQ(scene.images.size(), 7u);
    // A normal map gets tangents: +u is +x here, and v runs down the image (-y), so w = +1.
    for (const Vertex& v : scene.vertices) {
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(ObjTextures, MapDAloneMakesTheMaterialBlend) {
    const fs::path folder = makeTempFolder("t");
    writeBytes(folder / "d.png", pngBytes(1, 1, 1, {128}));
    const Scene scene = loadQuad("newmtl m\nmap_d d.png\n", folder);
    EXPECT_EQ(scene.materials[0].alphaMode, AlphaMode::Blend);
    EXPECT_FLOAT_EQ(scene.materials[0].opacity, 1.0f);
}

TEST(ObjTextures, MissingAndEscapingTexturesFallBackWithAWarning) {
    const fs::path folder = makeTempFolder("t");
    const Scene scene =
        loadQuad("newmtl m\nKd 0.5 0.5 0.5\nmap_Kd missing.png\nmap_Ks ../../secret.png\n", folder);
    const Material& m = scene.materials[0];
    EXPECT_FALSE(m.baseColor.present());
    EXPECT_FALSE(m.specularMap.present());
    EXPECT_EQ(m.diffuse, glm::vec3(0.5f));
    EXPECT_EQ(countWarningsContaining(
                  scene, "missing.png: texture no such file; material 'm' uses the factor instead"),
              1)
        << allWarnings(scene);
    EXPECT_EQ(
        countWarningsContaining(scene, "texture '../../secret.png' is outside the model's folder"),
        1)
        << allWarnings(scene);
    EXPECT_TRUE(scene.images.empty());
}

TEST(ObjTextures, BumpHeightMapIsConvertedAndNormalMapIsKept) {
    const fs::path folder = makeTempFolder("t");
    // A grey ramp rising to the right: a height map.
    std::vector<std::uint8_t> ramp(8 * 8);
    for (int y = 0; y < 8; ++y) {
        for (int x = 0; x < 8; ++x) {
            ramp[std::size_t(y * 8 + x)] = std::uint8_t(x * 20);
        }
    }
    writeBytes(folder / "h.png", pngBytes(8, 8, 1, ramp));
    // A constant tilted normal (0.6, 0, 0.8) as a normal map.
    std::vector<std::uint8_t> normal(4 * 4 * 3);
    for (std::size_t i = 0; i < normal.size(); i += 3) {
        normal[i] = 204;
        normal[i + 1] = 128;
        normal[i + 2] = 230;
    }
    writeBytes(folder / "n.png", pngBytes(4, 4, 3, normal));
    writeFile(folder / "quad.obj",
              std::string(kTexturedQuad) + "usemtl other\nf 1/1/1 2/2/1 3/3/1\n");
    writeFile(folder / "m.mtl", "newmtl m\nbump -bm 2 h.png\nnewmtl other\nmap_Bump n.png\n");
    const Scene scene = loadScene((folder / "quad.obj").string(), {false, {}});
    ASSERT_EQ(scene.materials.size(), 2u) << allWarnings(scene);
    const TextureImage& height =
        scene.images[scene.textures[std::size_t(scene.materials[0].normalMap.texture)].image];
    const TextureImage& kept =
        scene.images[scene.textures[std::size_t(scene.materials[1].normalMap.texture)].image];
    // Converted: an interior texel leans away from the rise (-x), not up or down.
    const std::uint8_t* texel = &height.pixels[(3 * 8 + 3) * 4];
    EXPECT_LT(texel[0], 128);
    EXPECT_EQ(texel[1], 128);
    EXPECT_GT(texel[2], 128);
    // Slope: 20/255 per texel times -bm 2.
    const float slope = 2.0f * 20.0f / 255.0f;
    EXPECT_NEAR((texel[0] / 255.0f) * 2.0f - 1.0f, -slope / std::sqrt(1.0f + slope * slope), 0.01f);
    EXPECT_EQ(kept.pixels[0], 204);
    EXPECT_EQ(kept.pixels[2], 230);
}

TEST(BumpMaps, GreyIsHeightAndUnitVectorsAreNormals) {
    TextureImage grey{"g", 2, 1, false, {100, 100, 100, 255, 200, 200, 200, 255}};
    EXPECT_FALSE(looksLikeNormalMap(grey));
    TextureImage flat{"n", 2, 1, false, {128, 128, 255, 255, 150, 128, 250, 255}};
    EXPECT_TRUE(looksLikeNormalMap(flat));
    TextureImage colour{"c", 2, 1, false, {255, 0, 0, 255, 0, 255, 0, 255}};
    EXPECT_FALSE(looksLikeNormalMap(colour));
}

TEST(TextureTest, GeneratedSceneLoadsWithAllItsTextures) {
    const fs::path folder = makeTempFolder("tt");
    for (const GeneratedFile& file : generateTextureTest(64)) {
        writeBytes(folder / file.name, file.bytes);
    }
    const Scene scene = loadScene((folder / "texturetest.obj").string(), {false, {}});
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
    ASSERT_EQ(scene.materials.size(), 6u);
    EXPECT_EQ(scene.images.size(), 4u);
    const Material* everything = nullptr;
    for (const Material& m : scene.materials) {
        if (m.name == "everything") {
            everything = &m;
        }
    }
    ASSERT_NE(everything, nullptr);
    EXPECT_TRUE(everything->baseColor.present() && everything->normalMap.present() &&
                everything->roughnessMap.present() && everything->metalnessMap.present());
    for (const TextureImage& image : scene.images) {
        EXPECT_EQ(image.width, 64u);
    }
    for (const Vertex& v : scene.vertices) {
        EXPECT_GE(v.uv.x, 0.0f);
    }
}

}  // namespace
}  // namespace shadelab
