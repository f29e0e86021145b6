// Equirectangular mapping of directions, the same as src/scene/environment.cpp: rows from the
// zenith (+Y) down, the image centre looking along -Z.
#ifndef EQUIRECT_GLSL
#define EQUIRECT_GLSL

const float EQUIRECT_PI = 3.14159265358979323846;

vec2 equirectUv(vec3 d) {
    return vec2(0.5 + atan(d.x, -d.z) / (2.0 * EQUIRECT_PI),
                acos(clamp(d.y, -1.0, 1.0)) / EQUIRECT_PI);
}

vec3 equirectDirection(vec2 uv) {
    float phi = (uv.x - 0.5) * 2.0 * EQUIRECT_PI;
    float theta = uv.y * EQUIRECT_PI;
    return vec3(sin(theta) * sin(phi), cos(theta), -sin(theta) * cos(phi));
}

#endif
