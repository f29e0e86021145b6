// Image-based lighting of the scene shaders: the environment term that replaces the
// specification's constant ambient when an environment is set (split-sum approximation,
// Karis, "Real Shading in Unreal Engine 4", SIGGRAPH 2013 course; see README).
#ifndef ENVIRONMENT_GLSL
#define ENVIRONMENT_GLSL

#include "brdf.glsl"
#include "equirect.glsl"
#include "scene_interface.glsl"

layout(set = 0, binding = SL_BINDING_ENVIRONMENT) uniform sampler2D environmentMap;
layout(set = 0, binding = SL_BINDING_IRRADIANCE) uniform sampler2D irradianceMap;
layout(set = 0, binding = SL_BINDING_PREFILTERED) uniform sampler2D prefilteredMaps[SL_NDF_COUNT];
layout(set = 0, binding = SL_BINDING_ALBEDO_LUT) uniform sampler2DArray albedoLut;

// Pipelines for frames without an environment are made with kEnvironment = 0, which removes
// the environment term; the frame's flag still decides where the constant is 1 (the default).
layout(constant_id = SL_SPEC_ENVIRONMENT) const uint kEnvironment = 1u;

bool environmentLit() {
    return kEnvironment != 0u && frame.environment.x != 0.0;
}

// World direction -> the map's frame (the environment turned about +Y).
vec3 toEnvironmentFrame(vec3 d) {
    float c = frame.environment.z;
    float s = frame.environment.w;
    return vec3(c * d.x + s * d.z, d.y, -s * d.x + c * d.z);
}

vec2 environmentUv(vec3 worldDirection) {
    return equirectUv(toEnvironmentFrame(worldDirection));
}

// Radiance arriving from `worldDirection` (the skybox).
vec3 environmentRadiance(vec3 worldDirection) {
    return frame.environment.y * textureLod(environmentMap, environmentUv(worldDirection), 0.0).rgb;
}

// (1 / pi) integral L(l) (n.l)+ dl: the radiance a white Lambertian surface reflects.
vec3 environmentIrradiance(vec3 n) {
    return frame.environment.y * textureLod(irradianceMap, environmentUv(n), 0.0).rgb;
}

// Radiance around the mirror direction r, prefiltered with NDF `ndf` at roughness a.
vec3 prefilteredRadiance(uint ndf, vec3 r, float a) {
    float level = sqrt(clamp(a, 0.0, 1.0)) * float(SL_PREFILTER_LEVELS - 1);
    return frame.environment.y * textureLod(prefilteredMaps[ndf], environmentUv(r), level).rgb;
}

// (A, B, C) of the directional-albedo table `layer` (see albedo_lut.comp). Texel i holds
// the value at i / (size - 1): the texture coordinate of x is (x (size - 1) + 0.5) / size.
vec3 albedoTerms(uint layer, float nDotV, float a) {
    const float size = float(SL_ALBEDO_LUT_SIZE);
    vec2 x = clamp(vec2(nDotV, a), 0.0, 1.0);
    return textureLod(albedoLut, vec3((x * (size - 1.0) + 0.5) / size, float(layer)), 0.0).rgb;
}

// Where the prefiltered radiance is read: the mirror direction r for smooth surfaces, moving
// towards n as the lobe widens. A rough lobe seen at an angle is not centred on r (its peak
// leans towards n; the n = v = r prefilter cannot know v), and reading at r alone makes a
// small bright source in the mirror direction too bright. The blend is Lagarde and de
// Rousiers' fit, "Moving Frostbite to Physically Based Rendering", SIGGRAPH 2014 (for GGX;
// used for every NDF here, whose lobes have the same width at the same a).
vec3 dominantDirection(vec3 n, vec3 r, float a) {
    float smoothness = clamp(1.0 - a, 0.0, 1.0);
    float blend = smoothness * (sqrt(smoothness) + a);
    return normalize(mix(n, r, blend));
}

// The microfacet models' environment term: F0 A + B times the prefiltered radiance around
// the lobe's dominant direction, plus the diffuse lobe's factor times the irradiance, which
// `occlusion` (the occlusion map's factor, as for the constant ambient) multiplies.
vec3 environmentPbr(vec3 n, vec3 v, vec3 cMat, float metalness, float shininess, float occlusion,
                    uint ndf, uint masking, uint diffuseTerm) {
    float a = roughnessFromShininess(shininess);
    float nDotV = max(dot(n, v), 0.0);
    vec3 terms = albedoTerms(SL_ALBEDO_LUT_LAYER(ndf, masking, diffuseTerm), nDotV, a);
    vec3 f0 = baseReflectivity(cMat, metalness);
    vec3 specular =
        prefilteredRadiance(ndf, dominantDirection(n, reflect(-v, n), a), a) * (f0 * terms.x + terms.y);
    vec3 diffuseFactor = cMat * (1.0 - metalness) * terms.z;
    if (diffuseTerm == SL_DIFFUSE_LAMBERT) {
        diffuseFactor *= 1.0 - f0;
    }
    return specular + occlusion * diffuseFactor * environmentIrradiance(n);
}

// The modified Blinn-Phong model's: c_diff times the irradiance (times `occlusion`), and its
// own lobe, whose half vectors follow the Blinn-Phong NDF of the same exponent.
vec3 environmentBlinnPhong(vec3 n, vec3 v, vec3 cDiff, vec3 cSpec, float shininess,
                           float occlusion) {
    float a = roughnessFromShininess(shininess);
    float lobe = albedoTerms(SL_ALBEDO_LUT_LAYER_BLINN_PHONG, max(dot(n, v), 0.0), a).x;
    return occlusion * cDiff * environmentIrradiance(n) +
           cSpec * lobe *
               prefilteredRadiance(SL_NDF_BLINN_PHONG, dominantDirection(n, reflect(-v, n), a), a);
}

#endif
