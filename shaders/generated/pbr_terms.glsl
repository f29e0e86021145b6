// Generated from src/shading/registry.cpp; do not edit. After changing the registry:
//   cmake --build --preset release --target update-shading-glsl
// (the unit test Registry.GeneratedGlslIsCurrent fails until this file matches).
// PBR.frag's terms: each pipeline fixes them as specialization constants, so the
// compiler keeps one branch of each function and no fragment branches on them.
#ifndef PBR_TERMS_GLSL
#define PBR_TERMS_GLSL

#include "brdf.glsl"
#include "generated/shading_vocabulary.glsl"
#include "shared/gpu_types.h"

layout(constant_id = SL_SPEC_NDF) const uint kNdf = SL_NDF_BLINN_PHONG;
layout(constant_id = SL_SPEC_MASKING) const uint kMasking = SL_MASKING_COOK_TORRANCE;
layout(constant_id = SL_SPEC_DIFFUSE) const uint kDiffuse = SL_DIFFUSE_LAMBERT;

float selectedNdf(float nDotH, float shininess, float a) {
    if (kNdf == SL_NDF_BLINN_PHONG) {
        return ndfBlinnPhong(nDotH, shininess);
    }
    if (kNdf == SL_NDF_BECKMANN) {
        return ndfBeckmann(nDotH, a);
    }
    if (kNdf == SL_NDF_GGX) {
        return ndfGgx(nDotH, a);
    }
    if (kNdf == SL_NDF_GTR1) {
        return ndfGtr1(nDotH, a);
    }
    return 0.0;  // every value has a branch above
}

float selectedMasking(float nDotH, float nDotV, float nDotL, float vDotH, float a) {
    if (kMasking == SL_MASKING_COOK_TORRANCE) {
        return maskingCookTorrance(nDotH, nDotV, nDotL, vDotH);
    }
    if (kMasking == SL_MASKING_SMITH_GGX) {
        return maskingSmithGgx(nDotV, nDotL, a);
    }
    if (kMasking == SL_MASKING_SCHLICK_GGX) {
        return maskingSchlickGgx(nDotV, nDotL, a);
    }
    return 0.0;  // every value has a branch above
}

vec3 selectedDiffuse(vec3 cMat, vec3 f, float nDotL, float nDotV, float lDotH, float a, float metalness) {
    if (kDiffuse == SL_DIFFUSE_LAMBERT) {
        return diffuseLambert(cMat, f, metalness);
    }
    if (kDiffuse == SL_DIFFUSE_BURLEY) {
        return diffuseBurley(cMat, nDotL, nDotV, lDotH, a, metalness);
    }
    return vec3(0.0);  // every value has a branch above
}

#endif
