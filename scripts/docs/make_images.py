"""Renders the README's images with shadelab and composes them with matplotlib."""
import csv
import io
import math
import os
import subprocess
import sys
import tempfile
import time

import matplotlib

matplotlib.use("Agg")
import matplotlib.image as mpimg  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402

BINARY, OUT = sys.argv[1], sys.argv[2]
WORK = tempfile.mkdtemp(prefix="shadelab-docs-")
os.makedirs(OUT, exist_ok=True)


def shadelab(*args):
    subprocess.run([BINARY, *args], check=True, stdout=subprocess.DEVNULL)


def render(name, *args, size="960x540"):
    path = os.path.join(WORK, name + ".png")
    shadelab("render", "--size", size, "-o", path, *args)
    return path


def grid(paths_and_titles, columns, output, cell_width=3.2):
    rows = math.ceil(len(paths_and_titles) / columns)
    first = mpimg.imread(paths_and_titles[0][0])
    aspect = first.shape[0] / first.shape[1]
    figure, axes = plt.subplots(rows, columns, figsize=(columns * cell_width,
                                                        rows * cell_width * aspect + 0.35 * rows))
    axes = list(axes.flat) if hasattr(axes, "flat") else [axes]
    for axis in axes:
        axis.axis("off")
    for axis, (path, title) in zip(axes, paths_and_titles):
        axis.imshow(mpimg.imread(path))
        axis.set_title(title, fontsize=10)
    figure.tight_layout(pad=0.3)
    figure.savefig(os.path.join(OUT, output), dpi=110)
    plt.close(figure)


def copy(path, output):
    with open(path, "rb") as source, open(os.path.join(OUT, output), "wb") as target:
        target.write(source.read())


# ---- The material test per model (README top and model sections) -------------------------
for shading in ("blinn-phong", "pbr", "pbr-custom"):
    copy(render("materialtest_" + shading, "--shading", shading, size="1280x720"),
         "materialtest_%s.png" % shading.replace("-", "_"))

# ---- Debug views, like the spec's Figures 2, 4 and 7 ---------------------------------------
close = ["--camera-pos", "-3.3,5.2,9.5", "--camera-target", "-1.2,0.6,1.5"]
vectors = [(render("v_" + v, "--view", v, *close, size="480x270"), v)
           for v in ("normal", "view-dir", "light-dir", "half-dir")]
grid(vectors, 4, "views_vectors.png")
bp_views = [(render("bp_" + v, "--shading", "blinn-phong", "--view", v, *close, size="480x270"), v)
            for v in ("ambient", "diffuse", "specular", "n-dot-l", "n-dot-h", "final")]
grid(bp_views, 3, "views_blinn_phong.png")
pbr_views = [(render("pbr_" + v, "--shading", "pbr", "--view", v, *close, size="480x270"), v)
             for v in ("D", "F", "G", "F0", "diffuse", "specular", "n-dot-v", "final")]
grid(pbr_views, 4, "views_pbr.png")

# ---- Custom PBR: GGX against the spec's Blinn-Phong NDF at three shininess levels ---------
def sphere_scene(shininess_values):
    lines = ["mtllib spheres.mtl"]
    mtl = []
    segments, rings = 96, 48
    offset = 0
    for index, shininess in enumerate(shininess_values):
        cx = (index - 1) * 2.4
        mtl += ["newmtl s%d" % index, "Kd 0.75 0.22 0.12", "Ks 0.04 0.04 0.04",
                "Pr %g" % shininess, "Pm 0"]
        lines.append("usemtl s%d" % index)
        for r in range(rings + 1):
            theta = math.pi * r / rings
            for s in range(segments + 1):
                phi = 2 * math.pi * s / segments
                d = (math.sin(theta) * math.cos(phi), math.cos(theta), math.sin(theta) * math.sin(phi))
                lines.append("v %.5f %.5f %.5f" % (cx + d[0], 1 + d[1], d[2]))
                lines.append("vn %.5f %.5f %.5f" % d)
        for r in range(rings):
            for s in range(segments):
                a = offset + r * (segments + 1) + s + 1
                b, c, d = a + segments + 1, a + segments + 2, a + 1
                lines.append("f %d//%d %d//%d %d//%d %d//%d" % (a, a, d, d, c, c, b, b))
        offset += (rings + 1) * (segments + 1)
    path = os.path.join(WORK, "spheres.obj")
    with open(path, "w") as f:
        f.write("\n".join(lines) + "\n")
    with open(os.path.join(WORK, "spheres.mtl"), "w") as f:
        f.write("\n".join(mtl) + "\n")
    return path


spheres = sphere_scene([8, 64, 512])
sphere_view = ["--camera-pos", "0,2.2,5.6", "--camera-target", "0,0.9,0", "--light", "3,4,4:1,1,1",
               "--fov", "45"]
