// Sampling of the precomputation shaders: low-discrepancy points and half vectors drawn with
// density D(h) (n.h), which every NDF of brdf.glsl integrates to 1.
#ifndef IMPORTANCE_SAMPLING_GLSL
#define IMPORTANCE_SAMPLING_GLSL

#include "brdf.glsl"
#include "generated/shading_vocabulary.glsl"
#include "shared/gpu_types.h"

// Point i of an N-point Hammersley set in [0, 1)^2 (radical inverse in base 2).
vec2 hammersley(uint i, uint count) {
    return vec2((float(i) + 0.5) / float(count), float(bitfieldReverse(i)) * 2.3283064365386963e-10);
}

// Shininess of roughness a: alpha_p = 2 / a^2 - 2, the inverse of roughnessFromShininess.
float shininessFromRoughness(float a) {
    return max(2.0 / (a * a) - 2.0, 0.0);
}

// cos(theta_h) of a half vector drawn with density D(h) (n.h), from a uniform u in [0, 1).
float sampleNdfCosTheta(uint ndf, float a, float u) {
    if (ndf == SL_NDF_GGX) {
        // tan^2 theta = a^2 u / (1 - u)
        return sqrt((1.0 - u) / (1.0 + (a * a - 1.0) * u));
    }
    if (ndf == SL_NDF_BECKMANN) {
        // tan^2 theta = -a^2 ln(1 - u)
        return inversesqrt(1.0 - a * a * log(1.0 - u));
    }
    if (ndf == SL_NDF_GTR1) {
        // cos^2 theta = (1 - a^(2 (1 - u))) / (1 - a^2); as a -> 1, D -> 1 / pi: 1 - u.
        float a2 = a * a;
        float cos2 = abs(1.0 - a2) < 1e-4 ? 1.0 - u : (1.0 - pow(a2, 1.0 - u)) / (1.0 - a2);
        return sqrt(clamp(cos2, 0.0, 1.0));
    }
    // Blinn-Phong: cos theta = u^(1 / (alpha_p + 2))
    return pow(u, 1.0 / (shininessFromRoughness(a) + 2.0));
}

float evaluateNdf(uint ndf, float nDotH, float a) {
    if (ndf == SL_NDF_GGX) {
        return ndfGgx(nDotH, a);
    }
    if (ndf == SL_NDF_BECKMANN) {
        return ndfBeckmann(nDotH, a);
    }
    if (ndf == SL_NDF_GTR1) {
        return ndfGtr1(nDotH, a);
    }
    return ndfBlinnPhong(nDotH, shininessFromRoughness(a));
}

// A unit vector at cos theta from `n` and azimuth 2 pi u around it.
vec3 aroundNormal(vec3 n, float cosTheta, float u) {
    vec3 helper = abs(n.z) < 0.999 ? vec3(0.0, 0.0, 1.0) : vec3(1.0, 0.0, 0.0);
    vec3 t = normalize(cross(helper, n));
    vec3 b = cross(n, t);
    float sinTheta = sqrt(max(1.0 - cosTheta * cosTheta, 0.0));
    float phi = 2.0 * PI * u;
    return normalize(sinTheta * cos(phi) * t + sinTheta * sin(phi) * b + cosTheta * n);
}

#endif
