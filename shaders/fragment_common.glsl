// The per-fragment vectors and material inputs every shading model needs: texture maps
// applied, normal mapped, alpha tested (README, "Textures, normal maps and alpha"), and the
// entry point of a model's shader, which calls the model's shadeFragment().
//
// A model's .frag is compiled three ways from the one source (shaders/shader_modules.hpp):
// - as the forward scene pass's fragment shader, its inputs interpolated by the rasteriser;
// - with SL_DEFERRED, as the deferred path's compute shader (README, "Render paths"): the
//   visibility pass stored which triangle covers each pixel, and main() below interpolates
//   that triangle's vertices at the pixel centre (and at its neighbours, for derivatives)
//   into the same inputs before calling shadeFragment(), then stores its outColor;
// - with SL_DEFERRED_UNTEXTURED, that compute shader without texture lookups, for devices that
//   cannot index the texture array per pixel (untextured scenes only);
// - with SL_DEFERRED_FRAGMENT, the deferred path's fragment-stage shading (untextured scenes,
//   CPU devices; README "Render paths"): the fragment shader of a fullscreen draw whose depth
//   test skips the pixels without geometry, reading the inputs the G-buffer pass
//   (visibility.frag) stored instead of interpolating a triangle; it writes outColor;
// - with SL_DEFERRED_MSAA (and SL_DEFERRED_MSAA_UNTEXTURED), the compute shader for a
//   multisampled visibility image: it shades each triangle among a pixel's samples once and
//   averages them, as the forward path's resolve does.
// A model writes its code once, against the inputs below, and every path runs it.
#ifndef FRAGMENT_COMMON_GLSL
#define FRAGMENT_COMMON_GLSL

#ifdef SL_DEFERRED_FRAGMENT
#define SL_DEFERRED
#define SL_NO_TEXTURES
#endif
#ifdef SL_DEFERRED_MSAA_UNTEXTURED
#define SL_DEFERRED_MSAA
#define SL_NO_TEXTURES
#endif
#ifdef SL_DEFERRED_UNTEXTURED
#define SL_DEFERRED
#define SL_NO_TEXTURES
#endif
#ifdef SL_DEFERRED_MSAA
#define SL_DEFERRED
#endif
#if defined(SL_DEFERRED) && !defined(SL_NO_TEXTURES)
// Neighbouring pixels may show different materials: the texture index is not uniform.
#extension GL_EXT_nonuniform_qualifier : require
#endif

#include "scene_interface.glsl"
#include "brdf.glsl"

#ifdef SL_DEFERRED
#include "light_marker.glsl"
#ifndef SL_DEFERRED_FRAGMENT
layout(local_size_x = SL_DEFERRED_GROUP_SIZE, local_size_y = SL_DEFERRED_GROUP_SIZE) in;
#endif
// What the visibility pass wrote, and the scene's geometry to interpolate.
#ifdef SL_DEFERRED_MSAA
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_VISIBILITY) uniform sampler2DMS visibility;
layout(constant_id = SL_SPEC_VISIBILITY_SAMPLES) const uint kVisibilitySamples = 4u;
#else
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_VISIBILITY) uniform sampler2D visibility;
#endif
#ifdef SL_DEFERRED_FRAGMENT
// The depth test is what skips the pixels without geometry: before the shading.
layout(early_fragment_tests) in;
layout(location = 0) out vec4 shadedColor;
// The G-buffer pass's values at this pixel (SL_BINDING_GBUFFER_*), and every material as a
// uniform array: indexed per pixel, CPU devices gather these as vectors, where they load a
// storage buffer lane by lane.
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_GBUFFER_POSITION) uniform sampler2D
    gbufferPosition;
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_GBUFFER_NORMAL) uniform sampler2D gbufferNormal;
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_GBUFFER_COLOR) uniform sampler2D gbufferColor;
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_MATERIAL_ARRAY,
       std140) uniform MaterialArrayBlock {
    GpuMaterial materialArray[SL_MAX_UNIFORM_MATERIALS];
};
float gbufferFlip;  // -1 where the G-buffer pass turned the normal towards the viewer
#else
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_DEFERRED_OUTPUT) writeonly uniform image2D
    hdrOutput;
