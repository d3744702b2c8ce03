"""Crafts as data from Python: a craft by shipped name or folder (wise.Craft.load, wise.Design), the
option words from the library's vocabulary, what a built craft remembers (info, engines, parts,
pilot gains), the doors that take a craft (Scenario, Study), and the WiSE-8's long-standing
Python names, pinned to the C functions they no longer call."""
import csv
import ctypes
import math
import os
import re
import shutil
import subprocess
import sys
import tempfile
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
sys.path.insert(0, os.path.join(HERE, ".."))
import wise  # noqa: E402
from wise import _lib as L  # noqa: E402

CLI = os.environ.get("WISE_CLI") or os.path.join(ROOT, "build", "wise")
SHIPPED = os.path.join(ROOT, "data", "crafts", "wise8")


def trim_bits(craft, **request):
    """A trim's results and the trimmed state's vector, to compare to the last bit."""
    s = craft.state()
    t = wise.trim(craft, state=s, **request)
    return t, s.vector


def new_folder(parent, name, edits=()):
    """A folder written by `wise craft new`, each (file, old, new) edit applied once (the old text
    must be there): the path, and {file: [its lines]} after the edits."""
    path = os.path.join(parent, name)
    r = subprocess.run([CLI, "craft", "new", path], capture_output=True, text=True)
    if r.returncode != 0:
        raise AssertionError("wise craft new: " + r.stderr)
    for f, old, new in edits:
        p = os.path.join(path, f)
        with open(p) as fh:
            text = fh.read()
        if old not in text:
            raise AssertionError("%s has no %r" % (f, old))
        with open(p, "w") as fh:
            fh.write(text.replace(old, new, 1))
    return path


def line_of(path, text):
    """The 1-based number of the first line of the file holding text."""
    with open(path) as f:
        for i, line in enumerate(f, 1):
            if text in line:
                return i
    raise AssertionError("%s has no line with %r" % (path, text))


