#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "scene/obj/mtl_textures.hpp"
#include "scene/scene.hpp"

namespace shadelab {

// Every material a model can name in usemtl, from all the MTL texts it loaded. Materials are
// converted when they are added, but their conversion warnings are kept back, so only materials
// that end up drawn produce them.
class MaterialLibrary {
  public:
    static constexpr std::uint32_t kDefaultId = 0;  // defaultMaterial()

    MaterialLibrary();

    // Checks `text` strictly (UserError "<mtlLabel>:<line>: ..." on bad input), parses it with
    // tinyobj::LoadMtl and adds its materials. A name that is already known keeps its first
    // definition (with a warning into `warnings`).
    // `folders`, when given, locates the texture files its materials name (see MtlTextureSet).
    void addMtlText(std::string_view text, const std::string& mtlLabel,
                    std::vector<std::string>& warnings, const MtlTextureFolders* folders = nullptr);

    // The textures the materials' slots index.
    const MtlTextureSet& textures() const { return textures_; }

    std::optional<std::uint32_t> find(std::string_view name) const;

    std::size_t size() const { return entries_.size(); }
    const Material& material(std::uint32_t id) const { return entries_[id].material; }
    const std::vector<std::string>& warnings(std::uint32_t id) const {
        return entries_[id].warnings;
    }

  private:
    struct Entry {
        Material material;
        std::string definedAt;  // "<mtlLabel>:<line>", for duplicate warnings
        std::vector<std::string> warnings;
    };

    std::vector<Entry> entries_;
    MtlTextureSet textures_;
    std::unordered_map<std::string, std::uint32_t> byName_;
};

}  // namespace shadelab
