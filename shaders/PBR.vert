#version 460
// Vertex shader of the microfacet PBR model (README, "Microfacet PBR").
#include "mesh_vertex.glsl"
