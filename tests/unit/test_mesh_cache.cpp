#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <fstream>

#include "scene/city_generator.hpp"
#include "scene/mesh_cache.hpp"
#include "scene/scene_loader.hpp"
#include "util/hash.hpp"

namespace shadelab {
namespace {

namespace fs = std::filesystem;

class MeshCacheTest : public ::testing::Test {
  protected:
    void SetUp() override {
        root_ = fs::path(::testing::TempDir()) /
                ("shadelab-cache-" +
                 std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
        fs::remove_all(root_);
        fs::create_directories(root_ / "model");
        cacheDir_ = root_ / "cache";
        const GeneratedModel city = generateCity(2000, 5);
        write(obj(), city.obj);
        write(root_ / "model" / "city.mtl", city.mtl);
    }
    void TearDown() override { fs::remove_all(root_); }

    fs::path obj() const { return root_ / "model" / "city.obj"; }
    static void write(const fs::path& path, const std::string& text) {
        std::ofstream(path, std::ios::binary | std::ios::trunc) << text;
    }
    Scene load(bool useCache = true) const {
        return loadScene(obj().string(), {useCache, cacheDir_});
    }
    std::vector<fs::path> entries() const {
        std::vector<fs::path> out;
        if (fs::exists(cacheDir_)) {
            for (const auto& entry : fs::directory_iterator(cacheDir_)) {
                out.push_back(entry.path());
            }
        }
        return out;
    }
    static int countContaining(const std::vector<std::string>& lines, const std::string& text) {
        int count = 0;
        for (const auto& line : lines) {
            count += line.find(text) != std::string::npos;
        }
        return count;
    }

    fs::path root_;
    fs::path cacheDir_;
};

void expectSameScene(const Scene& a, const Scene& b) {
    EXPECT_EQ(a.name, b.name);
    ASSERT_EQ(a.vertices.size(), b.vertices.size());
    ASSERT_EQ(a.indices.size(), b.indices.size());
    EXPECT_EQ(
        0, std::memcmp(a.vertices.data(), b.vertices.data(), a.vertices.size() * sizeof(Vertex)));
    EXPECT_EQ(a.indices, b.indices);
    ASSERT_EQ(a.draws.size(), b.draws.size());
    for (std::size_t i = 0; i < a.draws.size(); ++i) {
        EXPECT_EQ(a.draws[i].firstIndex, b.draws[i].firstIndex);
        EXPECT_EQ(a.draws[i].indexCount, b.draws[i].indexCount);
        EXPECT_EQ(a.draws[i].materialIndex, b.draws[i].materialIndex);
    }
    ASSERT_EQ(a.materials.size(), b.materials.size());
    for (std::size_t i = 0; i < a.materials.size(); ++i) {
        EXPECT_EQ(a.materials[i].name, b.materials[i].name);
        EXPECT_EQ(a.materials[i].diffuse, b.materials[i].diffuse);
        EXPECT_EQ(a.materials[i].shininess, b.materials[i].shininess);
        EXPECT_EQ(a.materials[i].metalness, b.materials[i].metalness);
    }
    EXPECT_EQ(a.bounds.min, b.bounds.min);
    EXPECT_EQ(a.bounds.max, b.bounds.max);
}

TEST(Hash, StreamingEqualsOneShotForEverySplit) {
    std::string text;
    for (int i = 0; i < 300; ++i) {
        text += char('a' + i % 23);
    }
    for (std::size_t length : {0u, 1u, 7u, 31u, 32u, 33u, 64u, 100u, 300u}) {
        const std::uint64_t whole = hash64(text.data(), length);
        for (std::size_t split = 0; split <= length; split += 5) {
            Hasher hasher;
            hasher.update(text.data(), split);
            hasher.update(text.data() + split, length - split);
            EXPECT_EQ(hasher.finish(), whole) << length << " split at " << split;
        }
    }
    EXPECT_NE(hash64("abc"), hash64("abd"));
    EXPECT_NE(hash64("abc", 1), hash64("abc", 2));
}

TEST_F(MeshCacheTest, SecondLoadComesFromTheCacheAndEqualsTheFirst) {
    const Scene parsed = load();
    EXPECT_FALSE(parsed.load.cacheHit);
    ASSERT_EQ(entries().size(), 1u);
    const Scene cached = load();
    EXPECT_TRUE(cached.load.cacheHit);
    expectSameScene(parsed, cached);
    EXPECT_TRUE(cached.warnings.empty());
}

TEST_F(MeshCacheTest, NoCacheBypassesIt) {
    const Scene scene = load(false);
    EXPECT_FALSE(scene.load.cacheHit);
    EXPECT_TRUE(entries().empty());
}

TEST_F(MeshCacheTest, ATruncatedEntryIsReportedOnceAndRebuilt) {
    load();
    const fs::path entry = entries().at(0);
    fs::resize_file(entry, fs::file_size(entry) / 2);
    const Scene rebuilt = load();
    EXPECT_FALSE(rebuilt.load.cacheHit);
    EXPECT_EQ(countContaining(rebuilt.warnings, "is truncated; rebuilding it"), 1);
    const Scene again = load();
    EXPECT_TRUE(again.load.cacheHit);
    EXPECT_TRUE(again.warnings.empty());  // the warning was for that one load
    expectSameScene(rebuilt, again);
}

TEST_F(MeshCacheTest, ACorruptedByteIsDetectedByTheChecksum) {
    const Scene original = load();
    const fs::path entry = entries().at(0);
    {
        std::fstream file(entry, std::ios::in | std::ios::out | std::ios::binary);
        file.seekp(std::streamoff(fs::file_size(entry) - 5));
        file.put('\x5A');
    }
    const Scene rebuilt = load();
    EXPECT_FALSE(rebuilt.load.cacheHit);
    EXPECT_EQ(countContaining(rebuilt.warnings, "corrupt (checksum mismatch)"), 1);
    expectSameScene(original, rebuilt);
}

TEST_F(MeshCacheTest, GarbageInTheCacheFolderIsNotTrusted) {
    load();
    const fs::path entry = entries().at(0);
    write(entry, "not a cache at all");
    EXPECT_EQ(countContaining(load().warnings, "rebuilding it"), 1);
    write(entry, std::string(80, '\0'));
    EXPECT_EQ(countContaining(load().warnings, "not a shadelab mesh cache"), 1);
}

TEST_F(MeshCacheTest, EditingTheObjOrItsMtlInvalidatesTheEntry) {
    load();
    // A changed material library: same OBJ, so the same entry, which must not be used.
    std::ofstream(root_ / "model" / "city.mtl", std::ios::app) << "\n# edited\n";
    const Scene afterMtl = load();
    EXPECT_FALSE(afterMtl.load.cacheHit);
    EXPECT_EQ(countContaining(afterMtl.warnings, "stale (its MTL files changed)"), 1);
    EXPECT_TRUE(load().load.cacheHit);
    // A changed OBJ has another key: a miss without any warning, and a new entry.
    std::ofstream(obj(), std::ios::app) << "# edited\n";
    const Scene afterObj = load();
    EXPECT_FALSE(afterObj.load.cacheHit);
    EXPECT_TRUE(afterObj.warnings.empty());
    EXPECT_EQ(entries().size(), 2u);
}

TEST_F(MeshCacheTest, AMaterialLibraryThatAppearsInvalidatesTheEntry) {
    fs::rename(root_ / "model" / "city.mtl", root_ / "model" / "hidden.mtl");
    const Scene withoutMtl = load();
    EXPECT_EQ(countContaining(withoutMtl.warnings, "material library not loaded"), 1);
    EXPECT_TRUE(load().load.cacheHit);
    fs::rename(root_ / "model" / "hidden.mtl", root_ / "model" / "city.mtl");
    const Scene withMtl = load();
    EXPECT_FALSE(withMtl.load.cacheHit);
    EXPECT_GT(withMtl.materials.size(), 1u);
}

TEST_F(MeshCacheTest, AMaterialLibraryReplacedByAFolderInvalidatesTheEntry) {
    load();
    // Reading a folder fails only once reading starts; the check must not throw from there.
    fs::remove(root_ / "model" / "city.mtl");
    fs::create_directory(root_ / "model" / "city.mtl");
    Scene scene;
    ASSERT_NO_THROW(scene = load());
    EXPECT_FALSE(scene.load.cacheHit);
    EXPECT_EQ(countContaining(scene.warnings, "stale (its MTL files changed)"), 1);
}

TEST_F(MeshCacheTest, AnUnwritableCacheFolderIsAWarning) {
    write(cacheDir_, "a file where the folder should be");
    const Scene scene = load();
    EXPECT_FALSE(scene.load.cacheHit);
    EXPECT_EQ(countContaining(scene.warnings, "continuing without it"), 1);
    EXPECT_GT(scene.triangleCount(), 2000u);
}

TEST_F(MeshCacheTest, EntriesAreWrittenAtomically) {
    load();
    for (const auto& entry : entries()) {
        EXPECT_EQ(entry.extension(), ".mesh") << "no temporary file left behind: " << entry;
    }
}

}  // namespace
}  // namespace shadelab
