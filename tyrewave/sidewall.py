"""The sidewall below its ring frequency: P2 (Pinnington 2002) section 2.

An inextensible membrane arc of length l_s, pressurised, holding the belt
edge; the angle theta is the half-angle its arc subtends (radius
R = l_s / (2 theta), P2 Figure 2), in (0, pi/2). Stiffnesses are per unit
length of belt and per sidewall unless said otherwise. Time convention
``exp(+i omega t)`` (:mod:`tyrewave.conventions`): a lossy stiffness is
``K (1 + i eta)`` and a mass contributes ``-omega^2 m``.

Exact forms, from the geometry and the equilibrium P2 (1)-(5), stand beside
the paper's small-angle approximations (P2 (7)): the approximations are for
reading, the exact forms for computing.
"""

import numpy as np
from scipy.optimize import brentq

from . import _validate
from .conventions import complex_modulus

__all__ = [
    "arc_radius", "height", "bulge", "displacement_ratio", "displacement_ratio_printed",
    "displacement_ratio_small_angle", "static_force", "equilibrium_angle", "angle_under_load",
    "cavity_volume", "cavity_volume_slope", "tension_stiffness", "tension_stiffness_small_angle",
    "tension_stiffness_aspect", "arc_bending_stiffness", "arc_bending_stiffness_small_angle",
    "dynamic_mass", "dynamic_stiffness", "ring_frequency", "sidewall_tension",
]


def _angle(theta):
    t = np.asarray(theta, dtype=float)
    if np.any(~np.isfinite(t)) or np.any(t <= 0) or np.any(t > np.pi / 2):
        raise ValueError(f"theta must lie in (0, pi/2] rad (the half-angle of the sidewall arc), got {theta!r}")
    return t


def arc_radius(theta, sidewall):
    """Radius of the sidewall arc, R = l_s / (2 theta) [m] (P2 section 2)."""
    return sidewall.length / (2 * _angle(theta))


def height(theta, sidewall):
    """Height of the sidewall, the chord of its arc: l_s sin(theta) / theta [m], P2 (3)."""
    t = _angle(theta)
    return sidewall.length * np.sin(t) / t


def bulge(theta, sidewall):
    """Lateral displacement of the arc's midpoint, l_s (1 - cos theta) / (2 theta) [m], P2 (4)."""
    t = _angle(theta)
    return sidewall.length * (1 - np.cos(t)) / (2 * t)


def displacement_ratio(theta):
    """w_s / w: bulge per belt displacement of the inextensible arc, from P2 (3)-(5) [-].

    ``(d bulge / d theta) / (d height / d theta)
    = (theta sin theta - 1 + cos theta) / (2 (theta cos theta - sin theta))``,
    about ``-3 / (4 theta)`` at small angles: the arc bulges out as the belt
    comes down.

    Notes
    -----
    P2 (6) prints ``(theta/2)(theta cos theta + sin theta)/(theta cos theta - sin theta)``
    (about ``-3/theta + theta``, P2 (8)), which does not follow from (3)-(5); see
    :func:`displacement_ratio_printed` and the book's errata.
    """
    t = _angle(theta)
    return (t * np.sin(t) - 1 + np.cos(t)) / (2 * (t * np.cos(t) - np.sin(t)))


def displacement_ratio_printed(theta):
    """P2 (6) as printed (see :func:`displacement_ratio`)."""
    t = _angle(theta)
    return t / 2 * (t * np.cos(t) + np.sin(t)) / (t * np.cos(t) - np.sin(t))


def displacement_ratio_small_angle(theta):
    """P2 (8) as printed: -3/theta + theta, the small-angle form of the printed (6)."""
    t = _angle(theta)
    return -3 / t + t


def static_force(theta, sidewall):
    """Static force per unit length of belt borne by the section, P2 (11) [N/m].

    ``F = P (l_s cos(theta) / theta - b)``: the pressure on the effective
    length O-O of P2 Figure 3 (both sidewalls together). Positive is tension
    (the belt pulled outwards), negative a compressive load.
    """
    t = _angle(theta)
    return sidewall.pressure * (sidewall.length * np.cos(t) / t - sidewall.width)


