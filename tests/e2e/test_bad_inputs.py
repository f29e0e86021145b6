"""Bad input of every kind, through the real binary: paths, OBJ and MTL content, command lines.

Each case checks the whole program's contract: the exit code (0 works, 1 bad input or device
failure, 2 malformed command line); on failure exactly one error line on stderr, starting
"shadelab: " and saying what is wrong, besides any "shadelab: warning: " lines; on success only
warnings, each naming its fallback; and never an output file left behind by a failed run.
The loader's messages in detail are unit tests (tests/unit/test_obj_*.cpp).
"""
import base64
import json
import math
import os
import resource
import shutil
import signal
import socket
import subprocess
import struct
import tempfile
import time
import unittest
import zlib

import common
import environment_files

SIZE = "32x24"
TRIANGLE = "v 0 0 0\nv 1 0 0\nv 0 1 0\n"
QUAD = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\n"
WARNING = "shadelab: warning: "
NOBODY = 65534
CASES = 0  # subtests run, reported at the end


def count_case():
    global CASES
    CASES += 1


def tearDownModule():
    print(f"\n{CASES} bad-input cases checked")


def run_binary(args, timeout=120, preexec_fn=None, env=None, cwd=None):
    return subprocess.run([common.BINARY, *args], capture_output=True, text=True,
                          errors="replace", timeout=timeout, preexec_fn=preexec_fn, env=env,
                          cwd=cwd)


def as_nobody():
    os.setgroups([])
    os.setgid(NOBODY)
    os.setuid(NOBODY)


def file_size_limit(limit):
    def apply():
        # Ignored, SIGXFSZ lets write() fail with EFBIG instead of killing the process.
        signal.signal(signal.SIGXFSZ, signal.SIG_IGN)
        resource.setrlimit(resource.RLIMIT_FSIZE, (limit, limit))
    return apply


def address_space_limit(limit):
    return lambda: resource.setrlimit(resource.RLIMIT_AS, (limit, limit))


def obj_with_material(material="red", mtllib="m.mtl"):
    return f"mtllib {mtllib}\nusemtl {material}\n{TRIANGLE}f 1 2 3\n"


class BadInputCase(common.TempDirTestCase):
    def setUp(self):
        super().setUp()
        self.out_dir = self.path("out")
        os.mkdir(self.out_dir)
        self.out = os.path.join(self.out_dir, "image.png")

    def write(self, name, content):
        path = self.path(name)
        os.makedirs(os.path.dirname(path), exist_ok=True)
        with open(path, "wb") as f:
            f.write(content.encode() if isinstance(content, str) else content)
        return path

    def render(self, *args, scene=None, size=SIZE, out=None, **kwargs):
        command = ["render"]
        if size is not None:
            command += ["--size", size]
        command += ["-o", out or self.out, *args]
        if scene is not None:
            command.append(scene)
        return run_binary(command, **kwargs)

    def stderr_lines(self, result):
        lines = result.stderr.split("\n")
        if lines and lines[-1] == "":
            lines.pop()
        for line in lines:
            self.assertTrue(line.startswith("shadelab: "), f"stray stderr line: {line!r}")
        return lines

    def assert_fails(self, result, code, fragment, out_dir=None):
        """Exit `code`, one error line holding `fragment`, nothing written."""
        count_case()
        folder = out_dir or self.out_dir
        try:
            self.assertEqual(result.returncode, code, result.stderr)
            errors = [l for l in self.stderr_lines(result) if not l.startswith(WARNING)]
            self.assertEqual(len(errors), 1, result.stderr)
            self.assertIn(fragment, errors[0])
            self.assertEqual(os.listdir(folder), [], "a failed run left files")
        finally:
            # Whatever a broken run left must not fail the next case in the same test.
            for name in os.listdir(folder):
                shutil.rmtree(os.path.join(folder, name), ignore_errors=True)
                if os.path.exists(os.path.join(folder, name)):
                    os.remove(os.path.join(folder, name))

    def assert_works(self, result, *warnings, out=None):
        """Exit 0, a complete image, and warnings holding each of `warnings` (none if empty)."""
        count_case()
        self.assertEqual(result.returncode, 0, result.stderr)
        lines = self.stderr_lines(result)
        for line in lines:
            self.assertTrue(line.startswith(WARNING), line)
        for fragment in warnings:
            self.assertTrue(any(fragment in line for line in lines),
                            f"no warning about {fragment!r}: {result.stderr}")
        if not warnings:
            self.assertEqual(lines, [])
        width, height, _ = common.read_png(out or self.out)
        self.assertEqual((width, height), (32, 24))
        os.remove(out or self.out)  # the next case in the same test starts from nothing

    def chmod_for_nobody(self):
        """Lets `nobody` through the temp folder; False where it cannot run the binary."""
        if os.geteuid() != 0:
            return True
        os.chmod(self.temp, 0o755)
        os.chmod(self.out_dir, 0o777)
        try:
            probe = run_binary(["--version"], preexec_fn=as_nobody)
        except OSError:
            return False  # the binary sits in a folder nobody may not enter
        return probe.returncode == 0


