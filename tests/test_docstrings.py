"""Numpydoc docstrings (issue 12): every public function has a Parameters section naming every
parameter of its signature, and a Returns section.

Every module of the package is in ``COVERED`` and held to it (a subpackage with each of its
modules), or in ``NO_PUBLIC_FUNCTIONS`` and checked to have none; a new module goes into one of the
two lists, and a test fails until it does.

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
COVERED = [
    "tyrewave.sidewall", "tyrewave.coupled", "tyrewave.belt", "tyrewave.crossbelt", "tyrewave.foundation",
    "tyrewave.conventions", "tyrewave.parameters", "tyrewave.measurement", "tyrewave.derivations",
    "tyrewave.audit", "tyrewave.report", "tyrewave.analysis", "tyrewave._validate", "tyrewave.figures",
    "tyrewave.widgets", "tyrewave.claims", "tyrewave.__main__", "tyrewave.safe", "tyrewave.ring",
    "tyrewave.open_parameters",
]

#: Modules with no public function (data and classes only): when one gains a function, it moves to COVERED.
NO_PUBLIC_FUNCTIONS = ["tyrewave.errata"]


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


def modules_of(module_name):
    """The module, or a package and every module below it (``tyrewave.figures`` and its chapters)."""
    module = importlib.import_module(module_name)
    found = [module]
    if hasattr(module, "__path__"):
        found += [importlib.import_module(info.name)
                  for info in pkgutil.walk_packages(module.__path__, prefix=module_name + ".")]
    return found


def problems(module_name):
    """What each public function of the module (or package) lacks: a summary line, parameters, a Returns
    section."""
    out = []
    functions = {f"{m.__name__}.{name}": f for m in modules_of(module_name) for name, f in public_functions(m).items()}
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


def test_the_lists_are_disjoint_and_the_covered_modules_have_functions():
    assert not set(COVERED) & set(NO_PUBLIC_FUNCTIONS)
    for name in COVERED:
        assert any(public_functions(m) for m in modules_of(name)), name


def test_every_module_of_the_package_is_in_a_list():
    """A new module is documented from the start: it goes into COVERED (or NO_PUBLIC_FUNCTIONS)."""
    import tyrewave

    top = [f"tyrewave.{info.name}" for info in pkgutil.iter_modules(tyrewave.__path__)]
    listed = set(COVERED) | set(NO_PUBLIC_FUNCTIONS)
    assert set(top) - listed == set()


def test_a_package_is_checked_with_its_modules():
    assert {m.__name__ for m in modules_of("tyrewave.figures")} >= {"tyrewave.figures", "tyrewave.figures.render",
                                                                    "tyrewave.figures.coupled"}


@pytest.mark.parametrize("module_name", NO_PUBLIC_FUNCTIONS)
def test_modules_without_public_functions_have_none(module_name):
    assert public_functions(importlib.import_module(module_name)) == {}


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
