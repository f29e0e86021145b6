"""Soak test: the viewer under Xvfb, validation on, for a few minutes and thousands of frames,
while a fixed script of actions repeats: every model and many views, light counts 1 to 9,
split view, the term keys, markers, pause, resizes, screenshots, and scene loads (valid models
and broken ones: bad content, a missing file, a named pipe, a folder) through the viewer's
standard-input commands (`view --stdin-commands`).

Each round of the script ends in the same state (the canonical one below) with the same window
size and scene, and there the viewer's live Vulkan objects (`stats`: the handles its owners
hold) and its resident memory (VmRSS) are sampled. The first half of the rounds (at least
four) is the warm-up: it fills the pipeline cache, the mesh cache, the allocator's and the
driver's pools (seen on lavapipe: 90 to 93, 95 to 97, then 98 objects; resident memory 169 to
173, 186 to 189, 192 to 201, 206 MiB, then creeping to 209 to 211 MiB by round 9). After it
  - the live Vulkan object count may exceed the warm-up's by at most OBJECT_SLACK (an object
    first made when a state is reached late, then kept: once seen, 102 -> 103 at round 11),
    and must not grow at all over the last half of the rounds;
  - resident memory must stay within RSS_BOUND_MIB of the warm-up's level, in every round
    (a leak of about 4 MiB a round or more exceeds it over the second half's six rounds;
    seen without one: 5 to 13 MiB of slow creep over those rounds, levelling off);
and the viewer must report no validation message, print no unexpected error and exit 0.
Resident memory is also logged every few seconds, with frames and objects, to show the trend.

scripts/test runs this in its own stage (`soak`); SHADELAB_SOAK_SECONDS sets the duration
(default 170 s of scripted rounds).
"""
import os
import re
import subprocess
import sys
import threading
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "e2e"))
import common  # noqa: E402
from test_viewer import Viewer, VirtualDisplay  # noqa: E402

SECONDS = float(os.environ.get("SHADELAB_SOAK_SECONDS", "170"))
WARMUP_ROUNDS = 4
# Resident memory creeps for a while after the warm-up (seen: 5 to 13 MiB over six rounds,
# levelling off; the allocator's per-thread arenas of the driver's threads, most likely) but
# must not grow with the rounds: a leak of a few MiB per round exceeds this within the run.
RSS_BOUND_MIB = 24
MIN_FRAMES = 1000
OBJECT_SLACK = 2
BASE_SIZE = (360, 270)
CANONICAL = (r"shading=pbr view=final lights=1 animation=on markers=on panel=on split=off")
SIZES = [(640, 360), (200, 500), (97, 61), (1024, 600), (1, 1), (480, 320), BASE_SIZE]


def sphere_obj(rings=48, segments=96):
    """A UV sphere of rings x segments quads, as OBJ text (about 4600 vertices)."""
    import math
    lines = ["mtllib sphere.mtl", "usemtl gold"]
    for i in range(rings + 1):
        theta = math.pi * i / rings
        for j in range(segments):
            phi = 2 * math.pi * j / segments
            lines.append(f"v {math.sin(theta) * math.cos(phi):.6f} {math.cos(theta):.6f} "
                         f"{math.sin(theta) * math.sin(phi):.6f}")
    for i in range(rings):
        for j in range(segments):
            a = i * segments + j + 1
            b = i * segments + (j + 1) % segments + 1
            lines.append(f"f {a} {b} {b + segments} {a + segments}")
    return "\n".join(lines) + "\n"


def resident_kib(pid):
    with open(f"/proc/{pid}/status") as f:
        for line in f:
            if line.startswith("VmRSS:"):
                return int(line.split()[1])
    raise AssertionError("no VmRSS")


