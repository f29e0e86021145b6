#version 460
// Vertex shader of the modified Blinn-Phong model (spec 2.2).
#include "mesh_vertex.glsl"
