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
#ifdef SL_GBUFFER_PASS
// The G-buffer pass of the fragment-stage shading (DeferredShading::Fragment): instead of
// the triangle, the inputs it interpolates here, which that shading reads back (as
// fragment_common.glsl's SL_DEFERRED_FRAGMENT main() describes). CPU devices pay dearly for
// the primitive ID and for loading a triangle's vertices per pixel; the rasteriser's own
// interpolation costs them nothing extra.
layout(location = 0) out vec4 outPosition;  // xyz, the material index
layout(location = 1) out vec4 outNormal;    // the interpolated normal, -1 / 1: flipped or not
layout(location = 2) out vec4 outVertexColor;
#else
layout(location = 0) out float outVisibility;
#endif

void main() {
#ifdef SL_GBUFFER_PASS
    // (Before the alpha test's discard, after which derivatives are undefined.)
    vec3 dpdx = positionDerivativeX();
    vec3 dpdy = positionDerivativeY();
#endif
    if (kAlphaTest != 0u) {
        fragmentInputs();
    }
#ifdef SL_GBUFFER_PASS
    // fragmentInputs()'s n, v and double-sided flip, computed the same way.
    vec3 n = safeNormalize(inWorldNormal, vec3(0.0, 1.0, 0.0));
    vec3 v = safeNormalize(frame.cameraPosition.xyz - inWorldPosition, n);
    bool flip = facesAway(currentMaterial(), n, v, dpdx, dpdy);
    // As a float value, exact below 2^24 (the bits of a small index would be a denormal,
    // which a device may flush to zero).
    outPosition = vec4(inWorldPosition, float(draw.materialIndex));
    outNormal = vec4(inWorldNormal, flip ? -1.0 : 1.0);
    outVertexColor = inColor;
#else
    outVisibility = float(draw.firstTriangle + uint(gl_PrimitiveID) + 1u);
#endif
}