#endif
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_VERTICES, std430) readonly buffer VertexBlock {
    float vertexData[];
};
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_INDICES, std430) readonly buffer IndexBlock {
    uint indexData[];
};
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_TRIANGLE_MATERIALS,
       std430) readonly buffer TriangleMaterialBlock {
    uint triangleMaterials[];
};
#ifndef SL_DEFERRED_FRAGMENT
layout(set = SL_SET_DEFERRED, binding = SL_BINDING_DISPLAY_OUTPUT,
       rgba8) writeonly uniform image2D displayOutput;
#endif
layout(constant_id = SL_SPEC_DISPLAY_OUTPUT) const uint kDisplayOutput = 0u;
layout(push_constant) uniform DeferredBlock {
    DeferredConstants pass;
};
// The fragment stage's inputs and output, as variables main() sets and reads; with the
// derivatives the fragment stage would compute (the differences to the next pixel right and
// down).
DrawConstants draw;
vec3 inWorldPosition;
vec3 inWorldNormal;
vec2 inUv;
vec4 inTangent;
vec4 inColor;
vec3 positionDx;
vec3 positionDy;
vec2 uvDx;
vec2 uvDy;
vec4 outColor;
#else
layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec4 inColor;

#ifdef SL_VISIBILITY_PASS
vec4 outColor;  // (unused: the visibility pass writes an output of its own)
#else
layout(location = 0) out vec4 outColor;
#endif
#endif

// Screen-space derivatives of the interpolated position and texture coordinate.
vec3 positionDerivativeX() {
#ifdef SL_DEFERRED
    return positionDx;
#else
    return dFdx(inWorldPosition);
#endif
}
vec3 positionDerivativeY() {
#ifdef SL_DEFERRED
    return positionDy;
#else
    return dFdy(inWorldPosition);
#endif
}
vec2 uvDerivativeX() {
#ifdef SL_DEFERRED
    return uvDx;
#else
    return dFdx(inUv);
#endif
}
vec2 uvDerivativeY() {
#ifdef SL_DEFERRED
    return uvDy;
#else
    return dFdy(inUv);
#endif
}

// normalize() of a zero vector is NaN; degenerate inputs (a normal interpolated between
// opposite vertex normals, a light exactly at the fragment) fall back to `fallback`.
vec3 safeNormalize(vec3 v, vec3 fallback) {
    float lengthSquared = dot(v, v);
    return lengthSquared > 1e-30 ? v * inversesqrt(lengthSquared) : fallback;
}

// World-space shading frame of this fragment.
struct Surface {
    vec3 position;
    vec3 n;  // unit shading normal (after normal mapping)
    vec3 v;  // unit direction towards the camera
};

// The material at this fragment, texture maps applied.
struct MaterialInputs {
    vec3 baseColor;   // c_diff (Blinn-Phong) / c_mat (PBR)
    vec3 specular;    // c_spec
    vec3 emissive;    // c_emit
    float shininess;  // alpha_p
    float metalness;  // M
    float occlusion;  // multiplies the ambient term
    float alpha;      // opacity
};

struct Fragment {
    Surface surface;
    MaterialInputs material;
    vec3 geometricNormal;  // unit interpolated vertex normal, turned to the viewer (back faces)
    vec3 tangent;          // unit T of the tangent frame (0 where there is none)
    vec3 bitangent;        // unit B: the direction of decreasing v (the map's green axis)
};

// The material being shaded: the draw's (forward and visibility passes), or the pixel's
// triangle's (deferred compute pass, which sets draw.materialIndex per pixel).
GpuMaterial currentMaterial() {
#if defined(SL_DEFERRED_FRAGMENT)
    return materialArray[draw.materialIndex];
#elif defined(SL_DEFERRED)
    return materials[draw.materialIndex];
#else
    return drawMaterial;
#endif
}

bool hasMap(uint slot, GpuMaterial m) {
#ifdef SL_NO_TEXTURES
    return false;
#else
    return (kTextureSlots & (1u << slot)) != 0u && m.slots[slot].info.x != SL_NO_TEXTURE;
#endif
}

// The slot's texture coordinate: offset + R S uv, as rows of an affine map.
vec2 slotUv(GpuTextureSlot slot) {
    return vec2(dot(slot.u.xy, inUv) + slot.u.z, dot(slot.v.xy, inUv) + slot.v.z);
}

#ifdef SL_DEFERRED
// The derivative of slotUv() along a screen axis, from that of uv (the map is affine).
vec2 slotUvDerivative(GpuTextureSlot slot, vec2 duv) {
    return vec2(dot(slot.u.xy, duv), dot(slot.v.xy, duv));
}
#endif

