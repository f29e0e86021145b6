#version 460
// Modified (normalised) Blinn-Phong (README), per fragment in world space:
// L_o = c_emit + c_ambient c_diff o (o: the occlusion map's factor)
//       + sum over lights (c_diff / pi + (alpha_p + 2) / 8 (n.h)+^alpha_p c_spec) (n.l)+ c_light
#include "fragment_common.glsl"
#include "environment.glsl"

// Light i's contribution to L_o, split into the parts the debug views show.
struct LightTerms {
    vec3 diffuse;   // c_diff / pi (n.l)+ c_light
    vec3 specular;  // (alpha_p + 2) / 8 (n.h)+^alpha_p (n.l)+ c_spec c_light
    float nDotL;    // (n.l)+
    float nDotH;    // (n.h)+
    float hDotV;
};

LightTerms evaluateLight(Surface s, MaterialInputs m, uint index) {
    vec3 l = lightDirection(s, index);
    vec3 h = halfVector(s, l);
    vec3 cLight = lights[index].color.rgb;
    LightTerms t;
    t.nDotL = max(dot(s.n, l), 0.0);
    t.nDotH = max(dot(s.n, h), 0.0);
    t.hDotV = dot(h, s.v);
    t.diffuse = m.baseColor / PI * t.nDotL * cLight;
    t.specular = blinnPhongSpecularLobe(t.nDotH, m.shininess) * t.nDotL * m.specular * cLight;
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
    // c_ambient c_diff o, or the environment's light when one is set (o multiplies its
    // diffuse part).
    vec3 ambient = environmentLit() ? environmentBlinnPhong(s.n, s.v, m.baseColor, m.specular,
                                                            m.shininess, m.occlusion)
                                    : frame.ambient.rgb * m.baseColor * m.occlusion;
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

    // Term views: the term for light 0 (zero when no light is active).
    LightTerms t = LightTerms(vec3(0.0), vec3(0.0), 0.0, 0.0, 0.0);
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
    }
    outColor = vec4(value, 1.0);
}
