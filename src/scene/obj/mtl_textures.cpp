#include "scene/obj/mtl_textures.hpp"

#include <cmath>

#include "scene/model_paths.hpp"

namespace shadelab {

TextureSlot MtlTextureSet::add(const std::string& name, const tinyobj::texture_option_t& options,
                               bool srgb, bool bump, const MtlTextureFolders& folders,
                               const std::string& where, std::vector<std::string>& warnings) {
    TextureSlot slot;
    if (name.empty()) {
        return slot;
    }
    const std::filesystem::path resolved = (folders.mtlFolder / name).lexically_normal();
    if (!isInsideFolder(resolved, folders.modelFolder)) {
        warnings.push_back(where + ": texture '" + name +
                           "' is outside the model's folder and is not read");
        return slot;
    }
    const float bumpScale =
        bump && std::isfinite(options.bump_multiplier) ? float(options.bump_multiplier) : 1.0f;
    const auto key = std::make_tuple(resolved.string(), bump, bump ? bumpScale : 0.0f);
    std::uint32_t image = 0;
    if (const auto found = imageByFile_.find(key); found != imageByFile_.end()) {
        image = found->second;
    } else {
        image = std::uint32_t(images_.size());
        TextureImage entry;
        entry.source = (folders.displayFolder / name).lexically_normal().string();
        images_.push_back(entry);
        ImageSource source;
        source.file = resolved.string();
        source.bumpMap = bump;
        source.bumpScale = bumpScale;
        sources_.push_back(source);
        imageByFile_.emplace(key, image);
    }
    Texture texture;
    texture.image = image;
    texture.srgb = srgb;
    if (options.clamp) {
        texture.sampler.wrapU = texture.sampler.wrapV = TextureWrap::ClampToEdge;
    }
    slot.texture = std::int32_t(textures_.size());
    textures_.push_back(texture);

    // MTL's -o and -s act on (u, v) with v = 0 at the bottom: t' = o + s t. Vertex::uv has
    // v' = 1 - v (top-left origin), so in its terms offset = (o_u, 1 - o_v - s_v), scale = s.
    const auto finite = [](double value, float fallback) {
        return std::isfinite(value) ? float(value) : fallback;
    };
    slot.scale = glm::vec2(finite(options.scale[0], 1.0f), finite(options.scale[1], 1.0f));
    const glm::vec2 origin(finite(options.origin_offset[0], 0.0f),
                           finite(options.origin_offset[1], 0.0f));
    slot.offset = glm::vec2(origin.x, 1.0f - origin.y - slot.scale.y);
    return slot;
}

void MtlTextureSet::fill(Scene& scene) const {
    scene.textures = textures_;
    scene.images = images_;
    scene.imageSources = sources_;
}

}  // namespace shadelab
