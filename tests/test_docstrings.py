"""Numpydoc docstrings (issue 12): every public function has a Parameters section naming every
parameter of its signature, and a Returns section.

The modules in ``COVERED`` are held to it. Those in ``NOT_YET_COVERED`` are not yet: their check
is an expected failure, strict, so that when a module comes to pass it fails here and asks to be
moved to ``COVERED``. A new module goes into one of the two lists.

The docstrings are parsed with numpydoc's parser when numpydoc is installed, else with the small
parser below (which is tested on its own).
"""

import importlib
import inspect
import pkgutil
import re

import pytest

try:
    from numpydoc.docscrape import NumpyDocString
except ImportError:  # numpydoc is not a dependency of the package
    NumpyDocString = None

#: Modules whose public functions all have numpydoc Parameters and Returns sections.
COVERED = ["tyrewave.sidewall", "tyrewave.coupled", "tyrewave.claims"]

#: Modules not yet covered (public functions with a Parameters section, as of issue 12: belt 9 of 14,
#: crossbelt 1 of 12, conventions 3 of 4, parameters 1 of 2, measurement 1 of 9, derivations 17 of 20,
#: audit 1 of 16, report 0 of 4, figures 0 of 40, widgets 0 of 10; a subpackage's modules are checked each).
NOT_YET_COVERED = [
    "tyrewave.belt", "tyrewave.crossbelt", "tyrewave.conventions", "tyrewave.parameters",
    "tyrewave.measurement", "tyrewave.derivations", "tyrewave.audit", "tyrewave.report",
    "tyrewave.figures", "tyrewave.widgets",
]


def public_functions(module):
    """The functions defined in ``module`` that are in its ``__all__`` or do not start with ``_``."""
    exported = set(getattr(module, "__all__", ()))
    return {name: f for name, f in vars(module).items()
            if inspect.isfunction(f) and f.__module__ == module.__name__
            and (name in exported or not name.startswith("_"))}


_HEADER = re.compile(r"^([A-Z][A-Za-z ]*)\n-{3,}[ \t]*$", re.MULTILINE)


def _sections_regex(doc):
    """``{header: lines}`` of a numpydoc docstring: a header is a line underlined with dashes."""
    doc = inspect.cleandoc(doc)
    heads = list(_HEADER.finditer(doc))
    return {m.group(1).strip(): doc[m.end():(heads[i + 1].start() if i + 1 < len(heads) else len(doc))]
            .strip("\n").splitlines() for i, m in enumerate(heads)}


def documented(doc):
    """The parameter names of the Parameters section and whether a non-empty Returns section exists.

    A line ``a, b : type`` documents both a and b; leading stars (``**options``) are dropped.
    """
    if NumpyDocString is not None:
        parsed = NumpyDocString(doc)
        heads = [p.name for p in parsed["Parameters"]]
        has_returns = bool(parsed["Returns"])
    else:
        sections = _sections_regex(doc)
        heads = [line.split(" : ")[0] for line in sections.get("Parameters", [])
                 if line.strip() and not line[0].isspace()]
        has_returns = any(line.strip() for line in sections.get("Returns", []))
    names = {n.strip().lstrip("*") for head in heads for n in head.split(",")}
    return names, has_returns


def modules(module_name):
    """The module, or a subpackage and every module in it (``tyrewave.claims`` and its chapters)."""
    module = importlib.import_module(module_name)
    inside = [info.name for info in pkgutil.iter_modules(getattr(module, "__path__", []), module_name + ".")]
    return [module] + [importlib.import_module(name) for name in inside]


def problems(module_name):
    """What each public function of the module (of each module of a subpackage) lacks: a summary line,
    parameters, a Returns section."""
    functions = {f"{m.__name__}.{name}": f for m in modules(module_name) for name, f in public_functions(m).items()}
    out = []
    for name, f in sorted(functions.items()):
        doc = f.__doc__ or ""
        if not inspect.cleandoc(doc).strip():
            out.append(f"{name}: no docstring")
            continue
        names, has_returns = documented(doc)
        missing = [p for p in inspect.signature(f).parameters if p not in names]
        if missing:
            out.append(f"{name}: Parameters lacks {missing}")
        if not has_returns:
            out.append(f"{name}: no Returns section")
    return out


@pytest.mark.parametrize("module_name", COVERED)
def test_every_public_function_documents_its_parameters_and_returns(module_name):
    assert problems(module_name) == []


@pytest.mark.parametrize("module_name", NOT_YET_COVERED)
@pytest.mark.xfail(strict=True, reason="not yet covered; when it passes, move the module to COVERED")
def test_modules_not_yet_covered(module_name):
    assert problems(module_name) == []


def test_the_lists_are_disjoint_and_the_covered_modules_have_functions():
    assert not set(COVERED) & set(NOT_YET_COVERED)
    for name in COVERED:
        assert any(public_functions(m) for m in modules(name)), name


def test_a_subpackage_is_checked_module_by_module():
    names = [m.__name__ for m in modules("tyrewave.claims")]
    assert "tyrewave.claims._ledger" in names and "tyrewave.claims.dispersion" in names
    assert "tyrewave.claims._ledger.ledger" in {f"tyrewave.claims._ledger.{n}" for n in
                                                public_functions(importlib.import_module("tyrewave.claims._ledger"))}


_SAMPLE = '''Summary line [-].

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0.
    belt, sidewall : Belt, Sidewall
        The two structures.
    **options
        Keywords.

    Returns
    -------
    ndarray of complex
        Something [N/m].

    Notes
    -----
    not : a parameter
    '''


def test_the_parser_reads_parameters_and_returns():
    assert documented(_SAMPLE) == ({"omega", "belt", "sidewall", "options"}, True)


def test_the_parser_finds_what_is_missing():
    assert documented("Summary.\n\nNotes\n-----\nx : y\n") == (set(), False)
    assert documented(_SAMPLE.split("Returns")[0]) == ({"omega", "belt", "sidewall", "options"}, False)
