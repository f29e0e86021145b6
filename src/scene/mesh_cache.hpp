#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "scene/scene.hpp"

namespace shadelab {

// A binary cache of loaded and processed scenes, so a large OBJ is parsed once. One file per
// model: <directory>/<key>.mesh, where the key hashes the OBJ's content and absolute path.
//
// File layout (little endian): a fixed header (magic, format and loader versions, the OBJ's
// content hash and size, the byte size and hash of each section), then three sections: the
// metadata (name, warnings, MTL files with their content hashes, materials, draws, bounds),
// the vertices and the indices. Vertices and indices are read straight into the scene's
// arrays, so a load needs no memory beyond the scene itself.
//
// A cache entry is used only if every check passes: header, versions, OBJ hash, each section's
// hash, and the current content hash of every MTL file (an absent file must still be absent).
// Writes go to a temporary file that is renamed into place, so a crash never leaves a
// half-written entry under the real name.
class MeshCache {
  public:
    // Bump whenever loading or processing changes the resulting scene.
    static constexpr std::uint32_t kLoaderVersion = 1;

    explicit MeshCache(std::filesystem::path directory) : directory_(std::move(directory)) {}

    // $XDG_CACHE_HOME/shadelab, else $HOME/.cache/shadelab (on Windows then
    // %LOCALAPPDATA%/shadelab); nullopt if none is set.
    static std::optional<std::filesystem::path> defaultDirectory();

    std::filesystem::path entryPath(const std::filesystem::path& objPath,
                                    std::uint64_t objHash) const;

    // The cached scene for this OBJ, or nullopt. `problem` is set (one line) when an entry
    // existed but was unusable: truncated, corrupt, stale, or its MTL files changed.
    std::optional<Scene> load(const std::filesystem::path& objPath, std::uint64_t objHash,
                              std::uint64_t objSize, std::string& problem) const;

    // Stores `scene`. Throws UserError if the entry cannot be written.
    void store(const std::filesystem::path& objPath, std::uint64_t objHash, std::uint64_t objSize,
               const Scene& scene) const;

    // Rewrites the OBJ fields and section checksums of an entry's bytes so that only their
    // content decides whether load() accepts them: lets tests and the fuzzer craft entries.
    // Bytes too short for a header are left as they are.
    static void sealEntry(std::vector<char>& bytes, std::uint64_t objHash, std::uint64_t objSize);

  private:
    std::filesystem::path directory_;
};

}  // namespace shadelab
