#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#if !defined(_WIN32)
#include <sys/stat.h>  // mkfifo
#endif

#include "gltf_test_support.hpp"
#include "obj_test_support.hpp"
#include "scene/gltf/gltf_loader.hpp"
#include "scene/gltf/gltf_materials.hpp"
#include "scene/scene_loader.hpp"
#include "user_error.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;
using testing::GltfWriter;
using namespace testing;
using testing_support::allWarnings;
using testing_support::makeTempFolder;
using testing_support::userErrorOf;

Scene loadUncached(const fs::path& path) {
    return loadScene(path.string(), {false, {}});
}

fs::path writeText(const fs::path& path, const std::string& text) {
    writeBytes(path, std::vector<std::uint8_t>(text.begin(), text.end()));
    return path;
}

// The quad with a 2x2 NEAREST base-colour texture, in the buffer.
GltfWriter texturedQuad() {
    GltfWriter writer;
    const int image = writer.addImage(pngBytes(2, 2, 4, checker2x2()));
    const int texture = writer.addTexture(image, kNearest, kNearest);
    const int material = writer.addMaterial(
        {{"name", "checker"},
         {"pbrMetallicRoughness",
          {{"baseColorTexture", {{"index", texture}}}, {"metallicFactor", 0.0}}}});
    writer.setRoots({writer.addNode({{"mesh", addQuad(writer, material)}})});
    return writer;
}

void expectCheckerTexture(const Scene& scene) {
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& material = scene.materials[0];
    ASSERT_TRUE(material.baseColor.present()) << allWarnings(scene);
    const Texture& texture = scene.textures[std::size_t(material.baseColor.texture)];
    EXPECT_TRUE(texture.srgb);
    EXPECT_EQ(texture.sampler.magFilter, TextureFilter::Nearest);
    EXPECT_EQ(texture.sampler.minFilter, TextureFilter::Nearest);
    EXPECT_FALSE(texture.sampler.mipmaps);
    const TextureImage& image = scene.images[texture.image];
    EXPECT_EQ(image.width, 2u);
    EXPECT_EQ(image.height, 2u);
    EXPECT_FALSE(image.sixteenBit);
    EXPECT_EQ(image.pixels, checker2x2());
}

TEST(GltfLoader, QuadWithNearestTextureFromDataUri) {
    const fs::path path =
        writeText(makeTempFolder("g") / "quad.gltf", texturedQuad().gltfWithDataUri());
    const Scene scene = loadUncached(path);
    EXPECT_EQ(scene.triangleCount(), 2u);
    expectCheckerTexture(scene);
    EXPECT_TRUE(scene.warnings.empty()) << allWarnings(scene);
    // uv (0, 0) stays at the top-left corner (x = 0, y = 1): glTF and Vertex agree.
    bool found = false;
    for (const Vertex& v : scene.vertices) {
        if (v.position == glm::vec3(0, 1, 0)) {
            EXPECT_EQ(v.uv, glm::vec2(0, 0));
            found = true;
        }
    }
    EXPECT_TRUE(found);
}

TEST(GltfLoader, GlbAndExternalBinGiveTheSameScene) {
    const fs::path folder = makeTempFolder("g");
    const GltfWriter writer = texturedQuad();
    writer.writeGlb(folder / "quad.glb");
    writer.writeGltfWithBin(folder / "quad.gltf", "quad data.bin");
    const Scene glb = loadUncached(folder / "quad.glb");
    const Scene gltf = loadUncached(folder / "quad.gltf");
    expectCheckerTexture(glb);
    expectCheckerTexture(gltf);
    EXPECT_EQ(glb.vertices.size(), gltf.vertices.size());
    EXPECT_EQ(glb.indices, gltf.indices);
    // The GLB's image is read from the file, at its place in the BIN chunk.
    ASSERT_EQ(glb.imageSources.size(), 1u);
    EXPECT_EQ(glb.imageSources[0].file, (folder / "quad.glb").string());
    EXPECT_GT(glb.imageSources[0].offset, 20u);
    // External buffers are listed for the mesh cache.
    ASSERT_EQ(gltf.materialFiles.size(), 1u);
    EXPECT_TRUE(gltf.materialFiles[0].present);
}

