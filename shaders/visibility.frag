#version 460
// The deferred path's visibility pass (README, "Render paths"): the material and triangle
// that cover each pixel, which the deferred compute pass then shades. Alpha-masked materials
// run the forward path's alpha test (fragmentInputs() discards), so that both paths keep the
// same fragments; every other material's pipeline skips it.
#define SL_VISIBILITY_PASS
#include "fragment_common.glsl"

layout(constant_id = SL_SPEC_ALPHA_TEST) const uint kAlphaTest = 0u;

// The triangle's index in the scene's index buffer + 1 (0, the clear value, marks pixels
// without geometry). One 32-bit value a pixel: the compute pass finds the material through
// the triangle, and the graphics units write half the bytes of an (id, material) pair.
// Stored as a float, exact below 2^24 (the renderer keeps larger scenes forward): devices
// may have no multisampled integer attachments (lavapipe has none), and MSAA needs them.
layout(location = 0) out float outVisibility;

void main() {
    if (kAlphaTest != 0u) {
        fragmentInputs();
    }
    outVisibility = float(draw.firstTriangle + uint(gl_PrimitiveID) + 1u);
}