// The texture of slot `slot` (array element `index`) at `uv`. Without dynamic indexing of
// sampler arrays, the material's own set holds it at element `slot`, selected by a switch
// over constants; `slot` is a constant at every call, so the compiler keeps one case.
vec4 textureAt(uint slot, uint index, vec2 uv) {
#if defined(SL_NO_TEXTURES)
    return vec4(0.0);
#elif defined(SL_CONSTANT_TEXTURE_INDICES)
#define SL_SLOT_CASE(i) \
    case i:             \
        return texture(slotTextures[i], uv);
    switch (slot) {
        SL_SLOT_CASE(0) SL_SLOT_CASE(1) SL_SLOT_CASE(2) SL_SLOT_CASE(3)
        SL_SLOT_CASE(4) SL_SLOT_CASE(5) SL_SLOT_CASE(6) SL_SLOT_CASE(7)
    }
    return vec4(0.0);
#else
    return texture(textures[index], uv);
#endif
}

// Slot `slot`'s texel, or `absent` without a map. The material index is uniform per draw,
// so the branch is too and the implicit derivatives stay defined.
vec4 sampleSlot(uint slot, GpuMaterial m, vec4 absent) {
    if (!hasMap(slot, m)) {
        return absent;
    }
    GpuTextureSlot t = m.slots[slot];
#if defined(SL_DEFERRED) && !defined(SL_NO_TEXTURES)
    // No implicit derivatives in a compute shader: the level of detail comes from the
    // interpolated ones, as the fragment stage's would.
    return textureGrad(textures[nonuniformEXT(t.info.x)], slotUv(t),
                       slotUvDerivative(t, uvDx), slotUvDerivative(t, uvDy));
#else
    return textureAt(slot, t.info.x, slotUv(t));
#endif
}

float channel(vec4 texel, uint slot, GpuMaterial m) {
    return texel[m.slots[slot].info.y];
}

// alpha_p for roughness r: a = r^2 and a = sqrt(2 / (alpha_p + 2)) give alpha_p = 2 / r^4 - 2;
// r^4 is bounded below as roughnessFromShininess() bounds a (a >= 1e-3).
float shininessFromRoughness(float r) {
    float r2 = r * r;
    return 2.0 / max(r2 * r2, 1e-6) - 2.0;
}

// Tangent T and bitangent B (the map's +y, towards decreasing v) at this fragment: from the
// vertex tangent (w: handedness) where the mesh has one, else from the screen-space
// derivatives of position and uv (the surface gradients of u and -v), which follow mirrored
// UVs by construction.
void tangentFrame(vec3 n, vec3 dpdx, vec3 dpdy, out vec3 t, out vec3 b) {
    if (dot(inTangent.xyz, inTangent.xyz) > 0.0) {
        t = safeNormalize(inTangent.xyz - n * dot(n, inTangent.xyz), vec3(0.0));
        b = (inTangent.w < 0.0 ? -1.0 : 1.0) * cross(n, t);
        return;
    }
    // grad u = (dpyPerp du/dx + dpxPerp du/dy) / det with det = dpdx . dpyPerp, whose sign
    // depends on how the screen axes lie against n (the framebuffer's y runs down); only
    // the sign is needed before normalising.
    vec2 duvdx = uvDerivativeX();
    vec2 duvdy = uvDerivativeY();
    vec3 dpyPerp = cross(dpdy, n);
    vec3 dpxPerp = cross(n, dpdx);
    float orientation = dot(dpdx, dpyPerp) < 0.0 ? -1.0 : 1.0;
    t = orientation * safeNormalize(dpyPerp * duvdx.x + dpxPerp * duvdy.x, vec3(0.0));
    b = -orientation * safeNormalize(dpyPerp * duvdx.y + dpxPerp * duvdy.y, vec3(0.0));
}

// Double-sided: where the viewer (unit v) is on the other side of the face than the unit
// vertex normal n, the normal turns towards the viewer. The face normal's sign cancels, so
// this does not depend on the winding (OBJ files do not agree on one).
bool facesAway(GpuMaterial m, vec3 n, vec3 v, vec3 dpdx, vec3 dpdy) {
    vec3 face = cross(dpdx, dpdy);
    return m.doubleSided != 0u && dot(face, v) * dot(face, n) < 0.0;
}

