"""The belt as a waveguide across its width: P1 (Pinnington & Briscoe 2002) section 4.

Cross-belt mode m has m half-wavelengths across the width b, ``cos(m pi y / b)``
for even m and ``sin(m pi y / b)`` for odd m, with y = 0 on the midline, so
that every mode has its maximum at the edges y = +-b/2 where the sidewalls
hold it (P1 (42), Figure 9). Time convention ``exp(+i omega t)``, waves
``exp(-i k x)`` (:mod:`tyrewave.conventions`).

How mode m enters the belt model
--------------------------------
Substituting ``w = W exp(-i k x) cos(k_y y)``, ``k_y = m pi / b``, into P1 (41)
turns every y-derivative into a number: the cross-belt bending, tension and
shear terms and the sidewalls become a stiffness per unit area under the
one-dimensional belt of :mod:`tyrewave.belt`,

    K_m(omega) = B'_y k_y^4 + T'_y k_y^2 + K_sidewall,m      [N/m^3]

with ``B'_y = B_y (1 + N_y/S_y)`` and
``T'_y = N_y - B_y (k_sy^2 + k_cy^2 (1 + N_y/S_y))`` (P1 (39)-(40)), and the
sidewalls' modal stiffness ``2 K_s / b`` for m = 0 and ``4 K_s / b`` for m > 0
(P1 (46)). Mode m is then the belt of P1 section 2 on the foundation K_m:
its dispersion relation is P1 (44) and its response to a line force is P1 (34)
with its own roots (P1 section 4: "the substitution of the mode m axial
wavenumber"). P1 (44) adds K_m to the constant term only (``form="paper"``);
``form="eliminated"`` carries it through the elimination of the rotation
as for the sidewall of P1 (9) (see :func:`tyrewave.belt.dispersion_coefficients`),
so that m = 0 is exactly the one-dimensional belt. Either is a one-dimensional
reduction of the plate strip, not its exact solution (the old name
``form="exact"`` warns and means ``"eliminated"``).

The default form
----------------
For m > 0 the default is ``form="plate"`` (tyrewave 0.2; before, ``"eliminated"``):
the exact orthotropic Mindlin strip below, reduced with P1's own mode shapes
(42), which are exact under guided edges (``w_y = 0``, ``psi_y = 0`` at
``y = +-b/2``). It is the plate P1 section 4 describes, solved without
approximation, and it costs what the one-dimensional forms cost
(benchmarks/bench_plate.py). For m = 0 it is identical to ``"eliminated"``.
Over 10 Hz - 10 kHz the one-dimensional forms' roots differ from the plate's by
tens of per cent RMS for m = 2 - 6, most near the pole of K_y (2 - 3 kHz for
m = 2), where the plate's y-rotation resonates: the crossbelt chapter computes
the differences. ``"eliminated"`` and ``"paper"`` stay available by name. Two
consequences of the plate to know: :func:`cut_on_frequencies` returns
:class:`CutOn` tuples (frequency and kind) for it, and its point mobility at the
force has no finite sum (:func:`point_mobility`).

The exact plate strip
---------------------
``form="plate"`` is the orthotropic Mindlin plate (w, psi_x, psi_y; B_x, B_y,
S_x, S_y, N_x, N_y, rho I_x, rho I_y; no twist stiffness) under the mode
shapes (42), which solve it exactly between guided edges (``w_y = psi_y = 0``,
no edge force; :func:`tyrewave.derivations.plate_mode_edges`). Eliminating
psi_y from its 3x3 system leaves the Timoshenko belt in x on the foundation

    K_y(omega) = k_y^2 S_y (B_y k_y^2 - rho I_y omega^2) / (S_y + B_y k_y^2 - rho I_y omega^2) + N_y k_y^2

(:func:`tyrewave.derivations.plate_reduction`), so its relation is the
eliminated one with K_m -> K_y + K_sidewall,m, a quadratic in k^2 as fast as the
one-dimensional belt. Each mode m > 0 has three k = 0 frequencies
(:func:`cut_on_frequencies` with ``form="plate"``): the flexural cut-on, the
x-rotation ``sqrt(S_x / rho I_x)`` and a y-rotation above the pole of K_y. A
twist stiffness D_xy (not in the papers) couples psi_y into the x-waves and
gives three root pairs: :func:`plate_wavenumbers`.

The final term of mu' in P1 (39), ``-rho I_y k_sy^2``, is dropped by the paper
("its inclusion gives a negative total inertia at some frequencies");
``y_rotary_inertia=True`` keeps it (for every m, m = 0 included).
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from . import _validate
from . import belt as _belt
from .conventions import outgoing_root
from .foundation import belt_moduli, cross_moduli, cross_wavenumber, modal_stiffness, sidewall_modal_stiffness

__all__ = [
    "cross_wavenumber",
    "mode_shape",
    "sidewall_modal_stiffness",
    "modal_stiffness",
    "modal_force",
    "CutOn",
    "cut_on_frequencies",
    "cut_on_frequency",
    "rotational_cut_on_frequency",
    "cut_on_frequency_formula",
    "y_rotation_pole_frequency",
    "modal_mobility",
    "point_mobility",
    "point_mobility_terms",
    "plate_wavenumbers",
]


class CutOn(NamedTuple):
    """A k = 0 frequency of a cross-belt mode of the plate strip (:func:`cut_on_frequencies`, ``form="plate"``)."""

    frequency: float  #: f [Hz], lossless
    kind: str  #: "flexural", "x-rotation" or "y-rotation"



@_validate.keyword_only("m", ("y", "m", "belt"))
def mode_shape(y, belt, *, m):
    r"""Cross-belt shape of mode m at y, P1 (42).

    .. math::

        \psi_m(y) = \cos\frac{m\pi y}{b}\ (m\ \text{even}), \quad \sin\frac{m\pi y}{b}\ (m\ \text{odd})

    with y = 0 on the midline; ``|psi_m| = 1`` at the edges y = +-b/2 for every m.

    Parameters
    ----------
    y : array_like
        Position across the belt from its midline [m], finite and in [-b/2, b/2]
        (``ValueError`` otherwise).
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), of width b [m].
    m : int
        Number of half-wavelengths across the width, an integer ``>= 0``: even m a cosine,
        odd m a sine (the old positional call ``mode_shape(y, m, belt)`` warns).

    Returns
    -------
    ndarray of float, shape of y
        The mode shape [-].
    """
    m = _validate.mode_order(m)
    y = np.asarray(y, dtype=float)
    if np.any(~np.isfinite(y)) or np.any(np.abs(y) > belt.width / 2 * (1 + 1e-12)):
        raise ValueError(f"y must lie across the belt, in [-b/2, b/2] = [{-belt.width / 2}, {belt.width / 2}] m")
    arg = m * np.pi * y / belt.width
    return np.cos(arg) if m % 2 == 0 else np.sin(arg)


@_validate.keyword_only("m", ("m",))
def modal_force(*, m):
    r"""Modal line force of mode m per unit point force on the midline, P1 (49): ``b P_m / F_0``.

    .. math::

        P_0 = \frac{F_0}{b}, \quad P_m = \frac{2F_0}{b}\ (m > 0\ \text{even}), \quad P_m = 0\ (m\ \text{odd})

    The projection of the point force ``F_0 delta(x) delta(y)`` on the modes (42); P1 (48) prints
    an extra 1/b, corrected: see errata P1-eq48-prefactor. The mode's norm is b/2 instead of b
    for m > 0; an odd mode's sine shape vanishes on the midline.

    Parameters
    ----------
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword; the old positional call
        ``modal_force(m)`` warns).

    Returns
    -------
    float
        ``b P_m / F_0`` [-]: 1 for m = 0, 2 for even m > 0, 0 for odd m.
    """
    m = _validate.mode_order(m)
    return 1.0 if m == 0 else (2.0 if m % 2 == 0 else 0.0)


@_validate.keyword_only("m", ("belt", "m"))
def cut_on_frequencies(belt, *, m, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False, f_max=2.0e4,
                       twist_stiffness=0.0):
    r"""Frequencies [Hz] where a lossless root of mode m passes through k = 0, ascending.

    P1 (44), corrected: see errata P1-eq44-sidewall-sign (and, in the eliminated form,
    P1-eq10-foundation).

    In the one-dimensional forms (``"eliminated"``, ``"paper"``) found from the dispersion relation itself
    (:func:`tyrewave.belt.dispersion_coefficients`): the frequencies at which its constant term c (the product
    of the two roots k^2, times a) changes sign, bracketed on a logarithmic axis of 4000 points from 0.1 Hz to
    ``f_max`` and refined with scipy.optimize.brentq. For m > 0 the first is the cut-on of the mode (root 1
    starts to propagate) and the second the cut-on of its rotational wave (root 2); for m = 0 without sidewall
    root 1 propagates from 0 Hz and the only one is the rotational cut-on.

    With ``form="plate"``, the default, every k = 0 frequency of the exact plate strip in closed form, each
    with its kind (a tuple of :class:`CutOn`, not an array: the call without ``form`` returns it since
    tyrewave 0.2): the zeros of the 3x3 determinant at k = 0 (:func:`tyrewave.derivations.plate_cut_ons`),

    .. math::

        \rho I_x\omega^2 = S_x + D_{xy}k_y^2 \ (\text{x-rotation}), \quad
        (\mu_x\omega^2 - K_{s,m} - N_yk_y^2)(1 + A/S_y) = k_y^2 A,\ A = B_yk_y^2 - \rho I_y\omega^2

    the second a quadratic in omega^2 whose smaller root is the flexural cut-on and whose larger (above the
    pole of K_y, :func:`tyrewave.foundation.modal_stiffness`) the y-rotation. For m = 0 psi_y vanishes
    (P1 (42)'s ``sin 0``): the flexural k = 0 is ``mu_x omega^2 = 2 K_s / b`` (0 Hz without sidewall, the
    tension wave) and the x-rotation P1 (17)'s rotational cut-on.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); its loss factors are set to 0
        (:meth:`~tyrewave.parameters.Belt.lossless`).
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword; the old positional call
        ``cut_on_frequencies(belt, m)`` warns).
    sidewall_stiffness : float, optional
        K_s of one sidewall [N/m^2], a scalar; its real part is used (lossless). 0 by default.
    form : {"eliminated", "paper", "plate"}, optional
        As for :func:`tyrewave.belt.dispersion_coefficients`.
    y_rotary_inertia : bool, optional
        Keep the term ``-rho I_y k_sy^2`` of mu' in P1 (39); False by default (not with ``"plate"``).
    f_max : float, optional
        Upper end of the search [Hz], ``> 0.1``; 20 kHz by default.
    twist_stiffness : float, optional
        D_xy [N m], ``>= 0``, for ``form="plate"`` only (see :func:`plate_wavenumbers`); 0 by default.

    Returns
    -------
    ndarray of float, shape ``(n,)``, or tuple of CutOn
        The n sign changes in (0.1 Hz, f_max) [Hz], ascending; empty if there is none. With
        ``form="plate"``: a tuple of :class:`CutOn` (frequency [Hz], kind), ascending, those in
        [0, f_max].
    """
    D = _validate.twist_stiffness(twist_stiffness)
    if _validate.belt_form(form) == "plate":
        _validate.plate_without_y_rotary_inertia(y_rotary_inertia)
        return _plate_cut_ons(belt, _validate.mode_order(m), float(np.real(sidewall_stiffness)), D, f_max)
    if D:
        raise ValueError(f"twist_stiffness applies to form='plate' only, got {twist_stiffness!r} with form={form!r}")
    lossless = belt.lossless()
    ks = float(np.real(sidewall_stiffness))

    def const(f):
        _, _, c = _belt.dispersion_coefficients(
            2 * np.pi * f, lossless, m=m, sidewall_stiffness=ks, form=form, y_rotary_inertia=y_rotary_inertia
        )
        return np.real(c)

    return _sign_changes(const, f_max)


def _plate_cut_ons(belt, m, ks, twist, f_max):
    """The k = 0 frequencies of the lossless plate strip, :func:`cut_on_frequencies` with ``form="plate"``."""
    ky = cross_wavenumber(belt, m=m)
    mu, rIx, rIy = belt.mass_per_area, belt.rotary_inertia, belt.rotary_inertia_y
    By, Ny = belt.bending_stiffness_y, belt.tension_y
    sy = 0.0 if np.isinf(belt.shear_stiffness_y) else 1.0 / belt.shear_stiffness_y
    G = float(np.real(sidewall_modal_stiffness(belt, ks, m=m))) + Ny * ky**2
    found = []
    if m == 0:  # psi_y = P_y sin(0) = 0: the vertical balance alone
        omega2 = [(G / mu, "flexural")]
    else:  # a2 W^2 + a1 W + a0 = 0, W = omega^2: (mu W - G)(1 + s_y A) - k_y^2 A = 0, A = B_y k_y^2 - rho I_y W
        a2 = mu * sy * rIy
        a1 = -(mu * (1.0 + sy * By * ky**2) + rIy * (G * sy + ky**2))
        a0 = G * (1.0 + sy * By * ky**2) + By * ky**4
        if a2 == 0:
            omega2 = [(-a0 / a1, "flexural")]
        else:
            q = -0.5 * (a1 - np.sqrt(a1 * a1 - 4.0 * a2 * a0))  # a1 < 0: no cancellation
            low, high = sorted((a0 / q, q / a2))
            omega2 = [(low, "flexural"), (high, "y-rotation")]
    if rIx > 0 and not np.isinf(belt.shear_stiffness):
        omega2.append(((belt.shear_stiffness + twist * ky**2) / rIx, "x-rotation"))
    for W2, kind in omega2:
        f = np.sqrt(W2) / (2 * np.pi) if W2 >= 0 else np.nan
        if f <= f_max:
            found.append(CutOn(float(f), kind))
    return tuple(sorted(found))


def _sign_changes(g, f_max):
    """The frequencies [Hz] where the real function g(f) changes sign on (0.1 Hz, f_max), refined by brentq."""
    f = np.geomspace(0.1, f_max, 4000)
    v = g(f)
    change = np.nonzero(np.sign(v[1:]) != np.sign(v[:-1]))[0]
    return np.array([brentq(lambda x: float(g(x)), f[i], f[i + 1], xtol=1e-9, rtol=1e-12) for i in change])


def _mode_factor_zeros(belt, m, kwargs, f_max=2.0e4):
    """Zeros [Hz] of ``K_m(omega) - omega^2 mu``, the mode's factor of the constant term (lossless, eliminated form).

    In the eliminated form the constant term factors as
    ``(1 - omega^2 rho I / S)(K_m - omega^2 mu) / B``: the first factor vanishes at the
    rotational cut-on ``sqrt(S / rho I)`` for every m, the second at the mode's own cut-on.
    """
    lossless = belt.lossless()
    ks = float(np.real(kwargs.get("sidewall_stiffness", 0.0)))
    yr = kwargs.get("y_rotary_inertia", False)
    def g(f):
        w = 2 * np.pi * np.asarray(f, dtype=float)
        K = modal_stiffness(w, lossless, m=m, sidewall_stiffness=ks, y_rotary_inertia=yr, form="eliminated")[0]
        return np.real(K) - w**2 * belt.mass_per_area
    return _sign_changes(g, kwargs.get("f_max", f_max))


def _factored(kwargs):
    """True where the constant term factors as below: the eliminated form without the y rotary inertia.

    With ``y_rotary_inertia`` K_m itself carries ``rho I_y mu omega^4 / S_y``, and for m = 0 the constant
    term becomes a square that touches zero without changing sign (no rotational cut-on).
    """
    return (_validate.belt_form(kwargs.get("form", _validate.DEFAULT_BELT_FORM)) == "eliminated"
            and not kwargs.get("y_rotary_inertia", False))


@_validate.keyword_only("m", ("belt", "m"))
def cut_on_frequency(belt, *, m, **kwargs):
    r"""Cut-on frequency of mode m [Hz]: where its lossless root 1 passes through k = 0.

    P1 (44), corrected: see errata P1-eq44-sidewall-sign (and P1-eq10-foundation for the
    eliminated form).

    0 for m = 0 without a sidewall (the tension wave propagates from 0 Hz); with a sidewall, the belt/sidewall
    resonance. In the eliminated form, and in the plate (the default) with K_m -> K_y, the constant term of the
    dispersion relation factors as

    .. math::

        c = \left(1 - \frac{\omega^2\rho I}{S_x}\right)\frac{K_m(\omega) - \omega^2\mu_x}{B_x}

    and the cut-on is the first zero of the mode's factor ``K_m - omega^2 mu_x``, which for a
    high mode on a narrow belt lies above the rotational cut-on; with ``form="paper"`` or
    ``y_rotary_inertia`` it is the first zero of c (:func:`cut_on_frequencies`). With ``form="plate"``
    it is the plate's ``"flexural"`` k = 0 frequency (:func:`cut_on_frequencies`).

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), made lossless.
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword; the old positional call
        ``cut_on_frequency(belt, m)`` warns).
    **kwargs
        ``sidewall_stiffness``, ``form``, ``y_rotary_inertia``, ``f_max`` and ``twist_stiffness``, as for
        :func:`cut_on_frequencies`.

    Returns
    -------
    float
        The cut-on frequency [Hz]; NaN if none lies below ``f_max``.
    """
    m = _validate.mode_order(m)
    if m == 0 and not np.any(np.real(kwargs.get("sidewall_stiffness", 0.0))):
        return 0.0
    if _validate.belt_form(kwargs.get("form", _validate.DEFAULT_BELT_FORM)) == "plate":
        return _plate_kind(cut_on_frequencies(belt, m=m, **kwargs), "flexural")
    f = _mode_factor_zeros(belt, m, kwargs) if _factored(kwargs) else cut_on_frequencies(belt, m=m, **kwargs)
    return float(f[0]) if f.size else np.nan


def _plate_kind(cut_ons, kind):
    """The frequency [Hz] of the first of the plate's cut-ons of that kind; NaN if there is none."""
    return next((c.frequency for c in cut_ons if c.kind == kind), np.nan)


