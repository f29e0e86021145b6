// libFuzzer target for the mesh-cache reader: the input is the bytes of a cache entry. The
// harness rewrites the entry's OBJ fields and checksums (MeshCache::sealEntry), so the fuzzer
// explores what lies behind them (the metadata parser, the range checks) instead of being
// stopped by a checksum it cannot guess. Whatever the bytes, load() must return a scene that
// keeps the loader's contract, or nothing with one line of explanation; never crash.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "scene/mesh_cache.hpp"
#include "util/hash.hpp"

namespace {

namespace fs = std::filesystem;

struct Fixture {
    fs::path folder;
    fs::path obj;
    std::string objText = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n";

    Fixture() {
        folder = fs::temp_directory_path() / ("shadelab-fuzz-cache-" + std::to_string(::getpid()));
        fs::create_directories(folder);
        obj = folder / "model.obj";
        std::ofstream(obj) << objText;
    }
};

[[noreturn]] void broken(const char* what) {
    std::fprintf(stderr, "mesh cache contract broken: %s\n", what);
    std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    static const Fixture fixture;
    const std::uint64_t objHash = shadelab::hash64(fixture.objText);
    std::vector<char> bytes(data, data + size);
    shadelab::MeshCache::sealEntry(bytes, objHash, fixture.objText.size());
    const shadelab::MeshCache cache(fixture.folder);
    {
        std::ofstream out(cache.entryPath(fixture.obj, objHash),
                          std::ios::binary | std::ios::trunc);
        out.write(bytes.data(), std::streamsize(bytes.size()));
    }
    std::string problem;
    const auto scene = cache.load(fixture.obj, objHash, fixture.objText.size(), problem);
    if (!scene) {
        if (bytes.size() > 0 && problem.empty()) {
            broken("an unusable entry without a reason");
        }
        if (problem.find('\n') != std::string::npos) {
            broken("a reason of more than one line");
        }
        return 0;
    }
    for (const std::uint32_t index : scene->indices) {
        if (index >= scene->vertices.size()) {
            broken("index out of range");
        }
    }
    for (const auto& draw : scene->draws) {
        if (std::uint64_t(draw.firstIndex) + draw.indexCount > scene->indices.size() ||
            draw.materialIndex >= scene->materials.size()) {
            broken("draw out of range");
        }
    }
    return 0;
}
