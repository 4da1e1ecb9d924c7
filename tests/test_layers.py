"""The package's layers: physics modules import numpy and scipy only; nothing imports upward."""

import subprocess
import sys

import pytest

PHYSICS = ["conventions", "parameters", "belt", "crossbelt", "measurement", "sidewall", "claims", "errata"]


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