@_validate.keyword_only("m", ("belt", "m"))
def rotational_cut_on_frequency(belt, *, m, **kwargs):
    r"""Cut-on frequency of the rotational wave (root 2) of mode m [Hz].

    P1 (44), corrected: see errata P1-eq44-sidewall-sign.

    In the eliminated form it is the zero of the other factor of the constant term
    (see :func:`cut_on_frequency`), the same for every m:

    .. math::

        f_c = \frac{1}{2\pi}\sqrt{\frac{S_x}{\rho I}}

    (:func:`tyrewave.belt.rotational_cut_on`; P1 prints 1.5 kHz, errata P1-fig4-cut-on). With
    ``form="paper"`` or ``y_rotary_inertia`` it is the second zero of the constant term of
    :func:`cut_on_frequencies` (the first for m = 0 without a sidewall). With ``form="plate"`` it is
    the plate's ``"x-rotation"``, ``sqrt(S_x / rho I_x) / 2 pi`` without twist, P1's rotational wave of
    section 2 for every m; the plate's ``"y-rotation"`` is in :func:`cut_on_frequencies`.

    Parameters
    ----------
    belt, m, **kwargs
        As for :func:`cut_on_frequency` (m an integer ``>= 0``, keyword; the old positional
        call ``rotational_cut_on_frequency(belt, m)`` warns).

    Returns
    -------
    float
        The rotational cut-on [Hz]; ``inf`` without shear flexibility or rotary inertia (eliminated
        form); NaN where the constant term only touches zero.
    """
    m = _validate.mode_order(m)
    if _validate.belt_form(kwargs.get("form", _validate.DEFAULT_BELT_FORM)) == "plate":
        return _plate_kind(cut_on_frequencies(belt, m=m, **kwargs), "x-rotation")
    if _factored(kwargs):
        return float(_belt.rotational_cut_on(belt))
    f = cut_on_frequencies(belt, m=m, **kwargs)
    first = 0 if (m == 0 and not np.any(np.real(kwargs.get("sidewall_stiffness", 0.0)))) else 1
    return float(f[first]) if f.size > first else np.nan


