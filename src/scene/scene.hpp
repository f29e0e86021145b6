#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "io/texture_image.hpp"

namespace shadelab {

// How a material's texture is sampled and addressed (glTF samplers; OBJ -clamp).
enum class TextureWrap : std::uint8_t { Repeat, MirroredRepeat, ClampToEdge };
enum class TextureFilter : std::uint8_t { Nearest, Linear };
struct SamplerSettings {
    TextureWrap wrapU = TextureWrap::Repeat;
    TextureWrap wrapV = TextureWrap::Repeat;
    TextureFilter magFilter = TextureFilter::Linear;
    TextureFilter minFilter = TextureFilter::Linear;
    TextureFilter mipFilter = TextureFilter::Linear;
    bool mipmaps = true;  // false: sample level 0 only (glTF NEAREST / LINEAR minFilter)
    bool operator==(const SamplerSettings&) const = default;
};

// One image as a material samples it. The same image may be read as colour (sRGB-encoded,
// decoded to linear by the sampler) and as data (linear) by different materials; each use is
// its own Texture.
struct Texture {
    std::uint32_t image = 0;  // index into Scene::images
    bool srgb = false;        // base colour, specular and emissive maps: true; data maps: false
    SamplerSettings sampler;
};

// A material's use of a texture. The texture coordinate is (offset + R(rotation) S(scale) uv)
// as KHR_texture_transform defines it (OBJ's -o and -s set offset and scale).
struct TextureSlot {
    std::int32_t texture = -1;  // index into Scene::textures; -1: no texture
    std::uint32_t channel = 0;  // for single-value maps: which channel (0 = r ... 3 = a)
    glm::vec2 offset{0.0f};
    glm::vec2 scale{1.0f};
    float rotation = 0.0f;  // radians, counter-clockwise in UV space
    bool present() const { return texture >= 0; }
};

enum class AlphaMode : std::uint8_t { Opaque, Mask, Blend };

// Material parameters as the shading models use them (see README, "Materials"):
// MTL Kd -> diffuse (c_diff / c_mat), Ks -> specular (c_spec), Ke -> emissive (c_emit),
// Pr -> shininess (alpha_p, the spec's convention), Pm -> metalness (M). Each texture slot,
// where present, multiplies its factor (README, "Textures"); glTF materials are mapped onto the
// same parameters at load.
struct Material {
    std::string name;
    glm::vec3 diffuse{0.8f};
    glm::vec3 specular{0.04f};
    glm::vec3 emissive{0.0f};
    float shininess = 32.0f;
    float metalness = 0.0f;

    // Textures, all optional. Colour maps (base colour, specular, emissive) are sRGB; the rest
    // are data. A roughness map gives roughness r in [0, 1] (times roughnessFactor); shading
    // then uses alpha_p = 2 / r^4 - 2 at that texel, clamped as `shininess` is.
    TextureSlot baseColor;  // multiplies diffuse (rgb) and opacity (a)
    TextureSlot specularMap;
    TextureSlot emissiveMap;
    TextureSlot roughnessMap;  // channel: glTF G of metallicRoughness, OBJ map_Pr r
    TextureSlot metalnessMap;  // channel: glTF B of metallicRoughness, OBJ map_Pm r
    TextureSlot normalMap;     // tangent-space normal map (height maps are converted at load)
    TextureSlot occlusionMap;  // multiplies the ambient term; channel r
    TextureSlot opacityMap;    // OBJ map_d; channel as the file holds it
    float roughnessFactor = 1.0f;
    float normalScale = 1.0f;        // scales the map's x and y (glTF normalTexture.scale)
    float occlusionStrength = 1.0f;  // 1 + strength (texel - 1) (glTF occlusionTexture.strength)

    float opacity = 1.0f;  // glTF baseColorFactor.a, OBJ d
    AlphaMode alphaMode = AlphaMode::Opaque;
    float alphaCutoff = 0.5f;  // AlphaMode::Mask
    // glTF doubleSided: back faces are drawn with the normal turned towards the viewer.
    // Single-sided materials have their back faces culled. OBJ materials are double-sided.
    bool doubleSided = true;
};

// The material given to faces with no usemtl, or a usemtl naming no known material.
Material defaultMaterial();

struct Vertex {
    glm::vec3 position;
    glm::vec3 normal;         // unit length
    glm::vec2 uv{0.0f};       // texture coordinate 0, (0, 0) at the image's top-left corner
    glm::vec4 tangent{0.0f};  // xyz: unit tangent along +u, w: bitangent sign (+1 or -1);
                              // all zero where the model gives none and none was generated
    glm::vec4 color{1.0f};    // linear vertex colour (glTF COLOR_0), multiplies base colour
};

// A run of triangles sharing one material: one draw call.
struct DrawRange {
    std::uint32_t firstIndex = 0;
    std::uint32_t indexCount = 0;
    std::uint32_t materialIndex = 0;
    // Its triangles form closed, consistently oriented, outward-facing surfaces
    // (markClosedDraws): from outside its bounds no back face can be seen, so the renderer may
    // cull them even for double-sided materials.
    bool closed = false;
};

struct Bounds {
    glm::vec3 min{0.0f};
    glm::vec3 max{0.0f};

    glm::vec3 center() const { return 0.5f * (min + max); }
    glm::vec3 size() const { return max - min; }
};

// Where the time of loading a scene went (shadelab bench reports it).
struct LoadStats {
    bool cacheHit = false;
    double readMs = 0.0;         // reading and parsing the OBJ/MTL text, or reading the cache
    double processMs = 0.0;      // building the indexed mesh and optimising it (0 on a cache hit)
    double closedCheckMs = 0.0;  // of processMs: finding the closed draws (markClosedDraws)
    double textureMs = 0.0;      // reading and decoding texture images (on every load, hit or not)
};

// Where an image's encoded bytes (PNG, JPEG) are: `length` bytes at `offset` of `file`
// (length 0: the whole file), or, for glTF data URIs, `bytes` themselves (file empty). The mesh
// cache stores these references, so a cache hit decodes the same images again.
struct ImageSource {
    std::string file;
    std::uint64_t offset = 0;
    std::uint64_t length = 0;
    std::vector<std::uint8_t> bytes;
    // OBJ map_Bump / bump: a normal map if it looks like one, else a height map converted to a
    // normal map after decoding, with `bumpScale` (-bm) scaling the slopes (README, "Models and
    // textures").
    bool bumpMap = false;
    float bumpScale = 1.0f;
};

// A file a scene was built from, as the mesh cache checks it: its content hash, or absent.
struct SourceFile {
    std::string path;
    bool present = false;
    std::uint64_t hash = 0;
};

// A scene ready for upload: one indexed triangle list in world space, triangles grouped by
// material so that each DrawRange is contiguous.
struct Scene {
    std::string name;
    std::vector<Vertex> vertices;
    std::vector<std::uint32_t> indices;
    std::vector<DrawRange> draws;
    std::vector<Material> materials;
    std::vector<Texture> textures;
    std::vector<TextureImage> images;
    std::vector<ImageSource> imageSources;  // one per image; kept after decoding
    Bounds bounds;
    std::vector<std::string> warnings;  // non-fatal problems found while loading
    // The files besides the model itself that the scene was built from, read or not: the MTL
    // files an OBJ names, a glTF file's external buffers and images, texture files.
    std::vector<SourceFile> materialFiles;
    LoadStats load;

    std::size_t triangleCount() const { return indices.size() / 3; }
};

// Recomputes `bounds` from the vertices.
void computeBounds(Scene& scene);

}  // namespace shadelab
