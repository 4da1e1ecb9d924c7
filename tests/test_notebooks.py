"""The notebooks are committed executed, top to bottom, without errors, and all in the book.

Strict nbval (``make test-notebooks``) then checks that the stored outputs equal a
fresh execution; it silently skips a cell that was never executed, which this
module forbids.
"""

import json
import re
from pathlib import Path

import pytest
import yaml

ROOT = Path(__file__).resolve().parents[1]
NOTEBOOKS = sorted([*ROOT.glob("book/*.ipynb"), *ROOT.glob("exercises/*.ipynb")])


def toc_files():
    toc = yaml.safe_load((ROOT / "_toc.yml").read_text())
    return [toc["root"]] + [c["file"] for part in toc["parts"] for c in part["chapters"]]


def code_cells(nb):
    return [c for c in nb["cells"] if c["cell_type"] == "code" and "".join(c["source"]).strip()]


def test_there_are_notebooks():
    assert len(NOTEBOOKS) >= 8


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_notebook_is_executed_in_order_without_errors(path):
    nb = json.loads(path.read_text())
    cells = code_cells(nb)
    assert cells, "a chapter without code computes nothing"
    assert [c["execution_count"] for c in cells] == list(range(1, len(cells) + 1))
    for c in cells:
        assert all(o["output_type"] != "error" for o in c["outputs"])
        if "nbval-ignore-output" not in c.get("metadata", {}).get("tags", []):
            text = json.dumps(c["outputs"])
            assert not re.search(r"at 0x[0-9a-f]{6,}", text), "memory address in a stored output"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_notebook_is_in_the_toc(path):
    assert str(path.relative_to(ROOT).with_suffix("")) in toc_files()


def test_every_toc_entry_exists():
    for f in toc_files():
        assert any((ROOT / (f + ext)).exists() for ext in (".ipynb", ".md")), f


@pytest.mark.parametrize("path", sorted(ROOT.glob("exercises/*.ipynb")), ids=lambda p: p.name)
def test_exercises_have_checked_solutions(path):
    nb = json.loads(path.read_text())
    md = "".join("".join(c["source"]) for c in nb["cells"] if c["cell_type"] == "markdown")
    labels = re.findall(r"```\{exercise-start\}[^\n]*\n:label: ([\w-]+)", md)
    assert len(labels) >= 3
    for label in labels:
        assert f"{{solution-start}} {label}" in md
    checks = sum("assert " in "".join(c["source"]) for c in code_cells(nb))
    assert checks >= len(labels), "each solution checks its result against the package"


@pytest.mark.parametrize("path", NOTEBOOKS, ids=lambda p: str(p.relative_to(ROOT)))
def test_notebooks_are_thin(path):
    """Pages import, call, plot and compare: definitions belong in the package."""
    nb = json.loads(path.read_text())
    for c in code_cells(nb):
        src = "".join(c["source"])
        assert not re.search(r"^\s*(def|class) ", src, flags=re.M), src[:80]