@_validate.keyword_only("m", ("belt", "m"))
def cut_on_frequency_formula(belt, *, m):
    r"""Cut-on frequency of mode m [Hz] in closed form: P1 (39)-(40) and (44), lossless, no sidewall.

    k = 0 is a root of (44) without sidewall (its l_y is the width b, errata
    P1-eq44-sidewall-sign) when ``mu' omega^2 = B'_y k_y^4 + T'_y k_y^2``, with the final term of
    mu' (39) dropped as in the paper: a quadratic in omega^2,

    .. math::

        \frac{\mu_x\rho I_x}{S_x}\omega^4
        - \left(\mu_x + k_y^2\left(\frac{B_y\mu_x}{S_y} + \rho I_y(1 + \phi_y)\right)\right)\omega^2
        + B'_y k_y^4 + N_y k_y^2 = 0,

    whose smaller root is the cut-on (the larger is near the rotational cut-on); ``k_y = m pi / b``,
    ``phi_y = N_y / S_y``, ``B'_y = B_y (1 + phi_y)``. This is the ``form="paper"`` relation; the
    package's default (:func:`cut_on_frequency`) differs from it by the terms of errata
    P1-eq10-foundation.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the real x and y moduli, mu_x, rho I_x,
        rho I_y and b (loss factors ignored).
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword; the old positional call
        ``cut_on_frequency_formula(belt, m)`` warns).

    Returns
    -------
    float
        The cut-on frequency [Hz] (0 for m = 0).
    """
    m = _validate.mode_order(m)
    b = belt
    ky = cross_wavenumber(b, m=m)
    sx = 0.0 if np.isinf(b.shear_stiffness) else 1.0 / b.shear_stiffness
    sy = 0.0 if np.isinf(b.shear_stiffness_y) else 1.0 / b.shear_stiffness_y
    phi_y = b.tension_y * sy
    A = b.mass_per_area * b.rotary_inertia * sx
    Bq = b.mass_per_area + ky**2 * (b.bending_stiffness_y * b.mass_per_area * sy + b.rotary_inertia_y * (1 + phi_y))
    C = b.bending_stiffness_y * (1 + phi_y) * ky**4 + b.tension_y * ky**2
    w2 = C / Bq if A == 0 else (Bq - np.sqrt(Bq**2 - 4 * A * C)) / (2 * A)
    return float(np.sqrt(w2) / (2 * np.pi))


