#include "scene/obj/material_conversion.hpp"

#include <algorithm>
#include <cmath>

namespace shadelab {
namespace {

class Converter {
  public:
    Converter(const MtlMaterialInfo& info, const std::string& mtlLabel,
              std::vector<std::string>& warnings)
        : info_(info), mtlLabel_(mtlLabel), warnings_(warnings) {}

    // A colour key; `fallback` where the material does not set it. tinyobjloader reads a
    // one-number colour "Kd 0.5" as (0.5, 0, 0); the MTL format means grey.
    glm::vec3 colour(const char* key, const MtlKeyInfo& at, const tinyobj::real_t* rgb,
                     const glm::vec3& fallback) {
        if (!at.present()) {
            return fallback;
        }
        glm::vec3 value = at.singleValue ? glm::vec3(rgb[0]) : glm::vec3(rgb[0], rgb[1], rgb[2]);
        if (glm::any(glm::lessThan(value, glm::vec3(0.0f)))) {
            warn(at, std::string(key) + " has negative components; clamped to 0");
            value = glm::max(value, glm::vec3(0.0f));
        }
        return value;
    }

    float atLeastZero(const char* key, const MtlKeyInfo& at, float value) {
        if (value < 0.0f) {
            warn(at, std::string(key) + " " + number(value) + " is negative; clamped to 0");
            return 0.0f;
        }
        return value;
    }

    float unitRange(const char* key, const MtlKeyInfo& at, float value) {
        if (value < 0.0f || value > 1.0f) {
            const float clamped = std::clamp(value, 0.0f, 1.0f);
            warn(at, std::string(key) + " " + number(value) + " is outside [0, 1]; clamped to " +
                         number(clamped));
            return clamped;
        }
        return value;
    }

  private:
    static std::string number(float value) {
        std::string text = std::to_string(value);
        // std::to_string gives "1.500000"; trim the zeros for readability.
        text.erase(text.find_last_not_of('0') + 1);
        if (!text.empty() && text.back() == '.') {
            text.pop_back();
        }
        return text;
    }

    void warn(const MtlKeyInfo& at, const std::string& what) {
        warnings_.push_back(mtlLabel_ + ":" + std::to_string(at.line) + ": material '" +
                            info_.name + "': " + what);
    }

    const MtlMaterialInfo& info_;
    const std::string& mtlLabel_;
    std::vector<std::string>& warnings_;
};

}  // namespace

Material convertMaterial(const tinyobj::material_t& parsed, const MtlMaterialInfo& info,
                         const std::string& mtlLabel, std::vector<std::string>& warnings,
                         MtlTextureSet* textures, const MtlTextureFolders* folders) {
    const Material defaults = defaultMaterial();
    Converter convert(info, mtlLabel, warnings);

    Material material;
    material.name = info.name;
    material.diffuse = convert.colour("Kd", info.kd, parsed.diffuse, defaults.diffuse);
    material.specular = convert.colour("Ks", info.ks, parsed.specular, defaults.specular);
    material.emissive = convert.colour("Ke", info.ke, parsed.emission, defaults.emissive);
    if (info.pm.present()) {
        material.metalness = convert.unitRange("Pm", info.pm, parsed.metallic);
    }
    // This project's convention: Pr is the Phong exponent directly (see scene.hpp); Ns is the
    // classic MTL spelling of the same thing.
    if (info.pr.present()) {
        material.shininess = convert.atLeastZero("Pr", info.pr, parsed.roughness);
    } else if (info.ns.present()) {
        material.shininess = convert.atLeastZero("Ns", info.ns, parsed.shininess);
    }
    // tinyobjloader sets dissolve from d, or 1 - Tr; 1 when neither is given.
    material.opacity =
        std::isfinite(parsed.dissolve) ? std::clamp(float(parsed.dissolve), 0.0f, 1.0f) : 1.0f;
    material.doubleSided = true;
    if (textures != nullptr && folders != nullptr) {
        const std::string where =
            mtlLabel + ":" + std::to_string(info.line) + ": material '" + info.name + "'";
        const auto add = [&](const std::string& name, const tinyobj::texture_option_t& options,
                             bool srgb, bool bump = false) {
            return textures->add(name, options, srgb, bump, *folders, where, warnings);
        };
        material.baseColor = add(parsed.diffuse_texname, parsed.diffuse_texopt, true);
        material.specularMap = add(parsed.specular_texname, parsed.specular_texopt, true);
        material.emissiveMap = add(parsed.emissive_texname, parsed.emissive_texopt, true);
        material.roughnessMap = add(parsed.roughness_texname, parsed.roughness_texopt, false);
        material.metalnessMap = add(parsed.metallic_texname, parsed.metallic_texopt, false);
        material.opacityMap = add(parsed.alpha_texname, parsed.alpha_texopt, false);
        // norm is a normal map; map_Bump / bump may be either (told apart once decoded).
        if (!parsed.normal_texname.empty()) {
            material.normalMap = add(parsed.normal_texname, parsed.normal_texopt, false);
        } else {
            material.normalMap = add(parsed.bump_texname, parsed.bump_texopt, false, true);
        }
        // map_d is read from r: a grey image's value (MTL's map_d is a scalar map).
        material.opacityMap.channel = 0;
    }
    if (material.opacity < 1.0f || material.opacityMap.present()) {
        material.alphaMode = AlphaMode::Blend;
    }
    return material;
}

}  // namespace shadelab
