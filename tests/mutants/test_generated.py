"""The generated mutants' machinery (scripts/mutant_sites.py, scripts/mutant_schemata.py) on a small
hand-written C++ program: the sites of every kind are found, none in a constant expression; each
mutant switched on at run time in the one schemata build behaves as the same mutant written into
the source by hand and compiled alone; the trace names exactly the mutants on the lines that ran.

Run by CTest with Debian's /usr/bin/python3 (python3-clang-14).
"""
import json
import os
import subprocess
import sys
import tempfile
import unittest

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "scripts"))
import mutant_schemata  # noqa: E402
import mutant_sites  # noqa: E402

TOY = r"""#include <cstdio>
#include <cstdlib>

constexpr int twice(int n) { return 2 * n; }  // a constant expression: no mutant here
static_assert(twice(3) == 6);

int steps(int a, int b) {
  int s = 0;
  for (int i = 0; i < a; ++i) s += b * 2 - i;
  if (s > 10 && b != 3) return s / 2;
  return -s;
}

double shape(double x, bool flip) {
  double y = x < 0.5 ? 1.5 * x : x - 0.25;
  if (!flip || y >= 1.0) y *= 3.0;
  return y;
}

int never_called(int q) { return q + 7; }

int main(int argc, char** argv) {
  for (int a = 0; a < 6; ++a)
    for (int b = 1; b < 5; ++b) std::printf("%d %d %d\n", a, b, steps(a, b));
  for (int k = 0; k < 8; ++k) std::printf("%.17g %.17g\n", shape(0.2 * k, false), shape(0.2 * k, true));
  if (argc > 5) std::printf("%d\n", never_called(std::atoi(argv[1])));
  const char* names[3] = {"a", "b", "c"};  // the bound is a constant expression: no mutant of it
  std::printf("%s\n", names[argc % 3]);
  return 0;
}
"""


def compile_and_run(folder, name, text, env=None):
    src = os.path.join(folder, name + ".cpp")
    with open(src, "w") as f:
        f.write(text)
    exe = os.path.join(folder, name)
    subprocess.run(["g++", "-std=c++20", "-O0", "-o", exe, src], check=True, capture_output=True)
    return subprocess.run([exe], capture_output=True, text=True, env=env, timeout=20).stdout


