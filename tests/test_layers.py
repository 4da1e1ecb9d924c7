"""The package's layers: physics modules import numpy and scipy only; nothing imports upward."""

import ast
import subprocess
import sys
from pathlib import Path

import pytest

import tyrewave

#: The layers of the README's architecture section, bottom up; a subpackage's modules are in its layer.
LAYERS = {
    1: {"conventions", "_validate", "parameters", "analysis", "open_parameters"},
    2: {"foundation", "belt", "crossbelt", "sidewall", "coupled", "measurement", "safe", "ring"},
    3: {"derivations", "errata", "audit", "claims"},
    4: {"figures", "widgets", "report", "__main__"},
}

#: The modules that must load without plotting, widgets or sympy: layers 1 and 2, and the ledger and errata.
PHYSICS = sorted(LAYERS[1] | LAYERS[2] | {"claims", "errata"})

#: The only modules that may import plotting or display: the renderer, the widgets and the command line.
PRESENTATION = {"figures.render", "widgets", "__main__"}
PLOTTING = ("matplotlib", "IPython", "ipywidgets")

PACKAGE = Path(tyrewave.__file__).parent


def _module_names():
    """Every module of the package, dotted below ``tyrewave``: "belt", "figures" (a package's
    ``__init__``), "figures.render"."""
    names = []
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = path.relative_to(PACKAGE).with_suffix("").parts
        if parts == ("__init__",):
            continue
        names.append(".".join(parts[:-1]) if parts[-1] == "__init__" else ".".join(parts))
    return names


MODULES = _module_names()


def _path(module):
    base = PACKAGE.joinpath(*module.split("."))
    return base / "__init__.py" if base.is_dir() else base.with_suffix(".py")


def _package_of(module):
    """The dotted package a module's relative imports start from ("" for the top level)."""
    return module if _path(module).name == "__init__.py" else module.rpartition(".")[0]


def _resolve(name):
    """The module a dotted name below tyrewave refers to: the longest prefix that is a module."""
    parts = name.split(".")
    for n in range(len(parts), 0, -1):
        if ".".join(parts[:n]) in MODULES:
            return ".".join(parts[:n])
    return None


def _imports(module):
    """Every module a tyrewave module imports, at the top or inside functions: (tyrewave modules, others)."""
    tree = ast.parse(_path(module).read_text())
    inside, outside = set(), set()
    for node in ast.walk(tree):
        if isinstance(node, ast.Import):
            for alias in node.names:
                if alias.name.split(".")[0] == "tyrewave":
                    inside.add(_resolve(alias.name.removeprefix("tyrewave.")))
                else:
                    outside.add(alias.name.split(".")[0])
        elif isinstance(node, ast.ImportFrom):
            if node.level == 0 and not (node.module or "").startswith("tyrewave"):
                outside.add(node.module.split(".")[0])
                continue
            if node.level == 0:
                base = (node.module or "").removeprefix("tyrewave").lstrip(".")
            else:
                package = _package_of(module).split(".") if _package_of(module) else []
                if node.level - 1 > len(package):
                    raise AssertionError(f"{module}: a relative import above the package")
                package = package[:len(package) - (node.level - 1)]
                base = ".".join(package + ([node.module] if node.module else []))
            for alias in node.names:  # from . import belt; from ._spec import Curve
                full = f"{base}.{alias.name}" if base else alias.name
                inside.add(full if full in MODULES else _resolve(base) if base else None)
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


def _layer(module):
    top = module.split(".")[0]
    (layer,) = [n for n, names in LAYERS.items() if top in names]
    return layer


def test_every_module_has_a_layer_and_nothing_imports_upward():
    """The architecture of the README: a module imports only from its own layer or those below."""
    upward = [(m, i) for m in MODULES for i in _imports(m)[0] if _layer(i) > _layer(m)]
    assert upward == []


