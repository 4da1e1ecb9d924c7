"""Helpers and constants that the claims of several chapters share."""

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from .. import belt as _belt
from .. import sidewall as _sidewall
from ..parameters import B_S_TABLE_1, SIDEWALL_TABLE_1, TABLE_1
from ..parameters import SIDEWALL_MODULUS_SECTION_3 as E_S_SECTION_3
from ..parameters import SPEED_OF_SOUND_AIR

__all__ = ["E_S_SECTION_3", "SPEED_OF_SOUND_AIR"]


def _hz(f):
    """Angular frequency [rad/s] of frequencies f [Hz]."""
    return 2 * np.pi * np.asarray(f, dtype=float)


def _centre(f_lo, f_hi):
    """Geometric centre [Hz] of a band."""
    return float(np.sqrt(f_lo * f_hi))


def _phase_speed(f, belt=TABLE_1, root=0):
    """Phase speed omega / Re k [m/s] of a root (0: root 1, 1: root 2) of the belt at f [Hz] (P1 section 2.3)."""
    return float(_belt.phase_speed(_hz(f), belt)[root])


def _crossover(name, belt=TABLE_1):
    """One of the belt's wavenumber crossovers [Hz], "tension-bending" or "bending-shear" (P1 sections 2-3)."""
    return float(_belt.crossover_frequencies(belt)[name])


def _asymptote_crossing(low, high, belt=TABLE_1):
    """Frequency [Hz] where the moduli of two of P1's mobility asymptotes (35)-(37) are equal (lossless belt)."""
    b = belt.lossless()

    def gap(f):
        return float(np.log(abs(low(_hz(f), b) / high(_hz(f), b))))

    return brentq(gap, 1.0, 1.0e5, xtol=1e-9, rtol=1e-12)


def _table_bs(s):
    """The sidewall with P1 Table 1's B_s = 17 N m in place of the presets' thin plate."""
    return replace(s, bending_stiffness=B_S_TABLE_1)


def _theta0(s=SIDEWALL_TABLE_1):
    """The sidewall's equilibrium angle theta_0 [rad], P2 (12)."""
    return _sidewall.equilibrium_angle(s)


def _sidewall_static(s):
    """Static input stiffness K_b + K_T of one sidewall at its equilibrium angle [N/m^2]."""
    return float(_sidewall.dynamic_stiffness(0.0, s).real)


def _regime_bs(f, s=SIDEWALL_TABLE_1):
    """The B_s that puts the tension-bending change (56) at f [N m]: B = N_y^2 / (omega^2 mu_s)."""
    return float(_sidewall.sidewall_tension(_theta0(s), s) ** 2 / (_hz(f) ** 2 * s.mass_per_area))