class Paths(BadInputCase):
    def test_missing_file(self):
        self.assert_fails(self.render(scene=self.path("missing.obj")), 1, "missing.obj: no such file")

    def test_directory(self):
        os.mkdir(self.path("folder.obj"))
        self.assert_fails(self.render(scene=self.path("folder.obj")), 1, "is a directory")

    def test_unreadable_file(self):
        path = self.write("locked.obj", TRIANGLE + "f 1 2 3\n")
        os.chmod(path, 0)
        # Root reads anything: then the program runs as nobody, for whom the file is locked.
        if not self.chmod_for_nobody():
            self.skipTest("cannot run the binary as nobody")
        preexec = as_nobody if os.geteuid() == 0 else None
        self.assert_fails(self.render(scene=path, preexec_fn=preexec), 1,
                          "cannot be read: Permission denied")

    def test_empty_file(self):
        self.assert_fails(self.render(scene=self.write("empty.obj", "")), 1, "is empty")

    def test_binary_garbage(self):
        garbage = bytes((i * 7919 + 13) % 256 for i in range(4096))
        self.assert_fails(self.render(scene=self.write("garbage.obj", garbage)), 1, "NUL byte")
        high_bytes = bytes(0x80 + (i * 31) % 0x7f for i in range(4096))
        self.assert_fails(self.render(scene=self.write("high.obj", high_bytes)), 1,
                          "no faces to render")

    def test_devices_are_not_read(self):
        # /dev/zero never ends: reading it would exhaust memory.
        self.assert_fails(self.render(scene="/dev/zero"), 1, "/dev/zero: is a character device")
        folder = self.path("dev")
        os.mkdir(folder)
        os.symlink("/dev/zero", os.path.join(folder, "m.mtl"))
        path = self.write("dev/model.obj", obj_with_material())
        self.assert_works(self.render(scene=path), "is a character device", "unknown material 'red'")

    def special_files(self, folder):
        """A named pipe, a folder, /dev/zero and a listening UNIX socket, each under the name
        the caller gives; the socket is closed at the end of the test."""
        def fifo(path):
            os.mkfifo(path)

        def directory(path):
            os.mkdir(path)

        def device(path):
            os.symlink("/dev/zero", path)

        def unix_socket(path):
            server = socket.socket(socket.AF_UNIX, socket.SOCK_STREAM)
            self.addCleanup(server.close)
            server.bind(path)
            server.listen(1)

        # A socket's path must fit in 108 bytes: a short folder of its own.
        short = tempfile.mkdtemp(prefix="sl-", dir="/tmp")
        self.addCleanup(shutil.rmtree, short, True)
        return short, (("FIFO", fifo, "is a named pipe (FIFO), not a regular file"),
                       ("directory", directory, "is a directory"),
                       ("/dev/zero", device, "is a character device, not a regular file"),
                       ("socket", unix_socket, "is a socket, not a regular file"))

    def test_special_files_as_the_model_are_refused_at_once(self):
        # A named pipe without a writer once blocked open() forever; every non-file is refused
        # before a byte is read. The timeout turns a regression into a failure, not a hang.
        short, kinds = self.special_files(self.temp)
        for name, make, says in kinds:
            with self.subTest(kind=name):
                path = os.path.join(short, name.strip("/").replace("/", "_") + ".obj")
                make(path)
                started = time.monotonic()
                result = self.render(scene=path, timeout=10)
                self.assertLess(time.monotonic() - started, 5, "not refused at once")
                self.assert_fails(result, 1, f"{path}: {says}")

    def test_special_files_as_the_material_library_fall_back_at_once(self):
        short, kinds = self.special_files(self.temp)
        for index, (name, make, says) in enumerate(kinds):
            with self.subTest(kind=name):
                folder = os.path.join(short, str(index))
                os.mkdir(folder)
                make(os.path.join(folder, "m.mtl"))
                path = os.path.join(folder, "model.obj")
                with open(path, "w") as f:
                    f.write(obj_with_material())
                started = time.monotonic()
                result = self.render(scene=path, timeout=10)
                self.assertLess(time.monotonic() - started, 5, "not refused at once")
                self.assert_works(result, f"m.mtl: {says}", "unknown material 'red'")

    def test_utf8_and_space_names_work(self):
        mtl = "newmtl red\nKd 1 0 0\n"
        for folder, name, library in (("modèle ü", "étoile.obj", "matériaux.mtl"),
                                      ("my models", "a model.obj", "my\\ mats.mtl"),
                                      ("模型", "三角 形.obj", "材料.mtl")):
            with self.subTest(name=name):
                self.write(os.path.join(folder, library.replace("\\", "")), mtl)
                path = self.write(os.path.join(folder, name), obj_with_material(mtllib=library))
                # No warning: the library was found and its material used.
                self.assert_works(self.render(scene=path))

    def test_missing_material_library_falls_back(self):
        path = self.write("model.obj", obj_with_material())
        self.assert_works(self.render(scene=path), "material library not loaded",
                          "m.mtl: no such file", "unknown material 'red'; using the default")

    def test_unreadable_material_library_falls_back(self):
        os.chmod(self.write("m.mtl", "newmtl red\nKd 1 0 0\n"), 0)
        path = self.write("model.obj", obj_with_material())
        if not self.chmod_for_nobody():
            self.skipTest("cannot run the binary as nobody")
        preexec = as_nobody if os.geteuid() == 0 else None
        self.assert_works(self.render(scene=path, preexec_fn=preexec),
                          "material library not loaded", "Permission denied",
                          "using the default material")

    def test_material_library_outside_the_folder_is_not_read(self):
        self.write("m.mtl", "newmtl red\nKd 1 0 0\n")
        for library in ("../m.mtl", "sub/../../m.mtl", self.path("m.mtl")):
            with self.subTest(library=library):
                path = self.write("models/model.obj", obj_with_material(mtllib=library))
                self.assert_works(self.render(scene=path), "outside the model's folder",
                                  "using the default material")

    def test_material_library_that_is_a_directory(self):
        os.mkdir(self.path("m.mtl"))
        path = self.write("model.obj", obj_with_material())
        self.assert_works(self.render(scene=path), "material library not loaded")