class TestLoad(unittest.TestCase):
    def test_load_is_the_wise8_to_the_last_bit(self):
        """Craft.load('wise8') with the craft's own options, Craft.wise8() with the binding's
        long-standing defaults, the shipped folder read from disk, and the C library's own WiSE-8
        constructor trim alike to the last bit, level and in a turn."""
        old = ctypes.c_void_p()
        L._proto("wise_wise8_create", ctypes.c_int, ctypes.c_void_p, ctypes.POINTER(ctypes.c_void_p))
        self.assertEqual(L.lib.wise_wise8_create(None, ctypes.byref(old)), 0)
        crafts = {"load": wise.Craft.load("wise8"), "wise8": wise.Craft.wise8(), "folder": wise.Craft.load(SHIPPED),
                  "C": wise.Craft(old)}
        for request in ({"speed": 40.0, "height": 1.7}, {"speed": 38.0, "height": 2.0, "bank": math.radians(15)}):
            ref = trim_bits(crafts["C"], **request)
            for name, c in crafts.items():
                self.assertEqual(trim_bits(c, **request), ref, "%s, %s" % (name, request))
        self.assertEqual(crafts["load"].info()["name"], "wise8")
        self.assertEqual(crafts["folder"].info()["name"], "wise8")
        # the options read back as the library's words
        info = wise.Craft.wise8(thrust="vp", sea_level=True, hydro="tables").info()
        self.assertEqual((info["thrust"], info["air"], info["hydro"], info["rates"]),
                         ("vp", "sea-level", "tables", "per-rad-s"))

    def test_a_new_folder_with_its_own_mass_loads_and_trims(self):
        with tempfile.TemporaryDirectory() as d:
            path = new_folder(d, "lighter", [("craft.ini", "mass = 3200 kg", "mass = 2900 kg")])
            craft = wise.Craft.load(path)
            self.assertEqual(craft.mass, 2900.0)
            self.assertEqual(craft.info()["name"], "lighter")
            design = wise.Design.load(path)
            self.assertEqual((design.name, design.craft_def().mass), ("lighter", 2900.0))
            self.assertEqual(wise.Design.load(os.path.join(path, "craft.ini")).name, "lighter")
            light, _ = trim_bits(craft, speed=40.0, height=1.7)
            heavy, _ = trim_bits(wise.Craft.load("wise8"), speed=40.0, height=1.7)
            self.assertLess(light["residual"], 1e-6)
            # less weight to carry at the same speed and height: a smaller angle of attack
            self.assertLess(light["alpha"], heavy["alpha"])
            # the folder in memory is the same craft
            files = {}
            for n in os.listdir(path):
                with open(os.path.join(path, n), "rb") as f:
                    files[n] = f.read()
            again, _ = trim_bits(wise.Design.parse(files, source=path).build(), speed=40.0, height=1.7)
            self.assertEqual(again, light)

    def test_a_trim_takes_the_crafts_cruise(self):
        petrel = wise.Craft.load("petrel")
        self.assertEqual((petrel.definition.cruise_speed, petrel.definition.cruise_height), (35.0, 0.6))
        t = wise.trim(petrel)
        self.assertEqual((t["airspeed"], round(t["height"], 12)), (35.0, 0.6))
        self.assertEqual(t, wise.trim(petrel, speed=35.0, height=0.6))
        self.assertEqual(wise.trim(petrel, speed=30.0)["airspeed"], 30.0)
        s = wise.height_stability_trim(petrel)
        self.assertAlmostEqual(s["alpha"], t["alpha"], 12)
        with tempfile.TemporaryDirectory() as d:
            path = new_folder(d, "nocruise", [("craft.ini", "cruise_speed = 40 m/s", ""),
                                              ("craft.ini", "cruise_height = 1.7 m", "")])
            bare = wise.Craft.load(path)
            self.assertEqual(bare.definition.cruise_speed, 0.0)
            with self.assertRaisesRegex(ValueError, "gives no cruise"):
                wise.trim(bare)
            self.assertLess(wise.trim(bare, speed=40.0, height=1.7)["residual"], 1e-6)
            with self.assertRaisesRegex(ValueError, "gives no cruise"):
                wise.Lattice.from_craft(path)

    def test_design_accessors(self):
        d = wise.Design.builtin("wise8")
        self.assertEqual(wise.crafts()[0], "wise8")
        self.assertIn("Hartono", d.title)
        cd = d.craft_def()
        self.assertEqual((cd.mass, cd.wing_area, cd.chord, cd.span), (3200.0, 64.0, 6.35, 11.3))  # Table D.5
        self.assertEqual(cd.float_height, wise.Craft.load("wise8").definition.float_height)
        hull = d.stepped_hull()
        self.assertEqual(hull["beam"], 2.0)
        self.assertAlmostEqual(hull["deadrise"], math.radians(20), places=15)
        files = wise.Design.builtin_files("wise8")
        self.assertIn("craft.ini", files)
        self.assertEqual(wise.Design.parse(files, "mem").craft_def().mass, 3200.0)
        self.assertEqual(wise.Design.open(SHIPPED).name, "wise8")
        self.assertEqual(d.build(hydro="none").info()["hydro"], "none")
        with self.assertRaises(wise.WiseError) as e:
            wise.Design.builtin("wise9")
        self.assertIn("the shipped crafts: wise8", str(e.exception))
        with self.assertRaises(wise.WiseError) as e:
            wise.Craft.load("no-such-craft-or-folder")
        self.assertIn("no-such-craft-or-folder", str(e.exception))


