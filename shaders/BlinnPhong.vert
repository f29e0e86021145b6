#version 460
// Vertex shader of the modified Blinn-Phong model (README, "Modified Blinn-Phong").
#include "mesh_vertex.glsl"
