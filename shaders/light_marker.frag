#version 460
// The light markers' discs. With SL_MARKER_VISIBILITY, the deferred path's visibility pass
// variant: it stores which marker covers the pixel (and whether its rim), for the compute
// pass to colour as below (fragment_common.glsl).
#include "shared/gpu_types.h"
#include "light_marker.glsl"

layout(location = 0) in vec2 inCorner;
layout(location = 1) flat in vec3 inColor;
layout(location = 2) flat in uint inLight;
#ifdef SL_MARKER_VISIBILITY
layout(location = 0) out float outVisibility;
#else
layout(location = 0) out vec4 outColor;
#endif

void main() {
    float r = length(inCorner);
    if (r > 1.0) {
        discard;
    }
#ifdef SL_MARKER_VISIBILITY
    outVisibility = float(SL_MARKER_ID(inLight, markerRim(r)));
#else
    outColor = vec4(markerColor(inColor, markerRim(r)), 1.0);
#endif
}
