"""tyrewave: waves in a tyre belt, after Pinnington & Briscoe (2002) and Pinnington (2002).

Time convention: exp(+i omega t), waves exp(-i k x); see :mod:`tyrewave.conventions`.

The package root loads the foundations and the physics (layers 1 and 2 of the README's
architecture); the checks and the presentation (``claims``, ``errata``, ``audit``,
``derivations``, ``report``, ``figures``, ``widgets``) load when first used, as
``tyrewave.claims`` or ``from tyrewave import claims``, so that the root never imports upward.
"""

import importlib

from . import (analysis, belt, conventions, coupled, crossbelt, foundation, measurement, parameters, ring,
               sidewall)
from .parameters import (BAR, P1_TEST_TYRE, SIDEWALL_FIG7, SIDEWALL_TABLE_1, TABLE_1, Belt, Sidewall,
                         belt_tension_from_pressure)

#: The modules above the physics, loaded on first use (PEP 562).
_LAZY = ("audit", "claims", "derivations", "errata", "figures", "report", "widgets")

__all__ = ["BAR", "TABLE_1", "P1_TEST_TYRE", "SIDEWALL_TABLE_1", "SIDEWALL_FIG7", "Belt", "Sidewall", "belt",
           "belt_tension_from_pressure", "analysis", "conventions", "coupled", "crossbelt", "foundation", "measurement",
           "parameters", "ring", "sidewall", *_LAZY]
__version__ = "0.1.0"


def __getattr__(name):
    """Load a module of the upper layers on first use (``tyrewave.claims``)."""
    if name in _LAZY:
        return importlib.import_module(f".{name}", __name__)
    raise AttributeError(f"module 'tyrewave' has no attribute {name!r}")


def __dir__():
    return sorted(set(globals()) | set(_LAZY))
