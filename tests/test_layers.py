"""The package's layers: physics modules import numpy and scipy only; nothing imports upward."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import tyrewave

PHYSICS = ["conventions", "parameters", "foundation", "analysis", "belt", "crossbelt", "measurement", "sidewall",
           "coupled", "claims", "errata"]

#: The layers above the physics: the only modules that may import plotting or display.
PRESENTATION = {"figures", "widgets", "__main__"}
PLOTTING = ("matplotlib", "IPython", "ipywidgets")

PACKAGE = Path(tyrewave.__file__).parent
MODULES = sorted(p.stem for p in PACKAGE.glob("*.py") if p.stem != "__init__")


def _imports(module):
    """Every module a tyrewave module imports, at the top or inside functions: (tyrewave modules, others)."""
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    inside, outside = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                parts = alias.name.split(".")
                if parts[0] == "tyrewave":
                    if len(parts) > 1:
                        inside.add(parts[1])
                else:
                    outside.add(parts[0])
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0 and not (node.module or "").startswith("tyrewave"):
                outside.add(node.module.split(".")[0])
                continue
            if node.level > 1:
                raise AssertionError(f"{module}: a relative import above the package")
            target = (node.module or "").removeprefix("tyrewave").lstrip(".")
            if target:
                inside.add(target.split(".")[0])
            else:  # from . import belt, crossbelt as _crossbelt
                inside.update(alias.name for alias in node.names)
    return inside & set(MODULES), outside


def _graph():
    return {m: _imports(m)[0] - {m} for m in MODULES}


def _cycle(graph):
    """One import cycle as a list of modules, or None."""
    state = {}

    def visit(node, path):
        state[node] = "open"
        for nxt in sorted(graph[node]):
            if state.get(nxt) == "open":
                return path[path.index(nxt):] + [nxt]
            if nxt not in state:
                found = visit(nxt, path + [nxt])
                if found:
                    return found
        state[node] = "done"
        return None

    for start in sorted(graph):
        if start not in state:
            found = visit(start, [start])
            if found:
                return found
    return None


def test_the_package_import_graph_has_no_cycle():
    assert _cycle(_graph()) is None, f"import cycle: {' -> '.join(_cycle(_graph()))}"


def test_the_cycle_finder_finds_a_cycle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set()}) is None


def test_crossbelt_is_above_belt_and_the_foundation_below_both():
    graph = _graph()
    assert "belt" in graph["crossbelt"] and "crossbelt" not in graph["belt"]
    assert "foundation" in graph["belt"]
    assert graph["foundation"] <= {"_validate", "conventions"}
    top = ast.parse((PACKAGE / "crossbelt.py").read_text()).body
    assert any(isinstance(n, ast.ImportFrom) and n.level == 1 and any(a.name == "belt" for a in n.names) for n in top)


@pytest.mark.parametrize("module", sorted(set(MODULES) - PRESENTATION))
def test_no_physics_module_imports_plotting_anywhere(module):
    """Parsed, so imports inside functions count too."""
    inside, outside = _imports(module)
    assert not outside & set(PLOTTING)
    assert not inside & PRESENTATION


@pytest.mark.parametrize("module", ["sidewall", "coupled"])
def test_conventions_are_imported_at_the_top(module):
    tree = ast.parse((PACKAGE / f"{module}.py").read_text())
    top = set(map(id, tree.body))
    late = [n for n in ast.walk(tree) if isinstance(n, (ast.Import, ast.ImportFrom)) and id(n) not in top
            and (getattr(n, "module", None) or "").endswith("conventions")]
    assert not late


@pytest.mark.parametrize("module", PHYSICS)
def test_physics_modules_do_not_import_plotting_or_widgets(module):
    code = (
        "import sys, importlib; importlib.import_module('tyrewave.%s'); "
        "print(sorted(m for m in ('matplotlib', 'ipywidgets', 'IPython', 'sympy') if m in sys.modules))" % module
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_figures_do_not_import_widgets():
    code = "import sys, tyrewave.figures; print('ipywidgets' in sys.modules)"
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "False"


def test_every_zip_in_the_package_is_strict():
    for module in MODULES:
        for node in ast.walk(ast.parse((PACKAGE / f"{module}.py").read_text())):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "zip":
                assert any(k.arg == "strict" for k in node.keywords), f"{module}.py:{node.lineno}: zip without strict"



#: Imports of a sibling inside a function that are deliberate: derivations loads sympy, which the
#: physics modules must not load at import (test_physics_modules_do_not_import_plotting_or_widgets).
LAZY_SIBLINGS = {"claims": {"derivations"}}


def _late_imports(source):
    """The tyrewave modules (conventions, belt, ...) that ``source`` imports below its top level."""
    tree = ast.parse(source)
    top = set(map(id, tree.body))
    late = set()
    for node in ast.walk(tree):
        if id(node) in top:
            continue
        if isinstance(node, ast.ImportFrom) and (node.level or (node.module or "").startswith("tyrewave")):
            target = (node.module or "").removeprefix("tyrewave").lstrip(".")
            late |= {target.split(".")[0]} if target else {a.name for a in node.names}
        elif isinstance(node, ast.Import):
            late |= {a.name.split(".")[1] for a in node.names if a.name.startswith("tyrewave.")}
    return late


@pytest.mark.parametrize("module", MODULES)
def test_siblings_and_conventions_are_imported_at_the_top(module):
    """Issue 12: no module re-imports conventions names or a sibling module inside a function."""
    assert _late_imports((PACKAGE / f"{module}.py").read_text()) <= LAZY_SIBLINGS.get(module, set())


def test_the_late_import_finder_finds_them():
    source = ("import numpy as np\nfrom . import belt\n\ndef f():\n    from .conventions import outgoing_root\n"
              "    from . import crossbelt as c\n    import tyrewave.sidewall\n    import scipy\n")
    assert _late_imports(source) == {"conventions", "crossbelt", "sidewall"}
