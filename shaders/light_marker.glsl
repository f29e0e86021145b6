// The colours of the light markers (light_marker.vert / .frag), shared with the deferred
// path's compute pass, which shades the markers that its visibility pass stored
// (fragment_common.glsl).
#ifndef LIGHT_MARKER_GLSL
#define LIGHT_MARKER_GLSL

// Full brightness, the light's hue.
vec3 markerHue(vec3 lightColor) {
    return lightColor / max(max(lightColor.r, max(lightColor.g, lightColor.b)), 1e-6);
}

// Whether the point at distance r (in radii) from a marker's centre is on its white rim,
// which keeps dark-coloured lights visible against dark backgrounds.
bool markerRim(float r) {
    return r > 0.7;
}

vec3 markerColor(vec3 hue, bool rim) {
    return rim ? vec3(1.0) : hue;
}

#endif
