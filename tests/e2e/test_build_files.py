"""premake5.lua against the CMake build: premake5's gmake2 makefiles compile the same sources as
CMake (its compile_commands.json), each with the same preprocessor definitions, in Release and
Debug; and premake5 generates the Visual Studio 2022 solution without error, listing the same
sources. Only generation and configuration run here (seconds): scripts/test's premake stage
builds the packaged archive with premake5 and runs its unit tests.

premake5 is looked up as scripts/test does (scripts/lib/common.sh, shadelab_find_premake5:
$SHADELAB_PREMAKE5, ../shared/tools/premake5/premake5, premake5 on PATH); without one the test
is skipped, saying so.
"""
import json
import os
import re
import shlex
import shutil
import subprocess
import tempfile
import unittest
import xml.etree.ElementTree as ElementTree

import common

SOURCE = common.SOURCE_DIR
CONFIGS = {"Release": {"CMAKE_BUILD_TYPE": "Release"},
           "Debug": {"CMAKE_BUILD_TYPE": "Debug", "SHADELAB_DEFAULT_VALIDATION": "ON"}}
# Definitions whose value is a path: equal where both name the same place, after the roots of
# the two builds are replaced by a marker (the program is built into each build's own folder).
PROGRAM = "<the shadelab program>"


def find_premake5():
    script = f'source "{SOURCE}/scripts/lib/common.sh" && shadelab_find_premake5'
    result = subprocess.run(["bash", "-c", script], capture_output=True, text=True)
    return result.stdout.strip() if result.returncode == 0 else None


PREMAKE5 = find_premake5()


def copy_sources(destination):
    """The tree without build output: premake writes its Makefile at the top of the tree."""
    shutil.copytree(SOURCE, destination, symlinks=True,
                    ignore=shutil.ignore_patterns("build", "out", ".git", "__pycache__",
                                                  "Makefile", "shadelab.sln"))


def normalise_define(define, root):
    name, _, value = define.partition("=")
    value = value.replace(root, "<root>")
    if name == "SHADELAB_BINARY":
        # CMake's build/<preset>/src/shadelab, premake's build/premake/bin/<config>/shadelab
        value = PROGRAM if value.strip('"').endswith("/shadelab") else value
    return f"{name}={value}" if value else name


def is_generated(path):
    return "/build/" in path or path.startswith("<build>")


def cmake_compiles(root, build, settings):
    """{source: sorted definitions} from a fresh CMake configuration's compile_commands.json."""
    options = [f"-D{key}={value}" for key, value in settings.items()]
    subprocess.run(["cmake", "-S", root, "-B", build, "-G", "Ninja",
                    "-DCMAKE_EXPORT_COMPILE_COMMANDS=ON", *options],
                   check=True, capture_output=True, text=True, timeout=300)
    with open(os.path.join(build, "compile_commands.json")) as f:
        entries = json.load(f)
    compiles = {}
    for entry in entries:
        source = os.path.normpath(os.path.join(entry["directory"], entry["file"]))
        arguments = entry.get("arguments") or shlex.split(entry["command"])
        defines = []
        for i, argument in enumerate(arguments):
            if argument == "-D":
                defines.append(arguments[i + 1])
            elif argument.startswith("-D"):
                defines.append(argument[2:])
        key = source.replace(build, "<build>").replace(root, "<root>")
        if key in compiles:
            raise AssertionError(f"{key} compiled twice by CMake")
        compiles[key] = sorted(normalise_define(d, root) for d in defines)
    return compiles


def premake_compiles(root, config):
    """{source: sorted definitions} for `config` from premake5's gmake2 makefiles."""
    folder = os.path.join(root, "build", "premake")
    compiles = {}
    for name in sorted(os.listdir(folder)):
        if not name.endswith(".make"):
            continue
        with open(os.path.join(folder, name)) as f:
            text = f.read()
        sources = re.findall(r"^\$\(OBJDIR\)/[^:\s]+\.o: (\S+)$", text, re.M)
        if not sources:
            continue  # a utility project (the shaders, the commit): nothing compiled
        block = re.search(rf"ifeq \(\$\(config\),{config.lower()}\)\n(.*?)\n(?:else|endif)",
                          text.replace("else ifeq", "endif\nifeq"), re.S)
        if block is None:
            raise AssertionError(f"{name}: no {config} configuration")
        defines = []
        for line in re.findall(r"^DEFINES \+=(.*)$", block.group(1), re.M):
            defines += [d[2:] for d in shlex.split(line)]
        if "Per File Configurations" in text and "PERFILE_FLAGS" in text:
            raise AssertionError(f"{name}: per-file settings, which this test does not read")
        for source in sources:
            path = os.path.normpath(os.path.join(folder, source))
            key = path.replace(os.path.join(root, "build", "premake", "generated"), "<build>")
            key = key.replace(root, "<root>")
            if key in compiles:
                raise AssertionError(f"{key} compiled twice by premake")
            compiles[key] = sorted(normalise_define(d, root) for d in defines)
    return compiles


