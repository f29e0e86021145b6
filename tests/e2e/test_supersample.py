"""`render --supersample N`: the image is the N x N block average, in linear radiance, of the
same frame rendered at N times the size; the PNG is that average tone mapped and encoded."""
import common
from common import run

# The material test seen from the front; the sizes are small, the 2x image still cheap.
BASE = ["render", "--camera-pos", "0,6,12", "--camera-target", "0,0,0"]


def block_average(rows, factor):
    height, width = len(rows) // factor, len(rows[0]) // factor
    out = []
    for y in range(height):
        line = []
        for x in range(width):
            sums = [0.0, 0.0, 0.0]
            for dy in range(factor):
                for dx in range(factor):
                    pixel = rows[y * factor + dy][x * factor + dx]
                    for c in range(3):
                        sums[c] += pixel[c]
            line.append(tuple(s / (factor * factor) for s in sums))
        out.append(line)
    return out


def close(a, b, tolerance):
    return all(abs(p - q) <= tolerance * (1 + abs(q)) for p, q in zip(a, b))


class Supersample(common.TempDirTestCase):
    def render(self, name, *args):
        path = self.path(name)
        result = run(*BASE, *args, "--validation", "-o", path)
        self.assertEqual(result.returncode, 0, result.stderr)
        return path

    def test_pfm_is_the_block_average_of_the_larger_render(self):
        _, _, wide = common.read_pfm(self.render("wide.pfm", "--size", "128x96"))
        width, height, sampled = common.read_pfm(
            self.render("sampled.pfm", "--size", "64x48", "--supersample", "2"))
        self.assertEqual((width, height), (64, 48))
        expected = block_average(wide, 2)
        for y in range(height):
            for x in range(width):
                self.assertTrue(close(sampled[y][x], expected[y][x], 1e-6),
                                (x, y, sampled[y][x], expected[y][x]))

        # Where the 2x image is flat (a block and its neighbours alike: the background, the
        # inside of large surfaces), the average is the 1x pixel; edges differ.
        _, _, single = common.read_pfm(self.render("single.pfm", "--size", "64x48"))
        flat = differing = 0
        for y in range(1, height - 1):
            for x in range(1, width - 1):
                neighbourhood = [wide[v][u] for v in range(2 * y - 2, 2 * y + 4)
                                 for u in range(2 * x - 2, 2 * x + 4)]
                if all(close(p, expected[y][x], 0.002) for p in neighbourhood):
                    flat += 1
                    self.assertTrue(close(sampled[y][x], single[y][x], 0.005),
                                    (x, y, sampled[y][x], single[y][x]))
                elif not close(sampled[y][x], single[y][x], 0.01):
                    differing += 1
        self.assertGreater(flat, width * height // 4)
        self.assertGreater(differing, 0)  # the edges are anti-aliased

    def test_png_is_the_average_tone_mapped_and_encoded(self):
        for display in ([], ["--tonemap", "aces", "--exposure", "1"]):
            with self.subTest(display=display):
                args = ["--size", "48x36", "--supersample", "3", *display]
                _, _, linear = common.read_pfm(self.render("s.pfm", *args))
                width, height, png = common.read_png(self.render("s.png", *args))
                self.assertEqual((width, height), (48, 36))
                if display:
                    continue  # (the tone mappers themselves are tested against the GPU)
                for y in range(height):
                    for x in range(width):
                        for c in range(3):
                            value = round(255 * common.srgb_encode(linear[y][x][c]))
                            self.assertLessEqual(abs(png[y][x][c] - value), 1, (x, y, c))

    def test_split_view_keeps_its_divider(self):
        _, _, png = common.read_png(self.render(
            "split.png", "--size", "40x30", "--supersample", "2", "--split",
            "pbr,blinn-phong", "--split-at", "0.5"))
        for y in range(30):
            self.assertEqual(png[y][19], (255, 255, 255))
            self.assertEqual(png[y][20], (255, 255, 255))
        self.assertNotEqual(png[15][10], (255, 255, 255))

    def test_with_msaa_each_rendered_pixel_is_resolved_first(self):
        path = self.path("msaa.pfm")
        result = run(*BASE, "--size", "32x24", "--supersample", "2", "--msaa", "4",
                     "--validation", "-o", path)
        if result.returncode == 1 and "--msaa 4" in result.stderr:
            self.skipTest("the device has no 4x MSAA")
        self.assertEqual(result.returncode, 0, result.stderr)
        _, _, wide = common.read_pfm(self.render("wide.pfm", "--size", "64x48", "--msaa", "4"))
        _, _, sampled = common.read_pfm(path)
        expected = block_average(wide, 2)
        for y in range(24):
            for x in range(32):
                self.assertTrue(close(sampled[y][x], expected[y][x], 1e-6), (x, y))

    def test_bad_factors_are_refused_in_one_line(self):
        out = self.path("x.png")
        cases = [
            ["--supersample", "0"],
            ["--supersample", "5"],
            ["--supersample", "-1"],
            ["--supersample", "two"],
            ["--supersample", "2.0"],
            ["--supersample", ""],
            # beyond the largest image shadelab renders (16384 pixels a side)
            ["--size", "8193x16", "--supersample", "2"],
            ["--size", "16x4097", "--supersample", "4"],
        ]
        for args in cases:
            with self.subTest(args=args):
                result = run("render", "-o", out, *args)
                self.assertEqual(result.returncode, 2, result.stderr)
                lines = result.stderr.strip().splitlines()
                self.assertEqual(len(lines), 1, result.stderr)
                self.assertTrue(lines[0].startswith("shadelab: --supersample"), lines[0])
        # The option belongs to render alone.
        self.assertEqual(run("bench", "--supersample", "2").returncode, 2)


if __name__ == "__main__":
    common.main()
