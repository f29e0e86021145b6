#version 460
// Placeholder shading until the PBR model lands: ambient + Lambert.
#include "fragment_common.glsl"

void main() {
    Surface s = surfaceAtFragment();
    if (writeVectorView(s)) {
        return;
    }
    GpuMaterial m = materials[draw.materialIndex];
    vec3 color = m.emissive.rgb + frame.ambient.rgb * m.diffuse.rgb;
    for (uint i = 0u; i < frame.lightInfo.x; ++i) {
        vec3 l = lightDirection(s, i);
        color += m.diffuse.rgb * max(dot(s.n, l), 0.0) * lights[i].color.rgb;
    }
    outColor = vec4(color, 1.0);
}
