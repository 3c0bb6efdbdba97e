"""The docs a clone has: every recipe of docs/recipes.md runs as written and makes what it says; the
README and the docs point only at files inside the repository.

Run by CTest with Debian's /usr/bin/python3; VIBROBOX names the binary, SOURCE the source tree.
"""
import glob
import os
import re
import subprocess
import sys
import tempfile
import unittest

VIBROBOX = os.environ["VIBROBOX"]
SOURCE = os.environ["SOURCE"]
DOCS = ["README.md", "scenes/README.md", "bench/RESULTS.md"] + sorted(
    os.path.relpath(p, SOURCE) for p in glob.glob(os.path.join(SOURCE, "docs/*.md")))


def read(path):
    with open(os.path.join(SOURCE, path)) as f:
        return f.read()


def recipes():
    """(title, commands, files it makes) for each ```sh block of docs/recipes.md."""
    text = read("docs/recipes.md")
    out = []
    for m in re.finditer(r"^## (.+?)$(.*?)(?=^## |\Z)", text, re.S | re.M):
        for block in re.findall(r"```sh\n(.*?)```", m.group(2), re.S):
            makes = [f for line in block.splitlines() if line.startswith("# makes:") for f in line[8:].split()]
            out.append((m.group(1).strip(), block, makes))
    return out


class Docs(unittest.TestCase):
    def test_every_recipe_runs_and_makes_its_files(self):
        found = recipes()
        self.assertGreaterEqual(len(found), 5)
        with tempfile.TemporaryDirectory() as tmp:
            # The repository's root as the recipes see it: build/vibrobox and the scenes.
            os.makedirs(os.path.join(tmp, "build"))
            os.symlink(VIBROBOX, os.path.join(tmp, "build", "vibrobox"))
            os.symlink(os.path.join(SOURCE, "scenes"), os.path.join(tmp, "scenes"))
            for title, block, makes in found:
                with self.subTest(recipe=title):
                    self.assertTrue(makes, title + ": says no file it makes")
                    # python3 in a recipe is the interpreter running this test (Debian's, with
                    # h5py and matplotlib), whatever else PATH holds.
                    env = dict(os.environ, PATH=os.path.dirname(sys.executable) + os.pathsep + os.environ["PATH"])
                    r = subprocess.run(["bash", "-euo", "pipefail", "-c", block], cwd=tmp, capture_output=True,
                                       text=True, env=env)
                    self.assertEqual(r.returncode, 0, title + "\n" + r.stderr[-3000:])
                    for f in makes:
                        path = os.path.join(tmp, f)
                        self.assertTrue(os.path.isfile(path), title + ": no " + f)
                        self.assertGreater(os.path.getsize(path), 0, f)

    def test_links_stay_inside_the_repository(self):
        for doc in DOCS:
            text = read(doc)
            self.assertNotIn("../shared", text, doc)
            for target in re.findall(r"\]\(([^)#]+)(?:#[^)]*)?\)", text):
                if re.match(r"[a-z]+://", target):
                    continue
                path = os.path.normpath(os.path.join(SOURCE, os.path.dirname(doc), target))
                self.assertTrue(path.startswith(SOURCE + os.sep), (doc, target))
                self.assertTrue(os.path.exists(path), (doc, target))
            # Files named in backticks as docs/… or scenes/… exist.
            for name in re.findall(r"`((?:docs|scenes|bench|tests|scripts)/[A-Za-z0-9_./-]+\.(?:md|toml|py|sh))`", text):
                self.assertTrue(os.path.exists(os.path.join(SOURCE, name)), (doc, name))

    def test_every_figure_is_documented(self):
        text = read("docs/figures.md")
        r = subprocess.run([VIBROBOX, "plot", "--help"], capture_output=True, text=True)
        names = re.search(r"figure: ([a-z0-9_, ]+)", r.stdout).group(1).split(", ")
        self.assertIn("profiles", names)
        for name in names:
            self.assertRegex(text, r"## .*\b" + name + r"\b", name)


if __name__ == "__main__":
    unittest.main()
