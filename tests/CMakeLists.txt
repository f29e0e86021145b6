find_package(GTest REQUIRED)
include(GoogleTest)

# Helpers shared by the test programs: analytic scenes, the GPU test fixture.
file(GLOB support_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/support/*.cpp)
add_library(shadelab_test_support STATIC ${support_sources})
target_include_directories(shadelab_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_link_libraries(shadelab_test_support PUBLIC shadelab_core GTest::gtest)
target_compile_definitions(shadelab_test_support PUBLIC
    SHADELAB_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    SHADELAB_BINARY="$<TARGET_FILE:shadelab>")

# Unit tests: CPU code only (scene loading, reference shading models, camera, CLI parsing).
file(GLOB unit_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/unit/*.cpp)
add_executable(shadelab_unit_tests ${unit_sources})
target_link_libraries(shadelab_unit_tests PRIVATE shadelab_test_support GTest::gtest_main)
gtest_discover_tests(shadelab_unit_tests PROPERTIES LABELS unit DISCOVERY_TIMEOUT 60)

# GPU tests: headless rendering on the best Vulkan device (lavapipe without a GPU), with
# validation and synchronization validation; any validation message fails the test.
file(GLOB gpu_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/gpu/*.cpp)
add_executable(shadelab_gpu_tests ${gpu_sources})
target_link_libraries(shadelab_gpu_tests PRIVATE shadelab_test_support GTest::gtest_main)
gtest_discover_tests(shadelab_gpu_tests PROPERTIES LABELS gpu TIMEOUT 300 DISCOVERY_TIMEOUT 60)
# The reference, view, split-view and steady-state suites again on the deferred render path
# (README, "Render paths"), as "deferred.*" tests; the fixture fails any whose frames fall back
# to the forward path. Textured suites need per-pixel texture indexing, which lavapipe lacks;
# scripts/gpu_check.py runs them deferred on GPUs that have it. Of the white-furnace cases,
# those of every model and of multiple scattering: the 24 cases of pbr-custom's term
# combinations test the terms' tables, which do not depend on the path.
set(SHADELAB_DEFERRED_SUITES
    "*ShadingModels*:*ComponentViews*:*RegistryViews*:DebugViews.*:SplitView.*:*LightLinearity*:*WhiteFurnace*/blinn_phong_*:*WhiteFurnace*/pbr_*:*WhiteFurnace*/custom_default_*:*WhiteFurnace*/multiscatter_*:*SplitSumError*:EnvironmentLighting.SkyboxShowsTheMapWhereNothingIsDrawn:EnvironmentLighting.UnlitFramesKeepTheConstantAmbient:BackfaceCulling.*:SteadyState.FramesAllocateNothingWriteNoDescriptorsCreateNoPipelines:SteadyState.EnvironmentFramesAllocateNothingWriteNoDescriptorsCreateNoPipelines:RenderPaths.*:ToneMapping.*:Msaa.*:SteadyState.HoldsWithMsaaAndChangingToneMapping"
    CACHE INTERNAL "the GPU tests run on both render paths")
gtest_discover_tests(shadelab_gpu_tests TEST_PREFIX "deferred." TEST_FILTER "${SHADELAB_DEFERRED_SUITES}"
                     PROPERTIES LABELS gpu TIMEOUT 300 ENVIRONMENT "SHADELAB_TEST_PATH=deferred"
                     DISCOVERY_TIMEOUT 60)
# The same suites with the deferred path shading in the fragment stage from its G-buffer
# (DeferredShading::Fragment, untextured scenes at 1x; frames it cannot shade use the compute
# pass), as "deferred-fragment.*" tests. The render-path and MSAA suites are the compute
# pass's; FragmentStageShading compares this shading with the forward path in every stage.
set(SHADELAB_DEFERRED_FRAGMENT_SUITES
    "*ShadingModels*:*ComponentViews*:*RegistryViews*:DebugViews.*:SplitView.*:*LightLinearity*:*WhiteFurnace*/blinn_phong_*:*WhiteFurnace*/pbr_*:*WhiteFurnace*/custom_default_*:*WhiteFurnace*/multiscatter_*:*SplitSumError*:EnvironmentLighting.SkyboxShowsTheMapWhereNothingIsDrawn:EnvironmentLighting.UnlitFramesKeepTheConstantAmbient:BackfaceCulling.*:SteadyState.FramesAllocateNothingWriteNoDescriptorsCreateNoPipelines:SteadyState.EnvironmentFramesAllocateNothingWriteNoDescriptorsCreateNoPipelines:ToneMapping.*"
    CACHE INTERNAL "the GPU tests run on the deferred path's fragment-stage shading")
gtest_discover_tests(shadelab_gpu_tests TEST_PREFIX "deferred-fragment."
                     TEST_FILTER "${SHADELAB_DEFERRED_FRAGMENT_SUITES}"
                     PROPERTIES LABELS gpu TIMEOUT 300
                     ENVIRONMENT "SHADELAB_TEST_PATH=deferred-fragment" DISCOVERY_TIMEOUT 60)

# End-to-end tests of the command line and the window (Xvfb + xdotool), in Python.
find_package(Python3 REQUIRED COMPONENTS Interpreter)

# The include layers of src/ (README, "Architecture"): no include runs upward, no cycle.
add_test(NAME layers.includes
         COMMAND ${Python3_EXECUTABLE} ${PROJECT_SOURCE_DIR}/scripts/check_layers.py ${PROJECT_SOURCE_DIR})
set_tests_properties(layers.includes PROPERTIES LABELS unit)
file(GLOB e2e_scripts CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/e2e/test_*.py
     ${CMAKE_CURRENT_SOURCE_DIR}/window/test_*.py)
foreach(script IN LISTS e2e_scripts)
    get_filename_component(name ${script} NAME_WE)
    get_filename_component(folder ${script} DIRECTORY)
    get_filename_component(label ${folder} NAME)
    add_test(NAME ${label}.${name}
             COMMAND ${Python3_EXECUTABLE} ${script} $<TARGET_FILE:shadelab>)
    set_tests_properties(${label}.${name} PROPERTIES LABELS ${label} TIMEOUT 1200)
endforeach()

add_subdirectory(robustness)

# Documentation tools built on the test support (not tests): the README's split-sum error
# picture (scripts/make-docs runs it).
add_executable(shadelab_split_sum_error_map ${CMAKE_CURRENT_SOURCE_DIR}/tools/split_sum_error_map.cpp)
target_link_libraries(shadelab_split_sum_error_map PRIVATE shadelab_test_support)
