// GPU-visible structs, binding indices and constants: the single definition, included by
// both the C++ host code and the GLSL shaders. Uniform blocks use only vec4/mat4 members and
// scalars in groups of four, so std140 and the C++ layout agree without padding rules; src/render/
// gpu_types_layout.cpp static_asserts every offset.
#ifndef SHADELAB_GPU_TYPES_H
#define SHADELAB_GPU_TYPES_H

#ifdef __cplusplus
#include <cstdint>

#include <glm/glm.hpp>
namespace shadelab::gpu {
using uint = std::uint32_t;
using vec4 = glm::vec4;
using uvec4 = glm::uvec4;
using mat4 = glm::mat4;
#endif

// ---- Scene pass, descriptor set 0 -------------------------------------------------------
#define SL_BINDING_FRAME 0      // uniform FrameUniforms (per frame in flight)
#define SL_BINDING_LIGHTS 1     // uniform GpuLight[SL_MAX_LIGHTS] (per frame in flight)
#define SL_BINDING_MATERIALS 2  // storage GpuMaterial[] (static; the deferred pass)
#define SL_BINDING_TEXTURES 3   // combined image sampler[texture capacity]: the scene's textures
// Image-based lighting (written when the environment changes, never per frame):
#define SL_BINDING_ENVIRONMENT 4  // sampler2D: equirectangular radiance, full mip chain
#define SL_BINDING_IRRADIANCE 5   // sampler2D: cosine-weighted mean radiance around n
#define SL_BINDING_PREFILTERED 6  // sampler2D[SL_NDF_COUNT]: prefiltered radiance per NDF
#define SL_BINDING_ALBEDO_LUT 7   // sampler2DArray: directional-albedo tables
// The draw's own material, for the fragment stage of the graphics passes: a dynamic uniform
// buffer over the materials' buffer, bound at offset materialIndex * SL_MATERIAL_STRIDE.
#define SL_BINDING_DRAW_MATERIAL 8

// ---- Environment precomputation (compute shaders), descriptor set 0 ----------------------
#define SL_BINDING_PRECOMPUTE_SOURCE 0  // sampler2D: the environment (prefilter, irradiance)
#define SL_BINDING_PRECOMPUTE_OUTPUT 1  // storage image2D / image2DArray: what is computed
#define SL_PRECOMPUTE_GROUP_SIZE 8      // local size in x and y

// ---- Scene pass, descriptor set 1: only on devices without dynamic indexing of sampler
// arrays (shaders built with SL_CONSTANT_TEXTURE_INDICES), one set per material, bound per
// draw, written at scene load.
#define SL_SET_MATERIAL 1
#define SL_BINDING_MATERIAL_TEXTURES 0  // combined image sampler[SL_SLOT_COUNT], one per slot

// ---- Deferred shading pass (compute; src/render/deferred_pass.hpp), descriptor set 1 -----
// Set 0 is the scene pass's. The pass shades each pixel of the visibility image: it finds the
// triangle there, interpolates its vertices at the pixel and runs the model's fragment code.
#define SL_SET_DEFERRED 1
#define SL_BINDING_VISIBILITY 0          // sampler2D(MS): float(triangle index + 1), 0: none
#define SL_BINDING_DEFERRED_OUTPUT 1     // storage image2D: the HDR scene image
#define SL_BINDING_VERTICES 2            // storage float[]: the scene's vertices (SL_VERTEX_*)
#define SL_BINDING_INDICES 3             // storage uint[]: the scene's triangle indices
#define SL_BINDING_TRIANGLE_MATERIALS 4  // storage uint[]: each triangle's material index
#define SL_BINDING_DISPLAY_OUTPUT 5      // storage rgba8 image2D: the display image (fused output)
// The G-buffer of the fragment-stage shading (DeferredShading::Fragment), rgba32f sampler2Ds:
// the interpolated position and the material index (as a float), the interpolated normal and
// the double-sided flip (-1: flipped), the interpolated vertex colour.
#define SL_BINDING_GBUFFER_POSITION 6
#define SL_BINDING_GBUFFER_NORMAL 7
#define SL_BINDING_GBUFFER_COLOR 8
// uniform GpuMaterial[SL_MAX_UNIFORM_MATERIALS]: the materials, indexed per pixel as a
// uniform array (which CPU devices gather as vectors) by the fragment-stage shading.
#define SL_BINDING_MATERIAL_ARRAY 9
#define SL_MAX_UNIFORM_MATERIALS 128  // 64 KiB of GpuMaterial
#define SL_DEFERRED_GROUP_SIZE 8      // local size in x and y
// The visibility image's IDs at and above SL_MARKER_ID_BASE are light markers (drawn into it
// where the scene has no blended draws): light index and whether on its rim. All IDs are below
// 2^24, exact as the image's floats; scenes with more triangles render forward.
#define SL_MARKER_ID_BASE (16777216u - 2u * SL_MAX_LIGHTS)
#define SL_MARKER_ID(light, rim) (SL_MARKER_ID_BASE + 2u * (light) + ((rim) ? 1u : 0u))
// shadelab::Vertex as 32-bit floats (render/vertex_layout.cpp static_asserts the offsets).
#define SL_VERTEX_FLOATS 16
#define SL_VERTEX_POSITION 0
#define SL_VERTEX_NORMAL 3
#define SL_VERTEX_UV 6
#define SL_VERTEX_TANGENT 8
#define SL_VERTEX_COLOR 12

// ---- Output pass, descriptor set 0 ------------------------------------------------------
#define SL_BINDING_HDR_IMAGE 0  // combined image sampler: the linear HDR scene image

// ---- Vertex attributes --------------------------------------------------------------------
#define SL_ATTRIBUTE_POSITION 0
#define SL_ATTRIBUTE_NORMAL 1
#define SL_ATTRIBUTE_UV 2
#define SL_ATTRIBUTE_TANGENT 3
#define SL_ATTRIBUTE_COLOR 4

// ---- Specialization constants ------------------------------------------------------------
#define SL_SPEC_VIEW 0     // scene pass: which quantity the fragment shader outputs
#define SL_SPEC_NDF 1      // PBR: normal distribution function (SL_NDF_*)
#define SL_SPEC_MASKING 2  // PBR: masking-shadowing term (SL_MASKING_*)
#define SL_SPEC_DIFFUSE 3  // PBR: diffuse term (SL_DIFFUSE_*)
// Size of the texture array: fixed per device (src/render/gpu_textures.cpp), every element
// written, so the shaders index it with a dynamically uniform index and need no descriptor
// indexing. Shaders built with SL_CONSTANT_TEXTURE_INDICES (for devices that cannot index
// sampler arrays dynamically at all) read each material's textures from set 1 instead.
#define SL_SPEC_TEXTURE_CAPACITY 4
#define SL_SPEC_MULTISCATTER 5  // PBR: 1 adds the multiple-scattering lobe (multiscatter.glsl)
// Bit s set: the draw's material may have a map in slot s (SL_SLOT_*). Each pipeline is made
// for the slots its materials use, so that a material without maps samples nothing: CPU
// devices (lavapipe) run both sides of a branch and would pay for every slot's lookup.
#define SL_SPEC_TEXTURE_SLOTS 6
// 0: the frame has no environment, and the pipeline has no environment code (for the same
// reason: CPU devices would evaluate its lookups for every fragment, lit or not).
#define SL_SPEC_ENVIRONMENT 7
// Visibility pass: 1 for the pipeline of alpha-masked materials, which runs the alpha test.
#define SL_SPEC_ALPHA_TEST 8
// Deferred compute pass: 0 writes the HDR image only; 1 + SL_TONEMAP_* also writes each
// pixel's display value (the output pass fused into it, with that tone mapper).
#define SL_SPEC_DISPLAY_OUTPUT 9
// Deferred compute pass with MSAA (SL_DEFERRED_MSAA): the visibility image's samples per
// pixel, at most SL_MAX_VISIBILITY_SAMPLES.
#define SL_SPEC_VISIBILITY_SAMPLES 10
#define SL_MAX_VISIBILITY_SAMPLES 8
#define SL_SPEC_ENCODE_SRGB 0  // output pass: 1 when the target format is UNORM, not SRGB
// Output pass: the tone mapper (SL_TONEMAP_*), one pipeline each, so that CPU devices do not
// evaluate all of them for every pixel.
#define SL_SPEC_TONE_MAPPER 1

// Their values (SL_VIEW_*, SL_NDF_*, SL_MASKING_*, SL_DIFFUSE_*) are generated from the
// shading registry (src/shading/registry.cpp) into shaders/generated/shading_vocabulary.glsl.
#define SL_NDF_COUNT 4  // the registry's NDF rows (static_assert in environment_resources.cpp)
#define SL_MASKING_COUNT 3
#define SL_DIFFUSE_COUNT 2

// ---- Image-based lighting tables ----------------------------------------------------------
// Prefiltered radiance: mip level i of SL_PREFILTER_LEVELS holds roughness a = (i / (L - 1))^2,
// so a fragment reads level sqrt(a) (L - 1). Level 0 is SL_PREFILTER_WIDTH wide.
#define SL_PREFILTER_LEVELS 6
#define SL_PREFILTER_WIDTH 256
#define SL_IRRADIANCE_WIDTH 64
// Directional-albedo tables: SL_ALBEDO_LUT_SIZE^2 texels over (n.v, a), texel i at
// i / (size - 1). Layer 0: the Blinn-Phong model's lobe; then one layer per PBR term choice.
#define SL_ALBEDO_LUT_SIZE 64
#define SL_ALBEDO_LUT_LAYER_BLINN_PHONG 0
#define SL_ALBEDO_LUT_LAYERS (1 + SL_NDF_COUNT * SL_MASKING_COUNT * SL_DIFFUSE_COUNT)
#define SL_ALBEDO_LUT_LAYER(ndf, masking, diffuse) \
    (1 + ((ndf)*SL_MASKING_COUNT + (masking)) * SL_DIFFUSE_COUNT + (diffuse))

// ---- Output pass tone mappers (OutputConstants::toneMapper) ------------------------------
#define SL_TONEMAP_CLAMP 0
#define SL_TONEMAP_REINHARD 1
#define SL_TONEMAP_ACES 2
#define SL_TONEMAP_PBR_NEUTRAL 3

// ---- Limits ------------------------------------------------------------------------------
#define SL_MAX_LIGHTS 1024

// ---- Material texture slots (GpuMaterial::slots) -----------------------------------------
#define SL_SLOT_BASE_COLOR 0
#define SL_SLOT_SPECULAR 1
#define SL_SLOT_EMISSIVE 2
#define SL_SLOT_ROUGHNESS 3
#define SL_SLOT_METALNESS 4
#define SL_SLOT_NORMAL 5
#define SL_SLOT_OCCLUSION 6
#define SL_SLOT_OPACITY 7
#define SL_SLOT_COUNT 8
#define SL_NO_TEXTURE 0xffffffffu  // GpuTextureSlot::info.x of an absent map

#define SL_ALPHA_OPAQUE 0
#define SL_ALPHA_MASK 1
#define SL_ALPHA_BLEND 2

struct FrameUniforms {
    mat4 viewProjection;  // world -> clip; shading happens in world space
    vec4 cameraPosition;  // xyz: camera position in world space
    vec4 ambient;         // rgb: scene ambient light c_ambient
    uint lightCount;      // number of active lights, <= SL_MAX_LIGHTS
    uint reserved0;       // lightCount's 16-byte slot, so that std140 and C++ agree
    uint reserved1;
    uint reserved2;
    vec4 viewport;               // xy: target size in pixels, zw: its reciprocal
    mat4 inverseViewProjection;  // clip -> world, for the skybox's view rays
    // x: 1 when an environment replaces the ambient term, y: its intensity,
    // z, w: cos and sin of its rotation about +Y
    vec4 environment;
};

struct GpuLight {
    vec4 position;  // xyz: world position
    vec4 color;     // rgb: c_light
};

// A material's use of one texture. The coordinate sampled is (dot(u.xy, uv) + u.z,
// dot(v.xy, uv) + v.z): offset + R(rotation) S(scale) uv, precomputed on the host.
struct GpuTextureSlot {
    uvec4 info;  // x: texture array index (SL_NO_TEXTURE: absent), y: channel
    vec4 u;
    vec4 v;
};

struct GpuMaterial {
    vec4 diffuse;             // rgb: Kd (c_diff for Blinn-Phong, c_mat for PBR), a: opacity
    vec4 specular;            // rgb: Ks (c_spec, Blinn-Phong only)
    vec4 emissive;            // rgb: Ke (c_emit)
    float shininess;          // alpha_p (MTL Pr) where there is no roughness map
    float metalness;          // M (MTL Pm, glTF metallicFactor)
    float roughnessFactor;    // multiplies the roughness map's channel
    float normalScale;        // scales the normal map's x and y
    float occlusionStrength;  // 0: the occlusion map has no effect, 1: its full effect
    float alphaCutoff;        // SL_ALPHA_MASK: fragments of lower alpha are discarded
    uint alphaMode;           // SL_ALPHA_*
    uint doubleSided;         // 1: drawn without culling, the normal turned to the viewer
    GpuTextureSlot slots[SL_SLOT_COUNT];
    // To SL_MATERIAL_STRIDE bytes: each material starts at a multiple of 256, the largest
    // minUniformBufferOffsetAlignment the Vulkan specification allows, so that one can be
    // bound as a uniform buffer at its index.
    vec4 padding[3];
};
#define SL_MATERIAL_STRIDE 512

struct DrawConstants {
    uint materialIndex;
    uint firstTriangle;  // the draw's first triangle in the index buffer (visibility pass)
};

// Deferred shading pass push constants: one dispatch per part of a split view.
struct DeferredConstants {
    uvec4 rect;       // xy: the part's first pixel, zw: its size
    vec4 background;  // rgb: the clear colour of pixels without geometry
    uint skybox;      // 1: pixels without geometry show the environment instead
    // With SL_SPEC_DISPLAY_OUTPUT, the output pass's constants (OutputConstants), and
    // SL_DISPLAY_* flags.
    int dividerX;
    float exposureScale;
    uint displayFlags;
};
#define SL_DISPLAY_SWAP_RED_BLUE 1u  // the target stores blue first (B8G8R8A8): swap, then copy
#define SL_DISPLAY_HALF_HDR 2u       // the HDR image is rgba16f: map the radiance as rounded there

// Environment precomputation push constants (one struct for the three compute shaders).
struct PrecomputeConstants {
    uvec4 size;                 // xy: output size in texels, z: sample count, w: source mip level
    float roughness;            // a of the prefiltered level
    float log2TexelSolidAngle;  // log2 of the source's mean texel solid angle at level 0
    float reserved0;            // the struct's size stays a multiple of 16 bytes
    float reserved1;
};

// Output pass push constants. Exposure and tone mapper are push constants, not
// specialization constants: changing them (a panel slider) then needs no pipeline variant
// and no pipeline creation, and the branch on a uniform value costs nothing measurable.
struct OutputConstants {
    int dividerX;         // pixel column of the split-view divider line; -1: none
    uint toneMapper;      // SL_TONEMAP_*
    float exposureScale;  // 2^EV, applied before tone mapping
};

#ifdef __cplusplus
}  // namespace shadelab::gpu
#endif

#endif