def equilibrium_angle(sidewall):
    """The unloaded equilibrium angle theta_0, from theta_0 / cos(theta_0) = l_s / b, P2 (12) [rad]."""
    ratio = sidewall.length / sidewall.width
    return brentq(lambda t: t / np.cos(t) - ratio, 1e-12, np.pi / 2 - 1e-15, xtol=1e-15, rtol=1e-15)


def angle_under_load(force, sidewall):
    """The angle at which the section bears a static force per length ``force`` [N/m], P2 (19).

    A compressive load (force < 0) opens the angle towards pi/2, where the
    section bears its largest load, -P b. Raises ValueError beyond it.
    """
    P, ls, b = sidewall.pressure, sidewall.length, sidewall.width
    if P <= 0:
        raise ValueError("angle_under_load needs pressure > 0 [Pa]")
    if force <= -P * b:
        raise ValueError(f"force must exceed -P b = {-P * b:.4g} N/m, the largest compressive load (theta = pi/2)")
    return brentq(lambda t: ls * np.cos(t) / t - b - force / P, 1e-12, np.pi / 2, xtol=1e-15, rtol=1e-15)


def cavity_volume(theta, sidewall):
    """Cavity cross-section per unit length of belt, P2 (13) [m^2].

    The rectangle b x height plus the two circular segments of the bulging
    sidewalls: ``b l_s (sin(theta)/theta + (l_s/b) (1/(2 theta)) (1 - sin(2 theta)/(2 theta)))``.
    """
    t = _angle(theta)
    b, ls = sidewall.width, sidewall.length
    return b * ls * (np.sin(t) / t + (ls / b) / (2 * t) * (1 - np.sin(2 * t) / (2 * t)))


def cavity_volume_slope(theta, sidewall):
    """dV/d theta, P2 (14) [m^2/rad]: ``(b l_s / theta^2)(theta cos theta - sin theta)(1 - l_s cos theta / (b theta))``.

    Zero at the equilibrium angle: small motions about it leave the volume
    unchanged, and so do not drive the air in the cavity.
    """
    t = _angle(theta)
    b, ls = sidewall.width, sidewall.length
    return b * ls / t**2 * (t * np.cos(t) - np.sin(t)) * (1 - ls * np.cos(t) / (b * t))


def tension_stiffness(theta, sidewall):
    """Static stiffness of one sidewall from its pressure-borne tension, P2 (15)-(17) [N/m^2].

    ``K_T = (1/2)(dF/d theta) / (d height / d theta)
    = -(P/2)(theta sin theta + cos theta)/(theta cos theta - sin theta)``.
    P2 (16), the two derivatives, is misprinted (see the errata); (17) is right.
    Complex with the tension loss factor.
    """
    t = _angle(theta)
    K = -(sidewall.pressure / 2) * (t * np.sin(t) + np.cos(t)) / (t * np.cos(t) - np.sin(t))
    return complex_modulus(K, sidewall.tension_loss_factor)


def tension_stiffness_small_angle(theta, sidewall):
    """P2 (18): ``K_T = P (6 + 3 theta^2 - theta^4) / (4 theta^3)``, real [N/m^2]."""
    t = _angle(theta)
    return sidewall.pressure * (6 + 3 * t**2 - t**4) / (4 * t**3)


def tension_stiffness_aspect(sidewall):
    """P2 (20): ``K_T = (3P/2)(b/l_s)^3`` at the equilibrium angle, the cubic law of the aspect ratio [N/m^2]."""
    return 1.5 * sidewall.pressure * (sidewall.width / sidewall.length) ** 3


