// The terms of the shading models, one function each, written as the README's equations
// ("Shading models", "Custom PBR model") and those of the papers it cites. Dot products passed in are the raw
// (unclamped) values unless the name says "clamped"; every function is finite for every
// finite input (checked by the GPU tests against the double-precision reference in
// src/shading/).
#ifndef BRDF_GLSL
#define BRDF_GLSL

const float PI = 3.14159265358979323846;

// (x)+^e with the convention 0^0 = 1. GLSL leaves pow(0, e) undefined for e <= 0.
float powClamped(float x, float e) {
    return x > 0.0 ? pow(x, e) : (e == 0.0 ? 1.0 : 0.0);
}

// ---- Modified Blinn-Phong (README, Hoffman 2010) --------------------------------------

// (alpha_p + 2) / 8 * (n.h)+^alpha_p: the normalised specular lobe.
float blinnPhongSpecularLobe(float nDotH, float shininess) {
    return (shininess + 2.0) / 8.0 * powClamped(nDotH, shininess);
}

// ---- Microfacet PBR (README) ---------------------------------------------------------------

// F0 = (1 - M) [0.04, 0.04, 0.04] + M c_mat.
vec3 baseReflectivity(vec3 cMat, float metalness) {
    return mix(vec3(0.04), cMat, metalness);
}

// Schlick: F = F0 + (1 - F0) (1 - h.v)^5. h.v of a half vector lies in [0, 1]; the clamp
// only absorbs rounding.
vec3 fresnelSchlick(vec3 f0, float hDotV) {
    float m = 1.0 - clamp(hDotV, 0.0, 1.0);
    float m2 = m * m;
    return f0 + (1.0 - f0) * (m2 * m2 * m);
}

// Blinn-Phong NDF: D = (alpha_p + 2) / (2 pi) (n.h)+^alpha_p.
float ndfBlinnPhong(float nDotH, float shininess) {
    return (shininess + 2.0) / (2.0 * PI) * powClamped(nDotH, shininess);
}

// Roughness a of the Blinn-Phong / Beckmann correspondence (Walter et al. 2007):
// a = sqrt(2 / (alpha_p + 2)). Clamped below at 1e-3 (alpha_p ~ 2e6): sharper lobes are
// below float resolution, and a -> 0 would make GGX and Beckmann divide zero by zero. The
// double-precision reference (roughnessFromShininess in src/shading/terms.cpp) needs and has
// no clamp; the two differ only above alpha_p = 2e6, beyond every shininess the GPU tests use.
float roughnessFromShininess(float shininess) {
    return max(sqrt(2.0 / (shininess + 2.0)), 1e-3);
}

// Beckmann: D = exp(((n.h)^2 - 1) / (a^2 (n.h)^2)) / (pi a^2 (n.h)^4), for n.h > 0.
// Evaluated as one exponential of a sum of logarithms, because for small n.h both the
// exponential and (n.h)^4 underflow and their quotient would be 0 / 0. Below n.h = 1e-4
// the exponent is under -1e8 for every a <= 1: D is exactly 0 in float and in double.
float ndfBeckmann(float nDotH, float a) {
    if (nDotH <= 1e-4) {
        return 0.0;
    }
    float c2 = nDotH * nDotH;
    float a2 = a * a;
    return exp((c2 - 1.0) / (a2 * c2) - log(PI * a2) - 2.0 * log(c2));
}

// GGX / Trowbridge-Reitz (Walter et al. 2007): D = a^2 / (pi ((n.h)^2 (a^2 - 1) + 1)^2).
float ndfGgx(float nDotH, float a) {
    if (nDotH <= 0.0) {
        return 0.0;
    }
    float a2 = a * a;
    float t = nDotH * nDotH * (a2 - 1.0) + 1.0;  // >= a^2 > 0
    return a2 / (PI * t * t);
}

