# libFuzzer targets, built only with SHADELAB_BUILD_FUZZERS=ON and clang, in a build folder of
# their own (scripts/test uses build/fuzz):
#   CC=clang CXX=clang++ cmake -S . -B build/fuzz -G Ninja -DSHADELAB_BUILD_FUZZERS=ON
#   cmake --build build/fuzz --target shadelab_fuzzers
# The code under test is compiled with the fuzzers' instrumentation (once, into an object
# library they all link), rather than linked from shadelab_core, so coverage guidance and the
# sanitizers see all of it.
option(SHADELAB_BUILD_FUZZERS "Build the libFuzzer targets (clang only)" OFF)
if(NOT SHADELAB_BUILD_FUZZERS)
    return()
endif()
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "SHADELAB_BUILD_FUZZERS needs clang (libFuzzer); configure with "
                        "CC=clang CXX=clang++")
endif()

set(SHADELAB_FUZZ_FLAGS -fsanitize=fuzzer,address,undefined -fno-sanitize-recover=all
    -fno-omit-frame-pointer -g -O1)

# All fuzzers, for `cmake --build ... --target shadelab_fuzzers`. scripts/test runs every one
# listed in <build>/fuzzers.txt ("<binary> <seed folder>" per line).
add_custom_target(shadelab_fuzzers)
set(SHADELAB_FUZZER_LIST "")

# shadelab_add_fuzzer(NAME SOURCES...): fuzz_NAME from SOURCES, seeded from corpus/NAME.
function(shadelab_add_fuzzer name)
    add_executable(fuzz_${name} ${ARGN})
    target_compile_options(fuzz_${name} PRIVATE ${SHADELAB_FUZZ_FLAGS})
    target_link_options(fuzz_${name} PRIVATE ${SHADELAB_FUZZ_FLAGS})
    add_dependencies(shadelab_fuzzers fuzz_${name})
    set(SHADELAB_FUZZER_LIST
        "${SHADELAB_FUZZER_LIST}$<TARGET_FILE:fuzz_${name}> ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}\n"
        PARENT_SCOPE)
endfunction()

# src/scene (the OBJ/MTL loader, the mesh cache, the environment maps) and the utilities it
# uses (the input-file opener and the environment-file reader among them), nothing of Vulkan.
file(GLOB_RECURSE scene_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/src/scene/*.cpp)
set(scene_support ${PROJECT_SOURCE_DIR}/src/util/format.cpp ${PROJECT_SOURCE_DIR}/src/util/hash.cpp
    ${PROJECT_SOURCE_DIR}/src/io/input_file.cpp
    ${PROJECT_SOURCE_DIR}/src/io/image_decode.cpp ${PROJECT_SOURCE_DIR}/src/io/image_files.cpp
    ${PROJECT_SOURCE_DIR}/src/io/replacing_file.cpp
    ${PROJECT_SOURCE_DIR}/src/io/environment_file.cpp
    ${CMAKE_CURRENT_SOURCE_DIR}/stb_image_instrumented.c)
# stb_image's own code has harmless undefined behaviour in the letter of C for a PNG whose first
# IDAT chunk is empty (`z->idata + 0` and memcpy(dst, NULL, 0) with a null idata, in
# stbi__parse_png_file and stbi__getn), which is not ours to change. UBSan is off for that one
# third-party file only; AddressSanitizer still checks every access it makes.
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/stb_image_instrumented.c PROPERTIES
    COMPILE_OPTIONS "-fno-sanitize=undefined")
# The code under test is compiled once, with the fuzzers' instrumentation (fuzzer-no-link:
# coverage guidance without libFuzzer's main), and linked into every scene fuzzer: five copies
# of it were most of the fuzz stage's build time.
add_library(shadelab_fuzz_scene_code OBJECT ${scene_sources} ${scene_support})
target_compile_options(shadelab_fuzz_scene_code PRIVATE -fsanitize=fuzzer-no-link,address,undefined
                       -fno-sanitize-recover=all -fno-omit-frame-pointer -g -O1)
target_include_directories(shadelab_fuzz_scene_code PRIVATE ${PROJECT_SOURCE_DIR}/src)
target_compile_definitions(shadelab_fuzz_scene_code PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE
                                                            GLM_FORCE_RADIANS)
target_link_libraries(shadelab_fuzz_scene_code PRIVATE glm::glm tinyobjloader::tinyobjloader
                                                       meshoptimizer::meshoptimizer
                                                       tinyexr::tinyexr PkgConfig::STB)
function(shadelab_scene_fuzzer_settings target)
    target_sources(${target} PRIVATE $<TARGET_OBJECTS:shadelab_fuzz_scene_code>)
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/src)
    target_compile_definitions(${target} PRIVATE GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS)
    target_link_libraries(${target} PRIVATE glm::glm tinyobjloader::tinyobjloader
                                            meshoptimizer::meshoptimizer tinyexr::tinyexr
                                            PkgConfig::STB Threads::Threads)
endfunction()

# The OBJ/MTL loader.
shadelab_add_fuzzer(obj fuzz_obj_loader.cpp obj_fuzz_case.cpp)
shadelab_scene_fuzzer_settings(fuzz_obj)

# The mesh-cache reader; seeds are real entries (see README.md).
shadelab_add_fuzzer(mesh_cache fuzz_mesh_cache.cpp mesh_cache_fuzz_case.cpp)
shadelab_scene_fuzzer_settings(fuzz_mesh_cache)

# The glTF loader with the decoding of its images; seeds are hand-made glTF and GLB files.
shadelab_add_fuzzer(gltf fuzz_gltf_loader.cpp gltf_fuzz_case.cpp obj_fuzz_case.cpp)
shadelab_scene_fuzzer_settings(fuzz_gltf)
target_include_directories(fuzz_gltf PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The texture image decoder alone; seeds are small PNG files of every layout.
shadelab_add_fuzzer(image fuzz_image_decode.cpp gltf_fuzz_case.cpp obj_fuzz_case.cpp)
shadelab_scene_fuzzer_settings(fuzz_image)
target_include_directories(fuzz_image PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})

# The environment-map reader (.hdr through stb_image, .exr through tinyexr); seeds are small
# files of both formats, written by make_environment_seeds.py.
shadelab_add_fuzzer(environment fuzz_environment_file.cpp environment_fuzz_case.cpp)
shadelab_scene_fuzzer_settings(fuzz_environment)

file(GENERATE OUTPUT ${CMAKE_BINARY_DIR}/fuzzers.txt CONTENT "${SHADELAB_FUZZER_LIST}")
