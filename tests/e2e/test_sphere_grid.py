"""`generate-spheres`: the sphere grid of pbrbasic, written, rendered and benchmarked with the
light set and camera its OBJ names."""
import math
import os

import common
from common import run

BACKGROUND = (0.015, 0.015, 0.02)


class SphereGrid(common.TempDirTestCase):
    def setUp(self):
        super().setUp()
        result = run("generate-spheres", self.temp)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.obj = self.path("spheres.obj")
        self.assertEqual(result.stdout.split(), [self.obj, self.path("spheres.mtl")])
        prefix = "# Lit and seen as the example: shadelab bench spheres.obj "
        with open(self.obj) as f:
            lines = [line for line in f if line.startswith(prefix)]
        self.assertEqual(len(lines), 1)
        self.options = lines[0][len(prefix):].split()

    def test_render_shows_every_sphere_lit_on_the_background(self):
        width, height = 320, 180
        image = self.path("grid.pfm")
        result = run("render", self.obj, *self.options, "--size", "%dx%d" % (width, height),
                     "--validation", "--verbose", "-o", image)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("221088 triangles, 49 materials, 49 draws", result.stdout)
        self.assertIn("lights: 4 active", result.stdout)
        for x, y in ((-15, -15), (-15, 15), (15, 15), (15, -15)):
            self.assertIn("position %d.000,%d.000,7.500 colour 1.000,1.000,1.000" % (x, y),
                          result.stdout)
        _, _, rows = common.read_pfm(image)

        # The camera at (0, 0, 21) looks down -Z with a 50-degree vertical field of view.
        scale = 1.0 / (21.0 * math.tan(math.radians(25.0)))

        def pixel(x, y):
            column = int((x * scale / (width / height) + 1.0) * 0.5 * width)
            row = int((1.0 - y * scale) * 0.5 * height)
            return rows[row][column]

        def is_background(p):
            return all(abs(a - b) < 1e-6 for a, b in zip(p, BACKGROUND))

        for i in range(7):
            for j in range(7):
                x, y = (i - 3) * 2.5, (j - 3) * 2.5
                self.assertFalse(is_background(pixel(x, y)), (i, j))
        # Between neighbouring spheres of the middle row and column, and all round the
        # border of the image, nothing is drawn: the grid is framed with a margin.
        for k in range(6):
            middle = (k - 2.5) * 2.5
            self.assertTrue(is_background(pixel(middle, 0.0)), k)
            self.assertTrue(is_background(pixel(0.0, middle)), k)
        for column in range(width):
            self.assertTrue(is_background(rows[0][column]))
            self.assertTrue(is_background(rows[height - 1][column]))

    def test_bench_runs_it_with_four_lights(self):
        report = self.path("bench.json")
        result = run("bench", self.obj, *self.options, "--size", "128x72", "--frames", "2",
                     "--warmup", "1", "--validation", "--json", report)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("4 lights", result.stdout)
        self.assertIn("scene: 110642 vertices, 221088 triangles, 49 materials, 49 draw calls",
                      result.stdout)
        self.assertIn("(49 of 49 draws closed)", result.stdout)
        self.assertTrue(os.path.getsize(report) > 0)


if __name__ == "__main__":
    common.main()
