#version 460
// The deferred path's visibility pass: the scene's vertices, as every model's vertex stage
// transforms them, so that its depth equals the forward pass's.
#include "mesh_vertex.glsl"
