"""The submission archive: scripts/package's file list, then the README's test command run from
the unpacked archive alone, which must build everything and pass the whole suite."""
import os
import subprocess
import tarfile
import tempfile
import unittest

import common

SOURCE = common.SOURCE_DIR
# Set for the suite run inside the unpacked archive, so that run does not package itself again.
NESTED = "SHADELAB_INSIDE_PACKAGE_TEST"

REQUIRED = [
    "README.md", "third_party.md", "premake5.lua", "CMakeLists.txt", "CMakePresets.json",
    "shaders/BlinnPhong.vert", "shaders/BlinnPhong.frag", "shaders/PBR.vert", "shaders/PBR.frag",
    "assets/materialtest.obj", "assets/materialtest.mtl", "scripts/test",
]


def forbidden(name):
    """Why `name` (relative to shadelab/) must not be in the archive, or None."""
    parts = name.split("/")
    if parts[0] in ("build", "out"):
        return "build output"
    if ".git" in parts:
        return "version control"
    if name.endswith((".spv", ".o")) or parts[-1] == "CMakeCache.txt":
        return "build output"
    return None


def git(*args):
    return subprocess.run(["git", "-C", SOURCE, *args], capture_output=True, text=True,
                          check=True).stdout


@unittest.skipIf(os.environ.get(NESTED), "already inside the package test's own run")
@unittest.skipUnless(os.path.isdir(os.path.join(SOURCE, ".git")) or
                     os.path.isfile(os.path.join(SOURCE, ".git")),
                     "not a git checkout: the archive is built from git's file list")
class Package(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls._temp = tempfile.TemporaryDirectory(prefix="shadelab-package-")
        cls.temp = cls._temp.name
        dirty = git("status", "--porcelain", "--untracked-files=no").strip() != ""
        command = [os.path.join(SOURCE, "scripts", "package"), "--output-dir", cls.temp]
        if dirty:
            command.append("--allow-dirty")
        result = subprocess.run(command, capture_output=True, text=True, timeout=120)
        if result.returncode != 0:
            raise AssertionError(f"scripts/package failed:\n{result.stderr}")
        cls.archive = result.stdout.strip().splitlines()[-1]
        with tarfile.open(cls.archive) as tar:
            cls.members = tar.getmembers()

    @classmethod
    def tearDownClass(cls):
        cls._temp.cleanup()

    def test_archive_is_named_after_the_commit(self):
        short_hash = git("rev-parse", "--short", "HEAD").strip()
        self.assertEqual(os.path.basename(self.archive), f"shadelab-{short_hash}.tar.gz")

    def test_archive_holds_the_tracked_files_and_nothing_else(self):
        names = set()
        for member in self.members:
            self.assertTrue(member.name.startswith("shadelab/"), member.name)
            name = member.name[len("shadelab/"):]
            self.assertIsNone(forbidden(name), name)
            names.add(name)
        for name in REQUIRED:
            self.assertIn(name, names)
        tracked = {name for name in git("ls-files", "-z").split("\0")
                   if name and os.path.lexists(os.path.join(SOURCE, name))
                   and os.path.basename(name) not in (".gitignore", ".gitattributes", ".gitmodules")}
        self.assertEqual(names, tracked)

    def test_unpacked_archive_builds_passes_and_renders(self):
        unpacked = tempfile.TemporaryDirectory(prefix="shadelab-unpacked-")
        self.addCleanup(unpacked.cleanup)
        with tarfile.open(self.archive) as tar:
            # the "data" filter (where Python has it) refuses links and paths out of the folder
            safe = {"filter": "data"} if hasattr(tarfile, "data_filter") else {}
            tar.extractall(unpacked.name, **safe)
        root = os.path.join(unpacked.name, "shadelab")
        # The unpacked copy proves that the archive alone builds everything (every target,
        # the GPU and window test programs too), passes the tests that read the sources
        # (unit and robustness: the shader table, the generated GLSL, the registry's README
        # tables) and renders. The GPU, window and end-to-end tests would only repeat, on the
        # same sources, what the outer suite runs, and double its time on a 2-core machine.
        env = dict(os.environ, **{NESTED: "1", "SHADELAB_TEST_STAGES": "release"})
        # A fresh configure and build of everything (3 to 5 minutes on 2 cores), then ctest;
        # the time limit stays below CTest's 1200 s so that a slow run still shows its output.
        result = subprocess.run([os.path.join(root, "scripts", "test"), "-L", "unit|robustness"],
                                cwd=root, env=env, stdin=subprocess.DEVNULL, capture_output=True,
                                text=True, timeout=1140)
        output = result.stdout + result.stderr
        self.assertEqual(result.returncode, 0, failure_report(output))
        self.assertIn("100% tests passed", output, failure_report(output))
        image = os.path.join(unpacked.name, "materialtest.png")
        render = subprocess.run([os.path.join(root, "build", "release", "src", "shadelab"),
                                 "render", "-o", image, "--size", "160x120"],
                                cwd=unpacked.name, env=env, stdin=subprocess.DEVNULL,
                                capture_output=True, text=True, timeout=300)
        self.assertEqual(render.returncode, 0, render.stderr)
        with open(image, "rb") as png:
            self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n")


def failure_report(output):
    """What a failed nested run needs to show: the failing tests' own output and the end."""
    lines = output.splitlines()
    marks = [i for i, line in enumerate(lines)
             if "FAIL" in line or "Error" in line or "Traceback" in line]
    picked = []
    for i in marks[:20]:
        picked.extend(lines[max(0, i - 3):i + 12])
    return "\n".join(picked)[-12000:] + "\n...\n" + output[-3000:]


if __name__ == "__main__":
    common.main()
