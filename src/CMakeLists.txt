# Everything except main() lives in shadelab_core, so tests link exactly the code that ships.
file(GLOB_RECURSE core_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(REMOVE_ITEM core_sources ${CMAKE_CURRENT_SOURCE_DIR}/main.cpp)

# The commit goes into benchmark reports; regenerated on every build, rewritten only on change.
set(git_commit_source ${CMAKE_CURRENT_BINARY_DIR}/git_commit.cpp)
add_custom_target(shadelab_git_commit
    COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUTPUT=${git_commit_source}
            -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
    BYPRODUCTS ${git_commit_source}
    COMMENT "")

add_library(shadelab_core STATIC ${core_sources} ${git_commit_source})
add_dependencies(shadelab_core shadelab_git_commit)
target_include_directories(shadelab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(shadelab_core PUBLIC GLM_FORCE_DEPTH_ZERO_TO_ONE GLM_FORCE_RADIANS
                                                GLFW_INCLUDE_NONE)
if(SHADELAB_DEFAULT_VALIDATION)
    target_compile_definitions(shadelab_core PUBLIC SHADELAB_DEFAULT_VALIDATION=1)
endif()
target_link_libraries(shadelab_core PUBLIC
    shadelab_shaders volk glm::glm glfw tinyobjloader::tinyobjloader
    meshoptimizer::meshoptimizer tinyexr::tinyexr PkgConfig::STB glsl_compiler imgui_backends cli11
    Threads::Threads)

add_executable(shadelab main.cpp)
target_link_libraries(shadelab PRIVATE shadelab_core)

# glslang's static libraries are built without RTTI, so UndefinedBehaviorSanitizer's vptr check
# (which needs the typeinfo of every polymorphic class it sees) cannot link against them; the
# other checks stay on in the asan preset.
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize=[^ ]*undefined")
    set_source_files_properties(render/shader_compiler.cpp PROPERTIES COMPILE_OPTIONS
                                -fno-sanitize=vptr)
endif()
