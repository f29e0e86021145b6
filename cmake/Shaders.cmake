# Compiles GLSL to SPIR-V at build time and emits it as a C initializer list (glslc -mfmt=c),
# so the executable embeds its shaders and runs from any working directory. glslc writes a
# depfile, so editing an included .glsl/.h file recompiles every shader that includes it.
function(shadelab_compile_shaders out_var)
    set(outputs)
    foreach(row IN LISTS ARGN)
        shadelab_shader_row_parts(${row} src define output_name)
        set(out ${CMAKE_CURRENT_BINARY_DIR}/${output_name}.spv.inc)
        set(define_flag)
        if(define)
            set(define_flag -D${define})
        endif()
        # A compute row of a file whose extension names another stage.
        if(row MATCHES ":compute$")
            list(APPEND define_flag -fshader-stage=compute)
        endif()
        add_custom_command(
            OUTPUT ${out}
            COMMAND ${GLSLC} --target-env=vulkan1.3 -Werror -O -mfmt=c ${define_flag}
                    -I ${CMAKE_SOURCE_DIR}/shaders
                    -MD -MF ${out}.d -MT ${out}
                    -o ${out} ${CMAKE_CURRENT_SOURCE_DIR}/${src}
            MAIN_DEPENDENCY ${CMAKE_CURRENT_SOURCE_DIR}/${src}
            DEPFILE ${out}.d
            COMMENT "glslc ${output_name}"
            VERBATIM)
        list(APPEND outputs ${out})
    endforeach()
    set(${out_var} ${outputs} PARENT_SCOPE)
endfunction()

# A row as shadelab_shader_table_files lists it, FILE or FILE:DEFINE (and :compute), split into the file,
# the macro (empty if none) and the name of its SPIR-V: FILE, or FILE.DEFINE for a variant.
function(shadelab_shader_row_parts row file_var define_var name_var)
    string(REPLACE ":" ";" parts "${row}")
    list(GET parts 0 file)
    set(define)
    get_filename_component(name ${file} NAME)
    list(LENGTH parts count)
    if(count GREATER 1)
        list(GET parts 1 define)
        set(name ${name}.${define})
    endif()
    set(${file_var} ${file} PARENT_SCOPE)
    set(${define_var} "${define}" PARENT_SCOPE)
    set(${name_var} ${name} PARENT_SCOPE)
endfunction()

# The rows of the shader table (shaders/shader_modules.hpp), in table order, as FILE or
# FILE:DEFINE: every line of the form `ShaderModuleInfo{"FILE", ShaderStage::...`, whose last
# field may be a macro name `"DEFINE"}`. A compute row of a file that is not a .comp gets
# :compute appended. premake5.lua reads it the same way.
function(shadelab_shader_table_files out_var table)
    set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${table})
    file(STRINGS ${table} rows REGEX "^ *ShaderModuleInfo\\{\"[^\"]+\", ShaderStage::")
    set(files)
    foreach(row IN LISTS rows)
        string(REGEX REPLACE "^ *ShaderModuleInfo\\{\"([^\"]+)\".*" "\\1" file "${row}")
        if(row MATCHES ", \"([A-Za-z_][A-Za-z0-9_]*)\"\\},")
            set(file "${file}:${CMAKE_MATCH_1}")
        endif()
        if(row MATCHES "ShaderStage::Compute" AND NOT file MATCHES "\\.comp")
            set(file "${file}:compute")
        endif()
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
    foreach(row IN LISTS ARGN)
        shadelab_shader_row_parts(${row} src define name)
        string(APPEND text "const std::uint32_t kSpirv${index}[] =\n#include \"${name}.spv.inc\"\n    ;\n")
        list(APPEND names kSpirv${index})
        math(EXPR index "${index} + 1")
    endforeach()
    list(JOIN names ", " joined)
    string(APPEND text "const std::span<const std::uint32_t> kEmbeddedSpirv[] = {${joined}};\n")
    file(CONFIGURE OUTPUT ${output} CONTENT "${text}" @ONLY)
endfunction()
