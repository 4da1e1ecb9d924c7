"""What the papers leave open: the registry of the parameters P1 and P2 never fix.

Most of the ledger's disagreements in P2 trace back to a handful of values the papers give twice, give
for another frequency, or do not give at all. Each is registered here with the range the papers allow
(and the sentence it comes from), the value the presets take and the reason they take it. The registry
is the ground for the sensitivity study and the calibration on the papers' measurements: a parameter
set is a mapping ``{name: value}`` that :func:`apply` turns into the belt and the sidewall.

Values the papers give once are not open and are not here: the sidewall's thickness (7e-3 m, P2 Figure
12's caption), its length and the belt's geometry (P1 Table 1), the bending loss factor (0.15, P1 Table 1
and section 6). Every value is in SI units; the time convention of the moduli's loss factors is
``exp(+i omega t)`` (:mod:`tyrewave.conventions`).
"""

from dataclasses import dataclass, replace

import numpy as np

from .parameters import B_S_TABLE_1, LOSS_FACTOR, SIDEWALL_MODULUS_SECTION_3, SIDEWALL_TABLE_1, TABLE_1

__all__ = ["OpenParameter", "OPEN_PARAMETERS", "names", "parameter", "presets", "bounds", "apply", "from_unit",
           "to_unit"]

_PARTS = ("belt", "sidewall")


@dataclass(frozen=True)
class OpenParameter:
    """One value the papers leave open: its range, where the range comes from, its preset and why."""

    name: str  #: identifier, the key of a parameter set
    symbol: str  #: the papers' symbol
    unit: str  #: SI unit
    part: str  #: "belt" or "sidewall": the preset it changes
    field: str  #: the field of :class:`tyrewave.parameters.Belt` or :class:`~tyrewave.parameters.Sidewall`
    low: float  #: the lower end of the range the papers allow
    high: float  #: the upper end
    preset: float  #: the value the presets take
    scale: str  #: "linear" or "log": how the range is sampled (a range over a factor of 3 or more is logarithmic)
    source: str  #: the papers' sentences the range comes from, quoted, with where
    reason: str  #: why the preset takes its value

    def __post_init__(self):
        if self.part not in _PARTS:
            raise ValueError(f"part must be one of {_PARTS}, got {self.part!r}")
        if self.scale not in ("linear", "log"):
            raise ValueError(f"scale must be 'linear' or 'log', got {self.scale!r}")
        if not (self.low <= self.preset <= self.high) or not self.low < self.high:
            raise ValueError(f"{self.name}: the preset {self.preset!r} must lie in [{self.low!r}, {self.high!r}]")
        if self.scale == "log" and self.low <= 0:
            raise ValueError(f"{self.name}: a logarithmic range needs low > 0, got {self.low!r}")

    def check(self, value):
        """The value as a float, or a ValueError naming the parameter and its range.

        Parameters
        ----------
        value : float
            A value of the parameter [its unit].

        Returns
        -------
        float
            The value, within ``[low, high]``.
        """
        try:
            v = float(value)
        except (TypeError, ValueError):
            raise ValueError(f"{self.name} must be a real number in [{self.low:g}, {self.high:g}] {self.unit}, "
                             f"got {value!r}") from None
        if not (np.isfinite(v) and self.low <= v <= self.high):
            raise ValueError(f"{self.name} must lie in the range the papers allow, [{self.low:g}, {self.high:g}] "
                             f"{self.unit}, got {value!r}")
        return v


