// Fragment-stage inputs and the per-fragment vectors every shading model needs.
#ifndef FRAGMENT_COMMON_GLSL
#define FRAGMENT_COMMON_GLSL

#include "scene_interface.glsl"

layout(location = 0) in vec3 inWorldPosition;
layout(location = 1) in vec3 inWorldNormal;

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
    vec3 n;  // unit surface normal
    vec3 v;  // unit direction towards the camera
};

Surface surfaceAtFragment() {
    Surface s;
    s.position = inWorldPosition;
    s.n = safeNormalize(inWorldNormal, vec3(0.0, 1.0, 0.0));
    s.v = safeNormalize(frame.cameraPosition.xyz - inWorldPosition, s.n);
    return s;
}

// Unit direction towards light `index` (pointing *towards* the light, as the README's l).
vec3 lightDirection(Surface s, uint index) {
    return safeNormalize(lights[index].position.xyz - s.position, s.n);
}

// Unit half vector of l and v; for l = -v (undefined) it falls back to n.
vec3 halfVector(Surface s, vec3 l) {
    return safeNormalize(l + s.v, s.n);
}

// Views shared by all models: the world-space vectors n, v, l, h of the README. `handled` is
// false for any other view, which the model's shader then writes.
bool writeVectorView(Surface s) {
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
    }
    return false;
}

#endif