comparison = [
    (render("cmp_bp", spheres, "--shading", "pbr", *sphere_view, size="900x360"),
     "pbr: Blinn-Phong NDF (shininess 8, 64, 512)"),
    (render("cmp_ggx", spheres, "--shading", "pbr-custom", *sphere_view, size="900x360"),
     "pbr-custom: GGX NDF (same materials)"),
    (render("cmp_beckmann", spheres, "--shading", "pbr-custom", "--ndf", "beckmann", *sphere_view,
            size="900x360"), "pbr-custom --ndf beckmann"),
    (render("cmp_d_bp", spheres, "--shading", "pbr", "--view", "D", *sphere_view, size="900x360"),
     "D, Blinn-Phong (clamped to 1 for display)"),
    (render("cmp_d_ggx", spheres, "--shading", "pbr-custom", "--view", "D", *sphere_view,
            size="900x360"), "D, GGX: the long tail"),
    (render("cmp_burley", spheres, "--shading", "pbr-custom", "--masking", "smith-ggx",
            "--diffuse", "burley", *sphere_view, size="900x360"),
     "pbr-custom: GGX, Smith GGX, Burley"),
]
grid(comparison, 2, "custom_pbr_comparison.png", cell_width=5.0)

# ---- Lights --------------------------------------------------------------------------------
copy(render("lights9", "--lights", "9", "--light-markers", "--camera-pos", "0,22,30",
            "--camera-target", "0,3,0", size="1280x720"), "lights_9.png")

# ---- The viewer with its panel, under a virtual display (Xvfb + xdotool) -------------------
# ---- Textures and environment lighting (README "Textures, normal maps and alpha" and
# "Environment lighting") --------------------------------------------------------------------
texturetest = os.path.join(WORK, "texturetest")
shadelab("generate-texturetest", texturetest)
copy(render("texturetest_sky", os.path.join(texturetest, "texturetest.obj"), "--environment", "sky",
            "--lights", "3"), "texturetest_sky.png")
copy(render("materialtest_sky", "--shading", "pbr-custom", "--environment", "sky"),
     "materialtest_sky.png")
copy(render("furnace", "--shading", "pbr-custom", "--environment", "uniform:1,1,1", "--no-skybox"),
     "furnace.png")


def viewer_screenshot():
    read_fd, write_fd = os.pipe()
    xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0", "1600x1000x24",
                             "-nolisten", "tcp"], pass_fds=(write_fd,),
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    os.close(write_fd)
    with os.fdopen(read_fd) as pipe:
        display = ":" + pipe.readline().strip()
    env = dict(os.environ, DISPLAY=display)
    viewer = subprocess.Popen([BINARY, "view", "--size", "1280x720", "--no-light-markers"],
                              cwd=WORK, env=env, stdout=subprocess.PIPE, text=True)
    try:
        line = viewer.stdout.readline()  # "shadelab: viewing ..."
        window = subprocess.run(["xdotool", "search", "--sync", "--name", "^shadelab"], env=env,
                                capture_output=True, text=True, check=True).stdout.split()[0]
        def key(*names):
            for name in names:
                subprocess.run(["xdotool", "windowfocus", "--sync", window], env=env, check=True)
                subprocess.run(["xdotool", "key", name], env=env, check=True)
                time.sleep(0.3)
        key("3", "space", "x")
        time.sleep(1.5)
        key("ctrl+F12")
        path = None
        while path is None:
            line = viewer.stdout.readline()
            if line.startswith("shadelab: screenshot "):
                path = line.split(" ", 2)[2].strip()
        key("Escape")
        viewer.wait(timeout=30)
        copy(path, "viewer.png")
    finally:
        if viewer.poll() is None:
            viewer.kill()
        xvfb.terminate()


viewer_screenshot()

# ---- Directional albedo --------------------------------------------------------------------
def albedo_curves(*args):
    out = subprocess.run([BINARY, "albedo", "--csv", "--shininess", "1,8,32,256,1000",
                          "--n-dot-v", ",".join("%.3f" % (0.02 + i * 0.98 / 49) for i in range(50)),
                          *args], check=True, capture_output=True, text=True).stdout
    curves = {}
    for row in csv.DictReader(io.StringIO(out)):
        curves.setdefault(float(row["shininess"]), []).append(
            (float(row["n_dot_v"]), float(row["total_r"])))
    return curves