class TestBadFolders(unittest.TestCase):
    """One folder per kind of fault: each raises WiseError naming the file and its line."""

    FAULTS = (
        ("a negative mass", "craft.ini", "mass = 3200 kg", "mass = -3200 kg", "mass = -3200"),
        ("an inertia tensor that is not positive definite", "craft.ini",
         "inertia = 9242 31513 37088 -8 2638 3 kg m^2", "inertia = 9242 31513 37088 -8 26380 3 kg m^2",
         "inertia = "),
        ("limits the wrong way round", "craft.ini", "elevator = -25 25 deg", "elevator = 25 -25 deg",
         "elevator = 25 -25"),
        ("a word a key does not take", "craft.ini", "model = stepped", "model = raft", "model = raft"),
        ("a unit that is not a length", "craft.ini", "chord = 6.35 m", "chord = 6.35 kg", "chord = 6.35 kg"),
        ("table axes that do not increase", "aero_cl.csv", "2,1.529,1.139,0.872,0.733", "-1,1.529,1.139,0.872,0.733",
         "-1,1.529"),
    )

    def test_each_fault_names_its_file_and_line(self):
        with tempfile.TemporaryDirectory() as d:
            for i, (what, f, old, new, mark) in enumerate(self.FAULTS):
                path = new_folder(d, "bad%d" % i, [(f, old, new)])
                line = line_of(os.path.join(path, f), mark)
                for load in (wise.Craft.load, wise.Design.load):
                    with self.assertRaises(wise.WiseError, msg=what) as e:
                        load(path)
                    self.assertIn("%s:%d: " % (f, line), str(e.exception), what)
                    self.assertEqual((os.path.basename(e.exception.source), e.exception.line), (f, line), what)
                    self.assertTrue(e.exception.reason, what)

    def test_a_missing_key_and_a_missing_file(self):
        with tempfile.TemporaryDirectory() as d:
            path = new_folder(d, "nowing", [("craft.ini", "wing_area = 64 m^2\n", "")])
            with self.assertRaises(wise.WiseError) as e:
                wise.Craft.load(path)
            self.assertIn("craft.ini:", str(e.exception))
            self.assertIn("wing_area", str(e.exception))
            path = new_folder(d, "nocl", [])
            os.remove(os.path.join(path, "aero_cl.csv"))
            with self.assertRaises(wise.WiseError) as e:
                wise.Craft.load(path)
            self.assertIn("cannot open", str(e.exception))
            self.assertEqual(e.exception.line, line_of(os.path.join(path, "craft.ini"), "cl = aero_cl.csv"))
            # in memory, the same refusal names the folder given as its source
            files = dict(wise.Design.builtin_files("wise8"))
            files["craft.ini"] = files["craft.ini"].replace(b"mass = 3200 kg", b"mass = 0 kg")
            with self.assertRaises(wise.WiseError) as e:
                wise.Design.parse(files, source="in-memory")
            self.assertRegex(str(e.exception), r"in-memory.*craft\.ini:18: ")


class TestVocabulary(unittest.TestCase):
    def test_the_words_are_the_librarys(self):
        keys, i = [], 0
        while L.lib.wise_craft_option_key(i):
            keys.append(L.lib.wise_craft_option_key(i).decode())
            i += 1
        self.assertEqual(list(wise.craft_options()), keys)
        for key in keys:
            words, j = [], 0
            while L.lib.wise_craft_option_word(key.encode(), j):
                words.append(L.lib.wise_craft_option_word(key.encode(), j).decode())
                j += 1
            self.assertEqual(wise.craft_options()[key].words, tuple(words), key)
            self.assertEqual(wise.craft_options()[key].help, L.lib.wise_craft_option_help(key.encode()).decode())
            # a bad word is refused with the library's words, in its order
            with self.assertRaises(ValueError) as e:
                wise.Craft.load("wise8", **{key: "bogus"})
            self.assertEqual(str(e.exception), "%s must be one of %s, not 'bogus'" % (
                key, ", ".join(repr(w) for w in words)))
        self.assertIn("hull-table", wise.craft_options()["hydro"].words)
        with self.assertRaises(TypeError) as e:
            wise.Craft.load("wise8", wings="delta")
        self.assertIn(", ".join(keys), str(e.exception))
        with self.assertRaises(ValueError) as e:
            wise.Craft.wise8(hydro="boat")  # the old name takes the same words
        self.assertIn("'hull-table'", str(e.exception))

    def test_every_word_builds(self):
        """Each option's words build the WiSE-8 and read back (esdu is the table law's other name;
        True and False are yes and no)."""
        for key, opt in wise.craft_options().items():
            for word in opt.words:
                c = wise.Craft.load("wise8", **{key: word})
                if key in ("thrust", "hydro", "rates", "air"):
                    self.assertEqual(c.info()[key], "table" if word == "esdu" else word, (key, word))
        c = wise.Craft.load("wise8", planing=False, added_mass=True, manoeuvring=None)
        self.assertEqual(c.info()["hydro"], "hull")
        # the thesis' on-water model (no planing lift) differs from the default at speed on the water
        s1, s2 = c.state(), wise.Craft.load("wise8").state()
        for s in (s1, s2):
            s.vel_body = (15.0, 0.0, 0.0)
        self.assertNotEqual(s1.forces(c)["hydro"], s2.forces(wise.Craft.load("wise8"))["hydro"])


