"""Swapchain stress under Xvfb: many resizes (down to 1x1), injected OUT_OF_DATE/SUBOPTIMAL
results from acquire and present, a stretch of zero-size (minimised) framebuffers, and key
presses during all of it. The viewer must keep rendering, report no validation message and
exit cleanly."""
import os
import random
import re
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
import common  # noqa: E402
from test_viewer import Viewer, VirtualDisplay  # noqa: E402

FAULTS = ",".join([
    "acquire=out-of-date@15", "acquire=suboptimal@30", "acquire=out-of-date@31",
    "present=out-of-date@45", "present=suboptimal@60", "framebuffer=zero@200:40",
])
LAST_FAULT_FRAME = 240  # framebuffer=zero@200:40 ends there


class SwapchainStress(common.TempDirTestCase):
    def test_resizes_faults_and_keys(self):
        display = VirtualDisplay()
        # One sample per pixel: the test counts frames, and 4x MSAA costs lavapipe about 3.5x
        # per frame (the viewer test resizes with MSAA).
        viewer = Viewer(display.display, "--size", "320x240", "--msaa", "1", "--stdin-commands",
                        cwd=self.temp, env_extra={"SHADELAB_FAULTS": FAULTS},
                        stdin=subprocess.PIPE)
        try:
            viewer.wait_for_line(r"^shadelab: state ")
            window = viewer.window()
            rng = random.Random(5822)
            sizes = [(1, 1), (2, 300), (300, 1)] + [(rng.randint(1, 900), rng.randint(1, 700))
                                                    for _ in range(47)]
            keys = ["m", "v", "shift+v", "1", "3", "space", "x", "l", "n", "g", "b", "F1", "h"]
            viewer.xdotool("windowfocus", "--sync", window)
            for i, (width, height) in enumerate(sizes):
                viewer.xdotool("windowsize", window, str(width), str(height))
                viewer.xdotool("key", "--delay", "0", rng.choice(keys), rng.choice(keys))
                time.sleep(0.05 if i % 5 else 0.3)
            viewer.xdotool("windowsize", "--sync", window, "320", "240")
            # Frames must still come after the stress, and the run must reach past the last
            # injected fault (the zero-size stretch ends at frame 240) however slow the machine.
            deadline = time.monotonic() + 120
            submitted = 0
            while submitted <= LAST_FAULT_FRAME and time.monotonic() < deadline:
                count = len(viewer.stdout)
                viewer.process.stdin.write("stats\n")
                viewer.process.stdin.flush()
                time.sleep(0.5)
                for line in list(viewer.stdout)[count:]:
                    match = re.search(r"^shadelab: stats frames=(\d+)", line)
                    if match:
                        submitted = int(match.group(1))
            frames_before_quit = viewer.title_fps(window)
            viewer.xdotool("windowfocus", "--sync", window)
            viewer.xdotool("key", "Escape")
            code = viewer.finish(timeout=120)
        finally:
            if viewer.process.poll() is None:
                viewer.process.kill()
            display.close()
        self.assertEqual(code, 0, "\n".join(viewer.stderr[-20:]))
        self.assertEqual([line for line in viewer.stderr if "validation" in line], [])
        self.assertTrue(any("injecting faults" in line for line in viewer.stderr))
        summary = viewer.wait_for_line(r"frames, \d+ swapchain recreations")
        frames, recreations = map(int, re.findall(r"\d+", summary))
        self.assertGreater(frames, LAST_FAULT_FRAME)
        self.assertGreaterEqual(recreations, 5)  # the injected results alone force five
        self.assertGreater(frames_before_quit, 0)


if __name__ == "__main__":
    common.main()