class GeneratedMutants(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        root = os.path.realpath(cls.tmp.name)
        os.makedirs(os.path.join(root, "src"))
        cls.path = os.path.join(root, "src", "toy.cpp")
        with open(cls.path, "w") as f:
            f.write(TOY)
        with open(os.path.join(root, "compile_commands.json"), "w") as f:
            json.dump([{"directory": root, "file": cls.path,
                        "command": f"g++ -std=c++20 -o toy.o -c {cls.path}"}], f)
        cls.root = root
        cls.mutants = mutant_sites.generate(root, root, ["src"])
        for i, m in enumerate(cls.mutants):
            m["id"] = i

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def line_of(self, m):
        return TOY.split("\n")[m["line"] - 1]

    def test_every_kind_is_found_and_none_in_a_constant_expression(self):
        kinds = {m["kind"] for m in self.mutants}
        self.assertEqual(kinds, {"aor", "cor", "ror", "lcr", "crp", "neg", "sgn"})
        for m in self.mutants:
            self.assertNotIn("constexpr", self.line_of(m), m["name"])
            self.assertNotIn("static_assert", self.line_of(m), m["name"])
            self.assertFalse("names[3]" in self.line_of(m) and m["from"] == "3", m["name"])
        # Each operator of steps() and shape() by hand: the comparisons, both logical operators,
        # the compound assignments and the unary minus.
        changes = {(m["line"], m["from"], m["to"]) for m in self.mutants}
        for expected in [(9, "<", "<="), (10, ">", ">="), (10, "!=", "=="), (10, "&&", "||"), (16, "||", "&&"),
                         (9, "+=", "-="), (16, "*=", "/="), (11, "-", "+"), (10, "/", "*"), (15, "1.5", "3.0"),
                         (16, "!", ""), (15, "cond", "!cond"), (10, "cond", "!cond"), (9, "2", "3"), (9, "2", "1")]:
            self.assertIn(expected, changes)

    def test_each_switched_mutant_behaves_as_the_mutant_written_by_hand(self):
        header = os.path.join(self.root, "vb_mutant.h")
        mutant_schemata.write_header(header)
        schemata = mutant_schemata.File(TOY, self.mutants).rewritten(header)
        folder = self.root
        original = compile_and_run(folder, "original", TOY)
        self.assertEqual(compile_and_run(folder, "schemata", schemata, dict(os.environ, VB_MUTANT="-1")), original)
        exe = os.path.join(folder, "schemata")
        differ = 0
        for m in self.mutants:
            with self.subTest(mutant=m["name"]):
                by_hand = compile_and_run(folder, "by_hand", mutant_schemata.plain(TOY, m))
                switched = subprocess.run([exe], capture_output=True, text=True, timeout=20,
                                          env=dict(os.environ, VB_MUTANT=str(m["id"]))).stdout
                self.assertEqual(switched, by_hand)
                differ += by_hand != original
        self.assertGreater(differ, len(self.mutants) // 2)  # most of them change what the program prints

    def test_the_trace_names_the_mutants_on_the_lines_that_ran(self):
        header = os.path.join(self.root, "vb_mutant.h")
        mutant_schemata.write_header(header)
        compile_and_run(self.root, "traced", mutant_schemata.File(TOY, self.mutants).rewritten(header))
        trace = os.path.join(self.root, "trace")
        subprocess.run([os.path.join(self.root, "traced")], check=True, capture_output=True,
                       env=dict(os.environ, VB_MUTANT_TRACE=trace))
        with open(trace) as f:
            seen = [int(x) for x in f.read().split()]
        self.assertEqual(len(seen), len(set(seen)), "an id traced twice")
        never = {m["id"] for m in self.mutants if self.line_of(m).startswith("int never_called")}
        self.assertTrue(never)
        self.assertFalse(never & set(seen), "a mutant of a function never called was traced")
        ran = {m["id"] for m in self.mutants if m["line"] in (9, 10, 15, 16)}
        self.assertTrue(ran <= set(seen), "a mutant on a line that ran was not traced")

    def test_a_compiler_error_is_blamed_on_the_mutants_of_its_line(self):
        path = os.path.join(self.root, "blame.cpp")
        with open(path, "w") as f:
            f.write("int a = (vbm::on(4) ? (x) : (vbm::on(9) ? (y) : (z)));\n  more text\nint b = 0;\n")
        self.assertEqual(mutant_schemata.blame(path, 1), {4, 9})
        self.assertEqual(mutant_schemata.blame(path, 2), {4, 9})  # a span carried over lines
        self.assertEqual(mutant_schemata.blame(path, 3), {4, 9})


class Judging(unittest.TestCase):
    """The judge's pieces that need no build: a test run's outcome (a pass, a failure, a kill by
    time told apart) and a Python test file's methods listed as units, each run alone."""

    def test_a_run_passes_fails_or_runs_past_its_time_and_says_which(self):
        import mutants_generated
        with tempfile.TemporaryFile() as log:
            ok = mutants_generated.run(["true"], "/", dict(os.environ), 10, log)
            failed = mutants_generated.run(["false"], "/", dict(os.environ), 10, log)
            slow = mutants_generated.run(["sleep", "20"], "/", dict(os.environ), 0.5, log)
            crashed = mutants_generated.run(["sh", "-c", "kill -SEGV $$"], "/", dict(os.environ), 10, log)
        self.assertTrue(ok)
        self.assertEqual((bool(failed), failed.why), (False, "failed"))
        self.assertEqual((bool(slow), slow.why), (False, "past 0 s"))
        self.assertEqual((bool(crashed), crashed.why), (False, "signal 11"))

    def test_a_test_files_methods_are_listed_and_each_runs_alone(self):
        import mutants_generated
        with tempfile.TemporaryDirectory() as d:
            script = os.path.join(d, "test_toy.py")
            with open(script, "w") as f:
                f.write("import os, unittest\n"
                        "class A(unittest.TestCase):\n"
                        "    def test_one(self): open(os.environ['MARK'], 'a').write('one ')\n"
                        "    def test_two(self): self.fail('two')\n"
                        "class B(A):\n"
                        "    def test_three(self): pass\n"
                        "if __name__ == '__main__':\n"
                        "    unittest.main()\n")
            mark = os.path.join(d, "mark")
            env = dict(os.environ, MARK=mark)
            listed = subprocess.run([sys.executable, "-c", mutants_generated.LIST_METHODS, script], cwd=d, env=env,
                                    capture_output=True, text=True, check=True).stdout.split()
            self.assertEqual(listed, ["A.test_one", "A.test_two", "B.test_one", "B.test_three", "B.test_two"])
            self.assertFalse(os.path.exists(mark), "listing ran a test")
            one = subprocess.run([sys.executable, script, "-f", "A.test_one"], cwd=d, env=env, capture_output=True)
            self.assertEqual(one.returncode, 0)
            self.assertEqual(open(mark).read(), "one ")
            both = subprocess.run([sys.executable, script, "-f", "A.test_two", "A.test_one"], cwd=d, env=env,
                                  capture_output=True)
            self.assertNotEqual(both.returncode, 0)
            self.assertEqual(open(mark).read(), "one ", "-f did not stop at the first failure")


if __name__ == "__main__":
    unittest.main()