class TestRemembered(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.craft = wise.Craft.load("wise8")

    def test_info_and_engines(self):
        i = self.craft.info()
        self.assertEqual(i["tip"], (-2.2, 5.65, 0.4))
        self.assertEqual(i["liftoff_height"], 0.72)
        e = self.craft.engines()
        self.assertEqual(len(e), i["engines"])
        self.assertEqual(e[0].name, "main")
        self.assertEqual(e[0].position, (-2.1, 0.0, -1.5))
        self.assertAlmostEqual(e[0].power_max, 300 * 745.699872, places=9)  # 300 HP (thesis 2.7)
        self.assertAlmostEqual(e[0].rpm_max, 2500 * 2 * math.pi / 60, places=12)
        self.assertEqual(wise.Craft.create().info()["name"], "")
        self.assertEqual(wise.Craft.create().engines(), [])

    def check_mesh(self, p, vertices, triangles):
        nv = len(vertices)
        for t in triangles:
            self.assertEqual(len(set(t)), 3, p.name)
            self.assertTrue(all(0 <= k < nv for k in t), p.name)
        for v in vertices:
            self.assertEqual(len(v), 3)

    def test_parts_meshes_index_their_vertices(self):
        kinds = [False]
        try:
            import numpy
            kinds.append(True)
        except ImportError:
            numpy = None
        for arrays in kinds:
            parts = self.craft.parts(arrays=arrays)
            self.assertEqual(len(parts), self.craft.info()["parts"])
            for p in parts:
                v = p.vertices.tolist() if arrays else p.vertices
                t = p.triangles.tolist() if arrays else p.triangles
                self.assertGreater(len(t), 0, p.name)
                self.check_mesh(p, v, t)
                self.assertIn(p.material, wise.MATERIALS)
            by = {p.name: p for p in parts}
            # the hull and its floats together enclose the hull's volume, counter-clockwise seen
            # from outside (the divergence theorem over the triangles)
            vol = 0.0
            for name in ("hull", "floats"):
                v = by[name].vertices.tolist() if arrays else by[name].vertices
                for i, j, k in (by[name].triangles.tolist() if arrays else by[name].triangles):
                    a, b, c = v[i], v[j], v[k]
                    vol += (a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0])
                            + a[2] * (b[0] * c[1] - b[1] * c[0])) / 6.0
            self.assertAlmostEqual(vol, wise.Hull.of("wise8").volume, places=9)
            self.assertEqual((by["elevator"].control, by["aileron-left"].control, by["rudder"].control),
                             ("elevator", "aileron", "rudder"))
            self.assertIsNone(by["fin"].control)
            self.assertEqual(self.craft.engines()[by["propeller"].engine].name, "main")
            if arrays:
                self.assertEqual(by["fin"].vertices.shape, (8, 3))
                self.assertEqual(by["fin"].triangles.dtype, numpy.int32)

    def test_pilot_gains_are_the_crafts(self):
        """A folder whose [pilot] says bank_kp = 1.6 flies the bank hold as the WiSE-8 with that
        gain given from Python, and not as the WiSE-8 with its own."""
        self.assertEqual(self.craft.pilot_def()["bank_kp"], 0.8)
        with tempfile.TemporaryDirectory() as d:
            mine = wise.Craft.load(new_folder(d, "keen", [("craft.ini", "bank_kp = 0.8", "bank_kp = 1.6")]))
        self.assertEqual(mine.pilot_def()["bank_kp"], 1.6)

        def bank_after(craft, **kw):
            s = craft.state()
            wise.trim(craft, speed=40.0, height=2.0, state=s)
            h, _ = wise.run(craft, s, 3.0, pilot=wise.Pilot(craft, bank=math.radians(10), **kw), output_rate=10)
            return h.phi[-1]
        own = bank_after(mine)
        self.assertEqual(own, bank_after(self.craft, gains={"bank_kp": 1.6}))
        self.assertNotEqual(own, bank_after(self.craft))
        with self.assertRaises(ValueError) as e:
            wise.Pilot(self.craft, gains={"bank_gain": 1.0})
        self.assertIn("bank_kp", str(e.exception))

    def test_a_propeller_placed_anywhere(self):
        """A propeller with its hub and thrust line (the craft files' [engine]) pushes along that
        line through the hub: on body x, 0.5 m above the CG, it is the thrust_arm form of eq. 2-42;
        tilted 10 deg up, its force tilts and its moment is r x F."""
        axial = wise.BuiltinModel.propeller(1e5, eta_p=0.8, v_static=20.0, thrust_arm=0.5)
        placed = wise.BuiltinModel.propeller(1e5, eta_p=0.8, v_static=20.0, position=(-2.0, 0.0, -0.5),
                                             direction=(1.0, 0.0, 0.0))
        c = wise.condition(airspeed=40.0, controls={"power": 0.5})
        (fa, ma, _), (fp, mp, _) = axial.eval(c), placed.eval(c)
        self.assertAlmostEqual(fp[0], fa[0], places=9)
        self.assertAlmostEqual(mp[1], ma[1], places=9)
        a = math.radians(10)
        tilted = wise.BuiltinModel.propeller(1e5, eta_p=0.8, v_static=20.0, position=(-2.0, 0.0, -0.5),
                                             direction=(math.cos(a), 0.0, -math.sin(a)))
        f, m, _ = tilted.eval(c)
        t = 0.8 * 0.5e5 / 40.0  # eq. 2-41
        self.assertAlmostEqual(f[0], t * math.cos(a), places=9)
        self.assertAlmostEqual(f[2], -t * math.sin(a), places=9)
        self.assertAlmostEqual(m[1], -0.5 * f[0] - (-2.0) * f[2], places=9)  # (r x F)_y = z Fx - x Fz
        with self.assertRaises(ValueError):
            wise.BuiltinModel.propeller(1e5, position=(0.0, 0.0, 0.0))

    def test_a_slot_model_borrows_from_its_craft(self):
        c = wise.Craft.load("wise8", hydro="none")
        aero = c.model("aero")
        cond = wise.condition(airspeed=40.0, alpha=wise.deg(2), height=1.0, density=1.225)
        self.assertEqual(aero.eval(cond), wise.Craft.load("wise8").model("aero").eval(cond))
        with self.assertRaises(ValueError):
            c.model("hydro")  # an empty slot
        with self.assertRaises(ValueError):
            c.close()  # aero borrows from it
        other = wise.Craft.create(mass=3200.0)
        other.set_model("aero", aero)
        del aero
        with self.assertRaises(ValueError):
            c.close()  # other flies with it
        s = other.state()
        s.vel_body = (40.0, 0.0, 0.0)
        s.step(other, 0.01)
        del other, s
        c.close()


