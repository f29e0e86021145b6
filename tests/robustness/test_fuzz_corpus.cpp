// Replays every committed fuzz input (seeds and past findings) through the loader's contract:
// a one-line UserError naming the model, or a scene the renderer can use. The fuzzers run only
// in scripts/test's clang build; this keeps their inputs checked in every build.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "environment_fuzz_case.hpp"
#include "gltf_fuzz_case.hpp"
#include "mesh_cache_fuzz_case.hpp"
#include "obj_fuzz_case.hpp"

namespace shadelab {
namespace {

std::vector<std::filesystem::path> corpusFiles(const char* name) {
    std::vector<std::filesystem::path> files;
    for (const auto& entry : std::filesystem::directory_iterator(
             std::filesystem::path(SHADELAB_FUZZ_CORPUS_DIR) / name)) {
        if (entry.is_regular_file()) {
            files.push_back(entry.path());
        }
    }
    std::sort(files.begin(), files.end());
    return files;
}

std::string readBytes(const std::filesystem::path& path) {
    std::ifstream in(path, std::ios::binary);
    return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

TEST(FuzzCorpus, EveryObjInputKeepsTheLoaderContract) {
    const auto files = corpusFiles("obj");
    ASSERT_GE(files.size(), 10u) << "the seed corpus went missing";
    std::size_t loaded = 0;
    for (const auto& file : files) {
        SCOPED_TRACE(file.filename().string());
        fuzz::ObjFuzzResult result;
        ASSERT_NO_THROW(result = fuzz::runObjFuzzCase(readBytes(file)));
        EXPECT_EQ(result.violation, "");
        loaded += result.loaded ? 1 : 0;
    }
    // The seeds mix valid and invalid models; both kinds must be there to steer the fuzzer.
    EXPECT_GT(loaded, 0u);
    EXPECT_LT(loaded, files.size());
}

TEST(FuzzCorpus, EveryGltfInputKeepsTheLoaderContract) {
    const auto files = corpusFiles("gltf");
    ASSERT_GE(files.size(), 10u) << "the seed corpus went missing";
    std::size_t loaded = 0;
    for (const auto& file : files) {
        SCOPED_TRACE(file.filename().string());
        fuzz::GltfFuzzResult result;
        ASSERT_NO_THROW(result = fuzz::runGltfFuzzCase(readBytes(file)));
        EXPECT_EQ(result.violation, "");
        loaded += result.loaded ? 1 : 0;
    }
    EXPECT_GT(loaded, 0u);
    EXPECT_LT(loaded, files.size());
}

TEST(FuzzCorpus, EveryImageInputKeepsTheDecoderContract) {
    const auto files = corpusFiles("image");
    ASSERT_GE(files.size(), 5u) << "the seed corpus went missing";
    for (const auto& file : files) {
        SCOPED_TRACE(file.filename().string());
        EXPECT_EQ(fuzz::runImageFuzzCase(readBytes(file)), "");
    }
}

TEST(FuzzCorpus, EveryEnvironmentInputKeepsTheReaderContract) {
    const auto files = corpusFiles("environment");
    ASSERT_GE(files.size(), 4u) << "the seed corpus went missing";
    for (const auto& file : files) {
        SCOPED_TRACE(file.filename().string());
        fuzz::EnvironmentFuzzResult result;
        ASSERT_NO_THROW(result = fuzz::runEnvironmentFuzzCase(readBytes(file)));
        EXPECT_EQ(result.violation, "");
        // The seeds' names say which are valid; a valid one that stopped loading would no
        // longer lead the fuzzer into the pixel decoders.
        const std::string name = file.filename().string();
        const bool valid = name.starts_with("flat_") || name.starts_with("rle_") ||
                           name.starts_with("float_") || name.starts_with("zip_");
        EXPECT_EQ(result.loaded, valid) << result.error;
    }
}

TEST(FuzzCorpus, EveryMeshCacheInputKeepsTheCacheContract) {
    const auto files = corpusFiles("mesh_cache");
    ASSERT_GE(files.size(), 3u) << "the seed corpus went missing";
    const std::filesystem::path folder =
        std::filesystem::path(::testing::TempDir()) / "shadelab-mesh-cache-corpus";
    std::filesystem::remove_all(folder);
    std::size_t loaded = 0;
    for (const auto& file : files) {
        SCOPED_TRACE(file.filename().string());
        fuzz::MeshCacheFuzzResult result;
        ASSERT_NO_THROW(result = fuzz::runMeshCacheFuzzCase(readBytes(file), folder));
        EXPECT_EQ(result.violation, "");
        loaded += result.loaded ? 1 : 0;
    }
    std::filesystem::remove_all(folder);
    // Real entries among the seeds load; broken ones are refused with a reason.
    EXPECT_GT(loaded, 0u);
    EXPECT_LT(loaded, files.size());
}

TEST(FuzzCorpus, InputSplitsAtTheFirstNul) {
    using namespace std::string_view_literals;
    const auto both = fuzz::splitObjFuzzInput("v 1\0Kd 1\0x"sv);
    EXPECT_EQ(both.obj, "v 1");
    EXPECT_EQ(both.mtl, "Kd 1\0x"sv);
    const auto objOnly = fuzz::splitObjFuzzInput("f 1 2 3");
    EXPECT_EQ(objOnly.obj, "f 1 2 3");
    EXPECT_EQ(objOnly.mtl, "");
}

// The contract checks must be able to fail, or replaying the corpus proves nothing.
TEST(FuzzCorpus, ContractChecksCatchBrokenScenes) {
    auto result = fuzz::runObjFuzzCase("v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n");
    ASSERT_TRUE(result.loaded) << result.error;
    ASSERT_EQ(result.violation, "");

    Scene scene;
    scene.vertices = {{{0, 0, 0}, {0, 0, 1}}, {{1, 0, 0}, {0, 0, 1}}, {{0, 1, 0}, {0, 0, 1}}};
    scene.indices = {0, 1, 2};
    scene.draws = {{0, 3, 0}};
    scene.materials = {defaultMaterial()};
    computeBounds(scene);
    ASSERT_EQ(fuzz::sceneViolation(scene), "");

    Scene badIndex = scene;
    badIndex.indices[2] = 3;
    EXPECT_NE(fuzz::sceneViolation(badIndex), "");
    Scene badNormal = scene;
    badNormal.vertices[1].normal = {0, 0, 2};
    EXPECT_NE(fuzz::sceneViolation(badNormal), "");
    Scene badDraw = scene;
    badDraw.draws[0].indexCount = 6;
    EXPECT_NE(fuzz::sceneViolation(badDraw), "");
    Scene badMaterial = scene;
    badMaterial.materials[0].metalness = 1.5f;
    EXPECT_NE(fuzz::sceneViolation(badMaterial), "");
    Scene badWarning = scene;
    badWarning.warnings = {"fuzz:1: two\nlines"};
    EXPECT_NE(fuzz::sceneViolation(badWarning), "");
    Scene badBounds = scene;
    badBounds.bounds.max.x = 2.0f;
    EXPECT_NE(fuzz::sceneViolation(badBounds), "");
}

}  // namespace
}  // namespace shadelab
