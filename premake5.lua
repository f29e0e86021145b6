-- shadelab for premake5 (5.0 beta). CMake stays the primary, tested build; this file describes
-- the same library, program, embedded shaders and test programs, from the same globs, linking
-- the same libraries (cmake/Dependencies.cmake). README.md, "Building with premake5", says how
-- to use it and which parts of it are verified how.
--
--   Linux:   premake5 gmake2 && make config=release     (premake 5.0.0-beta5 on: premake5 gmake)
--            builds build/premake/bin/Release/shadelab
--   Windows: premake5 vs2022 --deps=DIR, then build shadelab.sln

require("premake", ">=5.0.0-beta1") -- externalincludedirs

newoption {
    trigger = "deps",
    value = "DIR",
    description = "Windows: folder with include/ and lib/ of GLFW, tinyobjloader, meshoptimizer, "
        .. "stb, CLI11 and GoogleTest, such as vcpkg's installed/x64-windows-static",
}

local root = _MAIN_SCRIPT_DIR
local generated = root .. "/build/premake/generated" -- glslc's output; embedded_shaders.cpp includes it
local windows = os.istarget("windows")
local vulkan_sdk = os.getenv("VULKAN_SDK") or ""
local deps = _OPTIONS["deps"] or ""

-- volk comes as source, volk.c beside volk.h: /usr/include on Debian (libvulkan-volk-dev), the
-- Vulkan SDK's Include/Volk on Windows.
local volk_dir
if windows then
    volk_dir = vulkan_sdk .. "/Include/Volk"
else
    volk_dir = os.findheader("volk.c") or ""
end

-- Missing dependencies fail here, naming what to install, rather than halfway through a build.
if _ACTION then
    if not os.isfile(volk_dir .. "/volk.c") then
        error("shadelab: volk.c not found; install libvulkan-volk-dev (Debian) or the Vulkan SDK "
            .. "with VULKAN_SDK set (Windows)", 0)
    end
    if windows and not os.isdir(deps .. "/include") then
        error("shadelab: --deps=DIR must name a folder with include/ and lib/ (see README)", 0)
    end
    if os.istarget("linux") and os.ishost("linux") then
        local debian = { { "glfw", "libglfw3-dev" }, { "tinyobjloader", "libtinyobjloader-dev" },
                         { "meshoptimizer", "libmeshoptimizer-dev" }, { "stb", "libstb-dev" } }
        for _, dependency in ipairs(debian) do
            if not os.findlib(dependency[1]) then
                error(("shadelab: lib%s not found; apt-get install %s"):format(table.unpack(dependency)), 0)
            end
        end
        if not os.pathsearch("glslc", os.getenv("PATH")) then
            error("shadelab: glslc not found; apt-get install glslc", 0)
        end
    end
end

-- Debian's libstb holds the implementation of stb_image_write; elsewhere stb is header-only, so
-- the Windows build compiles it from this one-line file.
local stb_implementation = generated .. "/stb_image_write.c"
if _ACTION and windows then
    os.mkdir(generated)
    io.writefile(stb_implementation, "#define STB_IMAGE_WRITE_IMPLEMENTATION\n#include <stb_image_write.h>\n")
end