class TestDoors(unittest.TestCase):
    def test_scenario_flies_a_folder(self):
        with tempfile.TemporaryDirectory() as d:
            path = new_folder(d, "lighter", [("craft.ini", "mass = 3200 kg", "mass = 2900 kg")])
            sc = wise.Scenario("cruise", set={"run.end": 5}, craft=path)
            self.assertEqual(sc.craft, path)
            summary, h = sc.run()
            self.assertEqual(h.mass[0], 2900.0)
            self.assertAlmostEqual(summary["end_speed"].value, 40.0, delta=0.5)
            self.assertEqual(h.time[-1], 5.0)
            ref_summary, ref = wise.Scenario("cruise", set={"run.end": 5}).run()
            self.assertEqual(ref.mass[0], 3200.0)
            self.assertNotEqual(h.alpha[0], ref.alpha[0])
            self.assertEqual(wise.Scenario("cruise", set={"run.end": 5}, craft="wise8").run()[1].alpha, ref.alpha)
            # a scenario file naming its craft folder relative to itself
            scn = os.path.join(d, "mine.scn")
            with open(scn, "w") as f:
                f.write(wise.Scenario.builtin_text("cruise").replace("[run]", "[craft]\nfile = lighter\n[run]", 1))
            self.assertEqual(wise.Scenario(path=scn, set={"run.end": 5}).run()[1].alpha, h.alpha)
            with self.assertRaises(wise.WiseError) as e:
                wise.Scenario("cruise", craft=os.path.join(d, "nothere"))
            self.assertIn("nothere", str(e.exception))

    def test_study_flies_a_folder(self):
        text = ("[study]\nscenario = cruise\nsampling = grid\n[set]\nrun.end = 2\ninitial.speed = ${speed}\n"
                "[parameters]\nspeed = list 38 42\n")
        with tempfile.TemporaryDirectory() as d:
            path = new_folder(d, "lighter", [("craft.ini", "mass = 3200 kg", "mass = 2900 kg")])
            ref = wise.study(wise.Study(text=text), workers=1, progress=False)
            here = os.getcwd()
            os.chdir(d)
            try:
                st = wise.Study(text=text, craft="lighter")  # a folder from the current directory
            finally:
                os.chdir(here)
            self.assertEqual(st.craft, path)
            self.assertIn("craft " + path, repr(st))
            mine = wise.study(st, workers=2, progress=False)
            again = wise.study(wise.Study(text=text), craft=path, workers=1, progress=False)
            self.assertEqual(repr(mine.rows), repr(again.rows))  # to the last bit (NaN where a figure is not reached)
            self.assertEqual([r[2] for r in mine.rows], ["WISE_OK", "WISE_OK"])
            self.assertEqual([r[1] for r in mine.rows], [r[1] for r in ref.rows])
            self.assertNotEqual([r[3] for r in mine.rows], [r[3] for r in ref.rows])  # another craft's figures
            with self.assertRaises(wise.WiseError):
                wise.Study(text=text, craft=os.path.join(d, "nothere"))
            # from a shell: python3 -m wise.study STUDY --craft DIR writes the same rows
            sf, out = os.path.join(d, "speeds.study"), os.path.join(d, "rows.csv")
            with open(sf, "w") as f:
                f.write(text)
            r = subprocess.run([sys.executable, "-m", "wise.study", sf, "--craft", "lighter", "--workers", "1",
                                "--out", out], cwd=d, capture_output=True, text=True,
                               env=dict(os.environ, PYTHONPATH=os.path.join(HERE, "..")))
            self.assertEqual(r.returncode, 0, r.stderr)
            with open(out) as f:
                rows = list(csv.reader(f))
            k = rows[0].index("end pitch [deg]")
            self.assertEqual([float(row[k]) for row in rows[1:]],
                             [row[3][mine.columns.index("end pitch [deg]") - len(mine.params) - 2] for row in mine.rows])


