"""tyrewave: waves in a tyre belt, after Pinnington & Briscoe (2002) and Pinnington (2002).

Time convention: exp(+i omega t), waves exp(-i k x); see :mod:`tyrewave.conventions`.
"""

from . import belt, claims, conventions, errata, parameters, report
from .parameters import BAR, TABLE_1, Belt, belt_tension_from_pressure

__all__ = ["BAR", "TABLE_1", "Belt", "belt", "belt_tension_from_pressure", "claims", "conventions", "errata",
           "parameters", "report"]
__version__ = "0.1.0"
