# Included right after project() by the asan preset (CMAKE_PROJECT_INCLUDE in CMakePresets.json):
# links keep_vulkan_loaded.cpp into every executable of that build, so that LeakSanitizer can
# name the Vulkan libraries its reports come from (see that file and lsan.supp).
add_library(shadelab_keep_vulkan_loaded OBJECT ${CMAKE_CURRENT_LIST_DIR}/keep_vulkan_loaded.cpp)
link_libraries("$<$<STREQUAL:$<TARGET_PROPERTY:TYPE>,EXECUTABLE>:shadelab_keep_vulkan_loaded>")
