#version 460
// Cosine-weighted mean radiance around each normal n, (1 / pi) integral L(l) (n.l)+ dl,
// summed over every texel of one mip level of the source (its solid angle and centre
// direction), so there is no sampling noise and no ringing (unlike a low-order spherical
// harmonics fit of a high-contrast map). The sum is divided by the sum of its weights
// (n.l)+ dl rather than by pi, their exact integral: the discretisation error of the weights
// then cancels, and a uniform environment gives exactly its radiance.
#include "shared/gpu_types.h"
#include "equirect.glsl"

layout(local_size_x = SL_PRECOMPUTE_GROUP_SIZE, local_size_y = SL_PRECOMPUTE_GROUP_SIZE) in;

layout(set = 0, binding = SL_BINDING_PRECOMPUTE_SOURCE) uniform sampler2D source;
layout(set = 0, binding = SL_BINDING_PRECOMPUTE_OUTPUT, rgba32f) uniform writeonly image2D irradiance;
layout(push_constant) uniform Block {
    PrecomputeConstants pc;
};

void main() {
    uvec2 texel = gl_GlobalInvocationID.xy;
    if (any(greaterThanEqual(texel, pc.size.xy))) {
        return;
    }
    vec3 n = equirectDirection((vec2(texel) + 0.5) / vec2(pc.size.xy));
    int sourceLevel = int(pc.size.w);
    ivec2 sourceSize = textureSize(source, sourceLevel);
    vec3 sum = vec3(0.0);
    float weight = 0.0;
    for (int j = 0; j < sourceSize.y; ++j) {
        float theta0 = EQUIRECT_PI * float(j) / float(sourceSize.y);
        float theta1 = EQUIRECT_PI * float(j + 1) / float(sourceSize.y);
        float solidAngle = 2.0 * EQUIRECT_PI / float(sourceSize.x) * (cos(theta0) - cos(theta1));
        for (int i = 0; i < sourceSize.x; ++i) {
            vec3 l = equirectDirection((vec2(i, j) + 0.5) / vec2(sourceSize));
            float nDotL = dot(n, l);
            if (nDotL > 0.0) {
                sum += texelFetch(source, ivec2(i, j), sourceLevel).rgb * (nDotL * solidAngle);
                weight += nDotL * solidAngle;
            }
        }
    }
    imageStore(irradiance, ivec2(texel), vec4(sum / weight, 1.0));
}
