// Generated from src/shading/registry.cpp; do not edit. After changing the registry:
//   cmake --build --preset release --target update-shading-glsl
// (the unit test Registry.GeneratedGlslIsCurrent fails until this file matches).
// The values of the specialization constants SL_SPEC_VIEW, SL_SPEC_NDF,
// SL_SPEC_MASKING and SL_SPEC_DIFFUSE: one per registry row.
#ifndef SHADING_VOCABULARY_GLSL
#define SHADING_VOCABULARY_GLSL

#define SL_NDF_BLINN_PHONG 0
#define SL_NDF_BECKMANN 1
#define SL_NDF_GGX 2
#define SL_NDF_GTR1 3

#define SL_MASKING_COOK_TORRANCE 0
#define SL_MASKING_SMITH_GGX 1
#define SL_MASKING_SCHLICK_GGX 2

#define SL_DIFFUSE_LAMBERT 0
#define SL_DIFFUSE_BURLEY 1

#define SL_VIEW_FINAL 0
#define SL_VIEW_NORMAL 1
#define SL_VIEW_VIEW_DIR 2
#define SL_VIEW_LIGHT_DIR 3
#define SL_VIEW_HALF_DIR 4
#define SL_VIEW_POSITION 5
#define SL_VIEW_AMBIENT 6
#define SL_VIEW_EMISSIVE 7
#define SL_VIEW_DIFFUSE 8
#define SL_VIEW_SPECULAR 9
#define SL_VIEW_N_DOT_L 10
#define SL_VIEW_N_DOT_H 11
#define SL_VIEW_N_DOT_V 12
#define SL_VIEW_H_DOT_V 13
#define SL_VIEW_D 14
#define SL_VIEW_F 15
#define SL_VIEW_G 16
#define SL_VIEW_F0 17
#define SL_VIEW_UV 18
#define SL_VIEW_BASE_COLOR 19
#define SL_VIEW_METALNESS 20
#define SL_VIEW_ROUGHNESS 21
#define SL_VIEW_SHININESS 22
#define SL_VIEW_OCCLUSION 23
#define SL_VIEW_ALPHA 24
#define SL_VIEW_TANGENT 25
#define SL_VIEW_BITANGENT 26
#define SL_VIEW_GEOMETRIC_NORMAL 27

#endif