#: The open parameters, in the order of the sensitivity study and the fit.
OPEN_PARAMETERS = (
    OpenParameter(
        "sidewall_bending_stiffness", "B_s", "N m", "sidewall", "bending_stiffness",
        low=SIDEWALL_TABLE_1.bending_stiffness, high=B_S_TABLE_1, preset=SIDEWALL_TABLE_1.bending_stiffness,
        scale="log",
        source="P1 Table 1: 'Bending stiffness/m, B_s, Sidewall, 700 Hz, 17.0, N m'; P2 Figure 12's caption: "
               "'E_s = 6.7 x 10^7, t = 7 x 10^-3', whose thin plate E_s t^3 / 12 is 1.9 N m; P2 section 5.2: 'a "
               "pinned-pinned sidewall value was assumed in the theory rather than a more practical "
               "pinned-clamped value'",
        reason="the thin plate of P2's own E_s and t_s: P2's text needs the arc's bending to be a small share of "
               "the pressure's at 2 bar ('the stiffness is proportional to the pressure', Figure 7), which 17 N m "
               "is not (parameters.SIDEWALL_TABLE_1 gives the whole argument)"),
    OpenParameter(
        "sidewall_modulus", "E_s", "N/m^2", "sidewall", "modulus",
        low=SIDEWALL_MODULUS_SECTION_3, high=SIDEWALL_TABLE_1.modulus, preset=SIDEWALL_TABLE_1.modulus,
        scale="linear",
        source="P2 Figure 12's caption: 'E_s = 6.7 x 10^7'; P2 section 3.2: 'For a Young's modulus of E_s = 3 x "
               "10^7 N/m^2 and pressure 2 bar, for the unloaded tyre there is a change in regime at 1300 Hz'",
        reason="the modulus of the figure P2 computes the straightened sidewall's stiffness for (Figure 12), whose "
               "curves P2 section 5.2 uses for the hub ('the upper curve of Figure 12')"),
    OpenParameter(
        "shear_stiffness", "S_x", "N/m", "belt", "shear_stiffness",
        low=TABLE_1.shear_stiffness, high=1.0e6, preset=TABLE_1.shear_stiffness, scale="log",
        source="P1 Table 1: 'Shear stiffness/m, S_x, Belt, x' at '100 Hz, 6.0 E 5', '1000 Hz, 3.0 E 5', "
               "'5000 Hz, 1.0 E 6'; P1 section 2.2: 'Three values are given for the shear stiffness on account of the "
               "viscoelastic stiffening effect with increasing frequency; the 1 kHz value was used in the "
               "modelling'",
        reason="the 1 kHz value, as P1 says it modelled with"),
    OpenParameter(
        "shear_loss_factor", "eta_2", "-", "belt", "shear_loss_factor",
        low=LOSS_FACTOR, high=0.25, preset=TABLE_1.shear_loss_factor, scale="linear",
        source="P1 Table 1: 'Shear loss factor, eta_2, Belt rubber, Dynamic, Approx. 0.25'; P1 section 6: "
               "'Realistic loss factors of 0.15 were used in the modelling'",
        reason="the 0.15 P1 section 6 says it modelled with, on the rubber's bending and shear alike"),
    OpenParameter(
        "tension_loss_factor", "eta_3", "-", "belt", "tension_loss_factor",
        low=0.0, high=LOSS_FACTOR, preset=TABLE_1.tension_loss_factor, scale="linear",
        source="P1 Appendix A: 'eta_3 tensile loss factor', given no value anywhere; P1 section 6: 'Realistic loss "
               "factors of 0.15 were used in the modelling'",
        reason="the tension is the inflation pressure's membrane stress: the air stores that energy and returns it, "
               "with a loss far below the rubber's (parameters.TABLE_1); 0.15 on it is the first edition's reading"),
    OpenParameter(
        "cross_belt_tension", "N_y", "N/m", "belt", "tension_y",
        low=0.0, high=TABLE_1.tension_y, preset=TABLE_1.tension_y, scale="linear",
        source="P1 section 4: 'Bending stiffness B_y, tension N_y and second moment of area in the y direction I_y "
               "must be included', with no value; P1 Table 1: 'Tension/m, N_s, Sidewall, Static, 2.00 E 4, N/m'",
        reason="the sidewall's tension pulls on the belt's edges across the width: Table 1's N_s; 0 is a belt "
               "whose cross-belt tension the sidewalls do not reach"),
)

_BY_NAME = {p.name: p for p in OPEN_PARAMETERS}


def names():
    """The names of the open parameters, in the registry's order.

    Returns
    -------
    tuple of str
        The keys of a parameter set.
    """
    return tuple(_BY_NAME)


def parameter(name):
    """One open parameter by its name.

    Parameters
    ----------
    name : str
        A name of :func:`names`.

    Returns
    -------
    OpenParameter
        Its range, source, preset and reason; a ValueError lists the names for an unknown one.
    """
    try:
        return _BY_NAME[name]
    except (KeyError, TypeError):
        raise ValueError(f"unknown open parameter {name!r}; known: {', '.join(_BY_NAME)}") from None