def test_the_package_root_imports_no_upper_layer():
    """``import tyrewave.belt`` loads the physics, not the ledger, the figures or sympy."""
    code = ("import sys, tyrewave, tyrewave.belt; "
            "print(sorted(m for m in ('tyrewave.claims', 'tyrewave.errata', 'tyrewave.figures', 'tyrewave.audit', "
            "'sympy', 'matplotlib') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"
    import tyrewave.claims
    assert tyrewave.claims.CLAIMS  # still reachable as an attribute of the package


def test_the_module_finder_resolves_subpackages():
    assert {"belt", "figures", "figures.render", "figures.dispersion", "claims", "claims._ledger",
            "claims.tyre_test"} <= set(MODULES)
    inside, outside = _imports("figures.dispersion")
    assert {"belt", "figures._spec", "parameters"} <= inside and "numpy" in outside
    assert {"figures.render", "figures.coupled"} <= _imports("figures")[0]


def test_crossbelt_is_above_belt_and_the_foundation_below_both():
    graph = _graph()
    assert "belt" in graph["crossbelt"] and "crossbelt" not in graph["belt"]
    assert "foundation" in graph["belt"]
    assert graph["foundation"] <= {"_validate", "conventions"}
    top = ast.parse(_path("crossbelt").read_text()).body
    assert any(isinstance(n, ast.ImportFrom) and n.level == 1 and any(a.name == "belt" for a in n.names) for n in top)


@pytest.mark.parametrize("module", sorted(set(MODULES) - PRESENTATION))
def test_no_physics_or_spec_module_imports_plotting_anywhere(module):
    """Parsed, so imports inside functions count too: only the renderer, the widgets and the command
    line import matplotlib or IPython; a figure's spec module never does (nor the renderer's users below)."""
    inside, outside = _imports(module)
    assert not outside & set(PLOTTING)
    allowed = {"figures.render"} if module == "figures" else set()  # the package re-exports render
    assert not (inside & PRESENTATION) - allowed


def test_the_renderer_is_the_one_module_that_imports_matplotlib():
    """The explorers draw through :class:`tyrewave.figures.render.LiveFigure`, so no other module does."""
    assert {m for m in MODULES if _imports(m)[1] & {"matplotlib", "IPython", "PIL"}} == {"figures.render"}


@pytest.mark.parametrize("module", ["sidewall", "coupled"])
def test_conventions_are_imported_at_the_top(module):
    tree = ast.parse(_path(module).read_text())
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


def test_figures_load_without_plotting_or_widgets():
    """matplotlib is imported when a figure is drawn, not when the figures are built."""
    code = ("import sys, tyrewave.figures as f; spec = f.figure('P1-4'); "
            "print(sorted(m for m in ('matplotlib', 'ipywidgets', 'IPython') if m in sys.modules))")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True).stdout
    assert out.strip() == "[]"


def test_every_zip_in_the_package_is_strict():
    for module in MODULES:
        for node in ast.walk(ast.parse(_path(module).read_text())):
            if isinstance(node, ast.Call) and getattr(node.func, "id", None) == "zip":
                assert any(k.arg == "strict" for k in node.keywords), f"{module}.py:{node.lineno}: zip without strict"


#: Imports of a sibling inside a function that are deliberate: derivations loads sympy, which the
#: physics modules must not load at import (test_physics_modules_do_not_import_plotting_or_widgets).
LAZY_SIBLINGS = {"claims.sidewall_static": {"derivations"}}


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
    assert _late_imports(_path(module).read_text()) <= LAZY_SIBLINGS.get(module, set())


def test_the_late_import_finder_finds_them():
    source = ("import numpy as np\nfrom . import belt\n\ndef f():\n    from .conventions import outgoing_root\n"
              "    from . import crossbelt as c\n    import tyrewave.sidewall\n    import scipy\n")
    assert _late_imports(source) == {"conventions", "crossbelt", "sidewall"}
