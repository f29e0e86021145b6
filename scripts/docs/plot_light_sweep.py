"""GPU frame ms against light count, one line per render path, from the light-sweep.json that
`scripts/gpu-check --light-sweep` writes:
    /usr/bin/python3 scripts/docs/plot_light_sweep.py out/gpu-check/light-sweep.json plot.png"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

if len(sys.argv) != 3:
    sys.exit("usage: plot_light_sweep.py LIGHT_SWEEP_JSON OUTPUT_PNG")
with open(sys.argv[1]) as f:
    sweep = json.load(f)

figure, axis = plt.subplots(figsize=(6.4, 4.2))
for path, points in sweep["paths"].items():
    if points:
        axis.plot([p["lights"] for p in points], [p["frame_ms"] for p in points], marker="o",
                  label="%s path" % path)
axis.set_xscale("log", base=2)
axis.set_yscale("log")
axis.set_xlabel("point lights")
axis.set_ylabel("GPU frame ms (median)")
axis.set_title("material test, PBR, %s\n%s" % (sweep["size"], sweep["device"]), fontsize=10)
axis.grid(alpha=0.3, which="both")
axis.legend()
figure.tight_layout()
figure.savefig(sys.argv[2], dpi=110)
