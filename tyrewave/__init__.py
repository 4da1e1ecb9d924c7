"""tyrewave: waves in a tyre belt, after Pinnington & Briscoe (2002) and Pinnington (2002).

Time convention: exp(+i omega t), waves exp(-i k x); see :mod:`tyrewave.conventions`.
"""

from . import belt, claims, conventions, crossbelt, errata, measurement, parameters, report, sidewall
from .parameters import (BAR, P1_TEST_TYRE, SIDEWALL_FIG7, SIDEWALL_TABLE_1, TABLE_1, Belt, Sidewall,
                         belt_tension_from_pressure)

__all__ = ["BAR", "TABLE_1", "P1_TEST_TYRE", "SIDEWALL_TABLE_1", "SIDEWALL_FIG7", "Belt", "Sidewall", "belt",
           "belt_tension_from_pressure", "claims", "conventions", "crossbelt", "errata", "measurement",
           "parameters", "report", "sidewall"]
__version__ = "0.1.0"