// Berry / Burley's GTR with gamma = 1 (Burley 2012, appendix B):
// D = (a^2 - 1) / (pi ln(a^2) (1 + (a^2 - 1)(n.h)^2)), for n.h > 0. With x = a^2 - 1,
// x / ln(1 + x) tends to 1 as a -> 1 (alpha_p -> 0), where float's log(a^2) has only an
// absolute accuracy: below |x| = 0.1 its Taylor series (to x^5, error < 2e-8) replaces it.
float ndfGtr1(float nDotH, float a) {
    if (nDotH <= 0.0) {
        return 0.0;
    }
    float x = a * a - 1.0;
    float ratio = abs(x) < 0.1
                      ? 1.0 + x * (1.0 / 2.0 + x * (-1.0 / 12.0 + x * (1.0 / 24.0 +
                                   x * (-19.0 / 720.0 + x * (3.0 / 160.0)))))
                      : x / log(a * a);
    return ratio / (PI * (1.0 + x * nDotH * nDotH));
}

// Cook-Torrance masking: G = min(1, min(2 (n.h)+ (n.v)+ / (v.h), 2 (n.h)+ (n.l)+ / (v.h))).
// For a true half vector v.h > 0; it is <= 0 only for the fallback h = n when l = -v, where
// G is taken as 0. The ratio is compared as a product, so a tiny v.h cannot overflow.
float maskingCookTorrance(float nDotH, float nDotV, float nDotL, float vDotH) {
    if (vDotH <= 0.0) {
        return 0.0;
    }
    float numerator = 2.0 * max(nDotH, 0.0) * min(max(nDotV, 0.0), max(nDotL, 0.0));
    return numerator >= vDotH ? 1.0 : numerator / vDotH;
}

// Smith height-correlated masking-shadowing for GGX (Heitz 2014): G = 1 / (1 + L(v) + L(l)),
// L(w) = (-1 + sqrt(1 + a^2 tan^2 theta_w)) / 2. Evaluated, as the CPU reference does
// (src/shading/terms.cpp), in the exactly equal form 2 (n.v)(n.l) / ((n.l) S(v) + (n.v) S(l)),
// S(w) = sqrt(a^2 + (1 - a^2)(n.w)^2): it has no -1 + sqrt(1 + x) cancellation (which costs
// float most of its digits for small a tan theta) and no tan^2 overflow at grazing angles.
float maskingSmithGgx(float nDotV, float nDotL, float a) {
    if (nDotV <= 0.0 || nDotL <= 0.0) {
        return 0.0;
    }
    float a2 = a * a;
    float cv = min(nDotV, 1.0);
    float cl = min(nDotL, 1.0);
    float sv = sqrt(a2 + (1.0 - a2) * cv * cv);
    float sl = sqrt(a2 + (1.0 - a2) * cl * cl);
    float denominator = cl * sv + cv * sl;
    return denominator > 0.0 ? 2.0 * cv * cl / denominator : 0.0;
}

// Schlick-GGX (Karis 2013): G = G1(v) G1(l), G1(w) = (n.w) / ((n.w)(1 - k) + k), k = a / 2.
float schlickG1(float c, float k) {
    return c > 0.0 ? c / (c * (1.0 - k) + k) : 0.0;
}
float maskingSchlickGgx(float nDotV, float nDotL, float a) {
    float k = 0.5 * a;
    return schlickG1(nDotV, k) * schlickG1(nDotL, k);
}

// Lambert diffuse of the README's "pbr": c_mat / pi (1 - F) (1 - M).
vec3 diffuseLambert(vec3 cMat, vec3 fresnel, float metalness) {
    return cMat / PI * (1.0 - fresnel) * (1.0 - metalness);
}

// Burley (Disney 2012) diffuse: c_mat / pi (1 + (F_D90 - 1)(1 - n.l)^5)
// (1 + (F_D90 - 1)(1 - n.v)^5), F_D90 = 0.5 + 2 r (l.h)^2, r = sqrt(a); times (1 - M).
vec3 diffuseBurley(vec3 cMat, float nDotL, float nDotV, float lDotH, float a, float metalness) {
    float fd90 = 0.5 + 2.0 * sqrt(a) * lDotH * lDotH;
    float l5 = pow(1.0 - clamp(nDotL, 0.0, 1.0), 5.0);
    float v5 = pow(1.0 - clamp(nDotV, 0.0, 1.0), 5.0);
    return cMat / PI * (1.0 + (fd90 - 1.0) * l5) * (1.0 + (fd90 - 1.0) * v5) * (1.0 - metalness);
}

#endif