// Everything the models shade with. Discards alpha-masked fragments (after every texture
// lookup and derivative, which must not follow a discard).
Fragment fragmentInputs() {
    GpuMaterial m = currentMaterial();
    vec4 baseTexel = sampleSlot(SL_SLOT_BASE_COLOR, m, vec4(1.0));
    vec4 specularTexel = sampleSlot(SL_SLOT_SPECULAR, m, vec4(1.0));
    vec4 emissiveTexel = sampleSlot(SL_SLOT_EMISSIVE, m, vec4(1.0));
    vec4 roughnessTexel = sampleSlot(SL_SLOT_ROUGHNESS, m, vec4(1.0));
    vec4 metalnessTexel = sampleSlot(SL_SLOT_METALNESS, m, vec4(1.0));
    vec4 normalTexel = sampleSlot(SL_SLOT_NORMAL, m, vec4(0.5, 0.5, 1.0, 1.0));
    vec4 occlusionTexel = sampleSlot(SL_SLOT_OCCLUSION, m, vec4(1.0));
    vec4 opacityTexel = sampleSlot(SL_SLOT_OPACITY, m, vec4(1.0));
    vec3 dpdx = positionDerivativeX();
    vec3 dpdy = positionDerivativeY();

    Fragment f;
    f.surface.position = inWorldPosition;
    vec3 n = safeNormalize(inWorldNormal, vec3(0.0, 1.0, 0.0));
    vec3 v = safeNormalize(frame.cameraPosition.xyz - inWorldPosition, n);
#ifdef SL_DEFERRED_FRAGMENT
    bool flip = gbufferFlip < 0.0;  // (as the G-buffer pass found it with facesAway())
#else
    bool flip = facesAway(m, n, v, dpdx, dpdy);
#endif

    // The frame is needed by normal maps and the views of it only.
    if ((kTextureSlots & (1u << SL_SLOT_NORMAL)) != 0u || kView == SL_VIEW_TANGENT ||
        kView == SL_VIEW_BITANGENT) {
        tangentFrame(n, dpdx, dpdy, f.tangent, f.bitangent);
    } else {
        f.tangent = vec3(0.0);
        f.bitangent = vec3(0.0);
    }
    vec3 shadingNormal = n;
    if (hasMap(SL_SLOT_NORMAL, m)) {
        vec3 t = normalTexel.xyz * 2.0 - 1.0;
        t.xy *= m.normalScale;
        shadingNormal = safeNormalize(f.tangent * t.x + f.bitangent * t.y + n * t.z, n);
    }
    float side = flip ? -1.0 : 1.0;
    f.geometricNormal = side * n;
    f.tangent *= side;
    f.bitangent *= side;
    f.surface.n = side * shadingNormal;
    f.surface.v = safeNormalize(frame.cameraPosition.xyz - inWorldPosition, f.surface.n);

    MaterialInputs mat;
    mat.baseColor = m.diffuse.rgb * baseTexel.rgb * inColor.rgb;
    mat.specular = m.specular.rgb * specularTexel.rgb;
    mat.emissive = m.emissive.rgb * emissiveTexel.rgb;
    mat.shininess = hasMap(SL_SLOT_ROUGHNESS, m)
                        ? shininessFromRoughness(channel(roughnessTexel, SL_SLOT_ROUGHNESS, m) *
                                                 m.roughnessFactor)
                        : m.shininess;
    mat.metalness = m.metalness * channel(metalnessTexel, SL_SLOT_METALNESS, m);
    mat.occlusion = 1.0 + m.occlusionStrength * (channel(occlusionTexel, SL_SLOT_OCCLUSION, m) - 1.0);
    mat.alpha = m.diffuse.a * baseTexel.a * inColor.a *
                channel(opacityTexel, SL_SLOT_OPACITY, m);
    f.material = mat;

#ifndef SL_DEFERRED
    // (The deferred path's visibility pass ran this test: what it stored passed it.)
    if (m.alphaMode == SL_ALPHA_MASK && mat.alpha < m.alphaCutoff) {
        discard;
    }
#endif
    return f;
}

// The alpha the final view writes: blended materials blend by their opacity (straight alpha,
// see the blend state); everything else, and every debug view, is opaque.
float outputAlpha(Fragment f) {
    return currentMaterial().alphaMode == SL_ALPHA_BLEND ? f.material.alpha : 1.0;
}

// Unit direction towards light `index` (pointing *towards* the light, as the README's l).
vec3 lightDirection(Surface s, uint index) {
    return safeNormalize(lights[index].position.xyz - s.position, s.n);
}