class Soak:
    def __init__(self, folder, viewer, window):
        self.folder = folder
        self.viewer = viewer
        self.window = window
        self.started = time.monotonic()
        self.expected_errors = 0
        self.samples = []  # (round, seconds, frames, objects, rss KiB) at each round's end

    def log(self, text):
        print(f"soak: {time.monotonic() - self.started:7.1f} s  {text}", flush=True)

    def keys(self, *names):
        # As a user types: into the focused window (events sent to a window directly are
        # marked synthetic, and GLFW may ignore them).
        self.viewer.xdotool("windowfocus", "--sync", self.window)
        for name in names:
            self.viewer.xdotool("key", "--delay", "0", name)
            time.sleep(0.08)

    def last_state(self):
        for line in reversed(list(self.viewer.stdout)):
            if line.startswith("shadelab: state "):
                return line
        return ""

    def press_until(self, key, pattern, limit=40):
        """Presses `key` until the latest state line matches `pattern`."""
        for _ in range(limit):
            if re.search(pattern, self.last_state()):
                return
            count = len(self.viewer.stdout)
            self.keys(key)
            deadline = time.monotonic() + 20
            while len(self.viewer.stdout) == count and time.monotonic() < deadline:
                time.sleep(0.02)
        raise AssertionError(f"{key} never led to {pattern!r}: {self.last_state()}")

    def command(self, text, reply=None):
        count = len(self.viewer.stdout)
        self.viewer.process.stdin.write(text + "\n")
        self.viewer.process.stdin.flush()
        if reply is None:
            return None
        deadline = time.monotonic() + 60
        while time.monotonic() < deadline:
            for line in list(self.viewer.stdout)[count:]:
                if re.search(reply, line):
                    return line
            if self.viewer.process.poll() is not None:
                break
            time.sleep(0.02)
        raise AssertionError(f"no reply to {text!r}; stderr: {self.viewer.stderr[-5:]}")

    def load(self, path, works):
        if works:
            self.command("load " + path, r"^shadelab: loaded ")
            return
        errors = len([l for l in self.viewer.stderr if "cannot load" in l])
        self.command("load " + path)
        self.expected_errors += 1
        deadline = time.monotonic() + 30
        while len([l for l in self.viewer.stderr if "cannot load" in l]) == errors:
            if time.monotonic() > deadline:
                raise AssertionError(f"loading {path} reported no error")
            time.sleep(0.02)

    def resize(self, width, height):
        # Without --sync: a 1x1 window may never report the size xdotool waits for.
        self.viewer.xdotool("windowsize", self.window, str(width), str(height))
        time.sleep(0.3)

    def settle(self):
        """Waits until the viewer has handled the keys sent (no new line for 0.5 s), so that
        the latest state line is the current state."""
        deadline = time.monotonic() + 30
        count = -1
        while count != len(self.viewer.stdout) and time.monotonic() < deadline:
            count = len(self.viewer.stdout)
            time.sleep(0.5)

    def normalise(self):
        """Back to the canonical state, whatever the round changed."""
        self.settle()
        self.press_until("x", r"split=off")
        self.press_until("m", r"shading=pbr-custom")
        self.press_until("n", r"shading=pbr-custom \(ggx,")
        self.press_until("g", r"shading=pbr-custom \(ggx, cook-torrance,")
        self.press_until("b", r"shading=pbr-custom \(ggx, cook-torrance, lambert\)")
        self.press_until("m", r"shading=pbr view")
        self.press_until("v", r"shading=pbr view=final")
        self.press_until("1", r"lights=1 ")
        self.press_until("space", r"animation=on")
        self.press_until("l", r"markers=on")
        self.press_until("F1", r"panel=on")
        self.assertState(CANONICAL)

    def assertState(self, pattern):
        state = self.last_state()
        if not re.search(pattern, state):
            raise AssertionError(f"state {state!r} is not {pattern!r}")

    def round(self, number, scenes):
        # Every model, with views stepped forwards and backwards.
        for _ in range(3):
            self.keys("v", "v", "v", "shift+v", "v", "v")
            self.keys("m")
        # Light counts, markers, pause.
        self.keys("9", "3", "7", "5", "2", "8", "4", "6", "1", "l", "l", "space", "space")
        # Split view with other views and models on it; the term keys.
        self.keys("x", "v", "m", "x", "shift+m")
        self.keys("n", "g", "b", "n", "m", "m", "m")
        # Resizes, down to 1x1 and up again; the panel off and on between them.
        for i, (width, height) in enumerate(SIZES):
            self.resize(width, height)
            if i == 2:
                self.keys("F1")
        self.keys("F1")
        # Scenes: valid, broken, valid again; the round ends on the material test.
        self.load(scenes["sphere"], True)
        for broken in scenes["broken"]:
            self.load(broken, False)
        self.keys("F12", "shift+F12")
        self.load(scenes["materialtest"], True)
        self.normalise()
        # Screenshots pile up in the working folder: the previous round's go.
        for name in os.listdir(self.folder):
            if name.startswith("shadelab-") and name.endswith((".png", ".pfm")):
                os.remove(os.path.join(self.folder, name))
        time.sleep(1.0)  # frames in the canonical state before the sample
        stats = self.command("stats", r"^shadelab: stats ")
        frames, objects = map(int, re.findall(r"=(\d+)", stats))
        rss = resident_kib(self.viewer.process.pid)
        self.samples.append((number, time.monotonic() - self.started, frames, objects, rss))
        self.log(f"round {number} ends: frames {frames}, vulkan objects {objects}, "
                 f"resident {rss / 1024:.1f} MiB")


def make_scenes(folder):
    subprocess.run([common.BINARY, "generate-materialtest", folder], check=True,
                   capture_output=True, timeout=60)
    with open(os.path.join(folder, "sphere.obj"), "w") as f:
        f.write(sphere_obj())
    with open(os.path.join(folder, "sphere.mtl"), "w") as f:
        f.write("newmtl gold\nKd 0.9 0.6 0.2\nPr 64\nPm 1\n")
    broken = []
    for name, content in (("nul.obj", "v 0 0 0\n\0\n"), ("index.obj", "v 0 0 0\nf 1 2 9\n"),
                          ("empty.obj", "")):
        path = os.path.join(folder, name)
        with open(path, "w") as f:
            f.write(content)
        broken.append(path)
    fifo = os.path.join(folder, "pipe.obj")
    os.mkfifo(fifo)
    directory = os.path.join(folder, "folder.obj")
    os.mkdir(directory)
    broken += [fifo, directory, os.path.join(folder, "missing.obj")]
    return {"materialtest": os.path.join(folder, "materialtest.obj"),
            "sphere": os.path.join(folder, "sphere.obj"), "broken": broken}


