"""The viewer in a real window under Xvfb, driven by xdotool: frames, resizes, keys, quit."""
import os
import re
import subprocess
import sys
import threading
import time
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
import common  # noqa: E402


class VirtualDisplay:
    """An Xvfb server on a free display number (chosen by Xvfb itself via -displayfd)."""

    def __init__(self):
        read_fd, write_fd = os.pipe()
        self.process = subprocess.Popen(
            ["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1600x1200x24", "-nolisten",
             "tcp"], pass_fds=(write_fd,), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        with os.fdopen(read_fd) as pipe:
            self.display = ":" + pipe.readline().strip()

    def close(self):
        self.process.terminate()
        self.process.wait(timeout=10)


class Viewer:
    """shadelab view in the virtual display; collects its output lines as they come."""

    def __init__(self, display, *args, cwd=None, env_extra=None, stdin=None):
        env = common.test_environment(dict({"DISPLAY": display}, **(env_extra or {})))
        env.pop("WAYLAND_DISPLAY", None)
        self.display = display
        self.process = subprocess.Popen([common.BINARY, "view", "--validation", *args],
                                        stdin=stdin, stdout=subprocess.PIPE,
                                        stderr=subprocess.PIPE, text=True, env=env, cwd=cwd)
        self.stdout = []
        self.stderr = []
        self._threads = [threading.Thread(target=self._collect, args=(self.process.stdout, self.stdout)),
                         threading.Thread(target=self._collect, args=(self.process.stderr, self.stderr))]
        for thread in self._threads:
            thread.daemon = True
            thread.start()

    def __enter__(self):
        return self

    def __exit__(self, *exception):
        if self.process.poll() is None:  # a failed test must not leave the viewer running
            self.process.kill()
            self.process.wait(timeout=10)

    @staticmethod
    def _collect(stream, lines):
        with stream:  # closed once the viewer has exited and the pipe is drained
            for line in stream:
                lines.append(line.rstrip("\n"))

    def wait_for_line(self, pattern, timeout=60):
        deadline = time.monotonic() + timeout
        while time.monotonic() < deadline:
            for line in list(self.stdout):
                if re.search(pattern, line):
                    return line
            if self.process.poll() is not None:
                break
            time.sleep(0.05)
        raise AssertionError(f"no output line matching {pattern!r}; stdout={self.stdout} "
                             f"stderr={self.stderr}")

    def xdotool(self, *args):
        env = dict(os.environ, DISPLAY=self.display)
        return subprocess.run(["xdotool", *args], capture_output=True, text=True, env=env,
                              timeout=30, check=True).stdout.strip()

    def window(self):
        return self.xdotool("search", "--sync", "--name", "^shadelab").splitlines()[0]

    def wait_for_title(self, window, pattern, timeout=10):
        deadline = time.monotonic() + timeout
        title = ""
        while time.monotonic() < deadline:
            title = self.xdotool("getwindowname", window)
            if re.search(pattern, title):
                return title
            time.sleep(0.1)
        raise AssertionError(f"window title {title!r} never matched {pattern!r}")

    def title_fps(self, window):
        """The frame rate the window title shows (0 if none yet)."""
        match = re.search(r"- (\d+) fps$", self.xdotool("getwindowname", window))
        return int(match.group(1)) if match else 0

    def key(self, window, *keys):
        self.xdotool("windowfocus", "--sync", window)
        for key in keys:
            self.xdotool("key", key)
            time.sleep(0.15)

    def finish(self, timeout=60):
        code = self.process.wait(timeout=timeout)
        for thread in self._threads:
            thread.join(timeout=5)
        return code


class ViewerWindow(common.TempDirTestCase):
    def setUp(self):
        super().setUp()
        self.display = VirtualDisplay()

    def tearDown(self):
        self.display.close()
        super().tearDown()

    def test_panel_screenshots_and_split_view(self):
        with Viewer(self.display.display, "--size", "400x300", cwd=self.temp) as viewer:
            viewer.wait_for_line(r"panel=on split=off")
            window = viewer.window()
            viewer.key(window, "F1")
            viewer.wait_for_line(r"panel=off")
            viewer.key(window, "m")  # keys work with the panel hidden
            viewer.wait_for_line(r"shading=pbr-custom .* panel=off")
            viewer.key(window, "x")
            viewer.wait_for_line(r"split=blinn-phong")
            viewer.key(window, "F12")
            shot = viewer.wait_for_line(r"^shadelab: screenshot .*\.png$").split(" ", 2)[2]
            viewer.key(window, "shift+F12")
            linear = viewer.wait_for_line(r"^shadelab: screenshot .*\.pfm$").split(" ", 2)[2]
            viewer.key(window, "F1", "ctrl+F12")
            viewer.wait_for_line(r"panel=on")
            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        self.assertEqual([line for line in viewer.stderr if "validation" in line], [])
        self.assertEqual(os.path.dirname(shot), self.temp)  # written into the working directory
        width, height, rows = common.read_png(shot)
        self.assertEqual((width, height), (400, 300))
        self.assertGreater(len({pixel for row in rows for pixel in row}), 50)  # a real image
        pfm_width, pfm_height, _ = common.read_pfm(linear)
        self.assertEqual((pfm_width, pfm_height), (400, 300))
        shots = [name for name in os.listdir(self.temp) if name.endswith(".png")]
        self.assertEqual(len(shots), 3)

    def test_scene_screenshots_leave_out_the_panel(self):
        with Viewer(self.display.display, "--size", "400x300", cwd=self.temp) as viewer:
            viewer.wait_for_line(r"panel=on split=off")
            window = viewer.window()
            viewer.key(window, "space")  # paused: every frame shows the same scene
            viewer.wait_for_line(r"animation=off")
            def shots():
                return [line.split(" ", 2)[2] for line in list(viewer.stdout)
                        if re.match(r"^shadelab: screenshot .*\.png$", line)]

            for count, keys in enumerate((["F12"], ["F1", "F12"], ["F1", "ctrl+F12"]), 1):
                viewer.key(window, *keys)
                deadline = time.monotonic() + 60
                while len(shots()) < count and time.monotonic() < deadline:
                    time.sleep(0.05)
                self.assertEqual(len(shots()), count, viewer.stderr)
            paths = shots()
            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        with_panel, without_panel, window_shot = (common.read_png(path)[2] for path in paths)
        self.assertEqual(with_panel, without_panel, "the panel leaked into a scene screenshot")
        self.assertNotEqual(window_shot, with_panel, "Ctrl+F12 must capture the panel too")

    def test_frames_resizes_keys_and_escape(self):
        # One sample per pixel: this test counts frames, and 4x MSAA costs lavapipe about
        # 3.5x per frame (test_msaa_tone_mapping_and_exposure_are_shown resizes with MSAA).
        with Viewer(self.display.display, "--size", "480x320", "--msaa", "1") as viewer:
            viewer.wait_for_line(r"^shadelab: state shading=pbr view=final lights=1 animation=on "
                                 r"markers=on")
            window = viewer.window()
            time.sleep(1.0)  # let frames render
            for width, height in ((640, 360), (200, 500), (1024, 768), (97, 61), (480, 320)):
                viewer.xdotool("windowsize", "--sync", window, str(width), str(height))
                # Long enough for a frame at each size: a textured-material frame on lavapipe
                # takes up to a second at 1024x768, and resizes within one frame coalesce.
                time.sleep(2.0)
            viewer.key(window, "m")
            viewer.wait_for_line(r"state shading=pbr-custom \(ggx, cook-torrance, lambert\) "
                                 r"view=final")
            viewer.key(window, "n")
            viewer.wait_for_line(r"shading=pbr-custom \(gtr1, cook-torrance, lambert\)")
            viewer.key(window, "n")  # wraps around to the first NDF
            viewer.wait_for_line(r"shading=pbr-custom \(blinn-phong, cook-torrance, lambert\)")
            viewer.key(window, "g", "b")
            viewer.wait_for_line(r"shading=pbr-custom \(blinn-phong, smith-ggx, burley\)")
            viewer.wait_for_title(window, r"pbr-custom \(blinn-phong, smith-ggx, burley\)")
            viewer.key(window, "v")
            viewer.wait_for_line(r"state shading=pbr-custom .* view=normal")
            viewer.key(window, "shift+v", "shift+v")
            # wrapped backwards to the last view
            viewer.wait_for_line(r"state shading=pbr-custom .* view=geometric-normal")
            viewer.key(window, *["shift+v"] * 10)  # back past the material inputs to F0
            viewer.wait_for_line(r"state shading=pbr-custom .* view=F0")
            viewer.key(window, "m")
            viewer.wait_for_line(r"state shading=blinn-phong view=final")  # F0 is PBR-only
            viewer.key(window, "w", "a", "s", "d", "e", "q")  # camera keys must not break anything
            viewer.key(window, "3")
            viewer.wait_for_line(r"state shading=blinn-phong view=final lights=3 animation=on")
            viewer.wait_for_line(r"^  light 2: position .* colour 0\.150,0\.600,0\.180")
            viewer.key(window, "space")
            viewer.wait_for_line(r"lights=3 animation=off")
            viewer.key(window, "1")
            viewer.wait_for_line(r"lights=1 animation=off")
            viewer.key(window, "l")
            viewer.wait_for_line(r"lights=1 animation=off markers=off")
            viewer.wait_for_title(window,
                                  r"^shadelab - materialtest - blinn-phong - view final - 1 light "
                                  r"\(paused\) - MSAA 1x - clamp - \d+ fps")
            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        self.assertEqual([line for line in viewer.stderr if "validation" in line], [])
        summary = viewer.wait_for_line(r"frames, \d+ swapchain recreations")
        frames, recreations = map(int, re.findall(r"\d+", summary))
        # Each of the 30-odd key presses above waited for the state it changes, but the
        # frames drawn meanwhile depend on the machine's load (16 with a build beside it).
        self.assertGreater(frames, 10)
        self.assertGreaterEqual(recreations, 3)  # the resizes recreated the swapchain

    def test_msaa_tone_mapping_and_exposure_are_shown(self):
        with Viewer(self.display.display, "--size", "320x240", "--tonemap", "aces",
                    "--exposure", "1", cwd=self.temp) as viewer:
            # 4 samples by default (lavapipe and every desktop GPU support them).
            viewer.wait_for_line(r"^shadelab: state .* msaa=4 tonemap=aces exposure=\+1\.00$")
            window = viewer.window()
            viewer.wait_for_title(window, r" - MSAA 4x - aces, \+1\.00 EV - \d+ fps$")
            for width, height in ((400, 300), (97, 61), (320, 240)):  # MSAA targets follow
                viewer.xdotool("windowsize", "--sync", window, str(width), str(height))
                time.sleep(0.4)
            viewer.key(window, "shift+F12")  # the scene and its linear image, with MSAA
            linear = viewer.wait_for_line(r"^shadelab: screenshot .*\.pfm$").split(" ", 2)[2]
            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        self.assertEqual([line for line in viewer.stderr if "validation" in line], [])
        self.assertEqual(common.read_pfm(linear)[:2], (320, 240))

    def test_deferred_frames_copy_their_display_image_into_the_swapchain(self):
        # The viewer's defaults (4x MSAA, light markers) on the deferred path: its compute pass
        # writes the display image and it is copied into the swapchain image, through resizes
        # and screenshots; without the markers too.
        with Viewer(self.display.display, "--size", "320x240", "--path", "deferred",
                    cwd=self.temp) as viewer:
            window = viewer.window()
            viewer.wait_for_title(window, r" - deferred, fused output - MSAA 4x - ", timeout=60)
            for width, height in ((400, 300), (97, 61), (360, 200)):
                viewer.xdotool("windowsize", "--sync", window, str(width), str(height))
                time.sleep(0.4)
            viewer.key(window, "F12")
            shot = viewer.wait_for_line(r"^shadelab: screenshot .*\.png$").split(" ", 2)[2]
            viewer.key(window, "l")
            viewer.wait_for_line(r"markers=off")
            viewer.wait_for_title(window, r" - deferred, fused output - MSAA 4x - ", timeout=60)
            viewer.key(window, "Escape")
            code = viewer.finish()
        self.assertEqual(code, 0, viewer.stderr)
        self.assertEqual([line for line in viewer.stderr if "validation" in line], [])
        width, height, rows = common.read_png(shot)
        self.assertEqual((width, height), (360, 200))
        self.assertGreater(len({pixel for row in rows for pixel in row}), 50)  # a real image


if __name__ == "__main__":
    common.main()
