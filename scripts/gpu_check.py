"""GPU tests plus the standard benchmark set, on the best Vulkan device present."""
import argparse
import json
import os
import re
import subprocess
import sys
import tempfile
import time

parser = argparse.ArgumentParser()
parser.add_argument("--binary", required=True)
parser.add_argument("--gpu-tests", required=True)
parser.add_argument("--out", default=os.path.join(os.path.dirname(os.path.dirname(
    os.path.abspath(__file__))), "out", "gpu-check"))
parser.add_argument("--quick", action="store_true", help="a few benchmarks only (smoke test)")
parser.add_argument("--skip-tests", action="store_true")
parser.add_argument("--light-sweep", action="store_true",
                    help="only GPU frame ms against light count (1 to 1024) on each render path, "
                         "into light-sweep.json (scripts/docs/plot_light_sweep.py plots it)")
parser.add_argument("--assets", action="store_true",
                    help="only the costs of real assets and lighting: the sky's precomputation "
                         "per model and NDF, the textured test scene on each path, and loading "
                         "a Sponza-sized glTF (parse, decode, staging, copies, mips), into "
                         "assets.json")
parser.add_argument("--goals", action="store_true",
                    help="only the performance goals (docs/PERFORMANCE.md, Goals), each measured "
                         "against its target")
options = parser.parse_args()
os.makedirs(options.out, exist_ok=True)
work = tempfile.mkdtemp(prefix="shadelab-gpu-check-")
env = dict(os.environ, XDG_CACHE_HOME=os.path.join(work, "cache"))


def log(text):
    print(text, flush=True)


# ---- GPU tests ------------------------------------------------------------------------
def deferred_suites():
    """The suites CTest runs a second time on the deferred path (tests/CMakeLists.txt), plus
    the textured ones, which need per-pixel texture indexing (GPUs have it, lavapipe not)."""
    root = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    with open(os.path.join(root, "tests", "CMakeLists.txt")) as f:
        suites = re.search(r'set\(SHADELAB_DEFERRED_SUITES\s+"([^"]+)"', f.read()).group(1)
    return suites + ":TexturedShading.*:RenderPathChoice.Textured*"


failed = False
if not options.skip_tests:
    for path, extra in (("forward", []), ("deferred", ["--gtest_filter=" + deferred_suites()])):
        started = time.time()
        result = subprocess.run([options.gpu_tests, "--gtest_brief=1", *extra],
                                env=dict(env, SHADELAB_TEST_PATH=path), capture_output=True,
                                text=True)
        with open(os.path.join(options.out, "gpu-tests-%s.log" % path), "w") as f:
            f.write(result.stdout + result.stderr)
        summary = [line for line in result.stdout.splitlines() if line.startswith("[  ")][-3:]
        log("GPU tests (%s path): exit %d in %.0f s; %s" % (
            path, result.returncode, time.time() - started, " | ".join(summary)))
        failed = failed or result.returncode != 0

# ---- Benchmarks -----------------------------------------------------------------------
def device_type():
    out = subprocess.run([options.binary, "bench", "--frames", "1", "--warmup", "0", "--size",
                          "16x16", "--json", os.path.join(work, "probe.json")], env=env,
                         capture_output=True, text=True)
    if out.returncode != 0:
        sys.exit("bench failed: " + out.stderr)
    with open(os.path.join(work, "probe.json")) as f:
        return json.load(f)["device"]["type"]


gpu = device_type() in ("discrete GPU", "integrated GPU", "virtual GPU")


def bench_report(name, *args):
    """The JSON report of one bench run, or None where it failed."""
    path = os.path.join(options.out, name + ".json")
    result = subprocess.run([options.binary, "bench", *args, "--json", path], env=env,
                            capture_output=True, text=True)
    if result.returncode != 0:
        log("FAILED %s: %s" % (name, result.stderr.strip().splitlines()[-1:]))
        return None
    with open(path) as f:
        return json.load(f)


def bench_median(name, *args):
    """GPU frame ms (median) of one bench run, or None where it failed."""
    report = bench_report(name, *args)
    return report["gpu_ms"]["frame"]["median"] if report and report["gpu_ms"] else None


def sphere_grid_args():
    """The sphere grid of pbrbasic (generate-spheres) with the light set and camera its OBJ
    names on the line starting with the prefix below."""
    directory = os.path.join(work, "spheres")
    subprocess.run([options.binary, "generate-spheres", directory], check=True,
                   stdout=subprocess.DEVNULL)
    obj = os.path.join(directory, "spheres.obj")
    prefix = "# Lit and seen as the example: shadelab bench spheres.obj "
    with open(obj) as f:
        line = next(line for line in f if line.startswith(prefix))
    return [obj, *line[len(prefix):].split()]


