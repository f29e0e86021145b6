# The shaders are compiled to SPIR-V at build time and embedded into shadelab_shaders.
shadelab_compile_shaders(shader_outputs
    BlinnPhong.vert BlinnPhong.frag
    PBR.vert PBR.frag
    fullscreen.vert output.frag
    light_marker.vert light_marker.frag
    skybox.frag environment_prefilter.comp environment_irradiance.comp albedo_lut.comp)

add_library(shadelab_shaders STATIC ${CMAKE_CURRENT_SOURCE_DIR}/embedded_shaders.cpp ${shader_outputs})
target_include_directories(shadelab_shaders PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(shadelab_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
