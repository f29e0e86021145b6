"""Plots GPU frame time against light count and against resolution from the summary.json
that scripts/gpu-check writes; one PNG per device.
    /usr/bin/python3 scripts/docs/plot_performance.py SUMMARY.json OUTPUT.png [TITLE]"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

summary_path, output = sys.argv[1], sys.argv[2]
with open(summary_path) as f:
    runs = json.load(f)
device = runs[0]["device"]["name"] if runs else "?"
title = sys.argv[3] if len(sys.argv) > 3 else device


def gpu_ms(run):
    return run["gpu_ms"]["frame"]["median"] if run["gpu_ms"] else None


def resolution(run):
    return "%dx%d" % (run["resolution"]["width"], run["resolution"]["height"])


figure, axes = plt.subplots(1, 2, figsize=(11, 4))
scenes = sorted({run["scene"]["name"] for run in runs})
largest = max((run["resolution"]["width"] * run["resolution"]["height"] for run in runs), default=0)
for scene in scenes:
    for shading in ("blinn-phong", "pbr", "pbr-custom (ggx, cook-torrance, lambert)"):
        points = sorted((run["lights"], gpu_ms(run)) for run in runs
                        if run["scene"]["name"] == scene and run["shading"] == shading
                        and run["view"] == "final" and gpu_ms(run) is not None
                        and run["resolution"]["width"] * run["resolution"]["height"] == largest)
        if points:
            axes[0].plot([p[0] for p in points], [p[1] for p in points], marker="o",
                         label="%s, %s" % (scene, shading.split(" ")[0]))
    floor = [gpu_ms(run) for run in runs if run["scene"]["name"] == scene and run["view"] == "normal"
             and run["resolution"]["width"] * run["resolution"]["height"] == largest]
    if floor and floor[0] is not None:
        axes[0].axhline(floor[0], linestyle=":", color="gray")
axes[0].set_xscale("log", base=2)
axes[0].set_xlabel("active lights")
axes[0].set_ylabel("GPU ms per frame (median)")
axes[0].set_title("light count, largest resolution (dotted: normal-view floor)", fontsize=9)
axes[0].legend(fontsize=7)
axes[0].grid(alpha=0.3)
for scene in scenes:
    points = sorted((run["resolution"]["width"] * run["resolution"]["height"] / 1e6, gpu_ms(run),
                     resolution(run)) for run in runs
                    if run["scene"]["name"] == scene and run["shading"] == "pbr"
                    and run["lights"] == 8 and run["view"] == "final" and gpu_ms(run) is not None)
    if points:
        axes[1].plot([p[0] for p in points], [p[1] for p in points], marker="o",
                     label="%s, pbr, 8 lights" % scene)
axes[1].set_xlabel("megapixels")
axes[1].set_ylabel("GPU ms per frame (median)")
axes[1].set_title("resolution", fontsize=9)
axes[1].legend(fontsize=7)
axes[1].grid(alpha=0.3)
figure.suptitle(title, fontsize=10)
figure.tight_layout()
figure.savefig(output, dpi=110)
print("wrote", output)