@unittest.skipIf(PREMAKE5 is None, "no premake5: set SHADELAB_PREMAKE5, put premake5 on PATH, "
                                   "or keep the shared tools beside the repository")
class BuildFiles(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._temp = tempfile.TemporaryDirectory(prefix="shadelab-build-files-")
        cls.root = os.path.join(cls._temp.name, "shadelab")
        copy_sources(cls.root)
        # One CMake configuration per build type, shared by the tests (each takes seconds).
        cls.cmake = {config: cmake_compiles(cls.root, os.path.join(cls._temp.name, "cmake-" + config),
                                            settings)
                     for config, settings in CONFIGS.items()}

    @classmethod
    def tearDownClass(cls):
        cls._temp.cleanup()

    def premake(self, *args, env=None):
        result = subprocess.run([PREMAKE5, *args], cwd=self.root, capture_output=True, text=True,
                                timeout=120, env=env)
        self.assertEqual(result.returncode, 0, result.stdout + result.stderr)
        return result

    def test_gmake2_compiles_what_cmake_compiles_with_the_same_definitions(self):
        self.premake("gmake2")
        for config in CONFIGS:
            with self.subTest(config=config):
                cmake = self.cmake[config]
                premake = premake_compiles(self.root, config)
                # Sources the builds generate (the commit, in each build's folder) are compared
                # by name.
                self.assertEqual(sorted(os.path.basename(s) for s in cmake if is_generated(s)),
                                 sorted(os.path.basename(s) for s in premake if is_generated(s)))
                ours = {s: d for s, d in cmake.items() if not is_generated(s)}
                theirs = {s: d for s, d in premake.items() if not is_generated(s)}
                self.assertEqual(sorted(set(ours) - set(theirs)), [],
                                 "compiled by CMake, not by premake")
                self.assertEqual(sorted(set(theirs) - set(ours)), [],
                                 "compiled by premake, not by CMake")
                differences = {s: {"cmake": ours[s], "premake": theirs[s]}
                               for s in ours if ours[s] != theirs[s]}
                self.assertEqual(differences, {}, "different definitions")
                # Not vacuous: the program, every test program and the definitions tests use.
                self.assertIn("<root>/src/main.cpp", ours)
                self.assertIn("<root>/tests/unit/test_key_bindings.cpp", ours)
                self.assertIn(f'SHADELAB_SOURCE_DIR="<root>"',
                              ours["<root>/tests/unit/test_key_bindings.cpp"])
                self.assertGreater(len(ours), 100)

    def test_vs2022_solution_is_generated_with_the_same_sources(self):
        # premake5.lua asks for the Vulkan SDK's volk and a dependency folder on Windows; empty
        # stand-ins are enough to generate (nothing is built).
        sdk = os.path.join(self._temp.name, "VulkanSDK")
        os.makedirs(os.path.join(sdk, "Include", "Volk"))
        open(os.path.join(sdk, "Include", "Volk", "volk.c"), "w").close()
        deps = os.path.join(self._temp.name, "deps")
        os.makedirs(os.path.join(deps, "include"))
        os.makedirs(os.path.join(deps, "src", "imgui", "backends"))
        self.premake("vs2022", f"--deps={deps}", env=dict(os.environ, VULKAN_SDK=sdk))
        self.assertTrue(os.path.isfile(os.path.join(self.root, "shadelab.sln")))
        ours = set()
        projects = [p for p in os.listdir(os.path.join(self.root, "build", "premake"))
                    if p.endswith(".vcxproj")]
        self.assertIn("shadelab_unit_tests.vcxproj", projects)
        for project in projects:
            tree = ElementTree.parse(os.path.join(self.root, "build", "premake", project))
            for element in tree.iter():
                if element.tag.endswith("}ClCompile") and "Include" in element.attrib:
                    path = element.attrib["Include"].replace("\\", "/")
                    path = os.path.normpath(os.path.join(self.root, "build", "premake", path))
                    # The project's own sources (volk and ImGui come from the stand-ins).
                    if path.startswith(self.root + "/") and "/build/" not in path:
                        ours.add(path.replace(self.root, "<root>"))
        expected = {s for s in self.cmake["Release"] if s.startswith("<root>/")}
        self.assertEqual(sorted(expected - ours), [], "missing from the Visual Studio projects")
        self.assertEqual(sorted(ours - expected), [], "only in the Visual Studio projects")


if __name__ == "__main__":
    common.main()