def y_rotation_pole_frequency(belt, *, m):
    r"""The pole of the plate's foundation K_y of mode m [Hz], lossless: the y-rotation of a cross-section at w = 0.

    .. math::

        f_p = \frac{1}{2\pi}\sqrt{\frac{S_y + B_y k_y^2}{\rho I_y}}, \quad k_y = \frac{m\pi}{b}

    (:func:`tyrewave.foundation.modal_stiffness` with ``form="plate"``). Just below it K_y is large and
    negative (mass-like), just above large and positive; the plate's y-rotation k = 0 frequency
    (:func:`cut_on_frequencies`) lies above it.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses S_y, B_y, rho I_y and b (loss factors ignored).
    m : int
        Cross-belt mode order, an integer ``>= 1`` (keyword).

    Returns
    -------
    float
        f_p [Hz]; ``inf`` for S_y = inf or rho I_y = 0.
    """
    m = _validate.mode_order(m)
    if m == 0:
        raise ValueError("m must be >= 1 for the pole of K_y (mode 0 has no psi_y), got 0")
    if np.isinf(belt.shear_stiffness_y) or belt.rotary_inertia_y == 0:
        return np.inf
    ky = cross_wavenumber(belt, m=m)
    return float(np.sqrt((belt.shear_stiffness_y + belt.bending_stiffness_y * ky**2) / belt.rotary_inertia_y)
                 / (2 * np.pi))


