"""--shader-dir: the GLSL of a folder compiled at run time instead of the built-in SPIR-V."""
import os
import re
import shutil

import common
from common import run

MAGENTA = (255, 0, 255)
FINAL_OUTPUT = "outColor = vec4(radiance, outputAlpha(f));"


def copy_shaders(folder):
    target = os.path.join(folder, "shaders")
    shutil.copytree(os.path.join(common.SOURCE_DIR, "shaders"), target)
    return target


def save(path, text):
    """Writes `text` to `path` as editors save: a new file renamed over the old one, so a
    watcher polling the file never reads it half written."""
    temporary = path + ".saving"
    with open(temporary, "w") as f:
        f.write(text)
    os.replace(temporary, path)


def edit(path, old, new):
    with open(path) as f:
        text = f.read()
    assert old in text, f"{old!r} not in {path}"
    save(path, text.replace(old, new, 1))


def insert_line(path, number, line):
    with open(path) as f:
        lines = f.readlines()
    lines.insert(number - 1, line + "\n")
    save(path, "".join(lines))


class ShaderDir(common.TempDirTestCase):
    def render(self, name, *args):
        out = self.path(name)
        result = run("render", "--validation", "--size", "96x64", "-o", out, *args)
        self.assertEqual(result.returncode, 0, result.stderr)
        return common.read_png(out)[2]

    def test_the_checkouts_shaders_render_the_built_in_image(self):
        built_in = self.render("built-in.png")
        compiled = self.render("compiled.png", "--shader-dir",
                               os.path.join(common.SOURCE_DIR, "shaders"))
        self.assertEqual(compiled, built_in)

    def test_an_edited_shader_renders_the_edit(self):
        shaders = copy_shaders(self.temp)
        edit(os.path.join(shaders, "PBR.frag"), FINAL_OUTPUT, "outColor = vec4(1.0, 0.0, 1.0, 1.0);")
        built_in = self.render("built-in.png")
        edited = self.render("edited.png", "--shader-dir", shaders)
        magenta = 0
        for y, row in enumerate(edited):
            for x, pixel in enumerate(row):
                if pixel == MAGENTA:
                    magenta += 1
                else:  # only the background is left as it was
                    self.assertEqual(pixel, built_in[y][x], (x, y))
        self.assertGreater(magenta, 96 * 64 // 4)
        self.assertNotIn(MAGENTA, {pixel for row in built_in for pixel in row})
        # blinn-phong has shaders of its own: untouched by the edit.
        self.assertEqual(self.render("bp-edited.png", "--shader-dir", shaders, "--shading", "blinn-phong"),
                         self.render("bp.png", "--shading", "blinn-phong"))

    def test_a_broken_shader_is_one_line_naming_file_and_line(self):
        shaders = copy_shaders(self.temp)
        pbr = os.path.join(shaders, "PBR.frag")
        with open(pbr) as f:
            line = f.read().split("\n").index("void shadeFragment() {") + 1  # outside any function
        insert_line(pbr, line, "float broken = ;")
        out = self.path("broken.png")
        for command in (["render", "-o", out], ["bench", "--frames", "1", "--warmup", "0"],
                        ["view"]):  # the viewer stops before it opens a window
            result = run(*command, "--shader-dir", shaders)
            self.assertEqual(result.returncode, 1, (command, result.stderr))
            lines = result.stderr.splitlines()
            self.assertEqual(len(lines), 1, (command, lines))
            self.assertRegex(lines[0], "^shadelab: error: " + re.escape(os.path.join(shaders, "PBR.frag"))
                             + f":{line}: error: .+")
        self.assertFalse(os.path.exists(out))

    def test_an_error_in_an_included_file_names_that_file(self):
        shaders = copy_shaders(self.temp)
        insert_line(os.path.join(shaders, "shared", "gpu_types.h"), 2, "#error planted")
        result = run("render", "-o", self.path("x.png"), "--shader-dir", shaders)
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(len(result.stderr.splitlines()), 1, result.stderr)
        self.assertIn(os.path.join(shaders, "shared", "gpu_types.h") + ":2: error: ", result.stderr)
        self.assertIn("planted", result.stderr)

    def test_a_missing_folder_or_shader_is_one_line(self):
        missing = self.path("nowhere")
        result = run("render", "-o", self.path("x.png"), "--shader-dir", missing)
        self.assertEqual(result.returncode, 1)
        self.assertEqual(result.stderr, f"shadelab: error: --shader-dir {missing}: not a folder\n")
        shaders = copy_shaders(self.temp)
        os.remove(os.path.join(shaders, "output.frag"))
        result = run("render", "-o", self.path("x.png"), "--shader-dir", shaders)
        self.assertEqual(result.returncode, 1)
        self.assertEqual(result.stderr, "shadelab: error: "
                         + os.path.join(shaders, "output.frag") + ": error: no such file\n")


if __name__ == "__main__":
    common.main()