def presets():
    """The presets' values of the open parameters.

    Returns
    -------
    dict of str to float
        ``{name: preset}`` [each in its unit]: :func:`apply` of it gives TABLE_1 and SIDEWALL_TABLE_1.
    """
    return {p.name: p.preset for p in OPEN_PARAMETERS}


def bounds(which=None):
    """The ranges the papers allow, as an array.

    Parameters
    ----------
    which : sequence of str, optional
        Names of :func:`names`; all of them, in order, by default.

    Returns
    -------
    ndarray of float, shape ``(len(which), 2)``
        ``[low, high]`` per parameter [each in its unit].
    """
    chosen = names() if which is None else which
    return np.array([[parameter(n).low, parameter(n).high] for n in chosen], dtype=float)


def apply(values, belt=TABLE_1, sidewall=SIDEWALL_TABLE_1):
    """The belt and the sidewall with some open parameters set.

    Parameters
    ----------
    values : mapping of str to float
        ``{name: value}``, each name of :func:`names` and each value within its range (a ValueError names the
        parameter and its range otherwise); parameters not given keep the belt's and the sidewall's values.
    belt : Belt, optional
        The belt to change; P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall to change; P1 Table 1's by default.

    Returns
    -------
    belt, sidewall : Belt, Sidewall
        New frozen parameter sets (:func:`dataclasses.replace`); the inputs are not changed.
    """
    changes = {part: {} for part in _PARTS}
    for name, value in dict(values).items():
        p = parameter(name)
        changes[p.part][p.field] = p.check(value)
    return replace(belt, **changes["belt"]), replace(sidewall, **changes["sidewall"])


def from_unit(u, which=None):
    """Map points of the unit cube onto the ranges: linear or logarithmic as each parameter's scale says.

    Parameters
    ----------
    u : array_like, shape ``(..., len(which))``
        Coordinates in [0, 1], one per parameter (a quasi-random sample, say).
    which : sequence of str, optional
        Names of :func:`names`; all of them by default.

    Returns
    -------
    ndarray of float, shape of u
        Parameter values [each in its unit], ``low`` at 0 and ``high`` at 1.
    """
    chosen = names() if which is None else tuple(which)
    u = np.asarray(u, dtype=float)
    if u.shape[-1:] != (len(chosen),):
        raise ValueError(f"u must have {len(chosen)} coordinates on its last axis, got shape {u.shape}")
    if np.any(~np.isfinite(u)) or np.any((u < 0) | (u > 1)):
        raise ValueError("u must lie in the unit cube [0, 1]")
    out = np.empty_like(u)
    for j, n in enumerate(chosen):
        p = parameter(n)
        if p.scale == "log":
            out[..., j] = np.exp(np.log(p.low) + u[..., j] * (np.log(p.high) - np.log(p.low)))
        else:
            out[..., j] = p.low + u[..., j] * (p.high - p.low)
        out[..., j] = np.clip(out[..., j], p.low, p.high)  # the round-off of exp(log(high))
    return out


def to_unit(x, which=None):
    """The inverse of :func:`from_unit`: parameter values to the unit cube.

    Parameters
    ----------
    x : array_like, shape ``(..., len(which))``
        Values within the ranges [each in its unit].
    which : sequence of str, optional
        Names of :func:`names`; all of them by default.

    Returns
    -------
    ndarray of float, shape of x
        Coordinates in [0, 1].
    """
    chosen = names() if which is None else tuple(which)
    x = np.asarray(x, dtype=float)
    if x.shape[-1:] != (len(chosen),):
        raise ValueError(f"x must have {len(chosen)} values on its last axis, got shape {x.shape}")
    out = np.empty_like(x)
    for j, n in enumerate(chosen):
        p = parameter(n)
        v = np.vectorize(p.check)(x[..., j]) if x[..., j].size else x[..., j]
        if p.scale == "log":
            out[..., j] = (np.log(v) - np.log(p.low)) / (np.log(p.high) - np.log(p.low))
        else:
            out[..., j] = (v - p.low) / (p.high - p.low)
    return out
