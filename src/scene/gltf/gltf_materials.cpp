#include "scene/gltf/gltf_materials.hpp"

#include <algorithm>
#include <cmath>

namespace shadelab {

namespace {

TextureWrap wrapOf(int mode) {
    switch (mode) {
        case TINYGLTF_TEXTURE_WRAP_CLAMP_TO_EDGE:
            return TextureWrap::ClampToEdge;
        case TINYGLTF_TEXTURE_WRAP_MIRRORED_REPEAT:
            return TextureWrap::MirroredRepeat;
        default:
            return TextureWrap::Repeat;
    }
}

SamplerSettings samplerOf(const tinygltf::Sampler& sampler) {
    SamplerSettings settings;
    settings.wrapU = wrapOf(sampler.wrapS);
    settings.wrapV = wrapOf(sampler.wrapT);
    settings.magFilter = sampler.magFilter == TINYGLTF_TEXTURE_FILTER_NEAREST
                             ? TextureFilter::Nearest
                             : TextureFilter::Linear;
    switch (sampler.minFilter) {
        case TINYGLTF_TEXTURE_FILTER_NEAREST:
            settings.minFilter = TextureFilter::Nearest;
            settings.mipmaps = false;
            break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR:
            settings.minFilter = TextureFilter::Linear;
            settings.mipmaps = false;
            break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_NEAREST:
            settings.minFilter = TextureFilter::Nearest;
            settings.mipFilter = TextureFilter::Nearest;
            break;
        case TINYGLTF_TEXTURE_FILTER_LINEAR_MIPMAP_NEAREST:
            settings.minFilter = TextureFilter::Linear;
            settings.mipFilter = TextureFilter::Nearest;
            break;
        case TINYGLTF_TEXTURE_FILTER_NEAREST_MIPMAP_LINEAR:
            settings.minFilter = TextureFilter::Nearest;
            settings.mipFilter = TextureFilter::Linear;
            break;
        default:  // LINEAR_MIPMAP_LINEAR, or unset: the best filtering
            break;
    }
    return settings;
}

// `value` as a float, or `fallback` where it is not finite as a float (1e300 is not).
float finiteOr(double value, float fallback) {
    const float narrowed = std::isfinite(value) ? float(value) : fallback;
    return std::isfinite(narrowed) ? narrowed : fallback;
}

glm::vec3 colour3(const std::vector<double>& values, glm::vec3 fallback) {
    if (values.size() < 3) {
        return fallback;
    }
    return {finiteOr(values[0], fallback.x), finiteOr(values[1], fallback.y),
            finiteOr(values[2], fallback.z)};
}

float unitClamp(float value) {
    return std::clamp(value, 0.0f, 1.0f);
}

// Reads a number array extension property into `out` if it has `n` finite numbers.
template <int N>
void numbers(const tinygltf::Value& object, const char* key, glm::vec<N, float>& out) {
    if (!object.Has(key)) {
        return;
    }
    const tinygltf::Value& array = object.Get(key);
    if (!array.IsArray() || array.ArrayLen() != N) {
        return;
    }
    glm::vec<N, float> value;
    for (int i = 0; i < N; ++i) {
        const tinygltf::Value& element = array.Get(i);
        if (!element.IsNumber() || !std::isfinite(float(element.GetNumberAsDouble()))) {
            return;
        }
        value[i] = float(element.GetNumberAsDouble());
    }
    out = value;
}

}  // namespace

float shininessFromRoughness(float roughness) {
    if (!(roughness > 0.0f)) {
        return kMaxShininess;
    }
    const float r = std::min(roughness, 1.0f);
    const float r2 = r * r;
    return std::clamp(2.0f / (r2 * r2) - 2.0f, 0.0f, kMaxShininess);
}

void GltfMaterialConverter::warnOnce(const std::string& text) {
    if (std::find(warned_.begin(), warned_.end(), text) == warned_.end()) {
        warned_.push_back(text);
        scene_.warnings.push_back(text);
    }
}

std::int32_t GltfMaterialConverter::texture(int textureIndex, bool srgb) {
    const auto key = std::make_pair(textureIndex, srgb);
    if (const auto found = textures_.find(key); found != textures_.end()) {
        return found->second;
    }
    std::int32_t result = -1;
    if (textureIndex >= 0 && std::size_t(textureIndex) < model_.textures.size()) {
        const tinygltf::Texture& source = model_.textures[std::size_t(textureIndex)];
        if (source.source >= 0 && std::size_t(source.source) < usableImage_.size() &&
            usableImage_[std::size_t(source.source)]) {
            Texture texture;
            texture.image = std::uint32_t(source.source);
            texture.srgb = srgb;
            if (source.sampler >= 0 && std::size_t(source.sampler) < model_.samplers.size()) {
                texture.sampler = samplerOf(model_.samplers[std::size_t(source.sampler)]);
            }
            result = std::int32_t(scene_.textures.size());
            scene_.textures.push_back(texture);
        } else if (source.source < 0 || std::size_t(source.source) >= usableImage_.size()) {
            warnOnce(label_ + ": texture " + std::to_string(textureIndex) +
                     " has no usable image; its materials use their factors");
        }
    } else {
        warnOnce(label_ + ": texture " + std::to_string(textureIndex) +
                 " does not exist; its materials use their factors");
    }
    textures_.emplace(key, result);
    return result;
}

TextureSlot GltfMaterialConverter::slot(int textureIndex, int texCoord,
                                        const tinygltf::ExtensionMap& extensions, bool srgb,
                                        const std::string& material) {
    TextureSlot result;
    if (textureIndex < 0) {
        return result;
    }
    result.texture = texture(textureIndex, srgb);
    const auto transform = extensions.find("KHR_texture_transform");
    if (transform != extensions.end() && transform->second.IsObject()) {
        const tinygltf::Value& object = transform->second;
        numbers<2>(object, "offset", result.offset);
        numbers<2>(object, "scale", result.scale);
        if (object.Has("rotation") && object.Get("rotation").IsNumber()) {
            result.rotation = finiteOr(object.Get("rotation").GetNumberAsDouble(), 0.0f);
        }
        if (object.Has("texCoord") && object.Get("texCoord").IsNumber()) {
            texCoord = object.Get("texCoord").GetNumberAsInt();
        }
    }
    if (texCoord != 0 && result.present()) {
        warnOnce(label_ + ": material '" + material + "' samples TEXCOORD_" +
                 std::to_string(texCoord) + "; shadelab reads TEXCOORD_0 only and uses it instead");
    }
    return result;
}

TextureSlot GltfMaterialConverter::slot(const tinygltf::TextureInfo& info, bool srgb,
                                        const std::string& material) {
    return slot(info.index, info.texCoord, info.extensions, srgb, material);
}

Material GltfMaterialConverter::convert(int index) {
    Material material;
    if (index < 0 || std::size_t(index) >= model_.materials.size()) {
        // The specification's default: white, fully metallic and rough, single-sided.
        material.name = "default";
        material.diffuse = glm::vec3(1.0f);
        material.metalness = 1.0f;
        material.roughnessFactor = 1.0f;
        material.shininess = shininessFromRoughness(1.0f);
        material.specular = glm::vec3(1.0f);
        material.doubleSided = false;
        material.emissive = glm::vec3(0.0f);
        return material;
    }
    const tinygltf::Material& source = model_.materials[std::size_t(index)];
    material.name = source.name.empty() ? "material " + std::to_string(index) : source.name;
    const tinygltf::PbrMetallicRoughness& pbr = source.pbrMetallicRoughness;

    glm::vec4 base(1.0f);
    if (pbr.baseColorFactor.size() == 4) {
        for (int c = 0; c < 4; ++c) {
            base[c] = unitClamp(finiteOr(pbr.baseColorFactor[std::size_t(c)], 1.0f));
        }
    }
    material.diffuse = glm::vec3(base);
    material.opacity = base.a;
    material.baseColor = slot(pbr.baseColorTexture, true, material.name);

    material.metalness = unitClamp(finiteOr(pbr.metallicFactor, 1.0f));
    material.roughnessFactor = unitClamp(finiteOr(pbr.roughnessFactor, 1.0f));
    material.shininess = shininessFromRoughness(material.roughnessFactor);
    // Blinn-Phong's c_spec: PBR's reflectance at normal incidence, F0 = mix(0.04, base, M).
    material.specular = glm::mix(glm::vec3(0.04f), material.diffuse, material.metalness);
    if (pbr.metallicRoughnessTexture.index >= 0) {
        material.metalnessMap = slot(pbr.metallicRoughnessTexture, false, material.name);
        material.metalnessMap.channel = 2;  // B
        material.roughnessMap = material.metalnessMap;
        material.roughnessMap.channel = 1;  // G
    }

    float strength = 1.0f;
    const auto emissiveStrength = source.extensions.find("KHR_materials_emissive_strength");
    if (emissiveStrength != source.extensions.end() && emissiveStrength->second.IsObject() &&
        emissiveStrength->second.Has("emissiveStrength") &&
        emissiveStrength->second.Get("emissiveStrength").IsNumber()) {
        strength = std::max(
            0.0f,
            finiteOr(emissiveStrength->second.Get("emissiveStrength").GetNumberAsDouble(), 1.0f));
    }
    material.emissive = glm::max(colour3(source.emissiveFactor, glm::vec3(0.0f)), 0.0f) * strength;
    if (!std::isfinite(material.emissive.x) || !std::isfinite(material.emissive.y) ||
        !std::isfinite(material.emissive.z)) {
        material.emissive = glm::vec3(0.0f);
        warnOnce(label_ + ": material '" + material.name +
                 "' has an emission beyond float range; not emissive");
    }
    material.emissiveMap = slot(source.emissiveTexture, true, material.name);

    material.occlusionMap = slot(source.occlusionTexture.index, source.occlusionTexture.texCoord,
                                 source.occlusionTexture.extensions, false, material.name);
    material.occlusionStrength = unitClamp(finiteOr(source.occlusionTexture.strength, 1.0f));
    material.normalMap = slot(source.normalTexture.index, source.normalTexture.texCoord,
                              source.normalTexture.extensions, false, material.name);
    material.normalScale = finiteOr(source.normalTexture.scale, 1.0f);

    if (source.alphaMode == "MASK") {
        material.alphaMode = AlphaMode::Mask;
    } else if (source.alphaMode == "BLEND") {
        material.alphaMode = AlphaMode::Blend;
    } else {
        material.alphaMode = AlphaMode::Opaque;
        if (!source.alphaMode.empty() && source.alphaMode != "OPAQUE") {
            warnOnce(label_ + ": material '" + material.name + "' has unknown alphaMode '" +
                     source.alphaMode + "'; drawn opaque");
        }
    }
    material.alphaCutoff = std::max(0.0f, finiteOr(source.alphaCutoff, 0.5f));
    material.doubleSided = source.doubleSided;
    return material;
}

}  // namespace shadelab