def arc_bending_stiffness(theta, sidewall):
    """Stiffness of the pinned arc in bending, P2 (22)-(25) [N/m^2], complex with the bending loss factor.

    ``K_b = 16 B_s theta^3 / (l_s^3 (4 theta + 2 theta cos 2 theta - 3 sin 2 theta))``:
    the complementary energy of the moment ``M = F R (cos - cos theta)`` of a
    force along the chord. At small angles ``30 B_s / (theta^2 l_s^3)``; P2 (26)
    prints 32 (see :func:`arc_bending_stiffness_small_angle`).
    """
    t = _angle(theta)
    B = complex_modulus(sidewall.bending_stiffness, sidewall.bending_loss_factor)
    return 16 * B * t**3 / (sidewall.length**3 * (4 * t + 2 * t * np.cos(2 * t) - 3 * np.sin(2 * t)))


def arc_bending_stiffness_small_angle(theta, sidewall, *, coefficient=32.0):
    """P2 (26): ``coefficient B_s / (theta^2 l_s^3)``; the paper's 32, or 30 from the series of (25)."""
    t = _angle(theta)
    B = complex_modulus(sidewall.bending_stiffness, sidewall.bending_loss_factor)
    return coefficient * B / (t**2 * sidewall.length**3)


def sidewall_tension(theta, sidewall):
    """Static membrane tension N_y = P R = P l_s / (2 theta) [N/m], P2 (2), (9), (56)."""
    return sidewall.pressure * arc_radius(theta, sidewall)


def dynamic_mass(theta, sidewall, *, form="exact"):
    """Mass per unit length the belt carries through the sidewalls' motion, from P2 (1)-(2), (10) [kg/m].

    The belt's own share m_s plus the bulging arcs' inertia turned into a
    vertical force by their tension: ``m_s (1 - (w_s/w) cot(theta))``. With
    ``form="paper"`` the small-angle ratio of P2 (8), which gives the
    coefficient of (27), ``m_s (1 + 3 (6 - 5 theta^2 + theta^4) / (theta^2 (6 - theta^2)))``.
    """
    t = _angle(theta)
    m = sidewall.modal_mass
    if form == "exact":
        return m * (1 - displacement_ratio(t) / np.tan(t))
    if form == "paper":
        return m * (1 + 3 * (6 - 5 * t**2 + t**4) / (t**2 * (6 - t**2)))
    raise ValueError(f"form must be 'exact' or 'paper', got {form!r}")


def dynamic_stiffness(omega, sidewall, *, theta=None, form="exact"):
    """Input dynamic stiffness of the sidewall below its ring frequency, P2 (27) [N/m^2].

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    sidewall : Sidewall
    theta : float, optional
        Sidewall angle [rad]; the unloaded equilibrium angle (12) by default.
    form : {"exact", "paper"}
        ``"exact"``: K_b of (25) + K_T of (17) - omega^2 times the dynamic mass
        from the exact geometry; ``"paper"``: (27) as printed, the small-angle
        forms (18), (26) and the mass of (10) with (8).

    Returns
    -------
    ndarray of complex
        K_s per unit length of belt [N/m^2] under ``exp(+i omega t)``; valid
        below :func:`ring_frequency`.
    """
    w = _validate.frequency(omega)
    t = equilibrium_angle(sidewall) if theta is None else float(_angle(theta))
    if form == "exact":
        K = arc_bending_stiffness(t, sidewall) + tension_stiffness(t, sidewall)
    elif form == "paper":
        K = arc_bending_stiffness_small_angle(t, sidewall) + complex_modulus(
            tension_stiffness_small_angle(t, sidewall), sidewall.tension_loss_factor)
    else:
        raise ValueError(f"form must be 'exact' or 'paper', got {form!r}")
    return K - w**2 * dynamic_mass(t, sidewall, form=form)


def ring_frequency(sidewall, theta=None):
    """Ring frequency of the sidewall arc, P2 (28) [Hz]: ``(1 / (2 pi R)) sqrt(E_s / rho_s)``.

    Below it the curved, inextensible membrane model of this module holds;
    above it the straightened sidewall of P2 section 3.
    """
    t = equilibrium_angle(sidewall) if theta is None else float(_angle(theta))
    return np.sqrt(sidewall.modulus / sidewall.density) / (2 * np.pi * arc_radius(t, sidewall))
