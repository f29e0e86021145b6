# Rewrites shaders/generated/ from the shading registry: run after adding a term or a view.
add_executable(write_shading_glsl write_shading_glsl.cpp)
target_link_libraries(write_shading_glsl PRIVATE shadelab_core)
add_custom_target(update-shading-glsl
    COMMAND write_shading_glsl ${PROJECT_SOURCE_DIR}/shaders
    COMMENT "Writing shaders/generated/ from src/shading/registry.cpp"
    VERBATIM)