panels = [
    ("spec Blinn-Phong lobe (c_diff = 0, c_spec = 1)",
     albedo_curves("--shading", "blinn-phong", "--color", "0,0,0")),
    ("spec PBR, white dielectric (M = 0)", albedo_curves("--shading", "pbr")),
    ("spec PBR, white metal (M = 1)", albedo_curves("--shading", "pbr", "--metalness", "1")),
    ("pbr-custom (GGX), white dielectric", albedo_curves("--shading", "pbr-custom")),
    ("pbr-custom (GGX), white metal", albedo_curves("--shading", "pbr-custom", "--metalness", "1")),
]
def plot_albedo_panels(panels, output, shared_range=None):
    """One plot per (title, curves) panel side by side, a curve per shininess, into `output`;
    `shared_range` (low, high) gives every panel that y range, else each its own."""
    figure, axes = plt.subplots(1, len(panels), figsize=(4.0 * len(panels), 3.6),
                                sharey=shared_range is not None)
    for axis, (title, curves) in zip(axes, panels):
        for shininess, points in sorted(curves.items()):
            axis.plot([p[0] for p in points], [p[1] for p in points],
                      label="shininess %g" % shininess)
        axis.axhline(1.0, color="black", linewidth=0.8, linestyle="--")
        axis.set_title(title, fontsize=10)
        axis.set_xlabel("n . v (cosine of the view angle)")
        if shared_range:
            axis.set_ylim(*shared_range)
        axis.grid(alpha=0.3)
    axes[0].set_ylabel("directional albedo")
    axes[0].legend(fontsize=8)
    figure.tight_layout()
    figure.savefig(os.path.join(OUT, output), dpi=110)
    plt.close(figure)


# Blinn-Phong's lobe reaches pi, the PBR panels stay below 1.6: each panel gets its own scale.
plot_albedo_panels(panels, "albedo.png")

# Multiple-scattering compensation: the same white metals without and with it.
ms_panels = []
for ndf, masking in (("ggx", "smith-ggx"), ("beckmann", "cook-torrance")):
    terms = ["--shading", "pbr-custom", "--ndf", ndf, "--masking", masking, "--metalness", "1"]
    ms_panels.append(("%s, %s, white metal" % (ndf, masking), albedo_curves(*terms)))
    ms_panels.append(("... with --multiscatter on",
                      albedo_curves(*terms, "--multiscatter", "on")))
plot_albedo_panels(ms_panels, "albedo_multiscatter.png", shared_range=(0.0, 1.1))


# ---- Split-sum error against the full environment integral ---------------------------------
def read_pfm(path):
    import numpy
    with open(path, "rb") as f:
        assert f.readline().strip() == b"PF"
        width, height = map(int, f.readline().split())
        scale = float(f.readline())
        data = numpy.frombuffer(f.read(), dtype="<f4" if scale < 0 else ">f4")
    return data.reshape(height, width, 3)[::-1]


def split_sum_error_figure():
    import numpy
    tool = os.path.join(os.path.dirname(os.path.dirname(BINARY)), "tests",
                        "shadelab_split_sum_error_map")
    folder = os.path.join(WORK, "split-sum-error")
    subprocess.run([tool, folder, "8"], check=True, stdout=subprocess.DEVNULL)
    split_sum = read_pfm(os.path.join(folder, "split_sum.pfm"))
    reference = read_pfm(os.path.join(folder, "reference.pfm"))
    covered = reference.sum(axis=2) > 0
    got, want = split_sum.mean(axis=2), reference.mean(axis=2)
    # The SplitSumError test's measure: relative to the reference, or to 5% of the mean
    # reference where a pixel is darker than that.
    floor = 0.05 * want[covered].mean()
    error = numpy.where(covered, (got - want) / numpy.maximum(want, floor), numpy.nan)
    # Exposed so that 98% of the covered pixels are below white (the sun's highlight clips).
    shown = max(float(numpy.percentile(reference[covered].max(axis=1), 98)), 1e-6)
    figure, axes = plt.subplots(1, 3, figsize=(12.0, 3.4))
    axes[0].imshow(numpy.clip(split_sum / shown, 0, 1) ** (1 / 2.2))
    axes[0].set_title("split sum (GPU), pbr shininess 8", fontsize=10)
    axes[1].imshow(numpy.clip(reference / shown, 0, 1) ** (1 / 2.2))
    axes[1].set_title("full integral (CPU Monte Carlo)", fontsize=10)
    image = axes[2].imshow(error, cmap="RdBu_r", vmin=-1.0, vmax=1.0)
    axes[2].set_title("relative error (mean |e| %.3f, worst %.2f)"
                      % (numpy.nanmean(numpy.abs(error)), numpy.nanmax(numpy.abs(error))),
                      fontsize=10)
    figure.colorbar(image, ax=axes[2], fraction=0.046)
    for axis in axes:
        axis.set_axis_off()
    figure.tight_layout()
    figure.savefig(os.path.join(OUT, "split_sum_error.png"), dpi=110)
    plt.close(figure)


split_sum_error_figure()
print("wrote images to", OUT)