class ObjContent(BadInputCase):
    def obj(self, text, name="model.obj"):
        return self.render(scene=self.write(name, text))

    def test_bad_face_indices(self):
        cases = [
            ("f 0 1 2", "uses index 0; OBJ indices start at 1"),
            ("f 1 2 4", "face refers to vertex 4, but only 3 vertices are defined"),
            ("f 1 2 99999999999", "vertex 99999999999"),
            ("f 1 2 999999999999999999999999999999", "vertex 999999999999999999999999999999"),
            ("f -4 -2 -1", "vertex -4, but only 3 vertices"),
            ("f 1/1 2/1 3/1", "texture coordinate 1, but only 0"),
            ("f 1//1 2//1 3//1", "normal 1, but only 0"),
            ("f 1/ 2 3", "is not a valid face vertex"),
            ("f 1/2/3/4 2 3", "is not a valid face vertex"),
            ("f 1.5 2 3", "is not a valid face vertex"),
            ("f a b c", "is not a valid face vertex"),
            ("f 1 2 3 # comment", "comments must be on a line of their own"),
        ]
        for face, fragment in cases:
            with self.subTest(face=face):
                self.assert_fails(self.obj(TRIANGLE + face + "\n"), 1, fragment)

    def test_mixed_face_forms_work(self):
        text = QUAD + "vt 0 0\nvt 1 0\nvt 1 1\nvn 0 0 1\nf 1 2/1 3//1 4/3/1\nf -4/-3/-1 -3 -2//-1\n"
        self.assert_works(self.obj(text))

    def test_faces_of_one_or_two_vertices_are_skipped(self):
        self.assert_works(self.obj(TRIANGLE + "f 1\nf 1 2\nf 1 2 3\n"),
                          "2 face(s) with fewer than 3 vertices skipped")

    def test_large_concave_and_degenerate_polygons_work(self):
        def polygon(points):
            return "".join(f"v {x:.6f} {y:.6f} 0\n" for x, y in points) + \
                "f " + " ".join(str(i + 1) for i in range(len(points))) + "\n"
        circle = [(math.cos(2 * math.pi * i / 300), math.sin(2 * math.pi * i / 300))
                  for i in range(300)]
        star = [((1 if i % 2 else 0.3) * math.cos(2 * math.pi * i / 600),
                 (1 if i % 2 else 0.3) * math.sin(2 * math.pi * i / 600)) for i in range(600)]
        cases = {
            "300 vertices": polygon(circle),
            "concave star of 600": polygon(star),
            "L shape": polygon([(0, 0), (2, 0), (2, 1), (1, 1), (1, 2), (0, 2)]),
            "collinear": polygon([(0, 0), (1, 0), (2, 0), (3, 0)]),
            "repeated corner": polygon([(0, 0), (1, 0), (1, 0), (1, 1), (0, 1)]),
            "self-intersecting": polygon([(0, 0), (1, 1), (1, 0), (0, 1)]),
        }
        for name, text in cases.items():
            with self.subTest(polygon=name):
                self.assert_works(self.obj(text))
        big = [(math.cos(2 * math.pi * i / 5000), math.sin(2 * math.pi * i / 5000))
               for i in range(5000)]
        self.assert_works(self.obj(polygon(big)), "split as a fan")

    def test_nothing_to_draw(self):
        cases = [
            (TRIANGLE + "l 1 2 3\np 1\n", "no faces to render"),
            (TRIANGLE, "no faces to render"),
            ("# only a comment\n", "no faces to render"),
            ("\n\n  \t\n", "no faces to render"),
            (TRIANGLE + "f 1 2\n", "no faces to render"),
        ]
        for text, fragment in cases:
            with self.subTest(text=text):
                self.assert_fails(self.obj(text), 1, fragment)

    def test_all_vertices_identical_render_an_empty_image(self):
        # Decided: not an error. The triangles have no area, so only the background shows,
        # exactly as for a model seen edge-on; the camera frames a minimum size around it.
        self.assert_works(self.obj("v 1 2 3\nv 1 2 3\nv 1 2 3\nf 1 2 3\nf 3 2 1\n"))

    def test_bad_numbers(self):
        cases = [
            ("1e39", "1e39 does not fit in a float"),
            ("-1e400", "-1e400 does not fit in a float"),
            ("nan", "'nan' is not a number"),
            ("-nan", "'-nan' is not a number"),
            ("inf", "'inf' is not a number"),
            ("Infinity", "'Infinity' is not a number"),
            ("1.#IND", "'1.#IND' is not a number"),
            ("1.#INF", "'1.#INF' is not a number"),
            ("0x10", "'0x10' is not a number"),
            ("1,5", "'1,5' is not a number"),
            ("--1", "'--1' is not a number"),
            # tinyobjloader would read these as NaN (0 * 5^3804) and inf.
            ("0e3804", "'0e3804' has more than 300 digits or an exponent above 400"),
            ("1" + "0" * 320 + "e-300", "has more than 300 digits or an exponent above 400"),
        ]
        for number, fragment in cases:
            with self.subTest(number=number):
                self.assert_fails(self.obj(f"v {number} 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 3\n"), 1,
                                  fragment)
        self.assert_fails(self.obj(TRIANGLE + "vn 0 nan 1\nf 1 2 3\n"), 1, "'nan' is not a number")
        self.assert_fails(self.obj("v 1 2\n" + TRIANGLE + "f 2 3 4\n"), 1, "v takes 3, 4, 6 or 7")

    def test_tiny_numbers_become_zero(self):
        self.assert_works(self.obj("v 1e-400 0 0\nv 1 0 0\nv 0 1 1e-46\nf 1 2 3\n"))

    def test_coordinates_beyond_the_render_range(self):
        # The loader takes any float, but single-precision framing and shading cannot: these
        # rendered silently empty, with a NaN camera.
        for corner in ("3.4e38", "1e30", "2e16"):
            with self.subTest(corner=corner):
                text = f"v {corner} 0 0\nv 0 {corner} 0\nv 0 0 -{corner}\nf 1 2 3\n"
                self.assert_fails(self.obj(text), 1, "coordinates reach")
        self.assert_works(self.obj("v 1e16 0 0\nv 0 1e16 0\nv 0 0 -1e16\nf 1 2 3\n"))
        self.assert_works(self.obj("v 1e-30 0 0\nv 0 1e-30 0\nv 0 0 0\nf 1 2 3\n"))

    def test_large_models_are_framed(self):
        # The camera's view was rounded for positions beyond about 1e6 units: the image came out
        # empty. A floor seen from the default camera shows its normal (0, 1, 0) in the middle.
        for size in ("1", "1e7", "1e16"):
            with self.subTest(size=size):
                text = f"v -{size} 0 -{size}\nv {size} 0 -{size}\nv {size} 0 {size}\n" \
                       f"v -{size} 0 {size}\nf 1 4 3 2\n"
                out = os.path.join(self.out_dir, "floor.pfm")
                result = self.render("--view", "normal", scene=self.write("floor.obj", text),
                                     out=out)
                count_case()
                self.assertEqual(result.returncode, 0, result.stderr)
                _, _, rows = common.read_pfm(out)
                os.remove(out)
                for actual, expected in zip(rows[12][16], (0.0, 1.0, 0.0)):
                    self.assertAlmostEqual(actual, expected, places=4)

    def test_encodings_and_line_ends(self):
        plain = TRIANGLE + "f 1 2 3\n"
        works = {
            "crlf": plain.replace("\n", "\r\n").encode(),
            "lone cr": plain.replace("\n", "\r").encode(),
            "bom": b"\xef\xbb\xbf" + plain.encode(),
            "bom and crlf": b"\xef\xbb\xbf" + plain.replace("\n", "\r\n").encode(),
            "no final newline": plain.rstrip("\n").encode(),
            "tabs and blanks": b"v\t0  0\t 0 \nv 1 0 0\t\n  v 0 1 0\n\tf 1  2 3 \n",
        }
        for name, data in works.items():
            with self.subTest(encoding=name):
                self.assert_works(self.obj(data))
        fails = {
            "utf-16 le": (("\ufeff" + plain).encode("utf-16-le"), "is UTF-16 text"),
            "utf-16 be": (("\ufeff" + plain).encode("utf-16-be"), "is UTF-16 text"),
            "utf-16 without mark": (plain.encode("utf-16-le"), "model.obj:1: contains a NUL byte"),
            "nul byte": (plain.encode().replace(b"v 1 0 0", b"v 1\x000 0"),
                         "model.obj:2: contains a NUL byte"),
        }
        for name, (data, fragment) in fails.items():
            with self.subTest(encoding=name):
                self.assert_fails(self.obj(data), 1, fragment)

    def test_control_characters_stay_on_one_line(self):
        # Quoted tokens may hold any byte but blanks and line ends; printed raw, a vertical tab
        # or an escape sequence would break the one-line message.
        for token in (b"1\x0b2", b"\x1b[2J", b"1\x0c", b"\x7f"):
            with self.subTest(token=token):
                result = self.obj(b"v " + token + b" 0 0\n" + TRIANGLE.encode() + b"f 2 3 4\n")
                self.assert_fails(result, 1, "is not a number")
                self.assertNotRegex(result.stderr.rstrip("\n"), "[\x00-\x08\x0a-\x1f\x7f]")
                self.assertIn("\\x", result.stderr)

    def test_very_long_lines_work(self):
        comment = "#" + "x" * (4 << 20) + "\n"
        spaced = "v 0" + " " * (1 << 20) + "0 0\nv 1 0 0\nv 0 1 0\n"
        self.assert_works(self.obj(comment + spaced + "f 1 2 3\n"))
        fan = 20000
        ring = "".join(f"v {math.cos(2 * math.pi * i / fan):.7f} "
                       f"{math.sin(2 * math.pi * i / fan):.7f} 0\n" for i in range(fan))
        face = "f " + " ".join(str(i + 1) for i in range(fan)) + "\n"
        self.assert_works(self.obj(ring + face), "split as a fan")

    def test_truncated_big_file(self):
        # A valid 300 x 300 grid (several MB), cut short the way an interrupted copy is.
        n = 300
        vertices = "".join(f"v {x / n:.6f} {y / n:.6f} {((x * y) % 7) / 70:.6f}\n"
                           for y in range(n) for x in range(n))
        faces = "".join(f"f {y * n + x + 1} {y * n + x + 2} {(y + 1) * n + x + 2} "
                        f"{(y + 1) * n + x + 1}\n" for y in range(n - 1) for x in range(n - 1))
        whole = vertices + faces
        self.assertGreater(len(whole), 4 << 20)
        self.assert_works(self.obj(whole, "whole.obj"))
        # Inside a vertex line, after "v X Y": only two numbers on the last line.
        cut = vertices.index("\nv ", len(vertices) // 2) + 1
        cut = vertices.index(" ", vertices.index(" ", cut) + 1) + 3
        self.assert_fails(self.obj(whole[:cut], "cut_in_vertices.obj"), 1, "found 2")
        # Inside a face line, after two indices: a short face, skipped; the rest renders.
        start = len(vertices) + faces.index("\nf ", len(faces) * 9 // 10) + 1
        cut = whole.index(" ", whole.index(" ", start + 2) + 1)
        self.assert_works(self.obj(whole[:cut], "cut_in_faces.obj"), "fewer than 3 vertices")


class MtlContent(BadInputCase):
    def with_mtl(self, mtl, material="red"):
        self.write("m.mtl", mtl)
        return self.render(scene=self.write("model.obj", obj_with_material(material)))

    def test_undefined_material_falls_back(self):
        self.assert_works(self.with_mtl("newmtl red\nKd 1 0 0\n", material="blue"),
                          "unknown material 'blue'; using the default material")

    def test_out_of_range_values_are_clamped(self):
        cases = [
            ("Pr -1", "Pr -1 is negative; clamped to 0"),
            ("Ns -5", "Ns -5 is negative; clamped to 0"),
            ("Pm 2", "Pm 2 is outside [0, 1]; clamped to 1"),
            ("Pm -0.5", "Pm -0.5 is outside [0, 1]; clamped to 0"),
            ("Kd -1 0.5 0.5", "Kd has negative components; clamped to 0"),
            ("Ks 0 -0.1 0", "Ks has negative components; clamped to 0"),
            ("Ke -2", "Ke has negative components; clamped to 0"),
        ]
        for line, fragment in cases:
            with self.subTest(line=line):
                self.assert_works(self.with_mtl(f"newmtl red\n{line}\n"), fragment)

    def test_bad_values_reject_the_model(self):
        cases = [
            ("Kd nan 0 0", "m.mtl:2: 'nan' is not a number"),
            ("Kd inf 0 0", "'inf' is not a number"),
            ("Ke 1 1 -inf", "'-inf' is not a number"),
            ("Pr 1e39", "1e39 does not fit in a float"),
            ("Kd 0e999 0 0", "'0e999' has more than 300 digits or an exponent above 400"),
            ("Pm 1.#IND", "'1.#IND' is not a number"),
            ("Pr shiny", "'shiny' is not a number"),
            ("Kd red", "'red' is not a number"),
            ("Kd 1 0", "Kd takes 1 or 3 numbers, found 2"),
            ("Pm", "Pm takes 1 number, found 0"),
            ("illum two", "illum takes one integer"),
            ("illum 99999999999", "illum takes one integer"),
        ]
        for line, fragment in cases:
            with self.subTest(line=line):
                self.assert_fails(self.with_mtl(f"newmtl red\n{line}\n"), 1, fragment)
        self.assert_fails(self.with_mtl("newmtl\n"), 1, "newmtl needs a material name")
        self.assert_fails(self.with_mtl(b"newmtl red\nKd 1\x00 0 0\n"), 1, "NUL byte")
        self.assert_fails(self.with_mtl("newmtl red\n".encode("utf-16")), 1, "UTF-16")

    def test_missing_and_unsupported_texture_maps_warn(self):
        mtl = ("newmtl red\nKd 1 0 0\nmap_Kd missing.png\nbump -bm 2 nothere.png\nmap_Ks\n"
               "map_Ka ambient.png\n")
        self.assert_works(self.with_mtl(mtl), "unsupported texture maps are ignored (2 line(s))",
                          "missing.png: texture no such file; material 'red' uses the factor",
                          "nothere.png: texture no such file")

    def test_duplicates_and_unknown_statements_warn(self):
        mtl = "Kd 1 1 1\nnewmtl red\nKd 1 0 0\nnewmtl red\nKd 0 1 0\nsheen 0.5\n"
        self.assert_works(self.with_mtl(mtl), "before the first newmtl are ignored",
                          "already defined", "unsupported statements: sheen")

    def test_empty_library_falls_back(self):
        self.assert_works(self.with_mtl(""), "unknown material 'red'")


class EnvironmentFiles(BadInputCase):
    """--environment FILE: every broken .hdr / .exr is one line naming the file, exit 1."""

    def environment(self, name, content):
        return self.render("--environment", self.write(name, content))

    def test_good_files_work(self):
        self.assert_works(self.environment("sky.hdr", environment_files.hdr_bytes(8, 4)))
        self.assert_works(self.environment("sky.exr", environment_files.exr_bytes(8, 4)))
        self.assert_works(self.environment("SKY.HDR", environment_files.hdr_bytes(8, 4)))

    def test_paths(self):
        self.assert_fails(self.render("--environment", self.path("missing.hdr")), 1,
                          "missing.hdr: no such file")
        os.mkdir(self.path("folder.hdr"))
        self.assert_fails(self.render("--environment", self.path("folder.hdr")), 1,
                          "folder.hdr: is a directory")
        self.assert_fails(self.environment("map.png", b"\x89PNG"), 1, "must be .hdr or .exr")
        self.assert_fails(self.render("--environment", "/dev/zero"), 1,
                          "/dev/zero: environment maps must be .hdr or .exr")
        os.symlink("/dev/zero", self.path("zero.hdr"))
        self.assert_fails(self.render("--environment", self.path("zero.hdr")), 1,
                          "zero.hdr: is a character device, not a regular file")

    def test_fifo_does_not_hang(self):
        os.mkfifo(self.path("pipe.exr"))
        # Opening a FIFO for reading would block until a writer came: refused before opening.
        self.assert_fails(self.render("--environment", self.path("pipe.exr"), timeout=60), 1,
                          "pipe.exr: is a named pipe (FIFO), not a regular file")

    def test_empty_files(self):
        self.assert_fails(self.environment("empty.hdr", b""), 1, "empty.hdr: empty file")
        self.assert_fails(self.environment("empty.exr", b""), 1, "empty.exr: empty file")

    def test_malformed_hdr(self):
        garbage = bytes((i * 7919 + 13) % 256 for i in range(4096))
        self.assert_fails(self.environment("garbage.hdr", garbage), 1, "not a Radiance .hdr file")
        self.assert_fails(self.environment("header.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\n\n"),
                          1, "header.hdr: malformed .hdr")
        self.assert_fails(self.environment("format.hdr", b"#?RADIANCE\nFORMAT=xyz\n\n-Y 2 +X 2\n"),
                          1, "format.hdr: malformed .hdr")

    def test_truncated_hdr(self):
        whole = environment_files.hdr_bytes(16, 8)
        for cut in (len(whole) - 4, len(whole) - 200, len(whole) // 2 + 3):
            with self.subTest(cut=cut):
                self.assert_fails(self.environment("cut.hdr", whole[:cut]), 1,
                                  "cut.hdr: truncated .hdr")

    def test_zero_and_huge_hdr_sizes(self):
        zero = environment_files.hdr_bytes(0, 0)
        self.assert_fails(self.environment("zero.hdr", zero), 1, "zero.hdr: zero-sized image (0x0)")
        # Declared 100000 x 100000 (40 GB of floats) with four texels behind it: refused from
        # the header, before any allocation.
        huge = environment_files.hdr_bytes(2, 2, declared=(100000, 100000))
        self.assert_fails(self.environment("huge.hdr", huge), 1, "exceeds 16384x8192")
        self.assert_fails(self.environment("wide.hdr", environment_files.hdr_bytes(
            2, 2, declared=(16385, 1))), 1, "declared size 16385x1 exceeds")

    def test_malformed_exr(self):
        garbage = bytes((i * 7919 + 13) % 256 for i in range(4096))
        self.assert_fails(self.environment("garbage.exr", garbage), 1,
                          "garbage.exr: not an OpenEXR file")
        whole = environment_files.exr_bytes(8, 4)
        self.assert_fails(self.environment("header.exr", whole[:40]), 1,
                          "header.exr: malformed OpenEXR")
        for cut in (len(whole) - 7, len(whole) // 2):
            with self.subTest(cut=cut):
                self.assert_fails(self.environment("cut.exr", whole[:cut]), 1,
                                  "cut.exr: malformed OpenEXR")

    def test_huge_and_empty_exr_windows(self):
        huge = environment_files.exr_bytes(2, 2, window=(0, 0, 99999, 99999))
        self.assert_fails(self.environment("huge.exr", huge), 1,
                          "huge.exr: declared size 100000x100000 exceeds")
        empty = environment_files.exr_bytes(2, 2, window=(5, 5, 4, 4))
        self.assert_fails(self.environment("inverted.exr", empty), 1, "inverted.exr: ")

    def test_non_finite_and_negative_texels(self):
        for value, problem in ((math.inf, "not finite"), (math.nan, "not finite"),
                               (-1.0, "negative")):
            with self.subTest(value=value):
                content = environment_files.exr_bytes(
                    8, 4, texel=lambda x, y: (value, 1.0, 1.0) if (x, y) == (5, 2) else (1, 1, 1))
                self.assert_fails(self.environment("bad.exr", content), 1,
                                  f"bad.exr: texel (5, 2) is {problem}")

    def test_bad_environment_options(self):
        cases = [
            (["--environment", "uniform:1,-1,1"], "colour components must not be negative"),
            (["--environment", "uniform:1,1"], "expected a colour as three numbers"),
            (["--environment", ""], "--environment: expected none, sky"),
            (["--sun-dir", "0,-1,0", "--environment", "sky"], "the sun must be above the horizon"),
            (["--sun-dir", "0,0,0"], "the sun must be above the horizon"),
            (["--sun-dir", "1,nan,0"], "'nan' is not a finite number"),
            (["--environment-intensity", "-1"], "must be between 0 and 1000000"),
            (["--environment-rotation", "inf"], "not a finite number"),
            (["--skybox", "--no-skybox"], "contradict each other"),
        ]
        for args, fragment in cases:
            with self.subTest(args=args):
                self.assert_fails(self.render(*args), 2, fragment)


def png_bytes(width, height, channels, pixels):
    """A PNG of 8-bit pixels (zlib-compressed, CRCs right)."""
    colour_type = {1: 0, 2: 4, 3: 2, 4: 6}[channels]
    rows = b"".join(b"\0" + bytes(pixels[y * width * channels:(y + 1) * width * channels])
                    for y in range(height))

    def chunk(kind, data):
        return (struct.pack(">I", len(data)) + kind + data +
                struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF))
    return (b"\x89PNG\r\n\x1a\n" +
            chunk(b"IHDR", struct.pack(">IIBBBBB", width, height, 8, colour_type, 0, 0, 0)) +
            chunk(b"IDAT", zlib.compress(rows)) + chunk(b"IEND", b""))


def gltf_triangle(image_uri=None, buffer_uri=None):
    """A textured triangle as glTF JSON and its binary buffer."""
    data = struct.pack("<9f", 0, 0, 0, 1, 0, 0, 0, 1, 0) + struct.pack("<6f", 0, 1, 1, 1, 0, 0)
    data += struct.pack("<3H", 0, 1, 2) + b"\0\0"
    model = {
        "asset": {"version": "2.0"}, "scene": 0, "scenes": [{"nodes": [0]}],
        "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0, "TEXCOORD_0": 1},
                                    "indices": 2, "material": 0}]}],
        "materials": [{"name": "tex", "pbrMetallicRoughness": {"baseColorTexture": {"index": 0}},
                       "doubleSided": True}],
        "textures": [{"source": 0}],
        "images": [{"uri": image_uri or "t.png"}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3"},
            {"bufferView": 1, "componentType": 5126, "count": 3, "type": "VEC2"},
            {"bufferView": 2, "componentType": 5123, "count": 3, "type": "SCALAR"}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36},
                        {"buffer": 0, "byteOffset": 36, "byteLength": 24},
                        {"buffer": 0, "byteOffset": 60, "byteLength": 6}],
        "buffers": [{"byteLength": len(data), "uri": buffer_uri or (
            "data:application/octet-stream;base64," + base64.b64encode(data).decode())}],
    }
    return model, data


