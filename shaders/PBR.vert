#version 460
// Vertex shader of the microfacet PBR model (spec 2.3).
#include "mesh_vertex.glsl"
