#version 460
// Microfacet PBR (README, "Microfacet PBR"), per fragment in world space:
// L_o = c_emit + c_ambient c_mat + sum over lights f_r c_light (n.l)+,
// f_r = L_diffuse + D F G / (4 (n.v)+ (n.l)+).
// The same shader serves "pbr" (the README's fixed terms: Blinn-Phong D, Cook-Torrance G, Lambert
// diffuse) and "pbr-custom": the terms are specialization constants, so each pipeline is
// compiled with only its own terms and no fragment branches on the choice.
#include "fragment_common.glsl"
#include "generated/pbr_terms.glsl"
#include "environment.glsl"
#include "multiscatter.glsl"

// pbr-custom's multiple-scattering compensation (multiscatter.glsl): 1 adds its lobe.
layout(constant_id = SL_SPEC_MULTISCATTER) const uint kMultiscatter = 0u;
const uint kAlbedoLayer = SL_ALBEDO_LUT_LAYER(kNdf, kMasking, kDiffuse);

// Light i's contribution to L_o, and the terms the debug views show.
struct LightTerms {
    vec3 diffuse;   // L_diffuse c_light (n.l)+
    vec3 specular;  // (D F G / (4 (n.v)+ (n.l)+) [+ f_ms F_ms]) c_light (n.l)+
    float d;
    vec3 f;
    float g;
    float nDotL;  // (n.l)+
    float nDotH;  // (n.h)+
    float hDotV;
};

LightTerms evaluateLight(Surface s, MaterialInputs m, uint index) {
    vec3 cMat = m.baseColor;
    float shininess = m.shininess;
    float metalness = m.metalness;
    float a = roughnessFromShininess(shininess);
    vec3 l = lightDirection(s, index);
    vec3 h = halfVector(s, l);
    vec3 cLight = lights[index].color.rgb;
    float nDotL = dot(s.n, l);
    float nDotV = dot(s.n, s.v);
    float nDotH = dot(s.n, h);

    LightTerms t;
    t.nDotL = max(nDotL, 0.0);
    t.nDotH = max(nDotH, 0.0);
    t.hDotV = dot(h, s.v);
    t.d = selectedNdf(nDotH, shininess, a);
    t.f = fresnelSchlick(baseReflectivity(cMat, metalness), t.hDotV);
    t.g = selectedMasking(nDotH, nDotV, nDotL, t.hDotV, a);
    vec3 diffuseBrdf = selectedDiffuse(cMat, t.f, nDotL, nDotV, dot(l, h), a, metalness);
    t.diffuse = diffuseBrdf * cLight * t.nDotL;
    // The specular term D F G / (4 (n.v)+ (n.l)+) is multiplied by (n.l)+, which cancels:
    // what remains, D F G / (4 (n.v)+), needs no epsilon. Where (n.l)+ or (n.v)+ is 0 the
    // README's form is 0 / 0 and the term is 0. As n.v -> 0, G falls at least as fast as n.v
    // for every masking term, so the quotient stays finite; the 1e-20 bound only keeps a
    // denormal n.v (flushed to zero by some GPUs) from dividing zero by zero.
    t.specular = (nDotL > 0.0 && nDotV > 1e-20) ? t.d * t.f * t.g / (4.0 * nDotV) * cLight
                                                 : vec3(0.0);
    if (kMultiscatter != 0u) {
        vec3 f0 = baseReflectivity(cMat, metalness);
        t.specular += multiScatterLobe(kAlbedoLayer, f0, nDotV, nDotL, a) * cLight * t.nDotL;
    }
    return t;
}

// Called by the entry point of every path (fragment_common.glsl), with the fragment's inputs set.
void shadeFragment() {
    Fragment f = fragmentInputs();
    if (writeInputView(f)) {
        return;
    }
    Surface s = f.surface;
    MaterialInputs m = f.material;
    vec3 emissive = m.emissive;
    // L_ambient = c_ambient c_mat, or the environment's light when one is set; the occlusion
    // map's factor multiplies either's diffuse part.
    vec3 ambient = environmentLit()
                       ? environmentPbr(s.n, s.v, m.baseColor, m.metalness, m.shininess,
                                        m.occlusion, kNdf, kMasking, kDiffuse)
                       : frame.ambient.rgb * m.baseColor * m.occlusion;
    if (kMultiscatter != 0u && environmentLit()) {
        ambient += multiScatterEnvironment(kAlbedoLayer, s.n, s.v,
                                           baseReflectivity(m.baseColor, m.metalness),
                                           roughnessFromShininess(m.shininess));
    }
    uint lightCount = frame.lightCount;

    if (kView == SL_VIEW_FINAL) {
        vec3 radiance = emissive + ambient;
        for (uint i = 0u; i < lightCount; ++i) {
            LightTerms t = evaluateLight(s, m, i);
            radiance += t.diffuse + t.specular;
        }
        outColor = vec4(radiance, outputAlpha(f));
        return;
    }

    // Term views: the term for light 0 (zero when no light is active, except F0).
    LightTerms t = LightTerms(vec3(0.0), vec3(0.0), 0.0, vec3(0.0), 0.0, 0.0, 0.0, 0.0);
    if (lightCount > 0u) {
        t = evaluateLight(s, m, 0u);
    }
    vec3 value = vec3(0.0);
    switch (kView) {
        case SL_VIEW_AMBIENT: value = ambient; break;
        case SL_VIEW_EMISSIVE: value = emissive; break;
        case SL_VIEW_DIFFUSE: value = t.diffuse; break;
        case SL_VIEW_SPECULAR: value = t.specular; break;
        case SL_VIEW_N_DOT_L: value = vec3(t.nDotL); break;
        case SL_VIEW_N_DOT_H: value = vec3(t.nDotH); break;
        case SL_VIEW_N_DOT_V: value = vec3(max(dot(s.n, s.v), 0.0)); break;
        case SL_VIEW_H_DOT_V: value = vec3(t.hDotV); break;
        case SL_VIEW_D: value = vec3(t.d); break;
        case SL_VIEW_F: value = t.f; break;
        case SL_VIEW_G: value = vec3(t.g); break;
        case SL_VIEW_F0: value = baseReflectivity(m.baseColor, m.metalness); break;
    }
    outColor = vec4(value, 1.0);
}
