# Compiles GLSL to SPIR-V at build time and emits it as a C initializer list (glslc -mfmt=c),
# so the executable embeds its shaders and runs from any working directory. glslc writes a
# depfile, so editing an included .glsl/.h file recompiles every shader that includes it.
function(shadelab_compile_shaders out_var)
    set(outputs)
    foreach(src IN LISTS ARGN)
        get_filename_component(name ${src} NAME)
        set(out ${CMAKE_CURRENT_BINARY_DIR}/${name}.spv.inc)
        add_custom_command(
            OUTPUT ${out}
            COMMAND ${GLSLC} --target-env=vulkan1.3 -Werror -O -mfmt=c
                    -I ${CMAKE_SOURCE_DIR}/shaders
                    -MD -MF ${out}.d -MT ${out}
                    -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
            MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/${src}
            DEPFILE ${out}.d
            COMMENT "glslc ${name}"
            VERBATIM)
        list(APPEND outputs ${out})
        # Fragment shaders also in a variant that indexes the texture array with constants
        # only, for devices without shaderSampledImageArrayDynamicIndexing (src/render/
        # gpu_textures.hpp).
        if(name MATCHES "\\.frag$")
            set(fixed ${CMAKE_CURRENT_BINARY_DIR}/${name}.constant-indices.spv.inc)
            add_custom_command(
                OUTPUT ${fixed}
                COMMAND ${GLSLC} --target-env=vulkan1.3 -Werror -O -mfmt=c
                        -DSL_CONSTANT_TEXTURE_INDICES
                        -I ${CMAKE_SOURCE_DIR}/shaders
                        -MD -MF ${fixed}.d -MT ${fixed}
                        -o ${fixed} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
                MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/${src}
                DEPFILE ${fixed}.d
                COMMENT "glslc ${name} (constant texture indices)"
                VERBATIM)
            list(APPEND outputs ${fixed})
        endif()
    endforeach()
    set(${out_var} ${outputs} PARENT_SCOPE)
endfunction()
