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
    endforeach()
    set(${out_var} ${outputs} PARENT_SCOPE)
endfunction()

# The file names of the shader table (shaders/shader_modules.hpp), in table order: every line
# of the form `ShaderModuleInfo{"FILE", ShaderStage::...`. premake5.lua reads it the same way.
function(shadelab_shader_table_files out_var table)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
    file(STRINGS ${table} rows REGEX "^ *ShaderModuleInfo\\{\"[^\"]+\", ShaderStage::")
    set(files)
    foreach(row IN LISTS rows)
        string(REGEX REPLACE "^ *ShaderModuleInfo\\{\"([^\"]+)\".*" "\\1" file "${row}")
        list(APPEND files ${file})
    endforeach()
    if(NOT files)
        message(FATAL_ERROR "no shader rows found in ${table}")
    endif()
    set(${out_var} ${files} PARENT_SCOPE)
endfunction()

# Writes the C++ that embeds each shader's SPIR-V (the .spv.inc files of
# shadelab_compile_shaders) as kEmbeddedSpirv, in the order given; rewritten only on change.
function(shadelab_write_embedded_shader_list output)
    set(text "// Generated from shaders/shader_modules.hpp by cmake/Shaders.cmake.\n")
    set(names)
    set(index 0)
    foreach(src IN LISTS ARGN)
        get_filename_component(name ${src} NAME)
        string(APPEND text "const std::uint32_t kSpirv${index}[] =\n#include \"${name}.spv.inc\"\n    ;\n")
        list(APPEND names kSpirv${index})
        math(EXPR index "${index} + 1")
    endforeach()
    list(JOIN names ", " joined)
    string(APPEND text "const std::span<const std::uint32_t> kEmbeddedSpirv[] = {${joined}};\n")
    file(CONFIGURE OUTPUT ${output} CONTENT "${text}" @ONLY)
endfunction()
