#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <tuple>
#include <vector>

#include <tiny_obj_loader.h>

#include "scene/scene.hpp"

namespace shadelab {

// Where an MTL file's texture names resolve: relative to the MTL file's folder, and only
// inside the model's (the OBJ's) folder.
struct MtlTextureFolders {
    std::filesystem::path mtlFolder;      // absolute, lexically normal
    std::filesystem::path modelFolder;    // absolute, lexically normal
    std::filesystem::path displayFolder;  // the MTL file's folder as the user named it
};

// The textures the MTL materials of one model name. Materials hold indices into it, which
// become the Scene's texture indices unchanged (fill()).
class MtlTextureSet {
  public:
    // A texture slot for `name` with tinyobjloader's parsed options (-o, -s, -clamp, -bm), or an
    // empty slot (with a warning naming `where` and the file) when the name leaves the model's
    // folder. Images are shared by name; decoding happens later (decodeSceneTextures).
    TextureSlot add(const std::string& name, const tinyobj::texture_option_t& options, bool srgb,
                    bool bump, const MtlTextureFolders& folders, const std::string& where,
                    std::vector<std::string>& warnings);

    bool empty() const { return textures_.empty(); }

    // Sets scene.textures, images (not decoded) and imageSources.
    void fill(Scene& scene) const;

  private:
    std::vector<Texture> textures_;
    std::vector<TextureImage> images_;
    std::vector<ImageSource> sources_;
    std::map<std::tuple<std::string, bool, float>, std::uint32_t> imageByFile_;
};

}  // namespace shadelab
