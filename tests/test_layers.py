"""The include graph: every #include "..." of the sources goes to its own layer or to one the
README's table ("The code") lets it use; no header includes itself through others; sim/ does not
see HDF5 and render/ does not see the simulator. And no function in app/ or cli/ over 60 lines.

Run by CTest (SOURCE names the source tree); needs nothing built.
"""
import os
import re
import unittest
from pathlib import Path

SOURCE = Path(os.environ.get("SOURCE", Path(__file__).resolve().parents[1]))

# Each layer and the layers it may include besides itself (the README's table).
ALLOWED = {
    "sim": set(),
    "render": set(),
    "io": {"sim"},
    "app/scene": {"sim", "render", "io"},
    "app/control": {"sim", "render", "io", "app/scene"},
    "app/products": {"sim", "render", "io", "app/scene", "app/control"},
    "app/run": {"sim", "render", "io", "app/scene", "app/control", "app/products"},
    "app/study": {"sim", "render", "io", "app/scene", "app/control", "app/products"},
    "bench": {"sim", "render", "io", "app/scene", "app/control", "app/products", "app/run", "app/study"},
    "cli": {"sim", "render", "io", "app/scene", "app/control", "app/products", "app/run", "app/study", "bench"},
}
GENERATED = {"vibrobox/version.h", "shaders.h", "study_scenes.h"}  # made by CMake, included by any layer


def layer_of(path):
    for layer in sorted(ALLOWED, key=len, reverse=True):
        if path == layer or path.startswith(layer + "/"):
            return layer
    return None


def includes(path):
    text = (SOURCE / path).read_text()
    return re.findall(r'^#include "([^"]+)"', text, re.M), re.findall(r"^#include <([^>]+)>", text, re.M)


def sources():
    for layer in ALLOWED:
        for p in sorted((SOURCE / layer).glob("*")):
            if p.suffix in (".h", ".cpp"):
                yield str(p.relative_to(SOURCE))


class Layers(unittest.TestCase):
    def test_every_include_goes_to_its_layer_or_one_allowed(self):
        wrong = []
        for path in sources():
            own = layer_of(path)
            for inc in includes(path)[0]:
                if inc in GENERATED:
                    continue
                target = layer_of(inc)
                self.assertIsNotNone(target, f"{path} includes {inc}, which is in no layer")
                if target != own and target not in ALLOWED[own]:
                    wrong.append(f"{path} -> {inc}")
        self.assertEqual(wrong, [])

    def test_the_layers_are_those_of_the_tree(self):
        # A new folder of sources must be given its place in the table.
        found = {str(p.parent.relative_to(SOURCE)) for layer in ("sim", "render", "io", "app", "bench", "cli")
                 for p in (SOURCE / layer).rglob("*.cpp")}
        self.assertEqual(found - set(ALLOWED), set())

    def test_no_header_includes_itself_through_others(self):
        graph = {p: [i for i in includes(p)[0] if i not in GENERATED] for p in sources() if p.endswith(".h")}
        def visit(node, stack):
            if node in stack:
                return stack[stack.index(node):] + [node]
            for nxt in graph.get(node, []):
                cycle = visit(nxt, stack + [node])
                if cycle:
                    return cycle
            return None
        for h in graph:
            self.assertIsNone(visit(h, []), h)

    def test_the_simulator_sees_no_files_and_the_renderer_no_simulator(self):
        for path in sources():
            quoted, system = includes(path)
            if layer_of(path) == "sim":
                self.assertNotIn("hdf5.h", system, path)
            if layer_of(path) == "render":
                self.assertFalse([i for i in quoted if i.startswith("sim/")], path)

    def test_no_function_over_60_lines_in_app_or_cli(self):
        import importlib.util
        spec = importlib.util.spec_from_file_location("long_functions", SOURCE / "scripts/long_functions.py")
        lf = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(lf)
        found = lf.long_functions(SOURCE / "app", 60) + lf.long_functions(SOURCE / "cli", 60)
        self.assertEqual(found, [])
        # The check itself finds a long one (the kernel has a few over 20 lines).
        self.assertTrue(lf.long_functions(SOURCE / "sim", 20))

    def test_the_gl_backends_need_no_headers_of_their_own(self):
        # libEGL and libOSMesa are opened at run time: the build needs neither libegl-dev nor
        # libosmesa6-dev, only the GL core header (libgl-dev).
        for path in sources():
            for inc in includes(path)[1]:
                self.assertFalse(inc.startswith(("EGL/", "GL/osmesa")), f"{path} includes <{inc}>")

    def test_a_wrong_edge_is_caught(self):
        # The check itself: an edge upwards (sim -> app) is not allowed.
        self.assertNotIn(layer_of("app/run/pipeline.h"), ALLOWED[layer_of("sim/kernel.h")])
        self.assertEqual(layer_of("app/scene/scene.h"), "app/scene")


if __name__ == "__main__":
    unittest.main()
