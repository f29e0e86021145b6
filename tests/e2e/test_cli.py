"""The command-line contract: options, exit codes, images written, validation."""
import filecmp
import json
import os

import common
import environment_files
from common import run


class CommandLine(common.TempDirTestCase):
    def test_help_lists_every_option_with_defaults(self):
        result = run("render", "--help")
        self.assertEqual(result.returncode, 0, result.stderr)
        for option in ("--output", "--size", "--camera-pos", "--camera-target", "--fov", "--view",
                       "--ambient", "--light", "--validation", "--device", "--shading"):
            self.assertIn(option, result.stdout)
        self.assertIn("1280x720", result.stdout)  # a default value is shown
        for view in ("normal", "view-dir", "light-dir", "position", "final"):
            self.assertIn(view, result.stdout)
        self.assertEqual(run("--help").returncode, 0)
        self.assertIn("render", run("--help").stdout)

    def test_malformed_values_are_usage_errors(self):
        out = self.path("x.png")
        cases = [
            ["render", "-o", out, "--size", "0x5"],
            ["render", "-o", out, "--size", "100000x100000"],
            ["render", "-o", out, "--size", "12"],
            ["render", "-o", out, "--light", "1,2"],
            ["render", "-o", out, "--light", "1,2,3:1,1"],
            ["render", "-o", out, "--light", "1,2,3:-1,1,1"],
            ["render", "-o", out, "--camera-pos", "1,nan,3"],
            ["render", "-o", out, "--fov", "0"],
            ["render", "-o", out, "--view", "no-such-view"],
            ["render", "-o", out, "--view", "D", "--shading", "blinn-phong"],
            ["render", "-o", out, "--shading", "phong"],
            ["render", "-o", self.path("x.jpg")],
            ["render"],
            ["render", "-o", out, "--no-such-option"],
            ["render", "-o", out, "--ndf", "ggx"],  # terms need --shading pbr-custom
            ["render", "-o", out, "--shading", "pbr-custom", "--ndf", "phong"],
            ["render", "-o", out, "--shading", "pbr-custom", "--masking", "smith"],
            ["render", "-o", out, "--shading", "pbr-custom", "--diffuse", "oren-nayar"],
            ["render", "-o", out, "--multiscatter", "on"],  # a term: needs pbr-custom
            ["render", "-o", out, "--shading", "pbr-custom", "--multiscatter", "yes"],
            ["render", "-o", out, "--split", "pbr-custom:ggx:smith-ggx:lambert:maybe,pbr"],
            ["render", "-o", out, "--split", "pbr"],
            ["render", "-o", out, "--split", "pbr,phong"],
            ["render", "-o", out, "--split", "pbr,pbr:ggx"],  # terms need pbr-custom
            ["render", "-o", out, "--split", "blinn-phong,pbr", "--view", "D"],
            ["render", "-o", out, "--split", "pbr,pbr-custom", "--split-at", "1.5"],
            ["albedo", "--n-dot-v", "1.5"],
            ["albedo", "--shininess", "-1"],
        ]
        for args in cases:
            with self.subTest(args=args):
                result = run(*args)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertTrue(lines[0].startswith("shadelab: "), lines[0])
                self.assertFalse(os.path.exists(out))

    def test_albedo_table_shows_the_spec_models_energy_gain(self):
        result = run("albedo", "--shininess", "32,1000", "--n-dot-v", "0.1,1")
        self.assertEqual(result.returncode, 0, result.stderr)
        rows = [line.split() for line in result.stdout.splitlines()[2:]]
        # The spec's dielectric PBR reflects about 1.27 (shininess 32) and 1.49 (1000) of
        # the light arriving at n.v = 0.1: it gains energy at grazing view.
        self.assertAlmostEqual(float(rows[0][1]), 1.2676, places=3)
        self.assertAlmostEqual(float(rows[1][1]), 1.4904, places=3)
        self.assertLess(float(rows[0][2]), 1.0005)

    def test_multiscatter_brings_a_rough_white_metal_to_one(self):
        args = ["albedo", "--shading", "pbr-custom", "--masking", "smith-ggx", "--metalness",
                "1", "--shininess", "0", "--n-dot-v", "0.2,1"]
        single = run(*args)
        multiple = run(*args, "--multiscatter", "on")
        self.assertEqual(single.returncode, 0, single.stderr)
        self.assertEqual(multiple.returncode, 0, multiple.stderr)
        single_row = [float(x) for x in single.stdout.splitlines()[2].split()[1:]]
        multiple_row = [float(x) for x in multiple.stdout.splitlines()[2].split()[1:]]
        # GGX with Smith masking at a = 1 loses a fifth of the light at normal incidence.
        self.assertLess(single_row[1], 0.85)
        for value in multiple_row:
            self.assertAlmostEqual(value, 1.0, places=3)

    def test_every_view_of_every_model_renders_without_validation_messages(self):
        views = {"blinn-phong": ["final", "normal", "view-dir", "light-dir", "half-dir", "position",
                                 "ambient", "emissive", "diffuse", "specular", "n-dot-l", "n-dot-h",
                                 "n-dot-v", "h-dot-v", "uv", "base-color", "metalness",
                                 "roughness", "shininess", "occlusion", "alpha", "tangent",
                                 "bitangent", "geometric-normal"]}
        views["pbr"] = views["blinn-phong"] + ["D", "F", "G", "F0"]
        for shading, names in views.items():
            for view in names:
                with self.subTest(shading=shading, view=view):
                    result = run("render", "--size", "48x32", "--validation", "--shading", shading,
                                 "--view", view, "-o", self.path("view.pfm"))
                    self.assertEqual(result.returncode, 0, result.stderr)

    def test_final_image_does_not_depend_on_the_frame_count(self):
        images = []
        for frames in ("1", "90"):
            output = self.path(f"frames{frames}.pfm")
            result = run("render", "--size", "64x48", "--lights", "3", "--time", "3",
                         "--frames", frames, "--validation", "-o", output)
            self.assertEqual(result.returncode, 0, result.stderr)
            with open(output, "rb") as f:
                images.append(f.read())
        self.assertEqual(images[0], images[1])
        start = self.path("start.pfm")
        self.assertEqual(run("render", "--size", "64x48", "--lights", "3", "-o", start).returncode, 0)
        with open(start, "rb") as f:
            self.assertNotEqual(f.read(), images[0])  # time 3 s really moved the lights

    def render_pfm(self, name, *args):
        output = self.path(name)
        result = run("render", "--size", "48x36", "--validation", "-o", output, *args)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(output, "rb") as f:
            return f.read()

    def test_environment_none_is_the_constant_ambient(self):
        self.assertEqual(self.render_pfm("default.pfm"),
                         self.render_pfm("none.pfm", "--environment", "none"))
        self.assertNotEqual(self.render_pfm("default.pfm"),
                            self.render_pfm("sky.pfm", "--environment", "sky"))

    def test_environment_files_light_like_the_same_uniform_environment(self):
        # 0.5 is exact in RGBE and in float EXR: a file of it is the uniform environment.
        half = lambda x, y: (0.5, 0.5, 0.5)
        with open(self.path("half.hdr"), "wb") as f:
            f.write(environment_files.hdr_bytes(16, 8, half))
        with open(self.path("half.exr"), "wb") as f:
            f.write(environment_files.exr_bytes(16, 8, half))
        uniform = self.render_pfm("uniform.pfm", "--environment", "uniform:0.5,0.5,0.5")
        self.assertEqual(self.render_pfm("hdr.pfm", "--environment", self.path("half.hdr")), uniform)
        self.assertEqual(self.render_pfm("exr.pfm", "--environment", self.path("half.exr")), uniform)
        brighter = self.render_pfm("twice.pfm", "--environment", "uniform:0.5,0.5,0.5",
                                   "--environment-intensity", "2")
        self.assertNotEqual(brighter, uniform)

    def test_skybox_replaces_the_background(self):
        sky = self.path("sky.pfm")
        plain = self.path("plain.pfm")
        for output, extra in ((sky, []), (plain, ["--no-skybox"])):
            result = run("render", "--size", "48x36", "--validation", "-o", output,
                         "--environment", "sky", "--background", "0.25,0.5,0.75",
                         "--camera-pos", "0,1,8", "--camera-target", "0,3,0", *extra)
            self.assertEqual(result.returncode, 0, result.stderr)
        _, _, sky_rows = common.read_pfm(sky)
        _, _, plain_rows = common.read_pfm(plain)
        top_left_plain = plain_rows[0][0]
        self.assertEqual([round(c, 5) for c in top_left_plain], [0.25, 0.5, 0.75])
        r, g, b = sky_rows[0][0]
        self.assertGreater(b, r)  # the sky is blue above the horizon
        self.assertNotEqual(sky_rows[0][0], plain_rows[0][0])
        rotated = self.path("rotated.pfm")
        result = run("render", "--size", "48x36", "-o", rotated, "--environment", "sky",
                     "--camera-pos", "0,1,8", "--camera-target", "0,3,0",
                     "--environment-rotation", "90")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertNotEqual(common.read_pfm(rotated)[2], sky_rows)

    def test_no_animate_keeps_the_start_positions(self):
        still = run("render", "--size", "16x16", "--lights", "2", "--time", "5", "--no-animate",
                    "-v", "-o", self.path("a.png"))
        start = run("render", "--size", "16x16", "--lights", "2", "-v", "-o", self.path("b.png"))
        moved = run("render", "--size", "16x16", "--lights", "2", "--time", "5", "-v",
                    "-o", self.path("c.png"))
        light_lines = lambda out: [l for l in out.stdout.splitlines() if "light " in l]
        self.assertEqual(light_lines(still), light_lines(start))
        self.assertNotEqual(light_lines(moved), light_lines(start))
        self.assertIn("light 1: position", moved.stdout)

    def test_light_counts_from_zero_to_1024(self):
        for count in ("0", "9", "1024"):
            with self.subTest(count=count):
                result = run("render", "--size", "64x48", "--lights", count, "--validation",
                             "-v", "-o", self.path("n.pfm"))
                self.assertEqual(result.returncode, 0, result.stderr)
                self.assertIn(f"lights: {count} active", result.stdout)
        for bad in ("-1", "1025", "2.5", "many"):
            with self.subTest(bad=bad):
                self.assertEqual(run("render", "--lights", bad, "-o", self.path("n.png")).returncode, 2)
        self.assertEqual(run("render", "--frames", "0", "-o", self.path("n.png")).returncode, 2)
        self.assertEqual(run("render", "--light", "1,2,3:1,1,1", "--lights", "2",
                             "-o", self.path("n.png")).returncode, 2)

    def test_no_lights_leaves_ambient_and_emission(self):
        args = ["render", "--size", "48x32", "--camera-pos", "0,6,12", "--camera-target", "0,0,0"]
        dark = self.path("dark.pfm")
        ambient = self.path("ambient.pfm")
        emissive = self.path("emissive.pfm")
        self.assertEqual(run(*args, "--lights", "0", "-o", dark).returncode, 0)
        self.assertEqual(run(*args, "--view", "ambient", "-o", ambient).returncode, 0)
        self.assertEqual(run(*args, "--view", "emissive", "-o", emissive).returncode, 0)
        _, _, d = common.read_pfm(dark)
        _, _, a = common.read_pfm(ambient)
        _, _, e = common.read_pfm(emissive)
        background = (0.015, 0.015, 0.02)
        for y in range(len(d)):
            for x in range(len(d[0])):
                if tuple(round(v, 6) for v in a[y][x]) == background:
                    continue  # no geometry here
                for c in range(3):
                    self.assertAlmostEqual(d[y][x][c], a[y][x][c] + e[y][x][c], places=6)

    def test_bench_reports_gpu_cpu_and_load_times(self):
        city = os.path.join(self.temp, "city")
        self.assertEqual(run("generate-city", city, "--triangles", "20000", "--materials", "12")
                         .returncode, 0)
        report = self.path("bench.json")
        for expected_hit in (False, True):  # the second run reads the mesh cache
            result = run("bench", os.path.join(city, "city.obj"), "--frames", "5", "--warmup",
                         "2", "--size", "64x48", "--lights", "8", "--json", report, "--validation")
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("frames per second", result.stdout)
            with open(report) as f:
                data = json.load(f)
            self.assertEqual(data["load"]["cache_hit"], expected_hit)
            for key in ("read_ms", "process_ms", "texture_decode_ms", "upload_ms"):
                self.assertGreaterEqual(data["load"][key], 0.0)
            self.assertEqual(data["resolution"], {"width": 64, "height": 48})
            self.assertGreaterEqual(data["scene"]["triangles"], 20000)
            self.assertEqual(data["scene"]["materials"], 13)  # 12 and the street
            self.assertEqual(data["lights"], 8)
            self.assertIn("name", data["device"])
            self.assertTrue(data["git_commit"])
            self.assertEqual(data["cpu_ms"]["record"]["samples"], 5)
            self.assertIsNone(data["environment_ms"])  # no environment: nothing precomputed
            if data["gpu_ms"] is not None:  # lavapipe has timestamps too
                self.assertGreater(data["gpu_ms"]["frame"]["median"], 0.0)
                self.assertEqual(data["gpu_ms"]["frame"]["samples"], 5)
        self.assertIn("shadelab: bench frame", result.stderr)  # progress on stderr
        no_cache = run("bench", os.path.join(city, "city.obj"), "--frames", "1", "--warmup", "0",
                       "--size", "16x16", "--no-cache", "--json", report)
        self.assertEqual(no_cache.returncode, 0, no_cache.stderr)
        with open(report) as f:
            self.assertFalse(json.load(f)["load"]["cache_hit"])

    def test_bench_reports_the_visibility_pass_of_the_deferred_path(self):
        report = self.path("bench.json")
        for path in ("forward", "deferred"):
            result = run("bench", "--frames", "3", "--warmup", "1", "--size", "48x32", "--path",
                         path, "--json", report)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn("path " + path, result.stdout)
            self.assertEqual("visibility pass ms" in result.stdout, path == "deferred")
            with open(report) as f:
                gpu = json.load(f)["gpu_ms"]
            if gpu is None:
                continue
            visibility = gpu["visibility_pass"]
            self.assertEqual(visibility["samples"], 3)
            if path == "forward":  # marked at the frame's start: nothing in between
                self.assertLess(visibility["max"], 0.5 * gpu["scene_pass"]["min"])
            else:
                self.assertGreater(visibility["min"], 0.0)
                self.assertLess(visibility["max"], gpu["scene_pass"]["max"])

    def test_bench_reports_whether_the_output_pass_was_fused(self):
        report = self.path("bench.json")
        compute = ["--path", "deferred", "--deferred-shading", "compute"]
        cases = [(["--path", "forward"], "pass"), (compute, "fused"),
                 (compute + ["--fused-output", "off"], "pass"),
                 (compute + ["--light-markers"], "fused"),
                 (["--path", "deferred", "--light-markers", "--msaa", "4"], "fused"),
                 # The fragment-stage shading draws into the HDR image: the output pass follows.
                 (["--path", "deferred", "--deferred-shading", "fragment"], "pass")]
        for options, output in cases:
            result = run("bench", "--frames", "2", "--warmup", "0", "--size", "40x24", "--json",
                         report, *options)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertIn(", output " + output + "\n", result.stdout, options)
            with open(report) as f:
                self.assertEqual(json.load(f)["output"], output, options)
        bad = run("bench", "--frames", "1", "--fused-output", "on")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--fused-output on: expected auto or off", bad.stderr)

    def test_bench_reports_where_the_deferred_path_shaded(self):
        report = self.path("bench.json")
        for options, shading in ((["--path", "forward"], "none"),
                                 (["--path", "deferred", "--deferred-shading", "compute"],
                                  "compute"),
                                 (["--path", "deferred", "--deferred-shading", "fragment"],
                                  "fragment"),
                                 # One sample a pixel only: with MSAA the compute pass shades.
                                 (["--path", "deferred", "--deferred-shading", "fragment",
                                   "--msaa", "4"], "compute")):
            result = run("bench", "--frames", "2", "--warmup", "0", "--size", "40x24", "--json",
                         report, *options)
            self.assertEqual(result.returncode, 0, result.stderr)
            if shading != "none":
                self.assertIn("path deferred shading in " + shading + ",", result.stdout)
            with open(report) as f:
                self.assertEqual(json.load(f)["deferred_shading"], shading, options)
        bad = run("bench", "--frames", "1", "--deferred-shading", "gpu")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--deferred-shading gpu: expected auto, compute or fragment", bad.stderr)

    def test_bench_times_the_environment_precomputation_in_both_reports(self):
        report = self.path("bench.json")
        result = run("bench", "--frames", "1", "--warmup", "0", "--size", "32x24",
                     "--environment", "sky", "--json", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        with open(report) as f:
            steps = json.load(f)["environment_ms"]
        self.assertEqual(sorted(steps), ["albedo_table", "map", "prefilter", "upload_irradiance"])
        for step in steps.values():
            self.assertGreater(step, 0.0)
        line = next(l for l in result.stdout.splitlines() if l.startswith("environment:"))
        self.assertIn("prefilter %.1f ms" % steps["prefilter"], line)

    def test_split_render_halves_match_full_renders(self):
        args = ["render", "--size", "60x40", "--lights", "3", "--camera-pos", "0,6,12",
                "--camera-target", "0,0,0"]
        paths = {}
        for name, extra in (("a", ["--shading", "blinn-phong"]),
                            ("b", ["--shading", "pbr-custom", "--ndf", "beckmann"]),
                            ("split", ["--split", "blinn-phong,pbr-custom:beckmann",
                                       "--split-at", "0.25", "--validation"])):
            paths[name] = self.path(name + ".pfm")
            result = run(*args, *extra, "-o", paths[name])
            self.assertEqual(result.returncode, 0, result.stderr)
        _, _, a = common.read_pfm(paths["a"])
        _, _, b = common.read_pfm(paths["b"])
        _, _, split = common.read_pfm(paths["split"])
        for y in range(40):
            for x in range(60):
                self.assertEqual(split[y][x], (a if x < 15 else b)[y][x], (x, y))

    def test_missing_scene_is_an_input_error(self):
        result = run("render", os.path.join(self.temp, "missing.obj"), "-o", self.path("x.png"))
        self.assertEqual(result.returncode, 1)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertIn("missing.obj", result.stderr)

    def test_png_is_the_srgb_encoding_of_the_clamped_pfm(self):
        common_args = ["render", "--size", "96x64", "--validation", "--camera-pos", "0,6,12",
                       "--camera-target", "0,0,0"]
        png = self.path("image.png")
        pfm = self.path("image.pfm")
        for output in (png, pfm):
            result = run(*common_args, "-o", output)
            self.assertEqual(result.returncode, 0, result.stderr)
            self.assertNotIn("validation", result.stderr)
        width, height, display = common.read_png(png)
        pfm_width, pfm_height, linear = common.read_pfm(pfm)
        self.assertEqual((width, height), (96, 64))
        self.assertEqual((pfm_width, pfm_height), (96, 64))
        worst = 0
        lit = 0
        for y in range(height):
            for x in range(width):
                for c in range(3):
                    expected = round(common.srgb_encode(linear[y][x][c]) * 255)
                    worst = max(worst, abs(display[y][x][c] - expected))
                    lit += linear[y][x][c] > 0.1
        self.assertLessEqual(worst, 1)
        self.assertGreater(lit, 500)  # something was actually rendered

    def test_verbose_render_reports_scene_camera_and_lights(self):
        result = run("render", "--size", "32x32", "-o", self.path("v.png"), "--verbose",
                     "--light", "1,5,2:1,0,0", "--light", "-1,5,2:0,0,1")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("lights: 2 active", result.stdout)
        self.assertIn("light 1: position -1.000,5.000,2.000 colour 0.000,0.000,1.000",
                      result.stdout)
        self.assertIn("scene: materialtest", result.stdout)

    def test_default_light_is_the_specs(self):
        result = run("render", "--size", "32x32", "-o", self.path("v.png"), "--verbose")
        self.assertIn("light 0: position 0.000,9.300,-3.000 colour 1.000,1.000,0.800",
                      result.stdout)

    def test_generated_material_test_matches_the_committed_asset(self):
        result = run("generate-materialtest", self.temp)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("materialtest.obj", "materialtest.mtl"):
            committed = os.path.join(common.SOURCE_DIR, "assets", name)
            self.assertTrue(filecmp.cmp(self.path(name), committed, shallow=False),
                            f"assets/{name} differs from the generator's output; "
                            "regenerate it with `shadelab generate-materialtest assets`")

    def test_generated_texture_test_renders_without_warnings(self):
        result = run("generate-texturetest", self.temp)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("texturetest.obj", "texturetest.mtl", "checker.png", "bumps.png",
                     "rough.png", "metal.png"):
            self.assertTrue(os.path.isfile(self.path(name)), name)
        image = self.path("texturetest.png")
        result = run("render", "--size", "64x48", self.path("texturetest.obj"), "-o", image)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertEqual(result.stderr, "")
        self.assertTrue(os.path.isfile(image))

    def test_committed_material_test_renders_like_the_builtin_scene(self):
        builtin = self.path("builtin.pfm")
        loaded = self.path("loaded.pfm")
        args = ["render", "--size", "64x48"]
        self.assertEqual(run(*args, "-o", builtin).returncode, 0)
        asset = os.path.join(common.SOURCE_DIR, "assets", "materialtest.obj")
        result = run(*args, asset, "-o", loaded)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertTrue(filecmp.cmp(builtin, loaded, shallow=False))


if __name__ == "__main__":
    common.main()
