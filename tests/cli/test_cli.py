"""The command line: exit codes, messages, outputs put in place, nothing overwritten without --force.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import json
import glob
import os
import subprocess
import tempfile
import unittest

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]
SANITIZED = os.environ.get("VIBROBOX_SANITIZED") == "1"


def vibrobox(*args, cwd=None, env_display=None):
    # No display: rendering must not need one (a bogus DISPLAY must not matter either).
    env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
    if env_display:
        env["DISPLAY"] = env_display
    return subprocess.run([VIBROBOX, *args], capture_output=True, text=True, cwd=cwd, env=env)


class Cli(unittest.TestCase):
    def test_every_bad_scene_fails_cleanly(self):
        bad = sorted(glob.glob(os.path.join(SOURCE, "tests/data/bad/*.toml")))
        self.assertGreaterEqual(len(bad), 20)
        for path in bad:
            r = vibrobox("check", path)
            self.assertEqual(r.returncode, 2, path)  # an error, not a signal
            self.assertEqual(r.stdout, "", path)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
            expected = open(path).readline()[len("# expect: "):].strip()
            self.assertIn(expected, r.stderr, path)

    def test_version_is_the_projects_and_the_data_files(self):
        # The one version (CMakeLists.txt's project()), printed, and written into data files.
        import re
        cmake = open(os.path.join(SOURCE, "CMakeLists.txt")).read()
        version = re.search(r"project\(vibrobox VERSION ([0-9.]+)", cmake).group(1)
        r = vibrobox("--version")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stdout.strip(), "vibrobox " + version)
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("run", os.path.join(SOURCE, "scenes/default.toml"), "--out", d, "--quiet",
                         "--set", "gas.N=20", "--set", "run.collisions=200", "--set", "run.warmup=0")
            self.assertEqual(r.returncode, 0, r.stderr)
            import h5py
            with h5py.File(os.path.join(d, "default.h5"), "r") as f:
                self.assertEqual(f["h5md/creator"].attrs["version"], version)
                # The resolved scene comes back from h5py as str (variable-length UTF-8), whole.
                scene = f["parameters"].attrs["scene"]
                self.assertIsInstance(scene, str)
                self.assertIn("name = 'default'", scene)

    def test_plot_names_the_figure_meant_and_says_to_run_a_scene(self):
        r = vibrobox("plot", "x.h5", "--figure", "fig4")
        self.assertEqual(r.returncode, 2, r.stderr)
        self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        self.assertIn("--figure fig4: no such figure (did you mean fig4a?)", r.stderr)
        scene = os.path.join(SOURCE, "scenes/default.toml")
        r = vibrobox("plot", scene, "--figure", "fig4a")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("is a scene, not a data file: run it first (vibrobox run " + scene, r.stderr)

    def test_bench_case_filter_is_the_kernels_and_names_a_case(self):
        # (A filter that matched nothing would print nothing and pass: it is an error.)
        r = vibrobox("bench", "kernel", "--case", "static_e9")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertEqual(r.stdout, "")
        self.assertIn("--case static_e9: no kernel case by that name", r.stderr)
        r = vibrobox("bench", "plot", "--case", "fig4a")
        self.assertEqual(r.returncode, 1, r.stderr)
        self.assertIn("only `vibrobox bench kernel` takes --case", r.stderr)

    def test_shipped_scenes_check(self):
        for path in glob.glob(os.path.join(SOURCE, "scenes/*.toml")):
            r = vibrobox("check", path)
            self.assertEqual(r.returncode, 0, path + r.stderr)
            self.assertIn("ok", r.stdout)

    def test_shipped_scenes_run(self):
        # Every shipped scene is fast enough to run here (the long ones are short drafts of the
        # paper's protocol or few cells); each writes exactly the outputs it lists, no temporary,
        # and its data file's counts are those of its run: warm-up plus run collisions, one
        # snapshot every snapshot_every of them.
        import h5py
        data = ["{}.h5"]
        expected = {
            "biparabolic": data, "biparabolic-nsym": data, "sawtooth": data, "sawtooth-nsym": data,
            "sine": data, "static": data, "thermal": data, "study-base": data, "bed": data,
            "default": ["default-apogee.png", "default-perigee.png", "default.h5", "default.mp4", "fig4a.png",
                        "fig4b.png", "fig4c.png"],
            "fig1": ["fig1-apogee.png", "fig1-perigee.png"],
            "fig4": ["fig3b.png", "fig3c.png", "fig4.h5", "fig4a.pdf", "fig4a.png", "fig4b.png", "fig4c.png"],
            "fig5": ["fig5-cell1.h5", "fig5-cell2.h5", "fig5.png", "fig6.png", "cells-perigee.png"],
            "movie": ["movie.h5", "movie.mp4"],
            "talk": ["talk.h5", "talk.mp4"],
            "dense": ["dense.h5", "profiles.pdf", "fig4c.pdf"],
            "rough": ["rough.h5", "fig4a.png", "fig4c.png", "rotation.png", "pdf_wx.png", "rough.mp4"],
            "gravity-levels": ["gravity-levels-apogee.png", "gravity-levels-perigee.png", "gravity-levels-cell1.h5",
                               "gravity-levels-cell2.h5", "gravity-levels-cell3.h5", "gravity-levels.mp4"],
        }
        shipped = sorted(glob.glob(os.path.join(SOURCE, "scenes/*.toml")))
        self.assertEqual(sorted(os.path.basename(p)[:-5] for p in shipped), sorted(list(expected) + ["paper-study", "rough-study", "gravity-study", "bed-study"]))
        for path in shipped:
            name = os.path.basename(path)[:-5]
            if name == "paper-study":
                continue  # a sweep file (the 144-case study is a benchmark, bench/RESULTS.md)
            if name == "rough-study":  # a sweep file of 10 short cases, run as a user would
                if SANITIZED:
                    continue  # tests/app/study's rough sweep covers it there
                with tempfile.TemporaryDirectory() as tmp:
                    r = vibrobox("sweep", path, "--out", tmp, "--quiet")
                    self.assertEqual(r.returncode, 0, path + r.stderr)
                    for f in ["summary-R.png", "cases/beta1.0_N1200/rotation.png", "index.html"]:
                        self.assertTrue(os.path.exists(os.path.join(tmp, f)), f)
                continue
            if name == "gravity-study":  # a sweep file of 9 cases, from the ground to a rocket
                if SANITIZED:
                    continue  # tests/app/study's sweep over g covers it there
                with tempfile.TemporaryDirectory() as tmp:
                    r = vibrobox("sweep", path, "--out", tmp, "--quiet")
                    self.assertEqual(r.returncode, 0, path + r.stderr)
                    for f in ["summary-Z.png", "cases/gamma2.5/density.png", "index.html"]:
                        self.assertTrue(os.path.exists(os.path.join(tmp, f)), f)
                    with open(os.path.join(tmp, "manifest.json")) as f:
                        z = {c["name"]: c["z_max_over_L"] for c in json.load(f)["cases"]}
                    # A bed on the floor at 1 g, the paper's cluster in the middle at 10⁻⁵ g.
                    self.assertLess(z["gamma2.5"], 0.1)
                    self.assertGreater(z["gamma250000.0"], 0.4)
                    self.assertLess(z["gamma250000.0"], 0.6)
                continue
            if name == "bed-study":  # a sweep file of 9 cases of a bed on the ground
                if SANITIZED:
                    continue  # its base scene, bed.toml, runs below
                with tempfile.TemporaryDirectory() as tmp:
                    r = vibrobox("sweep", path, "--out", tmp, "--quiet")
                    self.assertEqual(r.returncode, 0, path + r.stderr)
                    with open(os.path.join(tmp, "manifest.json")) as f:
                        z = {c["name"]: c["z_max_over_L"] for c in json.load(f)["cases"]}
                    # On the floor at Γ = 6, a layer floating above it at Γ = 16 (bins of 1 D in 80).
                    self.assertLess(z["gamma6.0"], 1.5 / 80)
                    self.assertGreater(z["gamma16.0"], 4.5 / 80)
                continue
            # Under the sanitizers (several times slower) the long movies are cut to a second.
            short = ["--set", "movie.1.duration=1"] if SANITIZED and name in ("talk", "movie", "rough", "gravity-levels") else []
            with tempfile.TemporaryDirectory() as tmp:
                r = vibrobox("run", path, "--out", tmp, "--quiet", *short)
                self.assertEqual(r.returncode, 0, path + r.stderr)
                self.assertEqual(sorted(os.listdir(tmp)), sorted(f.format(name) for f in expected[name]), path)
                for h5 in glob.glob(os.path.join(tmp, "*.h5")):
                    with h5py.File(h5, "r") as f:
                        a, run = f["parameters"].attrs, f["run"].attrs
                        # The warm-up as run: "auto" says its length in /run (and so does a fixed one).
                        warmup, collisions = int(run["warmup_collisions"]), int(a["run.collisions"])
                        if a["run.warmup"] not in ("auto", b"auto"):
                            self.assertEqual(warmup, int(a["run.warmup"]), h5)
                        else:
                            self.assertGreaterEqual(warmup, 20 * int(a["gas.N"]), h5)
                        if "run.until_converged" in a:  # stopped once steady, before its cap
                            self.assertTrue(f["stats"].attrs["steady"], h5)
                            self.assertLess(run["collisions"], warmup + collisions, h5)
                            continue
                        if name == "gravity-levels":
                            # The cells of one picture are drawn at one time: the bed on the
                            # ground collides fastest and runs on past its count to the others'.
                            self.assertGreaterEqual(run["collisions"], warmup + collisions, h5)
                            continue
                        self.assertEqual(run["collisions"], warmup + collisions, h5)
                        self.assertGreater(run["wall_events"], 0, h5)
                        self.assertGreater(run["time"], 0, h5)
                        if a["run.sampling"] in (b"collisions", "collisions"):
                            samples = collisions // int(a["run.snapshot_every"])
                            self.assertEqual(f["stats"].attrs["samples"], samples, h5)
                            self.assertEqual(f["observables/collisions/value"].shape, (samples,), h5)
                            self.assertEqual(f["observables/collisions/value"][-1], warmup + collisions, h5)

    def test_sweep_files_are_checked_as_sweeps(self):
        study = os.path.join(SOURCE, "scenes/paper-study.toml")
        r = vibrobox("check", study)
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("144 cases", r.stdout)
        r = vibrobox("check", os.path.join(SOURCE, "scenes/rough-study.toml"))
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertIn("10 cases", r.stdout)
        r = vibrobox("run", study)
        self.assertEqual(r.returncode, 2)
        self.assertIn("use vibrobox sweep", r.stderr)

    def test_missing_file_and_bad_arguments(self):
        r = vibrobox("check", "/nonexistent/scene.toml")
        self.assertEqual(r.returncode, 2)
        self.assertIn("/nonexistent/scene.toml: no such file (no folder /nonexistent)", r.stderr)
        self.assertEqual(vibrobox("frobnicate").returncode, 2)
        self.assertEqual(vibrobox("run").returncode, 2)

    def test_run_writes_outputs_and_refuses_to_overwrite(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            out = os.path.join(tmp, "o")
            args = ["run", scene, "--out", out, "--set", "run.collisions=2000",
                    "--set", "run.warmup=0"]
            r = vibrobox(*args)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(os.listdir(out), ["default.h5"])  # no temporary left
            self.assertIn("run: 100%", r.stderr)  # plain progress lines off a terminal
            before = os.path.getmtime(os.path.join(out, "default.h5"))
            r = vibrobox(*args)
            self.assertNotEqual(r.returncode, 0)
            self.assertIn("--force", r.stderr)
            self.assertEqual(os.path.getmtime(os.path.join(out, "default.h5")), before)
            r = vibrobox(*args, "--force", "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stderr, "")

    def test_default_out_dir_and_no_trajectory(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene, "--set", "run.collisions=2000", "--set", "run.warmup=0",
                         "--quiet", cwd=tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.exists(os.path.join(tmp, "out/default/default.h5")))
            # No trajectory: the statistics alone.
            r = vibrobox("run", scene, "--set", "run.collisions=2000", "--set",
                         "data.trajectory=false", "--out", "stats_only", cwd=tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("positions and velocities not stored", r.stderr)
            import h5py
            with h5py.File(os.path.join(tmp, "stats_only/default.h5")) as f:
                self.assertIn("stats", f)
                self.assertNotIn("position", f["particles/all"])
            # Neither: no data file at all, and the log says so.
            r = vibrobox("run", scene, "--set", "run.collisions=2000", "--set",
                         "data.trajectory=false", "--set", "data.stats=false", "--out", "nodata",
                         cwd=tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(os.listdir(os.path.join(tmp, "nodata")), [])
            self.assertIn("no data file", r.stderr)
            self.assertIn("no statistics", r.stderr)

    def test_stats_summary(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene, "--set", "run.collisions=6000", "--set", "run.warmup=0",
                         "--out", tmp, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            r = vibrobox("stats", os.path.join(tmp, "default.h5"))
            self.assertEqual(r.returncode, 0, r.stderr)
            for word in ["window 1", "window 4", "whole run", "lower wall", "centre",
                         "upper wall", "convergence"]:
                self.assertIn(word, r.stdout)
            r = vibrobox("stats", os.path.join(tmp, "missing.h5"))
            self.assertEqual(r.returncode, 1)
            self.assertIn("no such file", r.stderr)
            junk = os.path.join(tmp, "junk.h5")
            with open(junk, "w") as f:
                f.write("not hdf5")
            r = vibrobox("stats", junk)
            self.assertEqual(r.returncode, 1)
            self.assertIn("not an HDF5 file", r.stderr)

    def test_stats_says_how_the_warm_up_ended_as_the_file_records_it(self):
        """A fixed warm-up, an automatic one that found the transient's end and one stopped at its
        cap each read as what /run records (warmup, warmup_capped), never one for another."""
        import h5py
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        cases = [("fixed", ["run.warmup=2000"], "(run.warmup)"),
                 ("auto", ["run.warmup=auto"], "the start-up transient over"),
                 ("capped", ["run.warmup=auto", "run.warmup_cap=2"], "stopped at run.warmup_cap")]
        said = {}
        with tempfile.TemporaryDirectory() as tmp:
            for name, keys, words in cases:
                out = os.path.join(tmp, name)
                sets = [a for k in keys + ["gas.N=300", "run.collisions=3000", "data.trajectory=false"]
                        for a in ("--set", k)]
                r = vibrobox("run", scene, *sets, "--out", out, "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                with h5py.File(os.path.join(out, "default.h5"), "r") as f:
                    run = f["run"].attrs
                    automatic = run["warmup"] in ("auto", b"auto")
                    capped = automatic and bool(run["warmup_capped"])
                self.assertEqual((automatic, capped), (name != "fixed", name == "capped"), name)
                r = vibrobox("stats", os.path.join(out, "default.h5"))
                self.assertEqual(r.returncode, 0, r.stderr)
                said[name] = [line for line in r.stdout.splitlines() if line.startswith("warm-up:")]
                self.assertEqual(len(said[name]), 1, r.stdout)
                self.assertIn(words, said[name][0], name)
            others = [w for n, _, w in cases]
            for name, _, words in cases:
                self.assertEqual([w for w in others if w in said[name][0]], [words], said[name])

    def test_steady_verdict(self):
        """The issue's case is not called converged; an elastic gas is, and every reader agrees."""
        import h5py
        with tempfile.TemporaryDirectory() as tmp:
            # BP Nsym, N = 3000, e = 0.7 after 100 N collisions of warm-up, capped at 10 per ball:
            # it was called converged there (1.49 < 1.5) while its windows disagreed.
            nsym = os.path.join(SOURCE, "scenes/biparabolic-nsym.toml")
            r = vibrobox("run", nsym, "--set", "gas.N=3000", "--set", "gas.e=0.7", "--set",
                         "run.warmup=300000", "--set", "run.until_converged=1.5", "--set",
                         "run.collisions=30000", "--set", "data.trajectory=false", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertNotIn("vibrobox: converged", r.stderr)
            self.assertIn("not steady", r.stderr)
            path = os.path.join(tmp, "biparabolic-nsym.h5")
            with h5py.File(path) as f:
                a = f["stats"].attrs
                self.assertEqual(a["steady"], 0)
                self.assertAlmostEqual(a["collisions_per_ball"], 9.9)  # first to last snapshot
                self.assertEqual(a["steady_threshold"], 1.5)  # the scene's until_converged
            r = vibrobox("stats", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("not steady: failed: convergence", r.stdout)
            self.assertIn("9.9 collisions per ball < 50", r.stdout)
            # An elastic gas between static walls, at equilibrium from the start: it stops once
            # steady, long before its cap of 1000 collisions per ball.
            static = os.path.join(SOURCE, "scenes/static.toml")
            r = vibrobox("run", static, "--set", "gas.N=300", "--set", "run.until_converged=1.5",
                         "--set", "run.collisions=300000", "--set", "data.trajectory=false",
                         "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("vibrobox: converged after", r.stderr)
            self.assertIn("collisions per ball (steady: convergence", r.stderr)
            path = os.path.join(tmp, "static.h5")
            with h5py.File(path, "r+") as f:
                a = f["stats"].attrs
                self.assertEqual(a["steady"], 1)
                self.assertEqual(a["steady_checks_held"], 3)
                self.assertLess(a["convergence"], 1.5)
                self.assertGreaterEqual(a["effective_samples"], 100)
                self.assertGreaterEqual(a["collisions_per_ball"], 50)
                self.assertLess(f["run"].attrs["collisions"], 300000 / 2)
            r = vibrobox("stats", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("\nsteady: convergence 1.", r.stdout)
            self.assertRegex(r.stdout, r"\((scatter|trend) of (n|T_plus|T_minus)\) < 1.5")
            self.assertIn("held at 3 of 3 checks", r.stdout)
            # A file of an older vibrobox, without the verdict: unknown, not guessed.
            with h5py.File(path, "r+") as f:
                for name in list(f["stats"].attrs):
                    if name.startswith("steady") or name in ("effective_samples", "collisions_per_ball",
                                                              "convergence_from"):
                        del f["stats"].attrs[name]
            r = vibrobox("stats", path)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("steady: unknown", r.stdout)
            self.assertIn("older vibrobox", r.stdout)

    def test_the_paper_scenes_verdict_names_a_length_that_is_steady(self):
        """fig4.toml as shipped (the paper's 100 collisions per ball) is not steady, says what failed
        and the length that would pass; run at that length, it is steady (issue 28)."""
        import re
        import h5py
        fig4 = os.path.join(SOURCE, "scenes/fig4.toml")
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", fig4, "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            verdict = [line for line in r.stderr.splitlines() if "steady" in line]
            self.assertEqual(len(verdict), 1, r.stderr)
            self.assertIn("not steady: failed: ", verdict[0])
            self.assertIn("effective samples per window < 100", verdict[0].split("; passed:")[0])
            self.assertIn("99.9 collisions per ball >= 50", verdict[0].split("; passed:")[1])
            m = re.search(r"Next: about \S+ collisions per ball .*--set run\.collisions_per_ball=(\d+), or "
                          r"run\.until_converged", verdict[0])
            self.assertIsNotNone(m, verdict[0])
            length = int(m.group(1))
            self.assertGreater(length, 100)
            r = vibrobox("run", fig4, "--out", tmp, "--force", "--set", f"run.collisions_per_ball={length}")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("; steady: convergence", r.stderr)
            with h5py.File(os.path.join(tmp, "fig4.h5")) as f:
                self.assertEqual(f["stats"].attrs["steady"], 1)
                self.assertGreaterEqual(f["stats"].attrs["effective_samples"], 100)
                # The length asked for, after the paper's warm-up of 100 per ball (first to last snapshot).
                self.assertAlmostEqual(f["stats"].attrs["collisions_per_ball"], length - 0.1, places=6)

    def test_images_at_perigee_and_apogee(self):
        scene = '''
name = "pic"
[gas]
N = 300
[run]
collisions = 3000
warmup = 3000
[data]
trajectory = false
[[image]]
size = [320, 240]
[[image]]
name = "late"
times = [500.0]
camera = "oblique"
color = "speed"
'''
        with tempfile.TemporaryDirectory() as tmp:
            path = os.path.join(tmp, "pic.toml")
            with open(path, "w") as f:
                f.write(scene)
            r = vibrobox("run", path, "--out", tmp, env_display=":99")
            self.assertEqual(r.returncode, 0, r.stderr)
            for name in ["pic-perigee.png", "pic-apogee.png", "late-t500.png"]:
                png = os.path.join(tmp, name)
                self.assertTrue(os.path.exists(png), name)
                with open(png, "rb") as f:
                    data = f.read()
                self.assertEqual(data[:8], b"\x89PNG\r\n\x1a\n")
                self.assertIn(b"seed", data)  # the text chunks
            from PIL import Image
            a = Image.open(os.path.join(tmp, "pic-perigee.png"))
            self.assertEqual(a.size, (320, 240))
            b = Image.open(os.path.join(tmp, "pic-apogee.png"))
            self.assertNotEqual(a.tobytes(), b.tobytes())
            # The moments drawn (text chunks): perigee at phase 0 with the wall at s = -b, apogee
            # at the saw-tooth's 1/2 with s = +b, the given time at t = 500.
            period = 4.0
            for png, phase, offset in ((a, 0.0, -1.0), (b, 0.5, 1.0)):
                t = float(png.text["time"])
                self.assertAlmostEqual(float(png.text["phase"]) % 1.0, phase, delta=1e-9)
                self.assertAlmostEqual(float(png.text["wall_offset"]), offset, delta=1e-9)
                self.assertAlmostEqual((t / period) % 1.0, phase, delta=1e-9)
            self.assertLess(float(a.text["time"]), float(b.text["time"]))
            self.assertLess(float(b.text["time"]) - float(a.text["time"]), period)
            late = Image.open(os.path.join(tmp, "late-t500.png"))
            self.assertAlmostEqual(float(late.text["time"]), 500.0, delta=1e-9)
            # No image: no GL context, and the log says so.
            r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", tmp,
                         "--set", "run.collisions=1000", "--set", "run.warmup=0")
            self.assertIn("no OpenGL context", r.stderr)

    def test_requests_that_would_exhaust_the_machine_are_refused_before_work(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene, "--out", tmp, "--set", "gas.N=20000", "--set", "run.collisions=1000000000000",
                         "--set", "run.snapshot_every=1")
            self.assertEqual(r.returncode, 1)
            self.assertIn("the trajectory would need about", r.stderr)
            self.assertIn("GiB", r.stderr)
            r = vibrobox("run", scene, "--out", tmp, "--set", "gas.N=20000", "--set", "run.collisions=1000000000000",
                         "--set", "run.snapshot_every=1", "--set", "data.trajectory=false")
            self.assertEqual(r.returncode, 1)
            self.assertIn("its statistics would hold about", r.stderr)
            self.assertEqual(os.listdir(tmp), [])  # nothing started

    def test_snapshots_locked_to_the_drive_are_warned_about(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        locked = ["--set", "run.sampling=time", "--set", "run.snapshot_dt=0.4"]
        r = vibrobox("check", scene, *locked)
        self.assertEqual(r.returncode, 0, r.stderr)  # a warning, not an error
        self.assertIn("ok", r.stdout)
        self.assertIn("vibrobox: warning: --set run.snapshot_dt=0.4: run.snapshot_dt = 0.4", r.stderr)
        self.assertIn("1/10 of the drive period T = 4", r.stderr)
        self.assertIn("only 10 phases", r.stderr)
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene, *locked, "--set", "run.collisions=2000", "--set", "run.warmup=0",
                         "--set", "data.trajectory=false", "--out", tmp)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("vibrobox: warning:", r.stderr)
            self.assertIn("only 10 phases", r.stderr)
        # The default spacing: no warning.
        r = vibrobox("check", scene, "--set", "run.sampling=time")
        self.assertEqual(r.returncode, 0, r.stderr)
        self.assertEqual(r.stderr, "")

    def test_single_ball_runs_on_time(self):
        scene = os.path.join(SOURCE, "tests/data/minimal.toml")
        with tempfile.TemporaryDirectory() as tmp:
            r = vibrobox("run", scene, "--set", "gas.N=1", "--set", "run.sampling=time",
                         "--set", "run.collisions=0", "--set", "run.time=40", "--set",
                         "run.warmup=0", "--out", tmp, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertTrue(os.path.exists(os.path.join(tmp, "default.h5")))


def read(path):
    with open(path) as f:
        return f.read()


def circular(a, b):
    d = abs(a - b) % 1.0
    return min(d, 1.0 - d)


class Thumbs(unittest.TestCase):
    """`vibrobox thumbs`: --set as `run` takes it; --phase on a data file picks the snapshot nearest
    that phase (within 0.05 of a period, the latest of the near-equal ones), says its phase, and
    skips a file with none that near."""

    TOLERANCE = 0.05

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.tmp.name
        sawtooth = os.path.join(SOURCE, "scenes/sawtooth.toml")
        # ST Nsym (apogee at phase 0.25, not 1/2), snapshots by collisions: 300 at spread phases.
        r = vibrobox("run", sawtooth, "--out", os.path.join(d, "nsym"), "--quiet", "--set", "gas.N=300",
                     "--set", "drive.asymmetry=0.25", "--set", "run.collisions=9000", "--set", "run.warmup=3000")
        assert r.returncode == 0, r.stderr
        cls.nsym = os.path.join(d, "nsym", "sawtooth.h5")
        # Stroboscopic snapshots (one a period, each at perigee, from t = 0: no warm-up): none near
        # apogee.
        r = vibrobox("run", sawtooth, "--out", os.path.join(d, "strobe"), "--quiet", "--set", "gas.N=300",
                     "--set", "run.sampling=time", "--set", "run.snapshot_dt=4", "--set", "run.time=40",
                     "--set", "run.warmup=0")
        assert r.returncode == 0, r.stderr
        cls.strobe = os.path.join(d, "strobe", "sawtooth.h5")
        r = vibrobox("run", os.path.join(SOURCE, "scenes/thermal.toml"), "--out", os.path.join(d, "thermal"), "--quiet",
                     "--set", "gas.N=300", "--set", "run.collisions=3000")
        assert r.returncode == 0, r.stderr
        cls.thermal = os.path.join(d, "thermal", "thermal.h5")

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def thumb(self, out, name):
        from PIL import Image
        with Image.open(os.path.join(out, name)) as im:
            return dict(im.text)

    def test_quiet_silences_thumbs_and_without_it_each_file_and_the_summary_are_reported(self):
        with tempfile.TemporaryDirectory() as d:
            sheet = os.path.join(d, "s.png")
            r = vibrobox("thumbs", self.nsym, self.thermal, "--out", os.path.join(d, "q"), "--sheet", sheet,
                         "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertEqual(r.stderr, "")
            self.assertEqual(len(os.listdir(os.path.join(d, "q"))), 2)
            r = vibrobox("thumbs", self.nsym, self.thermal, "--out", os.path.join(d, "l"), "--sheet", sheet,
                         "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("contact sheet " + sheet, r.stderr)
            self.assertRegex(r.stderr, r"vibrobox thumbs: 2 of 2 written to .*/l in [0-9.]+ s\n")

    def test_files_that_cannot_be_drawn_are_skipped_each_named_once_and_the_rest_drawn(self):
        with tempfile.TemporaryDirectory() as d:
            broken, missing = os.path.join(d, "broken.h5"), os.path.join(d, "missing.toml")
            with open(broken, "w") as f:
                f.write("not an HDF5 file")
            r = vibrobox("thumbs", broken, missing, self.thermal, "--out", os.path.join(d, "t"))
            self.assertEqual(r.returncode, 1, r.stderr)
            for name in (broken, missing):
                lines = [line for line in r.stderr.splitlines() if line.endswith("(skipped)") and name in line]
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertEqual(lines[0].count(name), 1, lines[0])
                self.assertTrue(lines[0].startswith("vibrobox thumbs: " + name + ": "), lines[0])
            drawn = os.listdir(os.path.join(d, "t"))
            self.assertEqual(len(drawn), 1, drawn)
            self.assertTrue(drawn[0].endswith("thermal.h5.png"), drawn)
            self.assertIn("1 of 3 written", r.stderr)

    def test_set_is_taken_as_run_takes_it(self):
        scene = os.path.join(SOURCE, "scenes/sawtooth.toml")
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("thumbs", "sawtooth.toml", "--set", "run.warmup=2000", "--set", "gas.N=300", "--out", d,
                         "--size", "160x90", cwd=os.path.dirname(scene))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("perigee, phase 0.000", r.stderr)
            self.assertIn("after 2000 warm-up collisions", r.stderr)
            text = self.thumb(d, "sawtooth.toml.png")
            self.assertGreater(float(text["time"]), 0.0)  # warmed up: not the gas as it starts
            self.assertAlmostEqual(circular(float(text["phase"]), 0.0), 0.0, delta=1e-9)
            # By default the automatic warm-up; without one the thumbnail says so.
            r = vibrobox("thumbs", scene, "--set", "gas.N=300", "--out", d, "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertRegex(r.stderr, r"after [1-9][0-9]* warm-up collisions")
            r = vibrobox("thumbs", scene, "--set", "gas.N=300", "--set", "run.warmup=0", "--out", d, "--force",
                         "--sheet", os.path.join(d, "s.png"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("after 0 warm-up collisions (none: the gas as it starts; --set run.warmup=N", r.stderr)
            self.assertIn("t = 0 (no warm-up)", read(os.path.join(d, "s.html")))
        # A refused --set refuses the command before anything is drawn (exit 2, as `run`), naming
        # the scene and the --set; so does one that does not apply to one of the scenes.
        thermal = os.path.join(SOURCE, "scenes/thermal.toml")
        for sets, named in ((["gas.N=abc"], scene), (["bogus.key=1"], scene),
                            (["run.warmup=-1"], scene), (["drive.asymmetry=0.25"], thermal)):
            with tempfile.TemporaryDirectory() as d:
                out = os.path.join(d, "thumbs")
                args = [a for s in sets for a in ("--set", s)]
                r = vibrobox("thumbs", scene, thermal, *args, "--out", out)
                self.assertEqual(r.returncode, 2, (sets, r.stderr))
                self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
                self.assertIn(named + ": --set " + sets[0] + ":", r.stderr)
                self.assertFalse(os.path.exists(out), sets)
                run = vibrobox("check", named, *args)
                self.assertEqual(run.returncode, 2)
                self.assertIn(run.stderr.strip()[len("vibrobox: "):], r.stderr)  # the same message as check's
        # Only data files: nothing to set.
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("thumbs", self.nsym, "--set", "gas.N=3", "--out", d)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn("--set applies to scenes", r.stderr)

    def test_phase_on_a_data_file_picks_the_snapshot_nearest_it(self):
        import h5py
        with h5py.File(self.nsym, "r") as f:
            phases = f["observables/drive_phase/value"][()]
            times = f["particles/all/position/time"][()]
            apogee = float(f["parameters"].attrs["drive.asymmetry"])
        self.assertEqual(apogee, 0.25)
        for asked, target in (("apogee", apogee), ("perigee", 0.0)):
            with tempfile.TemporaryDirectory() as d:
                r = vibrobox("thumbs", self.nsym, "--phase", asked, "--out", d, "--sheet", os.path.join(d, "s.png"))
                self.assertEqual(r.returncode, 0, r.stderr)
                text = self.thumb(d, [n for n in os.listdir(d) if n.endswith(".h5.png")][0])
                k = int(text["snapshot"])
                # The phase drawn is the file's own at that snapshot, within the tolerance of the
                # asked one, and the latest of those within 0.01 of the nearest.
                self.assertEqual(float(text["phase"]), phases[k])
                self.assertEqual(float(text["time"]), times[k])
                distances = [circular(p, target) for p in phases]
                self.assertLessEqual(distances[k], self.TOLERANCE)
                self.assertLessEqual(distances[k], min(distances) + 0.01 + 1e-12)
                self.assertTrue(all(x > min(distances) + 0.01 for x in distances[k + 1:]), asked)
                self.assertLess(k, len(phases) - 1)  # not merely the last snapshot
                said = "%s, phase %.3f" % (asked, phases[k] if phases[k] < 0.9995 else 0.0)
                self.assertIn(said, r.stderr)
                self.assertIn("(snapshot %d of %d)" % (k + 1, len(phases)), r.stderr)
                html = read(os.path.join(d, "s.html"))
                self.assertIn("%s, phase %.2f, t = " % (asked, phases[k] if phases[k] < 0.995 else 0.0), html)
        # Without --phase: the last snapshot, its phase said.
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("thumbs", self.nsym, "--out", d)
            self.assertEqual(r.returncode, 0, r.stderr)
            text = self.thumb(d, os.listdir(d)[0])
            self.assertEqual(int(text["snapshot"]), len(phases) - 1)
            self.assertIn("last snapshot, phase %.3f" % phases[-1], r.stderr)

    def test_no_snapshot_near_the_phase_skips_the_file_saying_the_nearest(self):
        import h5py
        with h5py.File(self.strobe, "r") as f:
            phases = f["observables/drive_phase/value"][()]
        self.assertTrue(all(circular(p, 0.5) > self.TOLERANCE for p in phases))
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("thumbs", self.strobe, self.nsym, "--phase", "apogee", "--out", d)
            self.assertEqual(r.returncode, 1, r.stderr)  # a broken input: skipped, the others drawn
            self.assertEqual(len(os.listdir(d)), 1)
            self.assertIn(self.strobe + ": --phase apogee: no snapshot within 0.05 of a period of apogee (phase 0.5)",
                          r.stderr)
            self.assertIn("the nearest is snapshot 1 of %d, at phase 0.000" % len(phases), r.stderr)
            self.assertIn("leave --phase out to draw the last snapshot", r.stderr)
            self.assertIn("1 of 2 written", r.stderr)
            # At perigee it has them all: the latest is drawn.
            r = vibrobox("thumbs", self.strobe, "--phase", "perigee", "--out", d, "--force")
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("(snapshot %d of %d)" % (len(phases), len(phases)), r.stderr)

    def test_walls_without_a_phase_draw_the_last_snapshot_and_say_so(self):
        import h5py
        with h5py.File(self.thermal, "r") as f:
            count = f["particles/all/position/value"].shape[0]
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("thumbs", self.thermal, "--phase", "apogee", "--out", d, "--sheet", os.path.join(d, "s.png"))
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertIn("last snapshot (--phase apogee: thermal walls have no drive phase)", r.stderr)
            text = self.thumb(d, [n for n in os.listdir(d) if n.endswith(".h5.png")][0])
            self.assertEqual(int(text["snapshot"]), count - 1)
            self.assertIn("last snapshot, no phase, t = ", read(os.path.join(d, "s.html")))

    def test_after_run_counts_the_phases_from_the_runs_end_and_leaves_the_times_where_they_are(self):
        """after = "run" draws an image's phases past the end of every cell's run; its times stay
        at the simulated times they name, inside the run."""
        from PIL import Image
        import h5py
        with tempfile.TemporaryDirectory() as d:
            scene = os.path.join(d, "after.toml")
            with open(scene, "w") as f:
                f.write('name = "after"\n[gas]\nN = 200\n[run]\nwarmup = 0\ncollisions = 4000\n[data]\n'
                        'trajectory = true\n[[image]]\nname = "shot"\nphases = ["perigee"]\ntimes = [12.0]\n'
                        'after = "run"\nsize = [96, 64]\n')
            r = vibrobox("run", scene, "--out", d, "--quiet")
            self.assertEqual(r.returncode, 0, r.stderr)
            with h5py.File(os.path.join(d, "after.h5"), "r") as f:
                end = float(f["particles/all/position/time"][-1])
            self.assertGreater(end, 12.0)
            times = {}
            for png in glob.glob(os.path.join(d, "shot-*.png")):
                with Image.open(png) as im:
                    times[os.path.basename(png)] = float(im.text["time"])
            self.assertEqual(sorted(times), ["shot-perigee.png", "shot-t12.png"], times)
            self.assertEqual(times["shot-t12.png"], 12.0)
            self.assertGreaterEqual(times["shot-perigee.png"], end)

    def test_a_thumbnail_is_the_picture_the_run_draws_of_the_same_moment(self):
        """A scene's thumbnail is the picture its own [[image]] draws at the first perigee after
        the warm-up, and a data file's that of its run's image at the snapshot's time, pixel for
        pixel, with the look of a thumbnail (no labels, legend or overlay): smooth and rough (the
        marking), in the paper's cell and in one that is not square."""
        from PIL import Image
        import numpy as np
        look = 'size = [480, 360]\nlabels = false\nlegend = false\noverlay = false\n'
        cases = {"smooth": "", "rough": "beta = 0.5\n"}
        cells = {"smooth": "", "rough": "[cell]\nsize = [16, 24, 48]\n"}

        def pixels(path):
            with Image.open(path) as im:
                return np.asarray(im.convert("RGB"))

        for name, rough in cases.items():
            with self.subTest(gas=name), tempfile.TemporaryDirectory() as d:
                scene = os.path.join(d, "warm.toml")
                with open(scene, "w") as f:
                    f.write('name = "warm"\n[gas]\nN = 200\nseed = 4\n' + rough + '[run]\nwarmup = 1000\n'
                            'collisions = 500\n' + cells[name] + '[[image]]\nname = "shot"\nphases = ["perigee"]\n' + look)
                r = vibrobox("run", scene, "--out", os.path.join(d, "run"), "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                r = vibrobox("thumbs", scene, "--size", "480x360", "--out", os.path.join(d, "t1"), "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                (thumb,) = os.listdir(os.path.join(d, "t1"))
                self.assertTrue(np.array_equal(pixels(os.path.join(d, "t1", thumb)),
                                               pixels(os.path.join(d, "run", "shot-perigee.png"))), "a scene's thumbnail")
                stored = os.path.join(d, "stored.toml")
                with open(stored, "w") as f:
                    f.write('name = "stored"\n[gas]\nN = 200\nseed = 4\n' + rough + '[run]\nwarmup = 0\ntime = 40.0\n'
                            'sampling = "time"\nsnapshot_dt = 4.0\n' + cells[name] + '[data]\ntrajectory = true\n'
                            '[[image]]\nname = "shot"\ntimes = [40.0]\n' + look)
                r = vibrobox("run", stored, "--out", os.path.join(d, "run2"), "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                r = vibrobox("thumbs", os.path.join(d, "run2", "stored.h5"), "--size", "480x360", "--out",
                             os.path.join(d, "t2"), "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                (thumb,) = os.listdir(os.path.join(d, "t2"))
                self.assertTrue(np.array_equal(pixels(os.path.join(d, "t2", thumb)),
                                               pixels(os.path.join(d, "run2", "shot-t40.png"))), "a data file's thumbnail")

    def test_a_data_file_is_drawn_as_stored_every_box_edge_and_a_rough_gas_orientations(self):
        """The thumbnail of a data file draws the stored snapshot: each edge of a cell that is not
        square, and a rough gas's stored orientations (its marking), change the picture when
        changed in the file."""
        import shutil
        import h5py
        from PIL import Image
        with tempfile.TemporaryDirectory() as d:
            r = vibrobox("run", os.path.join(SOURCE, "scenes/sawtooth.toml"), "--out", d, "--quiet",
                         "--set", "gas.N=200", "--set", "cell.size=[16, 24, 48]", "--set", "gas.beta=0.5",
                         "--set", "run.collisions=2000", "--set", "run.warmup=1000")
            self.assertEqual(r.returncode, 0, r.stderr)
            stored = os.path.join(d, "sawtooth.h5")

            def drawn(path, name):
                out = os.path.join(d, name)
                r = vibrobox("thumbs", path, "--out", out, "--size", "960x720", "--quiet")
                self.assertEqual(r.returncode, 0, r.stderr)
                (png,) = os.listdir(out)
                with Image.open(os.path.join(out, png)) as im:
                    return im.convert("RGB").tobytes()

            def changed(name, edit):
                path = os.path.join(d, name + ".h5")
                shutil.copy(stored, path)
                with h5py.File(path, "r+") as f:
                    edit(f)
                return drawn(path, name)

            reference = drawn(stored, "as-stored")
            self.assertTrue(drawn(stored, "again") == reference)  # the same file, the same pixels
            with h5py.File(stored, "r") as f:
                self.assertEqual(list(f["particles/all/box/edges/value"][-1]), [16.0, 24.0, 48.0])
            for k in range(3):
                def longer(f, k=k):
                    edges = f["particles/all/box/edges/value"]
                    e = edges[...]
                    e[:, k] *= 1.25
                    edges[...] = e
                self.assertTrue(changed("edge%d" % k, longer) != reference, "edge %d not drawn from the file" % k)

            def turned(f):
                q = f["particles/all/orientation/value"]
                t = q[...]
                t[..., [0, 1, 2, 3]] = t[..., [1, 0, 3, 2]]  # each ball turned half a turn about x
                q[...] = t
            self.assertTrue(changed("turned", turned) != reference, "the orientations not drawn from the file")


class WrongInvocations(unittest.TestCase):
    """What users get wrong, each once: a usage error exits 2, a run-time one 1; either way one
    line on stderr that starts with `vibrobox:` and names the option, key or file, with what to do
    (the allowed values, the nearest name, the command to run)."""

    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.data = os.path.join(cls.tmp.name, "run", "default.h5")
        r = vibrobox("run", os.path.join(SOURCE, "tests/data/minimal.toml"), "--out", os.path.join(cls.tmp.name, "run"),
                     "--quiet", "--set", "gas.N=300", "--set", "run.collisions=3000", "--set", "run.warmup=1000")
        assert r.returncode == 0, r.stderr

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def table(self):
        scenes = os.path.join(SOURCE, "scenes")
        fig4, data, out = os.path.join(scenes, "fig4.toml"), self.data, os.path.join(self.tmp.name, "new")
        study = os.path.join(scenes, "paper-study.toml")
        fig = ["plot", data, "--figure", "fig4a", "--out", out]
        return [
            # (arguments, exit code, what the message must name)
            (fig + ["--format", "jpg"], 2, ["--format", "jpg", "png", "vibrobox plot --help"]),
            (fig + ["--style", "Column"], 2, ["--style", "Column", "column"]),
            (fig + ["--width", "100in", "--dpi", "1200"], 2, ["--width 100in", "--dpi 1200", "120000", "lower --dpi"]),
            (fig + ["--width", "3parsecs"], 2, ["--width 3parsecs", "in, cm, mm or pt"]),
            (fig + ["--dpi", "5000"], 2, ["--dpi", "5000", "[30, 1200]"]),
            (fig + ["--dpi", "abc"], 2, ["--dpi", "abc is not a number"]),
            (fig + ["--font-size", "2"], 2, ["--font-size", "[4, 72]"]),
            (fig + ["--format", "pdf", "--dpi", "300"], 2, ["--dpi", "png and mp4"]),
            (fig + ["--format", "mp4"], 1, ["--format mp4", "phase_pdf_vz"]),
            (fig + ["--ylim", "0:1"], 2, ["--ylim 0:1", "logarithmic", "> 0"]),
            (fig + ["--xlim", "5:1"], 2, ["--xlim 5:1", "A < B"]),
            (fig + ["--xlim", "-3to5"], 2, ["--xlim -3to5", "A:B"]),
            (["plot", data, "--figure", "profiles", "--ylim", "0:9", "--out", out], 2,
             ["--ylim 0:9", "profiles", "different quantities", "x range"]),
            (["check", fig4, "--set", "plot.3.ylim=-1:1"], 2, ["plot.3.ylim", "-1:1", "logarithmic"]),
            (["check", fig4, "--set", "plot.3.xlim=3"], 2, ["plot.3.xlim", "expected a string"]),
            (["check", fig4, "--set", "image.0.size=[640,480]"], 2, ["--set image.0.size", "counts from 1", "image.1"]),
            (["check", fig4, "--set", "plot.9.format=pdf"], 2, ["--set plot.9.format", "has 6 tables, not 9", "plot.7 adds one"]),
            (["plot", data, "--figure", "nope"], 2, ["--figure nope", "fig4a"]),
            (["plot", data, "--figure", "fig6", "--out", out], 1, ["fig6", "takes 2 data files"]),
            (["plot", data], 2, ["--figure is required"]),
            (["plot", fig4, "--figure", "fig4a"], 1, [fig4, "is a scene", "vibrobox run " + fig4]),
            (["plot", data + "5", "--figure", "fig4a"], 1, [data + "5", "no such file", "did you mean " + data]),
            (["stats", fig4], 1, [fig4, "is a scene", "vibrobox run " + fig4]),
            (["stats", os.path.join(self.tmp.name, "run", "Default.h5")], 1, ["no such file", "did you mean " + data]),
            (["stats", self.tmp.name], 1, [self.tmp.name, "a folder, not a data file"]),
            (["stats", data, "--frobnicate"], 2, ["--frobnicate", "vibrobox stats --help"]),
            (["run", os.path.join(scenes, "fig4toml")], 2, ["fig4toml: no such file", "did you mean " + fig4]),
            (["run", os.path.join(scenes, "Fig4.toml")], 2, ["Fig4.toml: no such file", "did you mean " + fig4]),
            (["run", os.path.join(self.tmp.name, "nowhere", "fig4.toml")], 2, ["no such file", "no folder"]),
            (["run", fig4, "--out", fig4], 2, ["--out " + fig4, "a file, not a folder"]),
            (["run", study], 2, [study, "vibrobox sweep"]),
            (["run"], 2, ["scene is required", "vibrobox run --help"]),
            (["bogus"], 2, ["bogus: no such command", "run, check"]),
            (["rnu", fig4], 2, ["rnu: no such command", "did you mean run?"]),
            (["check", fig4, "--set", "gas.e"], 2, ["--set gas.e", "KEY=VALUE"]),
            (["check", fig4, "--set", "gas.N=30000"], 2, ["gas.N = 30000", "[1, 21299]", "cell.size = [20, 20, 60]"]),
            (["check", fig4, "--set", "run.collisions=-5"], 2, ["run.collisions = -5", "integer ≥ 0"]),
            (["check", fig4, "--set", "gas.bogus=1"], 2, ["gas.bogus", "unknown key"]),
            (["check", fig4, "--set", "drive.law=sinus"], 2, ["drive.law", "sinus", 'did you mean "sine"']),
            (["check", study, "--set", "gas.N=5"], 2, ["--set", "sweep files"]),
            (["check", os.path.join(SOURCE, "tests/data")], 2, ["a folder, not a scene file"]),
            (["sweep", os.path.join(scenes, "paper-study")], 2, ["paper-study: no such file", "did you mean " + study]),
            (["sweep", fig4], 2, [fig4, "base"]),
            (["sweep", study, "--jobs", "0"], 2, ["--jobs", "0", "vibrobox sweep --help"]),
            (["sweep", study, "--out", fig4], 2, ["--out " + fig4, "a file, not a folder"]),
            (["thumbs", fig4, "--size", "10x10", "--out", out], 2, ["--size 10x10", "[16, 16384]"]),
            (["thumbs", fig4, "--phase", "noon"], 2, ["--phase", "noon", "perigee"]),
            (["thumbs", fig4, "--out", fig4], 2, ["--out " + fig4, "a file, not a folder"]),
            (["render", data, "--set", "gas.N=5"], 2, ["--set gas.N=5", "image., movie. and render. keys"]),
            (["render", data, "--from", "soon"], 2, ["--from soon", "drive periods"]),
            (["render", data, "--image", "--preview", "2"], 2, ["--preview", "not to --image"]),
            (["render", data, "--movie", "--image"], 2, ["--image", "--movie", "vibrobox render --help"]),
            (["render", data, "--out", fig4], 2, ["--out " + fig4, "a file, not a folder"]),
            (["render", data + "5"], 1, [data + "5", "no such file", "did you mean " + data]),
            (["render", fig4], 1, [fig4, "is a scene", "vibrobox run " + fig4]),
            (["render", data, "--set", "movie.1.duration=900"], 1, ["asks 27000 frames", "movie.1.duration", "--to"]),
        ]

    def test_each_wrong_invocation_exits_2_or_1_with_one_line_that_names_what_to_change(self):
        table = self.table()
        self.assertGreaterEqual(len(table), 25)
        for args, code, named in table:
            with self.subTest(args=" ".join(args)):
                r = vibrobox(*args)
                self.assertEqual(r.returncode, code, r.stderr)
                lines = [line for line in r.stderr.splitlines() if not line.startswith("vibrobox: rendering ")]
                self.assertEqual(len(lines), 1, r.stderr)
                self.assertTrue(lines[0].startswith("vibrobox: "), lines[0])
                for word in named:
                    self.assertIn(word, lines[0])
                self.assertFalse(os.path.exists(os.path.join(self.tmp.name, "new")), "a refused command wrote")


if __name__ == "__main__":
    unittest.main()
