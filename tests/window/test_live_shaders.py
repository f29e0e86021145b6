"""Live shader editing: the viewer on a copy of shaders/ (--shader-dir) under Xvfb, the copy
edited while it runs."""
import os
import re
import sys
import time

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
import common  # noqa: E402
from test_shader_dir import FINAL_OUTPUT, MAGENTA, copy_shaders, edit, save  # noqa: E402
from test_viewer import Viewer, VirtualDisplay  # noqa: E402

# The viewer polls the sources every 200 ms; a lavapipe frame of this size takes far less
# than a second, so a swap must show well within this bound.
RELOAD_SECONDS = 10


def panel_top(rows):
    """The top of the control panel (placed at 10, 10 and 360 wide), above its Scene section."""
    return [row[10:370] for row in rows[10:110]]


class LiveShaders(common.TempDirTestCase):
    def setUp(self):
        super().setUp()
        self.display = VirtualDisplay()

    def tearDown(self):
        self.display.close()
        super().tearDown()

    def test_saving_swaps_the_pipelines_and_errors_keep_the_last_good_ones(self):
        shaders = copy_shaders(self.temp)
        pbr = os.path.join(shaders, "PBR.frag")
        with open(pbr) as f:
            original = f.read()
        with Viewer(self.display.display, "--size", "400x300", "--shader-dir", shaders,
                    cwd=self.temp) as viewer:
            viewer.wait_for_line(r"panel=on split=off")
            window = viewer.window()
            viewer.key(window, "space")  # paused: every frame shows the same scene
            viewer.wait_for_line(r"animation=off")

            def count(pattern, lines):
                return sum(1 for line in list(lines) if re.search(pattern, line))

            def wait_for_count(pattern, lines, wanted, timeout=RELOAD_SECONDS):
                deadline = time.monotonic() + timeout
                while count(pattern, lines) < wanted and time.monotonic() < deadline:
                    time.sleep(0.05)
                self.assertEqual(count(pattern, lines), wanted,
                                 f"{pattern!r}: stdout={viewer.stdout} stderr={viewer.stderr}")
                return time.monotonic()

            shots = []

            def screenshot(keys="F12"):
                viewer.key(window, keys)
                wait_for_count(r"^shadelab: screenshot .*\.png$", viewer.stdout, len(shots) + 1,
                               timeout=60)
                line = [line for line in list(viewer.stdout)
                        if re.match(r"^shadelab: screenshot .*\.png$", line)][-1]
                shots.append(line.split(" ", 2)[2])
                return common.read_png(shots[-1])[2]

            before = screenshot()
            reloaded = r"^shadelab: shaders reloaded: PBR\.frag$"

            # A changed constant: the next frames show it.
            saved = time.monotonic()
            edit(pbr, FINAL_OUTPUT, "outColor = vec4(1.0, 0.0, 1.0, 1.0);")
            swapped = wait_for_count(reloaded, viewer.stdout, 1)
            self.assertLess(swapped - saved, RELOAD_SECONDS)
            edited = screenshot()
            compiled_window = screenshot("ctrl+F12")
            self.assertNotEqual(edited, before)
            self.assertGreater(sum(row.count(MAGENTA) for row in edited), 400 * 300 // 8)

            # A syntax error: reported with file and line, the image stays as it was.
            save(pbr, original.replace(FINAL_OUTPUT, "outColor = vec4(undeclaredColour, 1.0);", 1))
            error_line = original[:original.index(FINAL_OUTPUT)].count("\n") + 1
            located = "^shadelab: " + re.escape(pbr) + f":{error_line}: error: "
            wait_for_count(located, viewer.stderr, 1)
            self.assertEqual(screenshot(), edited)
            # The panel's Shaders section, at its top, shows the error: the window differs there
            # from the shot taken before it, while the scene did not change.
            with_error = screenshot("ctrl+F12")
            self.assertNotEqual(panel_top(with_error), panel_top(compiled_window))
            self.assertEqual(count(reloaded, viewer.stdout), 1)

            # Fixed: the original shader, and the original image, are back.
            save(pbr, original)
            wait_for_count(reloaded, viewer.stdout, 2)
            self.assertEqual(screenshot(), before)

            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        self.assertEqual([line for line in viewer.stderr if "validation" in line.lower()], [])
        # Reported once for the save, not again for each frame that keeps the last good shader.
        self.assertEqual(count(located, viewer.stderr), 1, viewer.stderr)


if __name__ == "__main__":
    common.main()
