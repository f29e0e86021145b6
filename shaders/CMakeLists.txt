# The shaders are compiled to SPIR-V at build time and embedded into shadelab_shaders. Their
# list is the table in shader_modules.hpp (one row per line); editing it reconfigures.
shadelab_shader_table_files(shader_files ${CMAKE_CURRENT_SOURCE_DIR}/shader_modules.hpp)
shadelab_compile_shaders(shader_outputs ${shader_files})
shadelab_write_embedded_shader_list(${CMAKE_CURRENT_BINARY_DIR}/embedded_shader_list.inc
                                    ${shader_files})

add_library(shadelab_shaders STATIC ${CMAKE_CURRENT_SOURCE_DIR}/embedded_shaders.cpp ${shader_outputs})
target_include_directories(shadelab_shaders PRIVATE ${CMAKE_CURRENT_BINARY_DIR})
target_include_directories(shadelab_shaders PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