# ---- Light sweep: the render paths against light count, the material test, PBR -----------
if options.light_sweep:
    size, frames = (("1920x1080", ["--frames", "100", "--warmup", "20"]) if gpu else
                    ("640x360", ["--frames", "10", "--warmup", "3"]))
    sweep = {"size": size, "device": None, "paths": {}}
    for path in ("forward", "deferred"):
        points = []
        for lights in (1, 2, 4, 8, 16, 32, 64, 128, 256, 512, 1024):
            report = bench_report("sweep-%s-%d" % (path, lights), "--size", size, "--shading",
                                  "pbr", "--lights", str(lights), "--path", path, *frames)
            if not report or not report["gpu_ms"]:
                continue
            sweep["device"] = report["device"]["name"]
            points.append({"lights": lights,
                           "scene_ms": report["gpu_ms"]["scene_pass"]["median"],
                           "visibility_ms": report["gpu_ms"]["visibility_pass"]["median"],
                           "frame_ms": report["gpu_ms"]["frame"]["median"]})
            log("%-9s %5d lights  GPU frame %9.3f ms" % (path, lights, points[-1]["frame_ms"]))
        sweep["paths"][path] = points
    with open(os.path.join(options.out, "light-sweep.json"), "w") as f:
        json.dump(sweep, f, indent=1)
    sys.exit(0)

# ---- Assets: environment precomputation, textures, a large glTF's load ------------------
if options.assets:
    size = "1920x1080" if gpu else "640x360"
    frames = ["--frames", "100", "--warmup", "10"] if gpu else ["--frames", "5", "--warmup", "2"]
    assets = {"size": size, "precompute": [], "textured": [], "large_gltf": []}
    for shading in (["--shading", "pbr"], ["--shading", "pbr-custom", "--ndf", "ggx"],
                    ["--shading", "pbr-custom", "--ndf", "beckmann"], ["--shading", "blinn-phong"]):
        name = "sky-" + "-".join(a for a in shading if not a.startswith("--"))
        report = bench_report(name, "--size", size, "--lights", "1", "--environment", "sky",
                              *shading, *frames)
        if report:
            steps = report["environment_ms"]
            assets["precompute"].append({"configuration": name, "steps_ms": steps})
            log("%-32s %s" % (name, ", ".join("%s %.1f ms" % item for item in steps.items())))
    texture_dir = os.path.join(work, "texturetest")
    subprocess.run([options.binary, "generate-texturetest", texture_dir], check=True,
                   stdout=subprocess.DEVNULL)
    for path in ("forward", "deferred"):
        report = bench_report("textured-" + path, os.path.join(texture_dir, "texturetest.obj"),
                              "--size", size, "--shading", "pbr", "--lights", "8", "--path",
                              path, *frames)
        if report and report["gpu_ms"]:
            assets["textured"].append({"path": report["path"],
                                       "frame_ms": report["gpu_ms"]["frame"]["median"]})
            log("textured test scene, %-8s GPU frame %.3f ms" % (
                report["path"], report["gpu_ms"]["frame"]["median"]))
    large_dir = os.path.join(work, "large")
    subprocess.run([sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                 "bench", "make_large_gltf.py"), large_dir],
                   check=True, stdout=subprocess.DEVNULL)
    for attempt in range(3):
        report = bench_report("large-gltf-%d" % attempt, os.path.join(large_dir, "large.gltf"),
                              "--no-cache", "--size", "640x360", "--frames", "3", "--warmup", "1")
        if report:
            assets["large_gltf"].append(report["load"])
            log("large glTF load: " + ", ".join("%s %.0f" % (k, v) for k, v in
                                                report["load"].items() if k.endswith("_ms")))
    with open(os.path.join(options.out, "assets.json"), "w") as f:
        json.dump(assets, f, indent=1)
    sys.exit(0)

