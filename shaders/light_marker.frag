#version 460
layout(location = 0) in vec2 inCorner;
layout(location = 1) flat in vec3 inColor;
layout(location = 0) out vec4 outColor;

void main() {
    float r = length(inCorner);
    if (r > 1.0) {
        discard;
    }
    // A white rim keeps dark-coloured lights visible against dark backgrounds.
    outColor = vec4(r > 0.7 ? vec3(1.0) : inColor, 1.0);
}