// Unit half vector of l and v; for l = -v (undefined) it falls back to n.
vec3 halfVector(Surface s, vec3 l) {
    return safeNormalize(l + s.v, s.n);
}

// Views shared by all models: the world-space vectors n, v, l, h of the README and the material
// inputs. `handled` is false for any other view, which the model's shader then writes.
bool writeInputView(Fragment f) {
    Surface s = f.surface;
    MaterialInputs mat = f.material;
    vec3 l = frame.lightCount > 0u ? lightDirection(s, 0u) : vec3(0.0);
    switch (kView) {
        case SL_VIEW_NORMAL:
            outColor = vec4(s.n, 1.0);
            return true;
        case SL_VIEW_VIEW_DIR:
            outColor = vec4(s.v, 1.0);
            return true;
        case SL_VIEW_LIGHT_DIR:
            outColor = vec4(l, 1.0);
            return true;
        case SL_VIEW_POSITION:
            outColor = vec4(s.position, 1.0);
            return true;
        case SL_VIEW_HALF_DIR:
            outColor = vec4(frame.lightCount > 0u ? halfVector(s, l) : vec3(0.0), 1.0);
            return true;
        case SL_VIEW_UV:
            outColor = vec4(inUv, 0.0, 1.0);
            return true;
        case SL_VIEW_BASE_COLOR:
            outColor = vec4(mat.baseColor, 1.0);
            return true;
        case SL_VIEW_METALNESS:
            outColor = vec4(vec3(mat.metalness), 1.0);
            return true;
        case SL_VIEW_ROUGHNESS:
            outColor = vec4(vec3(roughnessFromShininess(mat.shininess)), 1.0);
            return true;
        case SL_VIEW_SHININESS:
            outColor = vec4(vec3(mat.shininess), 1.0);
            return true;
        case SL_VIEW_OCCLUSION:
            outColor = vec4(vec3(mat.occlusion), 1.0);
            return true;
        case SL_VIEW_ALPHA:
            outColor = vec4(vec3(mat.alpha), 1.0);
            return true;
        case SL_VIEW_TANGENT:
            outColor = vec4(f.tangent, 1.0);
            return true;
        case SL_VIEW_BITANGENT:
            outColor = vec4(f.bitangent, 1.0);
            return true;
        case SL_VIEW_GEOMETRIC_NORMAL:
            outColor = vec4(f.geometricNormal, 1.0);
            return true;
    }
    return false;
}

// The model's shading of this fragment, which writes outColor (the model's .frag defines it).
void shadeFragment();

#if defined(SL_DEFERRED)
#include "environment.glsl"
#include "display_mapping.glsl"

// The pixel's radiance into the HDR image and, when the output pass is fused into this one,
// its display value (sRGB-encoded here: the display image is UNORM) into the display image,
// mapped from the radiance as the HDR image holds it, as the output pass would read it.
void storePixel(ivec2 pixel, vec4 radiance) {
#ifdef SL_DEFERRED_FRAGMENT
    // (The fullscreen draw writes no display image: the output pass follows it.)
    shadedColor = radiance;
#else
    imageStore(hdrOutput, pixel, radiance);
    if (kDisplayOutput != 0u) {
        vec3 stored = radiance.rgb;
        if ((pass.displayFlags & SL_DISPLAY_HALF_HDR) != 0u) {
            stored = vec3(unpackHalf2x16(packHalf2x16(stored.rg)),
                          unpackHalf2x16(packHalf2x16(vec2(stored.b, 0.0))).x);
        }
        OutputConstants display =
            OutputConstants(pass.dividerX, kDisplayOutput - 1u, pass.exposureScale);
        vec3 value = encodeSrgb(displayValue(stored, pixel.x, display, kDisplayOutput - 1u));
        bool swap = (pass.displayFlags & SL_DISPLAY_SWAP_RED_BLUE) != 0u;
        imageStore(displayOutput, pixel, vec4(swap ? value.bgr : value, 1.0));
    }
#endif
}

