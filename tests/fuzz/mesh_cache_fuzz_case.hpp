#pragma once

#include <filesystem>
#include <string>
#include <string_view>

namespace shadelab::fuzz {

struct MeshCacheFuzzResult {
    bool loaded = false;    // load() returned a scene
    std::string problem;    // why it did not, when !loaded
    std::string violation;  // empty when the cache kept its contract, else what it broke
};

// Writes `entry` as the mesh-cache entry of a small fixed model in `folder` and loads it. The
// entry's OBJ fields and checksums are rewritten first (MeshCache::sealEntry), so the bytes
// reach the metadata parser and range checks instead of stopping at a checksum no fuzzer can
// guess. The contract: a scene whose indices and draws are in range, or nothing with a
// one-line reason (none needed for an empty entry). Any exception is a bug and propagates.
MeshCacheFuzzResult runMeshCacheFuzzCase(std::string_view entry,
                                         const std::filesystem::path& folder);

}  // namespace shadelab::fuzz