TEST(GltfLoader, ExtensionIsCaseInsensitive) {
    const fs::path folder = makeTempFolder("g");
    texturedQuad().writeGlb(folder / "QUAD.GLB");
    EXPECT_EQ(loadUncached(folder / "QUAD.GLB").triangleCount(), 2u);
}

TEST(GltfLoader, ExternalImageFile) {
    const fs::path folder = makeTempFolder("g");
    GltfWriter writer = texturedQuad();
    writeBytes(folder / "tex" / "checker.png", pngBytes(2, 2, 4, checker2x2()));
    writer.json()["images"][0] = {{"uri", "tex/checker.png"}};
    writeText(folder / "quad.gltf", writer.gltfWithDataUri());
    const Scene scene = loadUncached(folder / "quad.gltf");
    expectCheckerTexture(scene);
}

TEST(GltfLoader, NodeHierarchyFlattensWithMirroredNode) {
    GltfWriter writer;
    const int mesh = addQuad(writer, -1);
    // child: translate by (10, 0, 0) under a parent that mirrors x and scales y by 2.
    const int child = writer.addNode({{"mesh", mesh}, {"translation", {10, 0, 0}}});
    const int parent = writer.addNode({{"children", {child}}, {"scale", {-1, 2, 1}}});
    const int plain = writer.addNode(
        {{"mesh", mesh}, {"rotation", {0, 0, 0.70710678118654752, 0.70710678118654752}}});
    writer.setRoots({parent, plain});
    const fs::path path = writeText(makeTempFolder("g") / "nodes.gltf", writer.gltfWithDataUri());
    const Scene scene = loadUncached(path);
    EXPECT_EQ(scene.triangleCount(), 4u);
    // Bounds: mirrored quad spans x in [-11, -10], y in [0, 2]; the rotated one x in [-1, 0].
    EXPECT_NEAR(scene.bounds.min.x, -11.0f, 1e-5f);
    EXPECT_NEAR(scene.bounds.max.y, 2.0f, 1e-5f);
    // Every triangle still winds counter-clockwise around its (transformed) normal.
    for (std::size_t t = 0; t < scene.indices.size(); t += 3) {
        const Vertex& a = scene.vertices[scene.indices[t]];
        const Vertex& b = scene.vertices[scene.indices[t + 1]];
        const Vertex& c = scene.vertices[scene.indices[t + 2]];
        const glm::vec3 faceNormal = glm::cross(b.position - a.position, c.position - a.position);
        EXPECT_GT(glm::dot(faceNormal, a.normal), 0.0f) << "triangle " << t / 3;
        EXPECT_NEAR(glm::length(a.normal), 1.0f, 1e-5f);
    }
}

