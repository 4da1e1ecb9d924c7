"""Helpers and constants that the claims of several chapters share."""

from dataclasses import replace

import numpy as np
from scipy.optimize import brentq

from .. import belt as _belt
from .. import sidewall as _sidewall
from ..analysis import band_centre
from ..parameters import LOSS_FACTOR, SIDEWALL_TABLE_1, TABLE_1, with_table_1_bending
from ..parameters import SIDEWALL_MODULUS_SECTION_3 as E_S_SECTION_3
from ..parameters import SPEED_OF_SOUND_AIR

#: Table 1's belt with P1's loss factor 0.15 on the tension too (P1's Appendix writes N_x (1 + i eta_3)):
#: the alternative to the presets' lossless tension that the notes quote (parameters.TABLE_1 says why).
LOSSY_TENSION = replace(TABLE_1, tension_loss_factor=LOSS_FACTOR)

__all__ = ["LOSSY_TENSION", "E_S_SECTION_3", "SPEED_OF_SOUND_AIR", "hz", "band_centre", "phase_speed_at", "crossover",
           "asymptote_crossing", "with_table_1_bending", "theta0", "static_stiffness", "regime_bending_stiffness"]


def hz(f):
    """Angular frequency of frequencies in hertz.

    Parameters
    ----------
    f : array_like
        Frequency [Hz].

    Returns
    -------
    ndarray of float, shape of f
        omega = 2 pi f [rad/s].
    """
    return 2 * np.pi * np.asarray(f, dtype=float)


def phase_speed_at(f, belt=TABLE_1, root=0):
    """Phase speed omega / Re k of a root of the belt at one frequency (P1 section 2.3, Figure 6).

    Parameters
    ----------
    f : float
        Frequency [Hz], > 0.
    belt : Belt, optional
        The belt; P1 Table 1 by default.
    root : {0, 1}, optional
        Root 1 (0) or root 2 (1) of P1 (17).

    Returns
    -------
    float
        The phase speed [m/s].
    """
    return float(_belt.phase_speed(hz(f), belt)[root])


def crossover(name, belt=TABLE_1):
    """One of the belt's wavenumber crossovers (P1 sections 2-3, :func:`tyrewave.belt.crossover_frequencies`).

    Parameters
    ----------
    name : {"tension-bending", "bending-shear"}
        Which crossover.
    belt : Belt, optional
        The belt; P1 Table 1 by default.

    Returns
    -------
    float
        The crossover frequency [Hz].
    """
    return float(_belt.crossover_frequencies(belt)[name])


def asymptote_crossing(low, high, belt=TABLE_1):
    """Where the moduli of two of P1's mobility asymptotes (35)-(37) are equal, on the lossless belt.

    Parameters
    ----------
    low, high : callable
        Two of :func:`tyrewave.belt.string_mobility`, ``bending_mobility``, ``shear_mobility``, the
        one that holds below the crossing first.
    belt : Belt, optional
        The belt; P1 Table 1 by default (its losses are dropped).

    Returns
    -------
    float
        The crossing frequency [Hz].
    """
    b = belt.lossless()

    def gap(f):
        return float(np.log(abs(low(hz(f), b) / high(hz(f), b))))

    return brentq(gap, 1.0, 1.0e5, xtol=1e-9, rtol=1e-12)


def theta0(s=SIDEWALL_TABLE_1):
    """The sidewall's unloaded equilibrium angle theta_0, P2 (12).

    Parameters
    ----------
    s : Sidewall, optional
        The sidewall; P1 Table 1's by default.

    Returns
    -------
    float
        theta_0 [rad].
    """
    return _sidewall.equilibrium_angle(s)


def static_stiffness(s):
    """Static input stiffness K_b + K_T of one sidewall at its equilibrium angle, P2 (17), (25).

    Parameters
    ----------
    s : Sidewall
        The sidewall.

    Returns
    -------
    float
        K_s(0) per unit length of belt [N/m^2].
    """
    return float(_sidewall.dynamic_stiffness(0.0, s).real)


def regime_bending_stiffness(f, s=SIDEWALL_TABLE_1):
    """The sidewall bending stiffness that puts P2's tension-bending change (56) at a given frequency.

    Parameters
    ----------
    f : float
        Frequency [Hz], > 0.
    s : Sidewall, optional
        The sidewall; P1 Table 1's by default (its tension and mass per area are used).

    Returns
    -------
    float
        B_s = N_y^2 / (omega^2 mu_s) [N m].
    """
    return float(_sidewall.sidewall_tension(theta0(s), s) ** 2 / (hz(f) ** 2 * s.mass_per_area))
