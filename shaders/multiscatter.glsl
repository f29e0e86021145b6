// Multiple-scattering energy compensation for the microfacet models (Kulla and Conty,
// "Revisiting Physically Based Shading at Imageworks", SIGGRAPH 2017 course; README,
// "Multiple scattering"). A single-scattering microfacet BRDF loses the light that bounces
// more than once between microfacets: with F = 1 it reflects only E(mu) <= 1 of the light
// arriving from a direction at mu = n.v. The compensation lobe
//   f_ms(v, l) = (1 - E(n.v)) (1 - E(n.l)) / (pi (1 - E_avg)),  E_avg = 2 integral E(mu) mu dmu,
// reflects exactly the missing 1 - E(n.v), and is reciprocal. Coloured by
//   F_ms = F_avg^2 E_avg / (1 - F_avg (1 - E_avg)),  F_avg = F0 + (1 - F0) / 21,
// the energy that survives the bounces when each one reflects F_avg (the cosine-weighted
// average of Schlick's F: 2 integral (1 - mu)^5 mu dmu = 1 / 21).
#ifndef MULTISCATTER_GLSL
#define MULTISCATTER_GLSL

#include "environment.glsl"

// E(mu) at roughness a, from the directional-albedo table `layer` (albedo_lut.comp): A + B.
float singleScatterAlbedo(uint layer, float mu, float a) {
    vec3 terms = albedoTerms(layer, mu, a);
    return terms.x + terms.y;
}

// E_avg at roughness a: the alpha channel of the table's column 0.
float averageSingleScatterAlbedo(uint layer, float a) {
    const float size = float(SL_ALBEDO_LUT_SIZE);
    float y = (clamp(a, 0.0, 1.0) * (size - 1.0) + 0.5) / size;
    return textureLod(albedoLut, vec3(0.5 / size, y, float(layer)), 0.0).a;
}

vec3 multiScatterFresnel(vec3 f0, float eAverage) {
    vec3 fAverage = f0 + (1.0 - f0) / 21.0;
    return fAverage * fAverage * eAverage / (1.0 - fAverage * (1.0 - eAverage));
}

// 1 / (pi (1 - E_avg)); 0 where the table says no energy is lost (E_avg >= 1 within its
// sampling noise), so the lobe then vanishes instead of dividing by zero.
float multiScatterNormalization(float eAverage) {
    float lost = 1.0 - eAverage;
    return lost > 1e-4 ? 1.0 / (PI * lost) : 0.0;
}

// f_ms F_ms for one light (not multiplied by (n.l)+): zero unless n.v and n.l are positive.
vec3 multiScatterLobe(uint layer, vec3 f0, float nDotV, float nDotL, float a) {
    if (nDotV <= 0.0 || nDotL <= 0.0) {
        return vec3(0.0);
    }
    float eAverage = averageSingleScatterAlbedo(layer, a);
    float lostV = max(1.0 - singleScatterAlbedo(layer, nDotV, a), 0.0);
    float lostL = max(1.0 - singleScatterAlbedo(layer, nDotL, a), 0.0);
    return multiScatterFresnel(f0, eAverage) * (lostV * lostL * multiScatterNormalization(eAverage));
}

// The lobe under an environment: integral f_ms F_ms L(l) (n.l)+ dl, with the integral of
// (1 - E(n.l)) L(l) (n.l)+ taken as pi (1 - E_avg) times the irradiance's (1 / pi) integral
// L(l) (n.l)+ dl: exact for a uniform environment (the white furnace), and a cosine-weighted
// blur elsewhere, as the lobe itself is.
vec3 multiScatterEnvironment(uint layer, vec3 n, vec3 v, vec3 f0, float a) {
    float nDotV = dot(n, v);
    if (nDotV <= 0.0) {
        return vec3(0.0);
    }
    float eAverage = averageSingleScatterAlbedo(layer, a);
    float lostV = max(1.0 - singleScatterAlbedo(layer, nDotV, a), 0.0);
    float gate = eAverage < 1.0 - 1e-4 ? 1.0 : 0.0;
    return multiScatterFresnel(f0, eAverage) * (lostV * gate) * environmentIrradiance(n);
}

#endif