TEST(GltfLoader, MatrixTransformAndNonUniformScaleNormals) {
    GltfWriter writer;
    // A slanted triangle: its normal under scale (1, 4, 1) must follow the inverse-transpose.
    const int positions = writer.addFloats({0, 0, 0, 1, 1, 0, 0, 0, -1}, 3);
    const glm::vec3 n = glm::normalize(glm::vec3(1, -1, 0) * -1.0f);
    const int normals = writer.addFloats({n.x, n.y, n.z, n.x, n.y, n.z, n.x, n.y, n.z}, 3);
    const int mesh = writer.addMesh({{"POSITION", positions}, {"NORMAL", normals}});
    writer.setRoots({writer.addNode(
        {{"mesh", mesh}, {"matrix", {1, 0, 0, 0, 0, 4, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1}}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "m.gltf", writer.gltfWithDataUri()));
    const glm::vec3 expected = glm::normalize(glm::vec3(n.x, n.y / 4.0f, n.z));
    for (const Vertex& v : scene.vertices) {
        EXPECT_NEAR(glm::dot(v.normal, expected), 1.0f, 1e-5f);
    }
    EXPECT_NEAR(scene.bounds.max.y, 4.0f, 1e-5f);
}

TEST(GltfLoader, NonIndexedStripAndFanPrimitives) {
    GltfWriter writer;
    const int normals = writer.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1, 0, 0, 1}, 3);
    // A strip zig-zags; a fan goes round its first vertex.
    const nlohmann::json attributes = {
        {"POSITION", writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0, 1, 1, 0}, 3)},
        {"NORMAL", normals}};
    const nlohmann::json fanAttributes = {
        {"POSITION", writer.addFloats({0, 0, 0, 1, 0, 0, 1, 1, 0, 0, 1, 0}, 3)},
        {"NORMAL", normals}};
    const int strip = writer.addMesh(attributes, -1, -1, 5);
    const int fan = writer.addMesh(fanAttributes, -1, -1, 6);
    const int points = writer.addMesh(attributes, -1, -1, 0);
    const int lines = writer.addMesh(attributes, -1, -1, 1);
    writer.setRoots({writer.addNode({{"mesh", strip}}), writer.addNode({{"mesh", fan}}),
                     writer.addNode({{"mesh", points}}), writer.addNode({{"mesh", lines}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "s.gltf", writer.gltfWithDataUri()));
    EXPECT_EQ(scene.triangleCount(), 4u);
    EXPECT_EQ(
        testing_support::countWarningsContaining(scene, "2 primitives of points or lines skipped"),
        1)
        << allWarnings(scene);
    for (std::size_t t = 0; t < scene.indices.size(); t += 3) {
        const Vertex& a = scene.vertices[scene.indices[t]];
        const Vertex& b = scene.vertices[scene.indices[t + 1]];
        const Vertex& c = scene.vertices[scene.indices[t + 2]];
        EXPECT_GT(glm::cross(b.position - a.position, c.position - a.position).z, 0.0f);
    }
}

TEST(GltfLoader, MissingNormalsGiveFlatNormals) {
    GltfWriter writer;
    const int positions = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 0, -1}, 3);
    writer.setRoots({writer.addNode({{"mesh", writer.addMesh({{"POSITION", positions}})}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "f.gltf", writer.gltfWithDataUri()));
    for (const Vertex& v : scene.vertices) {
        EXPECT_NEAR(v.normal.y, 1.0f, 1e-6f);
    }
}

TEST(GltfLoader, NormalizedIntegerAndStridedAttributes) {
    GltfWriter writer;
    const int positions = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, 3);
    // Normals as normalized signed bytes (padded to 4 bytes a vertex: stride 4).
    const std::vector<std::int8_t> normals = {0, 0, 127, 0, 0, 0, -128, 0, 0, 0, 127, 0};
    const int normalView = writer.addView(normals.data(), normals.size(), 4);
    const int normalAccessor = writer.addAccessor(normalView, kByte, 3, "VEC3", true);
    // uv as normalized unsigned shorts, colour as normalized unsigned bytes (RGB).
    const std::vector<std::uint16_t> uvs = {0, 65535, 65535, 65535, 32768, 0};
    const int uvAccessor =
        writer.addAccessor(writer.addView(uvs.data(), 12), kUnsignedShort, 3, "VEC2", true);
    const std::vector<std::uint8_t> colours = {255, 0, 0, 0, 255, 0, 0, 0, 51};
    const int colourAccessor =
        writer.addAccessor(writer.addView(colours.data(), 9), kUnsignedByte, 3, "VEC3", true);
    const int mesh = writer.addMesh({{"POSITION", positions},
                                     {"NORMAL", normalAccessor},
                                     {"TEXCOORD_0", uvAccessor},
                                     {"COLOR_0", colourAccessor}});
    writer.setRoots({writer.addNode({{"mesh", mesh}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "n.gltf", writer.gltfWithDataUri()));
    ASSERT_EQ(scene.vertices.size(), 3u);
    for (const Vertex& v : scene.vertices) {
        if (v.position == glm::vec3(0, 0, 0)) {
            EXPECT_EQ(v.normal, glm::vec3(0, 0, 1));
            EXPECT_EQ(v.uv, glm::vec2(0, 1));
            EXPECT_EQ(v.color, glm::vec4(1, 0, 0, 1));
        } else if (v.position == glm::vec3(1, 0, 0)) {
            EXPECT_EQ(v.normal, glm::vec3(0, 0, -1));  // -128 clamps to -1
        } else {
            EXPECT_NEAR(v.uv.x, 32768.0f / 65535.0f, 1e-6f);
            EXPECT_NEAR(v.color.b, 0.2f, 1e-6f);
        }
    }
}

TEST(GltfLoader, SparseAccessorOverridesElements) {
    GltfWriter writer;
    const int base = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, 3);
    const std::vector<std::uint16_t> sparseIndices = {2};
    const std::vector<float> sparseValues = {0, 5, 0};
    const int indexView = writer.addView(sparseIndices.data(), 2);
    const int valueView = writer.addView(sparseValues.data(), 12);
    writer.json()["accessors"][std::size_t(base)]["sparse"] = {
        {"count", 1},
        {"indices", {{"bufferView", indexView}, {"componentType", kUnsignedShort}}},
        {"values", {{"bufferView", valueView}}}};
    writer.setRoots({writer.addNode({{"mesh", writer.addMesh({{"POSITION", base}})}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "sp.gltf", writer.gltfWithDataUri()));
    EXPECT_NEAR(scene.bounds.max.y, 5.0f, 1e-6f);
}

TEST(GltfLoader, MaterialMapping) {
    GltfWriter writer;
    const int image = writer.addImage(pngBytes(2, 2, 4, checker2x2()));
    const int texture = writer.addTexture(image, kLinear, 9987, 33071, 33648);
    const int material = writer.addMaterial(
        {{"name", "metal"},
         {"pbrMetallicRoughness",
          {{"baseColorFactor", {0.5, 0.25, 1.0, 0.5}},
           {"metallicFactor", 0.5},
           {"roughnessFactor", 0.5},
           {"metallicRoughnessTexture", {{"index", texture}}}}},
         {"normalTexture", {{"index", texture}, {"scale", 0.5}}},
         {"occlusionTexture", {{"index", texture}, {"strength", 0.25}}},
         {"emissiveTexture",
          {{"index", texture},
           {"extensions",
            {{"KHR_texture_transform",
              {{"offset", {0.5, 0.25}}, {"scale", {2, 3}}, {"rotation", 0.5}}}}}}},
         {"emissiveFactor", {1, 0.5, 0}},
         {"extensions", {{"KHR_materials_emissive_strength", {{"emissiveStrength", 4}}}}},
         {"alphaMode", "MASK"},
         {"alphaCutoff", 0.3},
         {"doubleSided", true}});
    writer.json()["extensionsRequired"] = {"KHR_texture_transform",
                                           "KHR_materials_emissive_strength"};
    writer.setRoots({writer.addNode({{"mesh", addQuad(writer, material)}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "mat.gltf", writer.gltfWithDataUri()));
    ASSERT_EQ(scene.materials.size(), 1u);
    const Material& m = scene.materials[0];
    EXPECT_EQ(m.name, "metal");
    EXPECT_EQ(m.diffuse, glm::vec3(0.5f, 0.25f, 1.0f));
    EXPECT_FLOAT_EQ(m.opacity, 0.5f);
    EXPECT_FLOAT_EQ(m.metalness, 0.5f);
    EXPECT_FLOAT_EQ(m.roughnessFactor, 0.5f);
    EXPECT_FLOAT_EQ(m.shininess, 2.0f / 0.0625f - 2.0f);
    // c_spec = F0 = mix(0.04, base colour, metallic).
    EXPECT_NEAR(m.specular.x, 0.27f, 1e-6f);
    EXPECT_NEAR(m.specular.z, 0.52f, 1e-6f);
    EXPECT_EQ(m.emissive, glm::vec3(4, 2, 0));
    EXPECT_EQ(m.alphaMode, AlphaMode::Mask);
    EXPECT_FLOAT_EQ(m.alphaCutoff, 0.3f);
    EXPECT_TRUE(m.doubleSided);
    EXPECT_FLOAT_EQ(m.normalScale, 0.5f);
    EXPECT_FLOAT_EQ(m.occlusionStrength, 0.25f);
    ASSERT_TRUE(m.metalnessMap.present() && m.roughnessMap.present());
    EXPECT_EQ(m.metalnessMap.channel, 2u);
    EXPECT_EQ(m.roughnessMap.channel, 1u);
    EXPECT_EQ(m.occlusionMap.channel, 0u);
    EXPECT_EQ(m.emissiveMap.offset, glm::vec2(0.5f, 0.25f));
    EXPECT_EQ(m.emissiveMap.scale, glm::vec2(2, 3));
    EXPECT_FLOAT_EQ(m.emissiveMap.rotation, 0.5f);
    // One image, read as colour (emissive) and as data: two textures.
    EXPECT_EQ(scene.images.size(), 1u);
    EXPECT_EQ(scene.textures.size(), 2u);
    EXPECT_TRUE(scene.textures[std::size_t(m.emissiveMap.texture)].srgb);
    const Texture& data = scene.textures[std::size_t(m.normalMap.texture)];
    EXPECT_FALSE(data.srgb);
    EXPECT_EQ(data.sampler.wrapU, TextureWrap::ClampToEdge);
    EXPECT_EQ(data.sampler.wrapV, TextureWrap::MirroredRepeat);
    EXPECT_TRUE(data.sampler.mipmaps);
    // Normal map without TANGENT: tangents generated along +u.
    for (const Vertex& v : scene.vertices) {
        EXPECT_NEAR(v.tangent.x, 1.0f, 1e-5f);
        EXPECT_EQ(v.tangent.w, 1.0f);
    }
}

TEST(GltfLoader, ShininessFromRoughnessIsClampedToTheShadersRange) {
    EXPECT_FLOAT_EQ(shininessFromRoughness(1.0f), 0.0f);
    EXPECT_FLOAT_EQ(shininessFromRoughness(0.0f), kMaxShininess);
    EXPECT_FLOAT_EQ(shininessFromRoughness(0.001f), kMaxShininess);
    // a = sqrt(2 / (alpha_p + 2)) recovers r^2.
    const float r = 0.3f;
    EXPECT_NEAR(std::sqrt(2.0f / (shininessFromRoughness(r) + 2.0f)), r * r, 1e-6f);
}

TEST(GltfLoader, MirroredUvGivesNegativeTangentHandedness) {
    GltfWriter writer;
    const int image = writer.addImage(pngBytes(1, 1, 4, {128, 128, 255, 255}));
    const int texture = writer.addTexture(image, kLinear, kLinear);
    const int material = writer.addMaterial({{"normalTexture", {{"index", texture}}}});
    const int plain = writer.addNode({{"mesh", addQuad(writer, material, false)}});
    const int mirrored =
        writer.addNode({{"mesh", addQuad(writer, material, true)}, {"translation", {2, 0, 0}}});
    writer.setRoots({plain, mirrored});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "t.gltf", writer.gltfWithDataUri()));
    for (const Vertex& v : scene.vertices) {
        const bool isMirrored = v.position.x > 1.5f;
        EXPECT_NEAR(v.tangent.x, isMirrored ? -1.0f : 1.0f, 1e-5f);
        EXPECT_EQ(v.tangent.w, isMirrored ? -1.0f : 1.0f);
        // Either way the bitangent cross(n, t) w points up the image (+y here).
        const glm::vec3 bitangent = glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w;
        EXPECT_NEAR(bitangent.y, 1.0f, 1e-5f);
    }
}

TEST(GltfLoader, GivenTangentsFollowAMirroringNode) {
    GltfWriter writer;
    const int positions = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, 3);
    const int normals = writer.addFloats({0, 0, 1, 0, 0, 1, 0, 0, 1}, 3);
    const int tangents = writer.addFloats({1, 0, 0, 1, 1, 0, 0, 1, 1, 0, 0, 1}, 4);
    const int mesh =
        writer.addMesh({{"POSITION", positions}, {"NORMAL", normals}, {"TANGENT", tangents}});
    writer.setRoots({writer.addNode({{"mesh", mesh}, {"scale", {-1, 1, 1}}})});
    const Scene scene =
        loadUncached(writeText(makeTempFolder("g") / "tm.gltf", writer.gltfWithDataUri()));
    for (const Vertex& v : scene.vertices) {
        EXPECT_EQ(glm::vec3(v.tangent), glm::vec3(-1, 0, 0));
        EXPECT_EQ(v.tangent.w, -1.0f);
        // The bitangent is the mirrored +y: still +y.
        EXPECT_NEAR((glm::cross(v.normal, glm::vec3(v.tangent)) * v.tangent.w).y, 1.0f, 1e-6f);
    }
}

TEST(GltfLoader, MeshCacheHitGivesTheSameScene) {
    const fs::path folder = makeTempFolder("g");
    const fs::path cache = folder / "cache";
    const GltfWriter writer = texturedQuad();
    writer.writeGltfWithBin(folder / "quad.gltf", "quad.bin");
    const Scene first = loadScene((folder / "quad.gltf").string(), {true, cache});
    const Scene second = loadScene((folder / "quad.gltf").string(), {true, cache});
    EXPECT_FALSE(first.load.cacheHit);
    ASSERT_TRUE(second.load.cacheHit) << allWarnings(second);
    expectCheckerTexture(second);
    EXPECT_EQ(first.indices, second.indices);
    EXPECT_EQ(first.textures.size(), second.textures.size());
    EXPECT_EQ(first.materials[0].alphaMode, second.materials[0].alphaMode);
    EXPECT_EQ(first.materials[0].doubleSided, second.materials[0].doubleSided);
    // A changed external buffer makes the entry stale.
    writeBytes(folder / "quad.bin", std::vector<std::uint8_t>(writer.buffer().size(), 0));
    const Scene third = loadScene((folder / "quad.gltf").string(), {true, cache});
    EXPECT_FALSE(third.load.cacheHit);
}

// Bad inputs: one line naming the file and the problem.
class GltfBadInput : public ::testing::Test {
  protected:
    void SetUp() override { folder_ = makeTempFolder("bad"); }
    std::string errorOf(const std::string& text, const std::string& name = "bad.gltf") {
        const fs::path path = writeText(folder_ / name, text);
        const std::string message = userErrorOf([&] { loadUncached(path); });
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
        EXPECT_EQ(message.rfind(path.string(), 0), 0u) << message;
        return message;
    }
    std::string errorOf(const GltfWriter& writer) { return errorOf(writer.gltfWithDataUri()); }
    fs::path folder_;
};

GltfWriter simpleTriangle() {
    GltfWriter writer;
    const int positions = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, 3);
    writer.setRoots({writer.addNode(
        {{"mesh", writer.addMesh({{"POSITION", positions}}, writer.addIndices({0, 1, 2}))}})});
    return writer;
}

TEST_F(GltfBadInput, MalformedJson) {
    EXPECT_NE(errorOf("{\"asset\": {\"version\": \"2.0\"}, \"nodes\": [").size(), 0u);
}

TEST_F(GltfBadInput, TruncatedGlb) {
    const std::vector<std::uint8_t> glb = simpleTriangle().glb();
    for (const std::size_t size :
         {std::size_t(3), std::size_t(12), std::size_t(30), glb.size() - 8}) {
        const fs::path path = folder_ / ("t" + std::to_string(size) + ".glb");
        writeBytes(path,
                   std::vector<std::uint8_t>(glb.begin(), glb.begin() + std::ptrdiff_t(size)));
        const std::string message = userErrorOf([&] { loadUncached(path); });
        EXPECT_EQ(message.rfind(path.string() + ": ", 0), 0u) << message;
        EXPECT_EQ(message.find('\n'), std::string::npos) << message;
    }
}

TEST_F(GltfBadInput, BufferViewOutOfRange) {
    GltfWriter writer = simpleTriangle();
    writer.json()["bufferViews"][0]["byteLength"] = 1000;
    EXPECT_NE(errorOf(writer).find("reaches past"), std::string::npos);
}

TEST_F(GltfBadInput, AccessorOutOfRangeAndOverflowingCounts) {
    GltfWriter writer = simpleTriangle();
    writer.json()["accessors"][0]["count"] = 4;
    EXPECT_NE(errorOf(writer).find("accessor 0"), std::string::npos);
    writer.json()["accessors"][0]["count"] = std::uint64_t(1) << 62;  // 2^62: offsets overflow
    EXPECT_NE(errorOf(writer).find("accessor 0"), std::string::npos);
    writer.json()["accessors"][0]["count"] = 3;
    writer.json()["accessors"][0]["byteOffset"] = 1u << 31;
    EXPECT_NE(errorOf(writer).find("accessor 0"), std::string::npos);
}

TEST_F(GltfBadInput, UnbackedAccessorCountIsBounded) {
    GltfWriter writer = simpleTriangle();
    writer.json()["accessors"][0].erase("bufferView");
    writer.json()["accessors"][0]["count"] = std::uint64_t(1000000000000);
    EXPECT_NE(errorOf(writer).find("no buffer view"), std::string::npos);
}

TEST_F(GltfBadInput, IndexOutOfRange) {
    GltfWriter writer;
    const int positions = writer.addFloats({0, 0, 0, 1, 0, 0, 0, 1, 0}, 3);
    writer.setRoots({writer.addNode(
        {{"mesh", writer.addMesh({{"POSITION", positions}}, writer.addIndices({0, 1, 7}))}})});
    EXPECT_NE(errorOf(writer).find("index 7 is out of range (3 vertices)"), std::string::npos);
}

TEST_F(GltfBadInput, CyclicNodeGraph) {
    GltfWriter writer = simpleTriangle();
    writer.json()["nodes"].push_back({{"children", {2}}});
    writer.json()["nodes"].push_back({{"children", {1}}});
    writer.setRoots({0, 1});
    EXPECT_NE(errorOf(writer).find("cycle"), std::string::npos);
    writer.json()["nodes"][0]["children"] = {0};
    writer.setRoots({0});
    EXPECT_NE(errorOf(writer).find("cycle"), std::string::npos);
}

TEST_F(GltfBadInput, UnsupportedRequiredExtensionsAreNamed) {
    GltfWriter writer = simpleTriangle();
    writer.json()["extensionsUsed"] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"};
    writer.json()["extensionsRequired"] = {"KHR_draco_mesh_compression", "EXT_meshopt_compression"};
    const std::string message = errorOf(writer);
    EXPECT_NE(message.find("KHR_draco_mesh_compression, EXT_meshopt_compression"),
              std::string::npos)
        << message;
}

TEST_F(GltfBadInput, DataUriThatIsNotBase64) {
    std::string text = simpleTriangle().gltfWithDataUri();
    const std::size_t comma = text.find("base64,") + 7;
    text.replace(comma, 8, "!!!!****");
    EXPECT_NE(errorOf(text).size(), 0u);
}

TEST_F(GltfBadInput, BufferOutsideTheFolderOrADevice) {
    const GltfWriter writer = simpleTriangle();
    writer.writeGltfWithBin(folder_ / "sub" / "m.gltf", "../outside.bin");
    const std::string message = userErrorOf([&] { loadUncached(folder_ / "sub" / "m.gltf"); });
    EXPECT_NE(message.find("outside the model's folder"), std::string::npos) << message;
#if !defined(_WIN32)
    // A FIFO must be refused without waiting for a writer.
    const fs::path fifo = folder_ / "pipe.bin";
    ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
    nlohmann::json json = nlohmann::json::parse(writer.gltfWithDataUri());
    json["buffers"][0]["uri"] = "pipe.bin";
    const std::string pipeMessage = errorOf(json.dump(), "pipe.gltf");
    EXPECT_NE(pipeMessage.find("is a named pipe (FIFO), not a regular file"), std::string::npos)
        << pipeMessage;
#endif
}

TEST_F(GltfBadInput, NoSceneOrNoTriangles) {
    GltfWriter writer = simpleTriangle();
    writer.json().erase("scenes");
    writer.json().erase("scene");
    EXPECT_NE(errorOf(writer).find("no scene"), std::string::npos);
    GltfWriter empty = simpleTriangle();
    empty.setRoots({});
    EXPECT_NE(errorOf(empty).find("no triangles"), std::string::npos);
}

// Texture problems are warnings; the material falls back to its factor.
class GltfBadTexture : public ::testing::Test {
  protected:
    Scene loadWithImage(const nlohmann::json& image,
                        const std::vector<std::uint8_t>* file = nullptr,
                        const std::string& fileName = "") {
        folder_ = makeTempFolder("tex");
        if (file != nullptr) {
            writeBytes(folder_ / fileName, *file);
        }
        GltfWriter writer = texturedQuad();
        writer.json()["images"][0] = image;
        return loadUncached(writeText(folder_ / "m.gltf", writer.gltfWithDataUri()));
    }
    static void expectFallback(const Scene& scene, const std::string& problem) {
        ASSERT_EQ(scene.materials.size(), 1u);
        EXPECT_FALSE(scene.materials[0].baseColor.present());
        EXPECT_TRUE(scene.images.empty());
        EXPECT_TRUE(scene.textures.empty());
        ASSERT_EQ(scene.warnings.size(), 1u) << allWarnings(scene);
        EXPECT_NE(scene.warnings[0].find(problem), std::string::npos) << scene.warnings[0];
    }
    fs::path folder_;
};

TEST_F(GltfBadTexture, MissingFile) {
    const Scene scene = loadWithImage({{"uri", "missing.png"}});
    expectFallback(scene, "missing.png: texture no such file; material 'checker' uses the factor");
}

TEST_F(GltfBadTexture, TruncatedPng) {
    std::vector<std::uint8_t> png = pngBytes(64, 64, 4, std::vector<std::uint8_t>(64 * 64 * 4, 7));
    png.resize(png.size() / 2);
    expectFallback(loadWithImage({{"uri", "t.png"}}, &png, "t.png"), "t.png: texture is");
}

TEST_F(GltfBadTexture, HugeDeclaredSizeIsRefusedBeforeDecoding) {
    // A valid header declaring 30000 x 30000 texels, then nothing.
    std::vector<std::uint8_t> png = png16Bytes(1, 1, 4, {1, 2, 3, 4});
    png[16] = 0;
    png[17] = 0;
    png[18] = 0x75;
    png[19] = 0x30;  // width 30000
    png[20] = 0;
    png[21] = 0;
    png[22] = 0x75;
    png[23] = 0x30;  // height 30000
    expectFallback(loadWithImage({{"uri", "h.png"}}, &png, "h.png"),
                   "declares 30000 x 30000 texels");
}

TEST_F(GltfBadTexture, ZeroSizedAndEmptyFiles) {
    const std::vector<std::uint8_t> empty;
    expectFallback(loadWithImage({{"uri", "e.png"}}, &empty, "e.png"), "e.png: texture");
    std::vector<std::uint8_t> zero = png16Bytes(1, 1, 4, {1, 2, 3, 4});
    zero[16] = zero[17] = zero[18] = zero[19] = 0;  // width 0
    expectFallback(loadWithImage({{"uri", "z.png"}}, &zero, "z.png"), "z.png: texture");
}

TEST_F(GltfBadTexture, PathsOutsideTheFolderAndDevices) {
    const Scene outside = loadWithImage({{"uri", "../../../../etc/passwd"}});
    ASSERT_EQ(outside.warnings.size(), 1u) << allWarnings(outside);
    EXPECT_NE(outside.warnings[0].find("outside the model's folder"), std::string::npos);
    EXPECT_FALSE(outside.materials[0].baseColor.present());
#if !defined(_WIN32)
    folder_ = makeTempFolder("fifo");
    ASSERT_EQ(::mkfifo((folder_ / "pipe.png").c_str(), 0600), 0);
    GltfWriter writer = texturedQuad();
    writer.json()["images"][0] = {{"uri", "pipe.png"}};
    expectFallback(loadUncached(writeText(folder_ / "m.gltf", writer.gltfWithDataUri())),
                   "pipe.png: texture is a named pipe (FIFO)");
#endif
}

}  // namespace
}  // namespace shadelab