// The weights b (summing to 1) of triangle (p0, p1, p2) at the pixel whose normalized device
// coordinates are `ndc`: the perspective-correct weights the rasteriser interpolates with.
// Clip coordinates are linear in b, so sum b_i (x_i, y_i, w_i) = t (ndc, 1) for some t:
// b is proportional to M^-1 (ndc, 1), M's columns the vertices' clip x, y, w. This holds for
// vertices behind the camera too (homogeneous rasterisation), where dividing by w would not.
vec3 pixelBarycentrics(mat3 inverseClip, vec2 ndc) {
    vec3 b = inverseClip * vec3(ndc, 1.0);
    return b / (b.x + b.y + b.z);
}

// A framebuffer point's normalized device coordinates. The scene pass flips Y with a negative
// viewport height: framebuffer row 0 is NDC y = 1.
vec2 framebufferNdc(vec2 framebufferPoint) {
    return vec2(framebufferPoint.x * frame.viewport.z * 2.0 - 1.0,
                1.0 - framebufferPoint.y * frame.viewport.w * 2.0);
}

vec3 vertexVec3(uint vertex, uint offset) {
    uint base = vertex * SL_VERTEX_FLOATS + offset;
    return vec3(vertexData[base], vertexData[base + 1u], vertexData[base + 2u]);
}
vec4 vertexVec4(uint vertex, uint offset) {
    uint base = vertex * SL_VERTEX_FLOATS + offset;
    return vec4(vertexData[base], vertexData[base + 1u], vertexData[base + 2u],
                vertexData[base + 3u]);
}
vec2 vertexVec2(uint vertex, uint offset) {
    uint base = vertex * SL_VERTEX_FLOATS + offset;
    return vec2(vertexData[base], vertexData[base + 1u]);
}

// Sets the fragment inputs of triangle `triangle` at framebuffer pixel `pixel`.
void interpolateTriangle(uint triangle, ivec2 pixel) {
    uint i0 = indexData[3u * triangle];
    uint i1 = indexData[3u * triangle + 1u];
    uint i2 = indexData[3u * triangle + 2u];
    vec3 p0 = vertexVec3(i0, SL_VERTEX_POSITION);
    vec3 p1 = vertexVec3(i1, SL_VERTEX_POSITION);
    vec3 p2 = vertexVec3(i2, SL_VERTEX_POSITION);
    vec4 c0 = frame.viewProjection * vec4(p0, 1.0);
    vec4 c1 = frame.viewProjection * vec4(p1, 1.0);
    vec4 c2 = frame.viewProjection * vec4(p2, 1.0);
    // Not singular: the rasteriser drew the triangle, so it is not seen edge-on.
    mat3 inverseClip = inverse(mat3(c0.xyw, c1.xyw, c2.xyw));
    vec2 centre = vec2(pixel) + 0.5;
    vec3 b = pixelBarycentrics(inverseClip, framebufferNdc(centre));
    // The derivatives as the fragment stage's fine ones: the differences to the neighbours.
    vec3 bx = pixelBarycentrics(inverseClip, framebufferNdc(centre + vec2(1.0, 0.0))) - b;
    vec3 by = pixelBarycentrics(inverseClip, framebufferNdc(centre + vec2(0.0, 1.0))) - b;

    inWorldPosition = b.x * p0 + b.y * p1 + b.z * p2;
    positionDx = bx.x * p0 + bx.y * p1 + bx.z * p2;
    positionDy = by.x * p0 + by.y * p1 + by.z * p2;
    inWorldNormal = b.x * vertexVec3(i0, SL_VERTEX_NORMAL) + b.y * vertexVec3(i1, SL_VERTEX_NORMAL) +
                    b.z * vertexVec3(i2, SL_VERTEX_NORMAL);
    vec2 uv0 = vertexVec2(i0, SL_VERTEX_UV);
    vec2 uv1 = vertexVec2(i1, SL_VERTEX_UV);
    vec2 uv2 = vertexVec2(i2, SL_VERTEX_UV);
    inUv = b.x * uv0 + b.y * uv1 + b.z * uv2;
    uvDx = bx.x * uv0 + bx.y * uv1 + bx.z * uv2;
    uvDy = by.x * uv0 + by.y * uv1 + by.z * uv2;
    inTangent = b.x * vertexVec4(i0, SL_VERTEX_TANGENT) + b.y * vertexVec4(i1, SL_VERTEX_TANGENT) +
                b.z * vertexVec4(i2, SL_VERTEX_TANGENT);
    inColor = b.x * vertexVec4(i0, SL_VERTEX_COLOR) + b.y * vertexVec4(i1, SL_VERTEX_COLOR) +
              b.z * vertexVec4(i2, SL_VERTEX_COLOR);
}