class TestPlotCraft(unittest.TestCase):
    def test_plot_craft_draws_a_shipped_craft_and_a_folder(self):
        try:
            import matplotlib  # noqa: F401
        except ImportError:
            reason = "matplotlib is not installed (Debian: python3-matplotlib)"
            if os.environ.get("WISE_CHECK_DIR"):  # make check counts it as skipped, never as passed
                os.makedirs(os.environ["WISE_CHECK_DIR"], exist_ok=True)
                with open(os.path.join(os.environ["WISE_CHECK_DIR"], "python-plot-craft.skipped"), "w") as f:
                    f.write(reason + "\n")
            self.skipTest(reason)
        script = os.path.join(ROOT, "examples", "python", "plot_craft.py")
        with tempfile.TemporaryDirectory() as d:
            out = os.path.join(d, "wise8.png")
            r = subprocess.run([sys.executable, script, "--out", out], capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertGreater(os.path.getsize(out), 20000)
            r = subprocess.run([sys.executable, script, "--out", out], capture_output=True, text=True)
            self.assertIn("exists; kept", r.stdout)
            path = new_folder(d, "mine", [("craft.ini", "span = 11.3 m", "span = 13 m")])
            r = subprocess.run([sys.executable, script, path, "--out", os.path.join(d, "mine.png")],
                               capture_output=True, text=True)
            self.assertEqual(r.returncode, 0, r.stderr)
            bad = new_folder(d, "bad", [("craft.ini", "span = 11.3 m", "span = -1 m")])
            r = subprocess.run([sys.executable, script, bad, "--out", os.path.join(d, "bad.png")],
                               capture_output=True, text=True)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("craft.ini:%d: " % line_of(os.path.join(bad, "craft.ini"), "span = -1 m"), r.stderr)
            self.assertFalse(os.path.exists(os.path.join(d, "bad.png")))


class TestDocsPage(unittest.TestCase):
    """docs/python-crafts.md as its reader types it: every sh and python block run in order in a
    scratch folder laid out as a checkout (the project's folders linked, wise and python3 on the
    PATH), each output block compared with what the block above it prints."""

    def test_every_block_prints_what_the_page_shows(self):
        with open(os.path.join(ROOT, "docs", "python-crafts.md")) as f:
            blocks = re.findall(r"```(\w+)[^\n]*\n(.*?)```", f.read(), re.S)
        self.assertGreater(sum(1 for lang, _ in blocks if lang in ("sh", "python")), 6)
        with tempfile.TemporaryDirectory() as d:
            for name in ("data", "bindings", "examples", "tools"):
                os.symlink(os.path.join(ROOT, name), os.path.join(d, name))
            os.mkdir(os.path.join(d, "build"))
            os.symlink(CLI, os.path.join(d, "build", "wise"))
            os.symlink(sys.executable, os.path.join(d, "build", "python3"))
            env = dict(os.environ, PATH=os.path.join(d, "build") + os.pathsep + os.environ.get("PATH", ""),
                       PYTHONPATH=os.path.join(d, "bindings", "python"))
            for i, (lang, code) in enumerate(blocks):
                if lang not in ("sh", "python"):
                    continue
                cmd = ["sh", "-e", "-c", code] if lang == "sh" else [sys.executable, "-c", code]
                r = subprocess.run(cmd, cwd=d, env=env, capture_output=True, text=True)
                self.assertEqual(r.returncode, 0, "block %d: %s" % (i, r.stdout + r.stderr))
                if i + 1 < len(blocks) and blocks[i + 1][0] == "text":
                    self.assertEqual([x.rstrip() for x in (r.stdout + r.stderr).strip().splitlines()],
                                     [x.rstrip() for x in blocks[i + 1][1].strip().splitlines()], "block %d" % i)


class TestWise8Names(unittest.TestCase):
    """The WiSE-8's Python names, over the generic path, give what the C library's WiSE-8
    functions give, to the last bit (the functions are declared here alone: the binding calls
    none of them)."""

    @classmethod
    def setUpClass(cls):
        P = ctypes.POINTER
        L._proto("wise_wise8_value", ctypes.c_int, ctypes.c_char_p, ctypes.c_char_p, P(ctypes.c_double))
        L._proto("wise_wise8_table", ctypes.c_int, ctypes.c_char_p, P(ctypes.c_void_p))
        L._proto("wise_wise8_derivatives", ctypes.c_int, P(L.AeroDerivatives))
        L._proto("wise_wise8_hull", ctypes.c_int, P(ctypes.c_void_p))
        L._proto("wise_wise8_aero", ctypes.c_int, ctypes.c_int, P(L.Model))
        L._proto("wise_wise8_propulsion", ctypes.c_int, ctypes.c_int, P(L.Model))
        L._proto("wise_wise8_hydro", ctypes.c_int, ctypes.c_int, ctypes.c_void_p, P(L.Model))

    def test_values(self):
        with open(os.path.join(ROOT, "src", "io", "wise8.c")) as f:
            names = re.findall(r'\{"(\w+)", "(\w+)", [a-z]', f.read())  # the constants it has always answered
        names += [("aero_derivatives", n) for n in ("CXq", "CZq", "Cmq", "CYp", "Clp", "Cnp", "CYr", "Clr", "Cnr",
                                                    "CYbeta", "Clbeta", "Cnbeta", "CXde", "CZde", "Cmde", "CYda",
                                                    "Clda", "Cnda", "CYdr", "Cldr", "Cndr")]
        self.assertGreater(len(names), 70)
        for f, n in names:
            v = ctypes.c_double()
            self.assertEqual(L.lib.wise_wise8_value(f.encode(), n.encode(), ctypes.byref(v)), 0, (f, n))
            self.assertEqual(wise.wise8_value(f, n), v.value, (f, n))
        with self.assertRaises(wise.WiseError):
            wise.wise8_value("propulsion", "warp")
        d = L.AeroDerivatives()
        self.assertEqual(L.lib.wise_wise8_derivatives(ctypes.byref(d)), 0)
        self.assertEqual(wise.wise8_derivatives(), {n: getattr(d, n) for n in L.AERO_DERIVATIVES})

    def test_tables(self):
        for name in ("aero_cl", "aero_cd", "aero_cm", "thrust_esdu", "power_fuel:fuel", "power_fuel:Pav",
                     "hydro_volume", "hydro_zb"):
            h = ctypes.c_void_p()
            self.assertEqual(L.lib.wise_wise8_table(name.encode(), ctypes.byref(h)), 0, name)
            ref, mine = wise.data.Table(h), wise.Table.wise8(name)
            self.assertEqual(mine.shape, ref.shape, name)
            for x in (-0.3, -0.01, 0.0, 0.05, 0.2, 0.7, 1.0, 15.0, 50.0, 80.0):
                for y in (0.0, 0.4, 1.5, 3.2, 2e5):
                    self.assertEqual(mine(x, y), ref(x, y), (name, x, y))
        self.assertEqual(wise.Table.builtin("wise8", "aero_cl")(0.1, 1.0), wise.Table.wise8("aero_cl")(0.1, 1.0))
        with open(os.path.join(SHIPPED, "aero_cl.csv")) as f:
            self.assertEqual(wise.Table.parse_csv(f.read())(0.1, 1.0), wise.Table.wise8("aero_cl")(0.1, 1.0))
        with open(os.path.join(SHIPPED, "power_fuel.csv")) as f:
            text = f.read()
        self.assertEqual(wise.Table.parse_csv(text, "fuel")(0.7), wise.Table.parse_csv(text, 2)(0.7))
        for bad, words in (("aero_lift", "its tables: aero_cd, aero_cl"), ("power_fuel", "'power_fuel:fuel'"),
                           ("power_fuel:speed", "its columns: Pav [HP], fuel [kg/s]")):
            with self.assertRaises(wise.WiseError) as e:
                wise.Table.wise8(bad)
            self.assertIn(words, str(e.exception))
        with self.assertRaises(wise.WiseError) as e:
            wise.Table.parse_csv("#! kind: grid\nx,1,2\n", source="mine.csv")
        self.assertIn("mine.csv", str(e.exception))

    def test_hull_and_models(self):
        h = ctypes.c_void_p()
        self.assertEqual(L.lib.wise_wise8_hull(ctypes.byref(h)), 0)
        ref = wise.Hull(h)
        self.assertEqual(wise.Hull.wise8().volume, ref.volume)
        self.assertEqual(wise.Hull.wise8().float(3200.0), ref.float(3200.0))
        conds = [wise.condition(airspeed=v, alpha=a, beta=b, height=hh, euler=(0.0, a, 0.0), altitude=alt, mass=3200.0,
                                rates=(0.01, -0.02, 0.03), controls={"elevator": -0.05, "aileron": 0.02,
                                                                     "rudder": 0.01, "power": pw})
                 for v, a, b, hh, alt, pw in ((40.0, 0.02, 0.0, 1.7, 2.7, 0.3), (12.0, 0.06, 0.03, 0.1, 0.9, 1.0),
                                              (3.0, 0.01, 0.0, 0.0, 0.95, 0.6))]
        for new, make in ((lambda: wise.BuiltinModel.wise8_aero(), lambda t: L.lib.wise_wise8_aero(0, t)),
                          (lambda: wise.BuiltinModel.wise8_aero("nondimensional"),
                           lambda t: L.lib.wise_wise8_aero(1, t)),
                          (lambda: wise.BuiltinModel.wise8_propulsion(), lambda t: L.lib.wise_wise8_propulsion(0, t)),
                          (lambda: wise.BuiltinModel.wise8_propulsion("vp"),
                           lambda t: L.lib.wise_wise8_propulsion(1, t)),
                          (lambda: wise.BuiltinModel.wise8_hydro(), lambda t: L.lib.wise_wise8_hydro(0, None, t)),
                          (lambda: wise.BuiltinModel.wise8_hydro("tables"),
                           lambda t: L.lib.wise_wise8_hydro(1, None, t))):
            t = L.Model()
            self.assertEqual(make(ctypes.byref(t)), 0)
            ref = wise.BuiltinModel(t)
            mine = new()
            for c in conds:
                self.assertEqual(mine.eval(c), ref.eval(c))


if __name__ == "__main__":
    unittest.main()