# ---- Goals: each configuration of docs/PERFORMANCE.md's goal table against its target ----
if options.goals:
    frames = ["--frames", "200", "--warmup", "30"] if gpu else ["--frames", "60", "--warmup", "10"]
    results = []
    if gpu:
        # The deferred path (the compute shading built for these goals) at one sample and, as
        # the viewer renders, with 4x MSAA and light markers; the forward path, for comparison.
        hd = ["--size", "1920x1080", "--shading", "pbr"] + frames
        eight_report = bench_report("goal-8-lights", *hd, "--lights", "8", "--path", "deferred")
        eight = (eight_report["gpu_ms"]["frame"]["median"]
                 if eight_report and eight_report["gpu_ms"] else None)
        # What the goal frame's parts cost: its visibility pass (on the graphics units), and
        # the same frame with the output pass instead of the fused output.
        eight_visibility = (eight_report["gpu_ms"]["visibility_pass"]["median"]
                            if eight_report and eight_report["gpu_ms"] else None)
        eight_unfused = bench_median("goal-8-lights-output-pass", *hd, "--lights", "8", "--path",
                                     "deferred", "--fused-output", "off")
        many = bench_median("goal-1024-lights", *hd, "--lights", "1024", "--path", "deferred")
        msaa = bench_median("goal-8-lights-msaa4", *hd, "--lights", "8", "--msaa", "4", "--path",
                            "deferred", "--light-markers")
        eight_forward = bench_median("goal-8-lights-forward", *hd, "--lights", "8", "--path",
                                     "forward")
        msaa_forward = bench_median("goal-8-lights-msaa4-forward", *hd, "--lights", "8", "--msaa",
                                    "4", "--path", "forward", "--light-markers")
        results += [("1920x1080, PBR, 8 lights: <= 0.6 ms", eight, eight is not None and eight <= 0.6),
                    ("1920x1080, PBR, 1024 lights: <= 10 ms", many, many is not None and many <= 10),
                    ("4x MSAA and markers cost <= 25%% (8 lights, deferred): %s" % (
                        "%.2fx" % (msaa / eight) if msaa and eight else "-"), msaa,
                     msaa is not None and eight is not None and msaa <= 1.25 * eight),
                    ("  (8 lights on the forward path)", eight_forward, None),
                    ("  (the same with 4x MSAA and markers: %s)" % (
                        "%.2fx" % (msaa_forward / eight_forward)
                        if msaa_forward and eight_forward else "-"), msaa_forward, None),
                    ("  (8 lights deferred: its visibility pass)", eight_visibility, None),
                    ("  (8 lights deferred, output %s; with the pass:)" % (
                        eight_report["output"] if eight_report else "-"), eight_unfused, None)]
    else:
        hd = ["--size", "1280x720", "--shading", "pbr", "--lights", "1"] + frames
        # The goal is a ratio against an older build: run both alternately (see Goals).
        auto = bench_median("goal-lavapipe-720p", *hd)
        off = bench_median("goal-lavapipe-720p-no-culling", *hd, "--backface-culling", "off")
        results += [("1280x720, PBR, 1 light (ms; compare with the older build)", auto, None),
                    ("the same without back-face culling", off, None)]
    # The peer's scene: pbrbasic's 49 spheres at 1280x720 with its four white lights (the
    # --lights 4 among the grid's options). Its goal is lavapipe's, in frames per second; on a
    # GPU it is only measured.
    spheres = bench_report("goal-sphere-grid-720p", *sphere_grid_args(), "--size", "1280x720",
                           "--shading", "pbr", *frames)
    fps = spheres["fps"] if spheres else None
    results.append(("pbrbasic's sphere grid, 1280x720, 4 lights%s (%s)" % (
        "" if gpu else ": >= 20 fps", "-" if fps is None else "%.1f fps" % fps),
        spheres["gpu_ms"]["frame"]["median"] if spheres and spheres["gpu_ms"] else None,
        None if gpu else (fps is not None and fps >= 20)))
    for goal, measured, met in results:
        log("%-60s %10s  %s" % (goal, "-" if measured is None else "%.3f ms" % measured,
                                "" if met is None else ("met" if met else "NOT met")))
    sys.exit(0)
city_dir = os.path.join(work, "city")
subprocess.run([options.binary, "generate-city", city_dir, "--triangles", "1000000", "--materials",
                "128"], check=True, stdout=subprocess.DEVNULL)
scenes = {"materialtest": [], "city": [os.path.join(city_dir, "city.obj")]}
sizes = ["1280x720", "1920x1080"] + (["3840x2160"] if gpu else [])
shadings = ["blinn-phong", "pbr", "pbr-custom"]
light_counts = ["1", "8", "64"]
frames, warmup = ("120", "20") if gpu else ("12", "3")
if options.quick:
    sizes, shadings, light_counts = sizes[:1], ["pbr"], ["1", "8"]

runs = []
for scene, scene_args in scenes.items():
    # The first load of the city parses it and fills the cache: record both.
    for size in sizes:
        configs = [(s, n, "final") for s in shadings for n in light_counts]
        configs.append(("pbr", "1", "normal"))  # the floor: same geometry, trivial shading
        for shading, lights, view in configs:
            name = "%s-%s-%s-%sl-%s" % (scene, size, shading, lights, view)
            path = os.path.join(options.out, name + ".json")
            command = [options.binary, "bench", *scene_args, "--size", size, "--shading", shading,
                       "--lights", lights, "--view", view, "--frames", frames, "--warmup", warmup,
                       "--json", path]
            result = subprocess.run(command, env=env, capture_output=True, text=True)
            if result.returncode != 0:
                log("FAILED %s: %s" % (name, result.stderr.strip().splitlines()[-1:]))
                failed = True
                continue
            with open(path) as f:
                report = json.load(f)
            runs.append(report)
            with open(os.path.join(options.out, "summary.json"), "w") as f:
                json.dump(runs, f, indent=1)  # after every run: a cut-off run keeps its results
            gpu_ms = report["gpu_ms"]["frame"]["median"] if report["gpu_ms"] else float("nan")
            log("%-55s GPU %8.3f ms  CPU %6.3f ms  interval %8.3f ms  load %s" % (
                name, gpu_ms, report["cpu_ms"]["record"]["median"],
                report["cpu_ms"]["frame_interval"]["median"],
                "cache %.0f ms" % report["load"]["read_ms"] if report["load"]["cache_hit"]
                else "parse %.0f + %.0f ms" % (report["load"]["read_ms"], report["load"]["process_ms"])))

with open(os.path.join(options.out, "summary.json"), "w") as f:
    json.dump(runs, f, indent=1)
log("wrote %d benchmark reports to %s" % (len(runs), options.out))
sys.exit(1 if failed else 0)
