"""scripts/objects on a fake Sweet Home 3D library (no 127 MB package): a zip
with a catalogue and four entries, a 4 x 6 x 8 box (Kitchen, real size 8 cm),
the same box again under another folder (a duplicate: left out), an OBJ
without faces (Bathroom: refused with the reader's reason) and a door (not an
object: never tried).

    objects_test.py REPO INERTIGRASP_BINARY
"""
import os
import subprocess
import sys
import tempfile
import unittest
import zipfile

REPO, BINARY = sys.argv[1], sys.argv[2]
SCRIPT = os.path.join(REPO, "scripts", "objects")

BOX_OBJ = """mtllib box.mtl
v 0 0 0
v 4 0 0
v 4 6 0
v 0 6 0
v 0 0 8
v 4 0 8
v 4 6 8
v 0 6 8
f 1 3 2
f 1 4 3
f 5 6 7
f 5 7 8
f 1 2 6
f 1 6 5
f 2 3 7
f 2 7 6
f 3 4 8
f 3 8 7
f 4 1 5
f 4 5 8
"""

CATALOGUE = r"""# a fake catalogue, in the format of sweethome3d-furniture's
id=Test#fake
license=CC0 test licence
name=Fake \
  catalogue

id#1=Test#box
name#1=Bo\u00eete
category#1=Kitchen
model#1=/fake/box/box.obj
width#1=4
depth#1=6
height#1=8
doorOrWindow#1=false
creator#1=Tester

id#2=Test#copy
name#2=Box again
category#2=Kitchen
model#2=/fake/copy/copy.obj
width#2=4
depth#2=6
height#2=9
doorOrWindow#2=false
creator#2=Tester

id#3=Test#points
name#3=Points
category#3=Bathroom
model#3=/fake/points/points.obj
width#3=5
depth#3=5
height#3=5
creator#3=Tester

id#4=Test#door
name#4=Door
category#4=Doors and windows
model#4=/fake/door/door.obj
width#4=90
depth#4=5
height#4=200
doorOrWindow#4=true
"""


def make_library(path):
    with zipfile.ZipFile(path, "w") as z:
        z.writestr("PluginFurnitureCatalog.properties", CATALOGUE.encode("iso-8859-1"))
        z.writestr("fake/box/box.obj", BOX_OBJ)
        z.writestr("fake/box/box.mtl", "newmtl none\nKd 1 1 1\n")
        z.writestr("fake/box/texture.png", b"\x89PNG not needed")
        z.writestr("fake/copy/copy.obj", BOX_OBJ)
        z.writestr("fake/points/points.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\n")
        z.writestr("fake/door/door.obj", BOX_OBJ.replace("mtllib box.mtl\n", "v 9 9 9\n"))


def read_manifest(path):
    with open(path, encoding="utf-8") as f:
        header = f.readline().rstrip("\n").split("\t")
        return [dict(zip(header, line.rstrip("\n").split("\t"))) for line in f]


class FakeLibrary(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.library = os.path.join(cls.tmp.name, "Fake.sh3f")
        make_library(cls.library)
        cls.out = os.path.join(cls.tmp.name, "objects")
        cls.proc = cls.run_script(cls.out)
        cls.rows = read_manifest(os.path.join(cls.out, "MANIFEST.tsv"))
        cls.by_name = {r["name"]: r for r in cls.rows}

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    @classmethod
    def run_script(cls, out):
        return subprocess.run(["/usr/bin/python3", SCRIPT, "--library", cls.library, "--out", out,
                               "--inertigrasp", BINARY, "--count", "2"],
                              capture_output=True, text=True, timeout=300)

    def test_fewer_usable_objects_than_asked_is_a_failure_with_a_manifest(self):
        self.assertEqual(self.proc.returncode, 1, self.proc.stderr)
        self.assertIn("1 usable, 1 refused", self.proc.stderr)

    def test_rows_in_order_without_the_door_and_the_duplicate(self):
        self.assertEqual([r["name"] for r in self.rows], ["fake_box", "fake_points"], self.proc.stderr)
        self.assertIn("same file as fake_box", self.proc.stderr)

    def test_the_box_row(self):
        box = self.by_name["fake_box"]
        self.assertEqual(box["usable"], "yes", box["reason"])
        self.assertEqual(box["file"], "sh3f/Fake/fake/box/box.obj")
        self.assertEqual(box["description"], "Bo\u00eete")
        self.assertEqual(box["category"], "Kitchen")
        self.assertEqual(box["creator"], "Tester")
        self.assertEqual(box["licence"], "CC0 test licence")  # the catalogue's: no Debian package owns the file
        self.assertTrue(box["source_package"].startswith("none"), box["source_package"])
        self.assertIn(self.library + "!/fake/box/box.obj", box["path_in_package"])
        self.assertEqual(box["original_size"], "4 x 6 x 8 cm (width x depth x height)")
        self.assertEqual(box["rule"], "real size (catalogue)")
        self.assertEqual(box["longest_side_m"], "0.08")
        self.assertAlmostEqual(float(box["scale"]), 0.01, places=9)
        self.assertEqual(box["file_size"], "4 x 6 x 8 (file units)")
        self.assertEqual(box["facets"], "12")
        self.assertEqual(box["solid"], "contact-surface")
        self.assertEqual(len(box["sha256"]), 64)

    def test_only_geometry_is_extracted(self):
        folder = os.path.join(self.out, "sh3f", "Fake", "fake", "box")
        self.assertEqual(sorted(os.listdir(folder)), ["box.mtl", "box.obj"])
        self.assertFalse(os.path.exists(os.path.join(self.out, "sh3f", "Fake", "fake", "door")))

    def test_the_refused_row_says_why(self):
        points = self.by_name["fake_points"]
        self.assertEqual(points["usable"], "no")
        self.assertTrue(points["reason"], points)
        self.assertNotIn(self.out, points["reason"])  # no absolute path of this machine

    def test_the_same_library_gives_the_same_manifest(self):
        again = os.path.join(self.tmp.name, "again")
        self.run_script(again)
        with open(os.path.join(self.out, "MANIFEST.tsv")) as a, open(os.path.join(again, "MANIFEST.tsv")) as b:
            first, second = a.read(), b.read()
        # The libraries' paths are the same; only the cache directory differs.
        self.assertEqual(first, second)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0], "-v"])