// The radiance of what the visibility pass stored at `pixel` (`id`: triangle + 1, 0: none, or
// a light marker's SL_MARKER_ID).
vec4 shadeVisible(uint id, ivec2 pixel) {
    if (id == 0u) {
        // As the forward path's clear and skybox: alpha 0 marks pixels without geometry.
        vec4 background = vec4(pass.background.rgb, 0.0);
        if (pass.skybox != 0u) {
            // The direction skybox.frag computes.
            vec2 ndc = framebufferNdc(vec2(pixel) + 0.5);
            vec4 point = frame.inverseViewProjection * vec4(ndc, 0.5, 1.0);
            vec3 direction = normalize(point.xyz / point.w - frame.cameraPosition.xyz);
            background = vec4(environmentRadiance(direction), 0.0);
        }
        return background;
    }
    if (id >= SL_MARKER_ID_BASE) {
        // A light marker, coloured as light_marker.frag colours it on the forward path.
        uint marker = id - SL_MARKER_ID_BASE;
        vec3 hue = markerHue(lights[marker >> 1u].color.rgb);
        return vec4(markerColor(hue, (marker & 1u) != 0u), 1.0);
    }
    uint triangle = id - 1u;
    draw.materialIndex = triangleMaterials[triangle];
    draw.firstTriangle = 0u;
    interpolateTriangle(triangle, pixel);
    shadeFragment();
    return outColor;
}

#ifdef SL_DEFERRED_FRAGMENT
void main() {
    // Only pixels with geometry get here: the draw's depth test failed the others, which
    // the clear (and the skybox drawn before) fill as the forward path does.
    ivec2 pixel = ivec2(gl_FragCoord.xy);
    vec4 position = texelFetch(gbufferPosition, pixel, 0);
    vec4 normal = texelFetch(gbufferNormal, pixel, 0);
    draw.materialIndex = uint(position.w);
    draw.firstTriangle = 0u;
    inWorldPosition = position.xyz;
    inWorldNormal = normal.xyz;
    gbufferFlip = normal.w;
    inColor = texelFetch(gbufferColor, pixel, 0);
    // Untextured scenes, and no view of the texture coordinate or tangent frame
    // (Renderer::deferredShadingFor): these inputs are unused.
    inUv = vec2(0.0);
    inTangent = vec4(0.0);
    positionDx = vec3(0.0);
    positionDy = vec3(0.0);
    uvDx = vec2(0.0);
    uvDy = vec2(0.0);
    shadeFragment();
    storePixel(pixel, outColor);
}
#else
void main() {
    uvec2 local = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(local, pass.rect.zw))) {
        return;
    }
    ivec2 pixel = ivec2(pass.rect.xy + local);
#ifdef SL_DEFERRED_MSAA
    // The forward path's MSAA shades each triangle that covers some of a pixel's samples
    // once, at the pixel centre (no sample-rate shading), stores that value in the samples
    // it covers, and its resolve averages the samples. The same here: each distinct triangle
    // (or none) among the samples is shaded once and weighted by its samples. A pixel inside
    // one triangle is shaded once, and its average (4 c / 4) is exactly the 1x value.
    uint ids[SL_MAX_VISIBILITY_SAMPLES];
    for (uint s = 0u; s < kVisibilitySamples; ++s) {
        ids[s] = uint(texelFetch(visibility, pixel, int(s)).x);
    }
    vec4 sum = vec4(0.0);
    uint remaining = (1u << kVisibilitySamples) - 1u;  // the samples not yet shaded
    // A loop rather than a branch per sample: CPU devices (lavapipe) run both sides of a
    // branch for all pixels of a SIMD group, but leave a loop once all of them are done,
    // after one iteration where none of them is on an edge.
    while (remaining != 0u) {
        uint id = ids[findLSB(remaining)];
        uint same = 0u;
        for (uint j = 0u; j < kVisibilitySamples; ++j) {
            same |= ids[j] == id ? 1u << j : 0u;
        }
        remaining &= ~same;
        sum += float(bitCount(same)) * shadeVisible(id, pixel);
    }
    storePixel(pixel, sum / float(kVisibilitySamples));
#else
    storePixel(pixel, shadeVisible(uint(texelFetch(visibility, pixel, 0).x), pixel));
#endif
}
#endif
#elif !defined(SL_VISIBILITY_PASS)
void main() {
    shadeFragment();
}
#endif

#endif