class ViewerSoak(common.TempDirTestCase):
    def test_rounds_keep_memory_and_vulkan_objects_flat(self):
        scenes = make_scenes(self.temp)
        display = VirtualDisplay()
        viewer = Viewer(display.display, "--size", "%dx%d" % BASE_SIZE, "--no-vsync",
                        "--stdin-commands", scenes["materialtest"], cwd=self.temp,
                        stdin=subprocess.PIPE)
        trend = threading.Event()
        try:
            viewer.wait_for_line(r"^shadelab: state ")
            window = viewer.window()
            soak = Soak(self.temp, viewer, window)

            def log_trend():
                while not trend.wait(5.0):
                    try:
                        soak.log(f"resident {resident_kib(viewer.process.pid) / 1024:.1f} MiB")
                    except (OSError, AssertionError):
                        return

            threading.Thread(target=log_trend, daemon=True).start()
            soak.normalise()
            number = 0
            def more_rounds():
                elapsed = time.monotonic() - soak.started
                if number < WARMUP_ROUNDS + 3 or elapsed < SECONDS:
                    return True
                # A slow machine runs on until the frame count is reached, for at most twice
                # the scripted time.
                return soak.samples[-1][2] < MIN_FRAMES and elapsed < 2 * SECONDS

            while more_rounds():
                number += 1
                soak.round(number, scenes)
            trend.set()
            viewer.process.stdin.close()  # the end of the commands: the viewer keeps running
            viewer.xdotool("windowfocus", "--sync", window)
            viewer.xdotool("key", "Escape")
            code = viewer.finish(timeout=120)
        finally:
            trend.set()
            if viewer.process.poll() is None:
                viewer.process.kill()
            display.close()
        # Every check is made and every problem reported together, so that a leak shows in
        # the objects, the memory and the validation layer's report at once.
        problems = []
        if code != 0:
            problems.append(f"exit code {code}: " + "\n".join(viewer.stderr[-5:]))
        validation = [line for line in viewer.stderr if "validation" in line]
        if validation:
            problems.append(f"{len(validation)} validation lines, first: {validation[0]}")
        unexpected = [line for line in viewer.stderr if "cannot load" not in line
                      and not line.startswith("shadelab: warning") and "validation" not in line]
        if unexpected:
            problems.append(f"unexpected errors: {unexpected[:5]}")
        load_errors = len([l for l in viewer.stderr if "cannot load" in l])
        if load_errors != soak.expected_errors:
            problems.append(f"{load_errors} load errors, {soak.expected_errors} expected")
        # The exit summary (missing if the viewer died before flushing its output).
        summaries = [line for line in viewer.stdout
                     if re.search(r"frames, \d+ swapchain recreations", line)]
        frames = int(re.findall(r"\d+", summaries[-1])[0]) if summaries else 0
        print(f"soak: {len(soak.samples)} rounds, {frames} frames: {summaries}", flush=True)
        if frames < MIN_FRAMES:
            problems.append(f"only {frames} frames (from the exit summary)")
        # The warm-up is the first half of the rounds, at least WARMUP_ROUNDS: resident memory
        # settles over several rounds (allocator and driver pools), a leak keeps growing.
        warm_rounds = max(WARMUP_ROUNDS, len(soak.samples) // 2)
        warm = soak.samples[warm_rounds - 1]
        later = soak.samples[warm_rounds:]
        self.assertGreaterEqual(len(later), 2)
        # A state first reached late in the run may create an object that is then kept for
        # the rest of it (a cached pipeline variant): at most OBJECT_SLACK such, and none may
        # appear in the last half of the later rounds. A leak grows with every round and
        # fails both (one fence per load: 130 -> 154 objects).
        settled = later[len(later) // 2][3]
        for number, _, _, objects, rss in later:
            if objects > warm[3] + OBJECT_SLACK:
                problems.append(f"round {number}: {objects} live Vulkan objects, {warm[3]} "
                                f"after the warm-up")
        if later[-1][3] > settled:
            problems.append(f"live Vulkan objects still growing: {settled} at round "
                            f"{later[len(later) // 2][0]}, {later[-1][3]} at the end")
        for number, _, _, objects, rss in later:
            if (rss - warm[4]) / 1024 > RSS_BOUND_MIB:
                problems.append(f"round {number}: resident memory {rss / 1024:.1f} MiB, more "
                                f"than {RSS_BOUND_MIB} MiB above the warm-up's "
                                f"{warm[4] / 1024:.1f} MiB")
        growth = (max(s[4] for s in later) - warm[4]) / 1024
        print(f"soak: after the warm-up ({warm[3]} Vulkan objects, resident memory "
              f"{warm[4] / 1024:.1f} MiB): objects {sorted({s[3] for s in later})}, resident "
              f"memory at most {growth:+.1f} MiB above (bound {RSS_BOUND_MIB} MiB)", flush=True)
        self.maxDiff = None
        self.assertEqual(problems, [])


if __name__ == "__main__":
    common.main()