def glb_bytes(model, data):
    del model["buffers"][0]["uri"]
    text = json.dumps(model).encode()
    text += b" " * (-len(text) % 4)
    data += b"\0" * (-len(data) % 4)
    body = (struct.pack("<I", len(text)) + b"JSON" + text +
            struct.pack("<I", len(data)) + b"BIN\0" + data)
    return b"glTF" + struct.pack("<II", 2, 12 + len(body)) + body


class GltfContent(BadInputCase):
    def gltf(self, model, name="model.gltf"):
        return self.render(scene=self.write(name, json.dumps(model)))

    def test_textured_gltf_and_glb_work(self):
        self.write("t.png", png_bytes(2, 2, 4, [255, 0, 0, 255] * 4))
        model, data = gltf_triangle()
        self.assert_works(self.gltf(model))
        model, data = gltf_triangle()
        self.assert_works(self.render(scene=self.write("model.glb", glb_bytes(model, data))))

    def test_malformed_models_are_refused(self):
        cases = []
        model, _ = gltf_triangle()
        cases.append(("malformed JSON", json.dumps(model)[:150]))
        model, _ = gltf_triangle()
        model["bufferViews"][0]["byteLength"] = 100000
        cases.append(("view out of range", json.dumps(model)))
        model, _ = gltf_triangle()
        model["accessors"][0]["count"] = 2 ** 62
        cases.append(("overflowing count", json.dumps(model)))
        model, _ = gltf_triangle()
        model["nodes"] = [{"mesh": 0, "children": [1]}, {"children": [0]}]
        cases.append(("cyclic nodes", json.dumps(model)))
        model, _ = gltf_triangle()
        model["extensionsRequired"] = ["KHR_draco_mesh_compression"]
        cases.append(("required extension", json.dumps(model)))
        model, _ = gltf_triangle(buffer_uri="data:application/octet-stream;base64,!!notbase64")
        cases.append(("bad data URI", json.dumps(model)))
        model, _ = gltf_triangle(buffer_uri="../outside.bin")
        cases.append(("buffer outside the folder", json.dumps(model)))
        for what, text in cases:
            with self.subTest(what):
                path = self.write("bad.gltf", text)
                self.assert_fails(self.render(scene=path), 1, path + ": ")

    def test_index_out_of_range_is_refused(self):
        model, data = gltf_triangle()
        data = data[:60] + struct.pack("<3H", 0, 1, 9) + b"\0\0"
        model["buffers"][0]["uri"] = ("data:application/octet-stream;base64," +
                                      base64.b64encode(data).decode())
        self.assert_fails(self.gltf(model), 1, "index 9 is out of range (3 vertices)")

    def test_truncated_glb_is_refused(self):
        model, data = gltf_triangle()
        glb = glb_bytes(model, data)
        for size in (3, 12, 40, len(glb) - 8):
            with self.subTest(size=size):
                path = self.write("cut.glb", glb[:size])
                self.assert_fails(self.render(scene=path), 1, path + ": ")

    def test_buffer_fifo_does_not_hang(self):
        os.mkfifo(self.path("pipe.bin"))
        model, _ = gltf_triangle(buffer_uri="pipe.bin")
        self.assert_fails(self.gltf(model), 1, "is a named pipe (FIFO), not a regular file")

    def test_bad_textures_fall_back_to_the_factor(self):
        good = png_bytes(16, 16, 4, [9] * 1024)
        huge = bytearray(good)
        huge[16:24] = struct.pack(">II", 30000, 30000)
        zero = bytearray(good)
        zero[16:20] = struct.pack(">I", 0)
        cases = [("truncated.png", good[:50], "truncated.png: texture is"),
                 ("huge.png", bytes(huge), "declares 30000 x 30000 texels"),
                 ("zero.png", bytes(zero), "has no texels"),
                 ("missing.png", None, "no such file")]
        for name, content, fragment in cases:
            with self.subTest(name):
                if content is not None:
                    self.write(name, content)
                model, _ = gltf_triangle(image_uri=name)
                self.assert_works(self.gltf(model), fragment, "material 'tex' uses the factor")
        model, _ = gltf_triangle(image_uri="../../../../etc/passwd")
        self.assert_works(self.gltf(model), "is outside the model's folder and is not read")
        os.symlink("/dev/zero", self.path("zero-device.png"))
        model, _ = gltf_triangle(image_uri="zero-device.png")
        self.assert_works(self.gltf(model), "is a character device, not a regular file")
        os.mkfifo(self.path("fifo.png"))
        model, _ = gltf_triangle(image_uri="fifo.png")
        self.assert_works(self.gltf(model), "is a named pipe (FIFO), not a regular file")