@_validate.keyword_only("m", ("omega", "belt", "m", "x"))
def modal_mobility(omega, belt, x=0.0, *, m, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""Modal mobility per width of mode m for a point force on the midline, P1 (47)-(49).

    The mode's modal force (49) times its line-force mobility, P1 (34) with the roots of mode m
    (the substitution of k_mx for k_x of P1 section 4):

    .. math::

        \frac{b\,\dot w_m(x)}{F_0} = \frac{b P_m}{F_0}\, Y_m(x)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); mode m is the one-dimensional belt on
        the foundation K_m (:func:`tyrewave.foundation.modal_stiffness`).
    x : array_like, optional
        Distance along the midline from the force [m], finite, broadcastable with omega; 0 (the
        input mobility) by default.
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword; the old positional call
        ``modal_mobility(omega, belt, m, x)`` warns).
    sidewall_stiffness, form, y_rotary_inertia
        As for :func:`tyrewave.belt.wavenumbers`.

    Returns
    -------
    ndarray of complex
        ``b w_dot_m(x) / F_0`` [m s^-1 / (N m^-1)], of the broadcast shape of omega and x, under
        ``exp(+i omega t)``. For m = 0 it is the one-dimensional input (x = 0) or transfer
        mobility; for even m > 0 it tends to twice that above the mode's cut-on; 0 for odd m.
    """
    Y = _belt.transfer_mobility(omega, belt, x, m=m, sidewall_stiffness=sidewall_stiffness, form=form,
                                y_rotary_inertia=y_rotary_inertia)
    return modal_force(m=m) * Y


@_validate.keyword_only("m_max", ("omega", "belt", "m_max", "x"))
def point_mobility_terms(omega, belt, x=0.0, *, m_max, sidewall_stiffness=0.0, form="plate"):
    """The terms of the point mobility at (x, 0) of a point force at (0, 0), m = 0, 2, ..., m_max, P1 (42), (47)-(49).

    Term m is :func:`modal_mobility` divided by the width, ``w_dot_m(x) / F_0``; odd modes vanish
    on the midline and are left out.

    Parameters
    ----------
    omega, belt, x, sidewall_stiffness, form
        As for :func:`point_mobility` (omega [rad/s] ``>= 0``, x [m] on the midline, 0 by
        default).
    m_max : int
        Highest mode order, an integer ``>= 0`` (an odd m_max is lowered by one; keyword, the old
        positional call ``point_mobility_terms(omega, belt, m_max, x)`` warns).

    Returns
    -------
    ndarray of complex, shape ``(m_max // 2 + 1,) + broadcast shape of omega and x``
        Term m [m s^-1 / N], in the order m = 0, 2, 4, ...
    """
    if _validate.mode_order(m_max) % 2:
        m_max -= 1
    return np.stack([
        modal_mobility(omega, belt, x, m=m, sidewall_stiffness=sidewall_stiffness, form=form) / belt.width
        for m in range(0, m_max + 1, 2)
    ])


def point_mobility(omega, belt, x=0.0, *, m_max=40, sidewall_stiffness=0.0, form="plate", tail=True):
    r"""Mobility of the belt to a point force on its midline, the sum over modes, P1 section 4, (42) and (47)-(49).

    .. math::

        \frac{\dot w(x, 0)}{F_0} = \frac{1}{b}\sum_{m = 0, 2, 4, \dots}^{m_{max}} \frac{b\,\dot w_m(x)}{F_0}
        \ (+\ \text{tail})

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), of width b; its even modes are summed.
    x : array_like, optional
        Distance along the midline from the force [m], broadcastable with omega; 0 by default.
    m_max : int, optional
        Highest mode order summed, an integer ``>= 0`` (even modes only: odd modes vanish on the
        midline); 40 by default.
    sidewall_stiffness, form
        As for :func:`tyrewave.belt.wavenumbers`.
    tail : bool, optional
        Add the sum of the modes above m_max from their asymptote (True by default). A mode of
        high order is far below its cut-on (the cut-ons grow with m): a stiffness-controlled,
        evanescent local deformation of the belt on the foundation B'_y k_y^4 (``"eliminated"``,
        ``"paper"``), whose input mobility falls as k_y^-2, so the terms fall as A / m^2 and the
        neglected tail is ``A / (2 (m_max + 1))`` with ``A = term(m_max) m_max^2``. Only meaningful
        at x = 0 (away from the force the terms fall off exponentially and the tail is negligible;
        it is then left out). The plate's foundation is shear-limited, ``K_y -> S_y k_y^2`` for
        ``B_y k_y^2 >> S_y``: its terms fall as 1 / m and the sum at the force grows as ln m_max
        without bound (a point load on a shear-deformable plate has an infinite deflection under
        it), so with ``form="plate"`` at x = 0 there is no tail to add: ``tail=True`` raises a
        ValueError there (pass ``tail=False`` for the truncated sum, or a one-dimensional form).

    Returns
    -------
    ndarray of complex
        ``w_dot(x, 0) / F_0`` [m s^-1 / N], of the broadcast shape of omega and x.
    """
    at_force = np.all(np.asarray(x) == 0)
    if tail and at_force and _validate.belt_form(form) == "plate":
        raise ValueError("tail=True at the force (x = 0) needs terms that fall as 1/m^2; the plate's (form='plate', "
                         "the default) fall as 1/m and their sum grows as ln m_max: pass tail=False for the "
                         "truncated sum, or form='eliminated' or form='paper'")
    terms = point_mobility_terms(omega, belt, x, m_max=m_max, sidewall_stiffness=sidewall_stiffness, form=form)
    total = terms.sum(axis=0)
    M = m_max - (m_max % 2)
    if tail and M > 0 and at_force:
        total = total + terms[-1] * M**2 / (2.0 * (M + 1))
    return total


@_validate.keyword_only("m", ("omega", "belt", "m"))
def plate_wavenumbers(omega, belt, *, m, twist_stiffness=0.0, sidewall_stiffness=0.0):
    r"""The three root pairs of the plate strip with twist stiffness D_xy (not in the papers), mode m.

    The orthotropic Mindlin plate of :func:`tyrewave.derivations.plate_energy` with the twist energy
    ``D_xy (psi_x,y + psi_y,x)^2 / 2`` under P1's mode shapes (42): the twist puts ``-D_xy k^2`` on psi_y
    and couples it to psi_x, so psi_y takes part in the x-waves and the determinant of the 3x3 system
    (:func:`tyrewave.derivations.plate_mode_system`) is a cubic in ``q = k^2``. With
    ``M_11 = mu omega^2 - K_s,m - (S_y + N_y) k_y^2 - (S_x + N_x) q``,
    ``M_22 = rho I_x omega^2 - S_x - D_xy k_y^2 - B_x q`` and
    ``M_33 = rho I_y omega^2 - S_y - B_y k_y^2 - D_xy q``,

    .. math::

        \det = M_{11}M_{22}M_{33} - D_{xy}^2k_y^2q\,M_{11} - S_x^2q\,M_{33} - 2S_xS_yD_{xy}k_y^2q
        - S_y^2k_y^2M_{22} = 0

    (P1's plate, :func:`tyrewave.belt.wavenumbers` with ``form="plate"``, at ``D_xy = 0``, when the q^3
    term vanishes). Solved at every omega at once: the eigenvalues of the cubic's companion matrices,
    polished by two Newton steps; in the Kirchhoff limit the twist is P1 (38)'s cross-modulus
    ``B_xy = 2 D_xy``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); complex moduli from its loss factors (the twist takes
        the bending loss factor). With ``twist_stiffness > 0`` its shear stiffnesses S_x, S_y must be
        finite (``ValueError``).
    m : int
        Cross-belt mode order, an integer ``>= 0``.
    twist_stiffness : float, optional
        D_xy [N m], finite and ``>= 0`` (``ValueError`` otherwise); 0 by default.
    sidewall_stiffness : array_like, optional
        K_s of one sidewall [N/m^2], as for :func:`tyrewave.belt.wavenumbers`; 0 by default.

    Returns
    -------
    k : ndarray of complex, shape ``omega.shape + (3,)``
        Root 1, root 2 and root 3 [rad/m], each the outgoing root (``Im k <= 0``, ``Re k > 0`` where real)
        under ``exp(+i omega t)``, waves ``exp(-i k x)``. Root 3 is the psi_y branch, the root with the
        largest ``|k^2|`` (for a small D_xy, ``k_3^2 -> -(S_y + B_y k_y^2 - rho I_y omega^2) / D_xy``); roots
        1 and 2 are the other two, root 1 the larger ``Re k^2``, as in :func:`tyrewave.belt.wavenumbers`.
        Where the twist vanishes (``D_xy = 0``), and for m = 0 (psi_y is ``P_y sin 0 = 0``: the mode has no
        psi_y), roots 1 and 2 are exactly those of ``form="plate"`` and root 3 is infinite, in the
        direction of the limit ``D_xy -> 0+``, ``sqrt(-(S_y + B_y k_y^2 - rho I_y omega^2))``: without twist
        psi_y is a local resonance of each cross-section, at the pole of K_y, not a wave.
    """
    w = _validate.frequency(omega)
    D = _validate.twist_stiffness(twist_stiffness)
    m = _validate.mode_order(m)
    ky = cross_wavenumber(belt, m=m)
    B, sx, N = belt_moduli(belt)
    By, sy, Ny = cross_moduli(belt)
    Dc = D * (1.0 + 1j * belt.bending_loss_factor)
    Ks = sidewall_modal_stiffness(belt, sidewall_stiffness, m=m)
    mu, rIx, rIy = belt.mass_per_area, belt.rotary_inertia, belt.rotary_inertia_y
    shape = np.broadcast(w, Ks).shape
    if D == 0 or m == 0:
        k12 = _belt.wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, form="plate")
        if sy:  # k_3^2 -> -(S_y + B_y k_y^2 - rho I_y omega^2) / D_xy
            direction = outgoing_root(np.sqrt(-(1.0 / sy + By * ky**2 - rIy * w**2)))
        else:
            direction = np.full(w.shape, -1j)
        direction = np.broadcast_to(direction, shape)
        k3 = np.empty(shape, dtype=complex)
        k3.real = np.where(direction.real != 0, np.inf, 0.0)
        k3.imag = np.where(direction.imag != 0, -np.inf, 0.0)
        return np.concatenate([k12, k3[..., None]], axis=-1)
    if sx == 0 or sy == 0:
        raise ValueError("twist_stiffness > 0 needs finite shear_stiffness and shear_stiffness_y (a Mindlin plate)")
    S, Sy = 1.0 / sx, 1.0 / sy
    # M_ii = p_i + q_i q
    p1, q1 = mu * w**2 - Ks - (Sy + Ny) * ky**2, -(S + N)
    p2, q2 = rIx * w**2 - S - Dc * ky**2, -B
    p3, q3 = rIy * w**2 - Sy - By * ky**2, -Dc
    c3 = q1 * q2 * q3
    c2 = q1 * q2 * p3 + q1 * p2 * q3 + p1 * q2 * q3 - Dc**2 * ky**2 * q1 - S**2 * q3
    c1 = (q1 * p2 * p3 + p1 * q2 * p3 + p1 * p2 * q3 - Dc**2 * ky**2 * p1 - S**2 * p3
          - 2.0 * S * Sy * Dc * ky**2 - Sy**2 * ky**2 * q2)
    c0 = p1 * p2 * p3 - Sy**2 * ky**2 * p2
    c3, c2, c1, c0 = np.broadcast_arrays(c3, c2, c1, c0)
    companion = np.zeros(shape + (3, 3), dtype=complex)
    companion[..., 0, 0], companion[..., 0, 1], companion[..., 0, 2] = -c2 / c3, -c1 / c3, -c0 / c3
    companion[..., 1, 0] = companion[..., 2, 1] = 1.0
    q = np.linalg.eigvals(companion)
    for _ in range(2):  # Newton on the cubic itself
        f = ((c3[..., None] * q + c2[..., None]) * q + c1[..., None]) * q + c0[..., None]
        df = (3.0 * c3[..., None] * q + 2.0 * c2[..., None]) * q + c1[..., None]
        with np.errstate(divide="ignore", invalid="ignore"):
            q = np.where(df != 0, q - f / df, q)
    order = np.argsort(np.abs(q), axis=-1)
    q = np.take_along_axis(q, order, axis=-1)
    swap = q[..., 1].real > q[..., 0].real
    r1, r2 = np.where(swap, q[..., 1], q[..., 0]), np.where(swap, q[..., 0], q[..., 1])
    return outgoing_root(np.sqrt(np.stack([r1, r2, q[..., 2]], axis=-1)))
