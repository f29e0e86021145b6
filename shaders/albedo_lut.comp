#version 460
// Directional-albedo table of one model and term choice (Karis 2013's second sum), over
// (n.v, a) with n = +z. Schlick's F = F0 (1 - Fc) + Fc, Fc = (1 - h.v)^5, is linear in F0,
// so the specular albedo is F0 A + B with
//   A = integral f_spec / F (1 - Fc) (n.l) dl,  B = integral f_spec / F Fc (n.l) dl,
// drawn with the model's own NDF (density D (n.h), weight G (v.h) / ((n.h)(n.v))). C is the
// diffuse lobe's factor: Lambert (1 / pi) integral (1 - Fc) (n.l) dl, to be multiplied by
// c_mat (1 - M)(1 - F0); Burley the mean of its two Schlick-like factors. For the Blinn-Phong
// model, A is its lobe's albedo, integral (alpha_p + 2) / 8 (n.h)^alpha_p (n.l) dl, B = 0, C = 1.
// The alpha channel of column 0 (n.v = 0) holds the PBR models' cosine-weighted average
// E_avg = 2 integral_0^1 E(mu) mu dmu of the single-scattering albedo E = A + B (F = 1) at
// that row's a, which multiple-scattering compensation needs (multiscatter.glsl); the other
// columns hold 1.
#include "shared/gpu_types.h"
#include "importance_sampling.glsl"

layout(local_size_x = SL_PRECOMPUTE_GROUP_SIZE, local_size_y = SL_PRECOMPUTE_GROUP_SIZE) in;
layout(constant_id = 0) const uint kPbr = 1u;  // 0: the Blinn-Phong model's lobe
layout(constant_id = 1) const uint kNdf = SL_NDF_BLINN_PHONG;
layout(constant_id = 2) const uint kMasking = SL_MASKING_COOK_TORRANCE;
layout(constant_id = 3) const uint kDiffuse = SL_DIFFUSE_LAMBERT;

layout(set = 0, binding = SL_BINDING_PRECOMPUTE_OUTPUT, rgba32f) uniform writeonly image2DArray table;
layout(push_constant) uniform Block {
    PrecomputeConstants pc;
};

float masking(float nDotH, float nDotV, float nDotL, float vDotH, float a) {
    if (kMasking == SL_MASKING_SMITH_GGX) {
        return maskingSmithGgx(nDotV, nDotL, a);
    }
    if (kMasking == SL_MASKING_SCHLICK_GGX) {
        return maskingSchlickGgx(nDotV, nDotL, a);
    }
    return maskingCookTorrance(nDotH, nDotV, nDotL, vDotH);
}

// (A, B) of the PBR models' specular lobe at (n.v, a), from `count` samples of the NDF.
vec2 specularTerms(uint ndf, float nDotV, float a, uint count) {
    const vec3 n = vec3(0.0, 0.0, 1.0);
    vec3 v = vec3(sqrt(1.0 - nDotV * nDotV), 0.0, nDotV);
    float scale = 0.0;
    float bias = 0.0;
    for (uint i = 0u; i < count; ++i) {
        vec2 xi = hammersley(i, count);
        float nDotH = sampleNdfCosTheta(ndf, a, xi.x);
        vec3 h = aroundNormal(n, nDotH, xi.y);
        float vDotH = dot(v, h);
        vec3 l = 2.0 * vDotH * h - v;
        float nDotL = l.z;
        if (nDotL <= 0.0 || vDotH <= 0.0) {
            continue;
        }
        float weight = masking(nDotH, nDotV, nDotL, vDotH, a) * vDotH / (nDotH * nDotV);
        float m = 1.0 - vDotH;
        float fc = m * m * m * m * m;
        scale += (1.0 - fc) * weight;
        bias += fc * weight;
    }
    return vec2(scale, bias) / float(count);
}

// E_avg = 2 integral_0^1 E(mu) mu dmu by the midpoint rule over kAverageNodes values of mu.
float averageAlbedo(uint ndf, float a, uint count) {
    const uint kAverageNodes = 32u;
    uint perNode = max(count / 4u, 64u);
    float sum = 0.0;
    for (uint k = 0u; k < kAverageNodes; ++k) {
        float mu = (float(k) + 0.5) / float(kAverageNodes);
        vec2 terms = specularTerms(ndf, mu, a, perNode);
        sum += 2.0 * mu * (terms.x + terms.y);
    }
    return sum / float(kAverageNodes);
}

void main() {
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(texel, pc.size.xy))) {
        return;
    }
    // Texel i holds n.v = i / (size - 1) (and a alike): the table reaches both ends, where
    // the albedo changes fastest. n.v = 0 and a = 0 themselves are singular (the weight
    // divides by n.v; a = 0 is a mirror) and are taken just inside.
    float nDotV = max(float(texel.x) / float(pc.size.x - 1u), 1e-4);
    float a = max(float(texel.y) / float(pc.size.y - 1u), 1e-3);
    const vec3 n = vec3(0.0, 0.0, 1.0);
    vec3 v = vec3(sqrt(1.0 - nDotV * nDotV), 0.0, nDotV);
    uint count = pc.size.z;
    uint ndf = kPbr != 0u ? kNdf : SL_NDF_BLINN_PHONG;

    float scale = 0.0;
    float bias = 0.0;
    float average = 1.0;
    if (kPbr == 0u) {
        for (uint i = 0u; i < count; ++i) {
            vec2 xi = hammersley(i, count);
            float nDotH = sampleNdfCosTheta(ndf, a, xi.x);
            vec3 h = aroundNormal(n, nDotH, xi.y);
            float vDotH = dot(v, h);
            float nDotL = 2.0 * vDotH * nDotH - nDotV;
            if (nDotL > 0.0 && vDotH > 0.0) {
                scale += PI * nDotL * vDotH / nDotH;
            }
        }
        scale /= float(count);
    } else {
        vec2 terms = specularTerms(ndf, nDotV, a, count);
        scale = terms.x;
        bias = terms.y;
        if (texel.x == 0u) {
            average = averageAlbedo(ndf, a, count);
        }
    }

    float diffuse = 1.0;
    if (kPbr != 0u) {
        // Cosine-distributed l: the (n.l) / pi of the integral is the density.
        diffuse = 0.0;
        for (uint i = 0u; i < count; ++i) {
            vec2 xi = hammersley(i, count);
            vec3 l = aroundNormal(n, sqrt(1.0 - xi.x), xi.y);
            vec3 h = normalize(l + v);
            float vDotH = clamp(dot(v, h), 0.0, 1.0);
            if (kDiffuse == SL_DIFFUSE_BURLEY) {
                float lDotH = dot(l, h);
                float fd90 = 0.5 + 2.0 * sqrt(a) * lDotH * lDotH;
                float l5 = pow(1.0 - clamp(l.z, 0.0, 1.0), 5.0);
                float v5 = pow(1.0 - nDotV, 5.0);
                diffuse += (1.0 + (fd90 - 1.0) * l5) * (1.0 + (fd90 - 1.0) * v5);
            } else {
                float m = 1.0 - vDotH;
                diffuse += 1.0 - m * m * m * m * m;
            }
        }
        diffuse /= float(count);
    }
    imageStore(table, ivec3(texel, int(pc.size.w)),
               vec4(scale, bias, diffuse, average));
}
