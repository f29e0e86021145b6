"""Anti-aliasing (--msaa) and the output pass's --exposure and --tonemap on the command line."""
import filecmp
import json

import common
from common import run

BASE = ["render", "--size", "64x48", "--camera-pos", "0,6,12", "--camera-target", "0,0,0"]


class DisplayOptions(common.TempDirTestCase):
    def test_malformed_values_are_usage_errors(self):
        out = self.path("x.png")
        cases = [
            ["render", "-o", out, "--msaa", "3"],
            ["render", "-o", out, "--msaa", "16"],
            ["render", "-o", out, "--msaa", "0"],
            ["render", "-o", out, "--msaa", "four"],
            ["bench", "--msaa", "5"],
            ["view", "--msaa", "6"],
            ["render", "-o", out, "--exposure", "21"],
            ["render", "-o", out, "--exposure", "nan"],
            ["render", "-o", out, "--exposure", "1EV"],
            ["render", "-o", out, "--tonemap", "filmic"],
            ["view", "--tonemap", "ACES"],
        ]
        for args in cases:
            with self.subTest(args=args):
                result = run(*args)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertTrue(lines[0].startswith("shadelab: "), lines[0])

    def test_counts_the_device_lacks_are_refused_in_one_line(self):
        for samples in ("2", "4", "8"):
            with self.subTest(samples=samples):
                out = self.path("m%s.pfm" % samples)
                result = run(*BASE, "--msaa", samples, "-o", out, "--validation")
                if result.returncode == 0:
                    continue  # the device supports it
                self.assertEqual(result.returncode, 1, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertIn("--msaa " + samples, lines[0])
                self.assertIn("supported: 1", lines[0])

    def test_exposure_and_tone_mapping_change_the_png_but_not_the_pfm(self):
        plain_png, plain_pfm = self.path("plain.png"), self.path("plain.pfm")
        mapped_png, mapped_pfm = self.path("mapped.png"), self.path("mapped.pfm")
        for output in (plain_png, plain_pfm):
            self.assertEqual(run(*BASE, "-o", output).returncode, 0)
        for output in (mapped_png, mapped_pfm):
            result = run(*BASE, "--tonemap", "aces", "--exposure", "1.5", "--validation",
                         "-o", output)
            self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(filecmp.cmp(plain_pfm, mapped_pfm, shallow=False))
        self.assertFalse(filecmp.cmp(plain_png, mapped_png, shallow=False))
        # The defaults are the specification's clamp at 0 EV, bit for bit.
        explicit = self.path("explicit.png")
        self.assertEqual(run(*BASE, "--tonemap", "clamp", "--exposure", "0", "-o", explicit)
                         .returncode, 0)
        self.assertTrue(filecmp.cmp(plain_png, explicit, shallow=False))

    def test_msaa_render_and_bench_report(self):
        single, multi = self.path("one.pfm"), self.path("four.pfm")
        self.assertEqual(run(*BASE, "-o", single).returncode, 0)
        result = run(*BASE, "--msaa", "4", "--validation", "--verbose", "-o", multi)
        if result.returncode == 1 and "--msaa 4" in result.stderr:
            self.skipTest("the device has no 4x MSAA")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("display: msaa 4x, tonemap clamp, exposure +0.00 EV", result.stdout)
        _, _, one = common.read_pfm(single)
        _, _, four = common.read_pfm(multi)
        # Pixels inside a surface keep their value up to the tiny difference between two
        # triangles' interpolants at a shared pixel's centre; edges change.
        def differs(a, b):
            return any(abs(p - q) > 0.01 * (1 + abs(p)) for p, q in zip(a, b))
        changed = sum(differs(one[y][x], four[y][x]) for y in range(48) for x in range(64))
        self.assertGreater(changed, 0)  # the edges are anti-aliased ...
        self.assertLess(changed, 64 * 48 // 2)  # ... the inside of surfaces is not

        report = self.path("bench.json")
        result = run("bench", "--size", "32x24", "--frames", "3", "--warmup", "1", "--msaa", "4",
                     "--hdr-format", "rgba16f", "--json", report, "--validation")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("targets: MSAA 4x, HDR rgba16f", result.stdout)
        with open(report) as f:
            data = json.load(f)
        self.assertEqual(data["msaa"], 4)
        self.assertEqual(data["hdr_format"], "rgba16f")


if __name__ == "__main__":
    common.main()
