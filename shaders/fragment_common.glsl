// Fragment-stage inputs and the per-fragment vectors and material inputs every shading model
// needs: texture maps applied, normal mapped, alpha tested (README, "Textures, normal maps and
// alpha").
#ifndef FRAGMENT_COMMON_GLSL
#define FRAGMENT_COMMON_GLSL

#include "scene_interface.glsl"
#include "brdf.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;
layout(location = 2) in vec2 inUv;
layout(location = 3) in vec4 inTangent;
layout(location = 4) in vec4 inColor;

layout(location = 0) out vec4 outColor;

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

bool hasMap(uint slot, GpuMaterial m) {
    return (kTextureSlots & (1u << slot)) != 0u && m.slots[slot].info.x != SL_NO_TEXTURE;
}

// The slot's texture coordinate: offset + R S uv, as rows of an affine map.
vec2 slotUv(GpuTextureSlot slot) {
    return vec2(dot(slot.u.xy, inUv) + slot.u.z, dot(slot.v.xy, inUv) + slot.v.z);
}

// The texture of slot `slot` (array element `index`) at `uv`. Without dynamic indexing of
// sampler arrays, the material's own set holds it at element `slot`, selected by a switch
// over constants; `slot` is a constant at every call, so the compiler keeps one case.
vec4 textureAt(uint slot, uint index, vec2 uv) {
#ifdef SL_CONSTANT_TEXTURE_INDICES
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
    return textureAt(slot, t.info.x, slotUv(t));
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
    vec2 duvdx = dFdx(inUv);
    vec2 duvdy = dFdy(inUv);
    vec3 dpyPerp = cross(dpdy, n);
    vec3 dpxPerp = cross(n, dpdx);
    float orientation = dot(dpdx, dpyPerp) < 0.0 ? -1.0 : 1.0;
    t = orientation * safeNormalize(dpyPerp * duvdx.x + dpxPerp * duvdy.x, vec3(0.0));
    b = -orientation * safeNormalize(dpyPerp * duvdx.y + dpxPerp * duvdy.y, vec3(0.0));
}

// Everything the models shade with. Discards alpha-masked fragments (after every texture
// lookup and derivative, which must not follow a discard).
Fragment fragmentInputs() {
    GpuMaterial m = materials[draw.materialIndex];
    vec4 baseTexel = sampleSlot(SL_SLOT_BASE_COLOR, m, vec4(1.0));
    vec4 specularTexel = sampleSlot(SL_SLOT_SPECULAR, m, vec4(1.0));
    vec4 emissiveTexel = sampleSlot(SL_SLOT_EMISSIVE, m, vec4(1.0));
    vec4 roughnessTexel = sampleSlot(SL_SLOT_ROUGHNESS, m, vec4(1.0));
    vec4 metalnessTexel = sampleSlot(SL_SLOT_METALNESS, m, vec4(1.0));
    vec4 normalTexel = sampleSlot(SL_SLOT_NORMAL, m, vec4(0.5, 0.5, 1.0, 1.0));
    vec4 occlusionTexel = sampleSlot(SL_SLOT_OCCLUSION, m, vec4(1.0));
    vec4 opacityTexel = sampleSlot(SL_SLOT_OPACITY, m, vec4(1.0));
    vec3 dpdx = dFdx(inWorldPosition);
    vec3 dpdy = dFdy(inWorldPosition);

    Fragment f;
    f.surface.position = inWorldPosition;
    vec3 n = safeNormalize(inWorldNormal, vec3(0.0, 1.0, 0.0));
    vec3 v = safeNormalize(frame.cameraPosition.xyz - inWorldPosition, n);
    // Double-sided: where the viewer is on the other side of the face than the vertex
    // normal, the normal turns towards the viewer. The face normal's sign cancels, so this
    // does not depend on the winding (OBJ files do not agree on one).
    vec3 face = cross(dpdx, dpdy);
    bool flip = m.doubleSided != 0u && dot(face, v) * dot(face, n) < 0.0;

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

    if (m.alphaMode == SL_ALPHA_MASK && mat.alpha < m.alphaCutoff) {
        discard;
    }
    return f;
}

// The alpha the final view writes: blended materials blend by their opacity (straight alpha,
// see the blend state); everything else, and every debug view, is opaque.
float outputAlpha(Fragment f) {
    return materials[draw.materialIndex].alphaMode == SL_ALPHA_BLEND ? f.material.alpha : 1.0;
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

#endif