class CommandLine(BadInputCase):
    def usage(self, *args):
        # --size may be given once only.
        return self.render(*args, size=None if "--size" in args else SIZE)

    def test_malformed_values_are_usage_errors(self):
        cases = [
            (["--size", "100000x100000"], "width and height must be 1..16384"),
            (["--size", "0x5"], "width and height must be 1..16384"),
            (["--size", "5x0"], "width and height must be 1..16384"),
            (["--size", "16385x1"], "width and height must be 1..16384"),
            (["--size", "-5x5"], "expected WIDTHxHEIGHT"),
            (["--size", "5x"], "expected WIDTHxHEIGHT"),
            (["--size", "12"], "expected WIDTHxHEIGHT"),
            (["--size", "1e3x5"], "expected WIDTHxHEIGHT"),
            (["--size", "18446744073709551617x5"], "expected WIDTHxHEIGHT"),
            (["--lights", "-1"], "--lights -1: must be between 0 and 1024"),
            (["--lights", "1025"], "--lights 1025: must be between 0 and 1024"),
            (["--lights", "2.5"], "not a whole number"),
            (["--light", "1,2,3:1,1,1", "--lights", "2"], "must be between 0 and 1"),
            (["--frames", "0"], "--frames 0: must be between 1 and 100000"),
            (["--frames", "-3"], "must be between 1 and 100000"),
            (["--frames", "100001"], "must be between 1 and 100000"),
            (["--frames", "99999999999999999999"], "not a whole number"),
            (["--fov", "0"], "--fov 0: must be between 1 and 170"),
            (["--fov", "180"], "--fov 180: must be between 1 and 170"),
            (["--fov", "-10"], "must be between 1 and 170"),
            (["--fov", "nan"], "--fov nan: not a finite number"),
            (["--fov", "inf"], "not a finite number"),
            (["--fov", "wide"], "not a finite number"),
            (["--time", "-1"], "--time -1: must be between 0 and 1000000000"),
            (["--time", "inf"], "--time inf: not a finite number"),
            (["--time", "nan"], "not a finite number"),
            (["--time", "1e300"], "must be between 0 and 1000000000"),
            (["--camera-pos", "1,2,3", "--camera-target", "1,2,3"],
             "--camera-target must differ from --camera-pos"),
            (["--camera-pos", "1,2"], "expected a vector as three numbers"),
            (["--camera-pos", "1,2,3,4"], "expected a vector as three numbers"),
            (["--camera-pos", "1,nan,3"], "'nan' is not a finite number"),
            (["--camera-pos", "1e31,0,0"], "'1e31' is not a finite number"),
            (["--camera-target", ",,"], "'' is not a finite number"),
            (["--ambient", "-1,0,0"], "--ambient -1,0,0: colour components must not be negative"),
            (["--ambient", "inf,0,0"], "'inf' is not a finite number"),
            (["--background", "0,-0.5,0"], "colour components must not be negative"),
            (["--background", "nan,0,0"], "'nan' is not a finite number"),
            (["--light", "1,2"], "expected X,Y,Z:R,G,B"),
            (["--light", "1,2,3:1,1"], "expected a colour as three numbers"),
            (["--light", "1,2,3:-1,1,1"], "colour components must not be negative"),
            (["--light", "1,2,3:inf,1,1"], "'inf' is not a finite number"),
            (["--shading", "phong"], "--shading phong: expected one of blinn-phong, pbr"),
            (["--view", "no-such-view"], "--view no-such-view: expected one of final"),
            (["--view", "D", "--shading", "blinn-phong"], "needs a PBR model"),
            (["--ndf", "ggx"], "add --shading pbr-custom"),
            (["--shading", "pbr-custom", "--ndf", "phong"], "--ndf phong: expected one of"),
            (["--shading", "pbr-custom", "--masking", "smith"], "--masking smith: expected one of"),
            (["--shading", "pbr-custom", "--diffuse", "oren-nayar"],
             "--diffuse oren-nayar: expected one of"),
            (["--no-such-option"], "--no-such-option"),
            (["a.obj", "b.obj"], "b.obj"),
            (["--shading", "a\nb"], "--shading a\\x0ab: expected one of"),
        ]
        for args, fragment in cases:
            with self.subTest(args=args):
                self.assert_fails(self.usage(*args), 2, fragment)
        self.assert_fails(run_binary(["render", "--size", SIZE]), 2, "--output")
        self.assert_fails(self.render(out=os.path.join(self.out_dir, "image.jpg")), 2,
                          "must end in .png or .pfm")
        self.assert_fails(run_binary(["albedo", "--color", "-1,0,0"]), 2,
                          "colour components must not be negative")

    def test_bench_and_generator_values_are_usage_errors(self):
        cases = [
            (["bench", "--frames", "0"], "--frames 0: must be between 1 and 1000000"),
            (["bench", "--frames", "1.5"], "--frames 1.5: not a whole number"),
            (["bench", "--warmup", "-1"], "--warmup -1: must be between 0 and 1000000"),
            (["bench", "--size", "0x1"], "width and height must be 1..16384"),
            (["bench", "--lights", "1025"], "must be between 0 and 1024"),
            (["generate-city", self.out_dir, "--triangles", "0"],
             "--triangles 0: must be between 1 and 100000000"),
            (["generate-city", self.out_dir, "--triangles", "1e9"], "not a whole number"),
            (["generate-city", self.out_dir, "--triangles", "999999999999"],
             "must be between 1 and 100000000"),
            (["generate-city", self.out_dir, "--materials", "0"],
             "--materials 0: must be between 1 and 100000"),
            (["albedo", "--shininess", "-1"], "--shininess -1: must be between 0 and 1000000"),
            (["albedo", "--n-dot-v", "2"], "--n-dot-v 2: must be between 0 and 1"),
            (["albedo", "--n-dot-v", "nan"], "--n-dot-v nan: not a finite number"),
        ]
        for args, fragment in cases:
            with self.subTest(args=args):
                self.assert_fails(run_binary(args), 2, fragment)

    def test_an_unwritable_bench_report_fails_before_the_run(self):
        result = run_binary(["bench", "--size", "8x8", "--frames", "1", "--warmup", "0",
                             "--json", os.path.join(self.out_dir, "missing", "report.json")])
        self.assert_fails(result, 1, "report.json: cannot be written")
        self.assertNotIn("bench frame", result.stderr)  # no progress: nothing was rendered

    def test_view_options_are_checked_before_a_window_opens(self):
        # No display is needed: the command line is refused first.
        cases = [
            (["--size", "0x5"], "width and height must be"),
            (["--size", "100000x100000"], "width and height must be"),
            (["--lights", "1025"], "must be between 0 and 1024"),
            (["--fov", "180"], "must be between 1 and 170"),
            (["--time", "inf"], "not a finite number"),
            (["--camera-pos", "0,0,0", "--camera-target", "0,0,0"], "must differ"),
            (["--shading", "nope"], "expected one of"),
            (["--view", "nope"], "expected one of"),
            (["--shading", "pbr-custom", "--masking", "nope"], "expected one of"),
            (["--ambient", "-1,-1,-1"], "must not be negative"),
            (["--frames", "2"], "--frames"),
            (["--output", "x.png"], "--output"),
        ]
        env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY")}
        for args, fragment in cases:
            with self.subTest(args=args):
                self.assert_fails(run_binary(["view", *args], env=env), 2, fragment)
        self.assert_fails(run_binary(["view"], env=env), 1, "cannot open a window")

    @unittest.skipUnless(shutil.which("Xvfb"), "needs Xvfb")
    def test_view_input_errors_in_a_window(self):
        read_fd, write_fd = os.pipe()
        xvfb = subprocess.Popen(["Xvfb", "-displayfd", str(write_fd), "-screen", "0",
                                 "640x480x24", "-nolisten", "tcp"], pass_fds=(write_fd,),
                                stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_fd)
        try:
            with os.fdopen(read_fd) as pipe:
                display = ":" + pipe.readline().strip()
            env = dict(os.environ, DISPLAY=display)
            env.pop("WAYLAND_DISPLAY", None)
            self.assert_fails(run_binary(["view", "--device", "99"], env=env), 1,
                              "--device 99: there are only")
            self.assert_fails(run_binary(["view", self.path("missing.obj")], env=env), 1,
                              "no such file")
        finally:
            xvfb.terminate()
            xvfb.wait(timeout=10)

    def test_devices(self):
        self.assert_fails(self.render("--device", "99"), 1, "--device 99: there are only")
        self.assert_fails(self.render("--device", "no-such-gpu"), 1, "matches no Vulkan device")
        self.assert_fails(self.render("--device", "-1"), 1, "matches no Vulkan device")

    def test_unwritable_outputs(self):
        blocker = self.write("file", "not a folder")
        cases = [
            (os.path.join(self.temp, "missing", "image.png"), "No such file or directory"),
            (os.path.join(blocker, "image.png"), "Not a directory"),
            ("/sys/shadelab-test.png", "cannot be written"),
        ]
        for out, fragment in cases:
            with self.subTest(out=out):
                self.assert_fails(self.render(out=out), 1, fragment)
                self.assertFalse(os.path.exists(out))
        os.mkdir(os.path.join(self.out_dir, "folder.png"))
        result = self.render(out=os.path.join(self.out_dir, "folder.png"))
        self.assertEqual(os.listdir(self.out_dir), ["folder.png"])
        os.rmdir(os.path.join(self.out_dir, "folder.png"))
        self.assert_fails(result, 1, "Is a directory")

    def test_unwritable_folder(self):
        os.chmod(self.out_dir, 0o555)
        if not self.chmod_for_nobody():
            self.skipTest("cannot run the binary as nobody")
        os.chmod(self.out_dir, 0o555)
        preexec = as_nobody if os.geteuid() == 0 else None
        self.assert_fails(self.render(preexec_fn=preexec), 1, "Permission denied")

    def test_a_failed_write_leaves_no_partial_file(self):
        # A 1000-byte file size limit makes the write fail half-way, like a full disk.
        for name in ("image.png", "image.pfm"):
            with self.subTest(output=name):
                out = os.path.join(self.out_dir, name)
                result = self.render("--size", "64x64", size=None, out=out,
                                     preexec_fn=file_size_limit(1000))
                self.assert_fails(result, 1, "write failed: File too large")
        # An existing image survives a failed overwrite untouched.
        self.assertEqual(self.render().returncode, 0)
        with open(self.out, "rb") as f:
            before = f.read()
        result = self.render("--size", "64x64", size=None, preexec_fn=file_size_limit(1000))
        count_case()
        self.assertEqual(result.returncode, 1, result.stderr)
        self.assertEqual(os.listdir(self.out_dir), ["image.png"])
        with open(self.out, "rb") as f:
            self.assertEqual(f.read(), before)

    def test_generate_into_an_unwritable_place(self):
        blocker = self.write("file", "x")
        result = run_binary(["generate-materialtest", os.path.join(blocker, "sub")])
        self.assert_fails(result, 1, "cannot create folder")

    def test_image_too_big_for_memory(self):
        # With 4 GiB of address space, a 16384 x 16384 image (4 GiB of float pixels alone)
        # cannot be allocated: a clean device error, not a crash. AddressSanitizer needs far
        # more address space than that for its shadow memory, so it cannot run this case.
        limit = address_space_limit(4 << 30)
        if run_binary(["render", "--size", SIZE, "-o", self.out], preexec_fn=limit).returncode:
            self.skipTest("the binary does not run in 4 GiB of address space (sanitizers?)")
        os.remove(self.out)
        result = run_binary(["render", "--size", "16384x16384", "-o", self.out],
                            preexec_fn=limit)
        self.assert_fails(result, 1, "MEMORY")


if __name__ == "__main__":
    common.main()
