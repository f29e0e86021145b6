#version 460
// The deferred path's visibility pass (README, "Render paths"): the material and triangle
// that cover each pixel, which the deferred compute pass then shades. Alpha-masked materials
// run the forward path's alpha test (fragmentInputs() discards), so that both paths keep the
// same fragments; every other material's pipeline skips it.
#define SL_VISIBILITY_PASS
#include "fragment_common.glsl"

layout(constant_id = SL_SPEC_ALPHA_TEST) const uint kAlphaTest = 0u;

// x: material index + 1 (0, the clear value, marks pixels without geometry), y: triangle.
layout(location = 0) out uvec2 outVisibility;

void main() {
    if (kAlphaTest != 0u) {
        fragmentInputs();
    }
    outVisibility = uvec2(draw.materialIndex + 1u, draw.firstTriangle + uint(gl_PrimitiveID));
}
