#version 460
// Prefiltered specular radiance of one roughness level (Karis 2013's first sum): for each
// direction r, with n = v = r, the mean of L(l) (n.l) over half vectors drawn with the
// selected NDF, divided by the sum of (n.l). Each sample reads the source at the mip level
// whose texels cover the sample's share of solid angle (Colbert and Krivanek, "GPU-Based
// Importance Sampling", GPU Gems 3, 2007), so a few hundred samples do not alias a small sun.
#include "shared/gpu_types.h"
#include "equirect.glsl"
#include "importance_sampling.glsl"

layout(local_size_x = SL_PRECOMPUTE_GROUP_SIZE, local_size_y = SL_PRECOMPUTE_GROUP_SIZE) in;
layout(constant_id = 0) const uint kNdf = SL_NDF_GGX;

layout(set = 0, binding = SL_BINDING_PRECOMPUTE_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SL_BINDING_PRECOMPUTE_OUTPUT, rgba32f) uniform writeonly image2D level;
layout(push_constant) uniform Block {
    PrecomputeConstants pc;
};

void main() {
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(texel, pc.size.xy))) {
        return;
    }
    vec2 uv = (vec2(texel) + 0.5) / vec2(pc.size.xy);
    float a = pc.roughness;
    if (a == 0.0) {
        // A mirror: the source itself, at the mip level of this level's resolution.
        imageStore(level, ivec2(texel), vec4(textureLod(source, uv, float(pc.size.w)).rgb, 1.0));
        return;
    }
    vec3 n = equirectDirection(uv);
    uint count = pc.size.z;
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (uint i = 0u; i < count; ++i) {
        vec2 xi = hammersley(i, count);
        float cosTheta = sampleNdfCosTheta(kNdf, a, xi.x);
        vec3 h = aroundNormal(n, cosTheta, xi.y);
        vec3 l = 2.0 * dot(n, h) * h - n;
        float nDotL = dot(n, l);
        if (nDotL <= 0.0) {
            continue;
        }
        // pdf of l: D (n.h) / (4 v.h), = D / 4 with v = n.
        float pdf = max(evaluateNdf(kNdf, cosTheta, a) * 0.25, 1e-30);
        float sampleSolidAngle = 1.0 / (float(count) * pdf);
        float lod = max(0.5 * (log2(sampleSolidAngle) - pc.log2TexelSolidAngle) + 1.0, 0.0);
        sum += textureLod(source, equirectUv(l), lod).rgb * nDotL;
        weight += nDotL;
    }
    imageStore(level, ivec2(texel), vec4(weight > 0.0 ? sum / weight : vec3(0.0), 1.0));
}