workspace "shadelab"
    configurations { "Debug", "Release" }
    location "."                       -- the Makefile / shadelab.sln; everything else in build/premake
    language "C++"
    cppdialect "C++20"
    targetdir "build/premake/bin/%{cfg.buildcfg}"
    objdir "build/premake/obj/%{cfg.buildcfg}/%{prj.name}"
    startproject "shadelab"

    -- As shadelab_core's public settings in src/CMakeLists.txt and volk's in Dependencies.cmake.
    defines { "GLM_FORCE_DEPTH_ZERO_TO_ONE", "GLM_FORCE_RADIANS", "GLFW_INCLUDE_NONE", "VK_NO_PROTOTYPES" }
    includedirs { "src", "shaders" }

    filter "configurations:Debug"
        symbols "On"
        defines { "SHADELAB_DEFAULT_VALIDATION=1" } -- as CMake's debug preset
    filter "configurations:Release"
        optimize "Speed"
        defines { "NDEBUG" }

    filter "system:not windows"
        externalincludedirs { "/usr/include/stb" } -- Debian's libstb-dev (pkg-config stb)
        buildoptions { "-Wall", "-Wextra", "-Wpedantic", "-Wshadow", "-Wno-missing-field-initializers" }
    filter "system:windows"
        architecture "x86_64"
        staticruntime "On" -- matches the x64-windows-static libraries
        warnings "Extra"
        -- on Debian all of these are on the compiler's default path (never -isystem /usr/include:
        -- it breaks libstdc++'s #include_next)
        externalincludedirs { vulkan_sdk .. "/Include", volk_dir, deps .. "/include" }
        libdirs { deps .. "/lib", deps .. "/lib/manual-link" } -- vcpkg keeps gtest_main in manual-link
    filter {}

-- Programs link shadelab_core and volk, then the system libraries (in this order, for GNU ld).
local function link_shadelab_core()
    links { "shadelab_core", "volk" }
    filter "system:not windows"
        links { "glfw", "tinyobjloader", "meshoptimizer", "stb", "dl", "pthread" }
    filter "system:windows"
        links { "glfw3", "tinyobjloader", "meshoptimizer" }
    filter {}
end

-- Every shaders/*.vert and *.frag, compiled to a C initializer list with CMake's glslc flags
-- (cmake/Shaders.cmake). A project of its own, built before shadelab_core, so that with make -j
-- no .spv.inc is still being written while embedded_shaders.cpp compiles. The depfile is written
-- as CMake's is, but premake's generators do not read depfiles: every shader lists every
-- included file as an input instead.
project "shaders"
    kind "Utility"
    location "build/premake"
    files { "shaders/*.vert", "shaders/*.frag" }

    filter "files:**.vert or **.frag"
        buildmessage "glslc %{file.name}"
        buildcommands {
            '{MKDIR} "' .. generated .. '"',
            'glslc --target-env=vulkan1.3 -Werror -O -mfmt=c -I "' .. root .. '/shaders"'
                .. ' -MD -MF "' .. generated .. '/%{file.name}.spv.inc.d"'
                .. ' -o "' .. generated .. '/%{file.name}.spv.inc" "%{!file.abspath}"',
        }
        buildoutputs { generated .. "/%{file.name}.spv.inc" }
        buildinputs(table.join(os.matchfiles(root .. "/shaders/**.glsl"),
                               os.matchfiles(root .. "/shaders/shared/*.h")))
    filter {}

-- volk.c, compiled once into its own library, as in Dependencies.cmake; its warnings are not ours.
project "volk"
    kind "StaticLib"
    language "C"
    location "build/premake"
    files { volk_dir .. "/volk.c" }
    warnings "Off"

-- Everything but main(), so the tests link exactly the code that ships (as in CMake).
project "shadelab_core"
    kind "StaticLib"
    location "build/premake"
    dependson { "shaders" }
    files { "src/**.cpp", "shaders/embedded_shaders.cpp" }
    removefiles { "src/main.cpp" }
    includedirs { generated }
    filter "system:windows"
        files { stb_implementation }
    filter {}

project "shadelab"
    kind "ConsoleApp"
    location "build/premake"
    files { "src/main.cpp" }
    link_shadelab_core()

-- The unit and GPU test programs of tests/CMakeLists.txt; the end-to-end and window tests run
-- under CTest only.
for _, suite in ipairs({ "unit", "gpu" }) do
    project("shadelab_" .. suite .. "_tests")
        kind "ConsoleApp"
        location "build/premake"
        files { "tests/" .. suite .. "/*.cpp", "tests/support/*.cpp" }
        includedirs { "tests/support" }
        links { "gtest_main", "gtest" }
        link_shadelab_core()
end
