"""The sidewall below its ring frequency (P2 (Pinnington 2002) section 2) and above it (section 3).

An inextensible membrane arc of length l_s, pressurised, holding the belt
edge; the angle theta is the half-angle its arc subtends (radius
R = l_s / (2 theta), P2 Figure 2), in (0, pi/2). Stiffnesses are per unit
length of belt and per sidewall unless said otherwise. Time convention
``exp(+i omega t)`` (:mod:`tyrewave.conventions`): a lossy stiffness is
``K (1 + i eta)`` and a mass contributes ``-omega^2 m``.

Exact forms, from the geometry and the equilibrium P2 (1)-(5), and for the
sidewall's inertia from the kinetic energy of the same arc deformation,
stand beside the paper's small-angle approximations (P2 (7)): the
approximations are for reading, the exact forms for computing.
"""

import warnings

import numpy as np
from scipy.optimize import brentq

from . import _validate
from .conventions import complex_modulus, outgoing_root
from .parameters import BELT_WAVE_SPEED

__all__ = [
    "arc_radius", "height", "bulge", "displacement_ratio", "displacement_ratio_printed",
    "displacement_ratio_small_angle", "static_force", "equilibrium_angle", "angle_under_load",
    "cavity_volume", "cavity_volume_slope", "tension_stiffness", "tension_stiffness_small_angle",
    "tension_stiffness_aspect", "arc_bending_stiffness", "arc_bending_stiffness_small_angle",
    "dynamic_mass", "dynamic_stiffness", "own_resonance", "ring_frequency", "sidewall_tension",
    "longitudinal_wavenumber",
    "longitudinal_stiffness", "out_of_plane_wavenumbers", "out_of_plane_wavenumbers_approx", "out_of_plane_stiffness",
    "out_of_plane_stiffness_matrix", "out_of_plane_limits", "regime_frequency", "straight_stiffness",
    "transfer_contributions", "above_ring_frequency", "tension_limit_stiffness", "paper_spectrum",
    "tension_wave_speed", "tangential_stiffness",
]


def _angle(theta):
    t = np.asarray(theta, dtype=float)
    if np.any(~np.isfinite(t)) or np.any(t <= 0) or np.any(t > np.pi / 2):
        raise ValueError(f"theta must lie in (0, pi/2] rad (the half-angle of the sidewall arc), got {theta!r}")
    return t


def arc_radius(theta, sidewall):
    """Radius of the sidewall arc, R = l_s / (2 theta) [m] (P2 section 2).

    The arc of fixed length l_s subtends the angle 2 theta (P2 Figure 2); R sets
    the membrane tension ``N_y = P R`` (P2 (2)) and the ring frequency (P2 (28)).

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    R : ndarray or float, shape of theta
        Radius of the arc [m], > 0.
    """
    return sidewall.length / (2 * _angle(theta))


def height(theta, sidewall):
    r"""Height of the sidewall, the chord of its arc: l_s sin(theta) / theta [m], P2 (3).

    .. math::

        \hat w = \frac{l_s \sin\theta}{\theta}

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    height : ndarray or float, shape of theta
        The radial distance from the hub to the belt edge [m], in (2 l_s / pi, l_s).
    """
    t = _angle(theta)
    return sidewall.length * np.sin(t) / t


def bulge(theta, sidewall):
    r"""Lateral displacement of the arc's midpoint, l_s (1 - cos theta) / (2 theta) [m], P2 (4).

    .. math::

        \hat w_s = \frac{l_s (1 - \cos\theta)}{2\theta}

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    bulge : ndarray or float, shape of theta
        Outward displacement of the arc's midpoint from its chord [m], >= 0.
    """
    t = _angle(theta)
    return sidewall.length * (1 - np.cos(t)) / (2 * t)


def displacement_ratio(theta):
    r"""w_s / w: bulge per belt displacement of the inextensible arc, from P2 (3)-(5) [-].

    ``(d bulge / d theta) / (d height / d theta)
    = (theta sin theta - 1 + cos theta) / (2 (theta cos theta - sin theta))``,
    about ``-3 / (4 theta)`` at small angles: the arc bulges out as the belt
    comes down.

    .. math::

        \frac{w_s}{w} = \frac{d\hat w_s/d\theta}{d\hat w/d\theta}
        = \frac{\theta\sin\theta - 1 + \cos\theta}{2(\theta\cos\theta - \sin\theta)}
        \approx -\frac{3}{4\theta}

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].

    Returns
    -------
    ratio : ndarray or float, shape of theta
        w_s / w [-], < 0 on (0, pi/2]: a positive (outward) belt displacement w
        draws the bulge in.

    Notes
    -----
    P2 (6) prints ``(theta/2)(theta cos theta + sin theta)/(theta cos theta - sin theta)``
    (about ``-3/theta + theta``, P2 (8)), which does not follow from (3)-(5); see
    :func:`displacement_ratio_printed` and the book's errata (erratum ``P2-eq6-ratio``
    of :mod:`tyrewave.errata`). This function implements the corrected form,
    derived with sympy in :func:`tyrewave.derivations.sidewall_displacement_ratio`.
    """
    t = _angle(theta)
    return (t * np.sin(t) - 1 + np.cos(t)) / (2 * (t * np.cos(t) - np.sin(t)))


def displacement_ratio_printed(theta):
    r"""P2 (6) as printed (see :func:`displacement_ratio`).

    .. math::

        \frac{w_s}{w} = \frac{\theta}{2}\,
        \frac{\theta\cos\theta + \sin\theta}{\theta\cos\theta - \sin\theta}

    Kept to show what the printed form changes; it does not follow from (3)-(5)
    (erratum ``P2-eq6-ratio``).

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].

    Returns
    -------
    ratio : ndarray or float, shape of theta
        w_s / w as printed [-].
    """
    t = _angle(theta)
    return t / 2 * (t * np.cos(t) + np.sin(t)) / (t * np.cos(t) - np.sin(t))


def displacement_ratio_small_angle(theta):
    r"""P2 (8) as printed: -3/theta + theta, the small-angle form of the printed (6).

    .. math::

        \frac{w_s}{w} \approx -\frac{3}{\theta} + \theta

    The corrected ratio tends to ``-3 / (4 theta)`` instead (erratum ``P2-eq6-ratio``,
    :func:`displacement_ratio`).

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].

    Returns
    -------
    ratio : ndarray or float, shape of theta
        w_s / w of the printed (8) [-].
    """
    t = _angle(theta)
    return -3 / t + t


def static_force(theta, sidewall):
    r"""Static force per unit length of belt borne by the section, P2 (11) [N/m].

    ``F = P (l_s cos(theta) / theta - b)``: the pressure on the effective
    length O-O of P2 Figure 3 (both sidewalls together). Positive is tension
    (the belt pulled outwards), negative a compressive load.

    .. math::

        F = P\left(\frac{l_s\cos\theta}{\theta} - b\right)

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses P [Pa], l_s [m] and the belt width b [m].

    Returns
    -------
    F : ndarray or float, shape of theta
        Force per unit length of belt [N/m]; zero at the equilibrium angle (12),
        -P b at theta = pi/2.
    """
    t = _angle(theta)
    return sidewall.pressure * (sidewall.length * np.cos(t) / t - sidewall.width)


def equilibrium_angle(sidewall):
    r"""The unloaded equilibrium angle theta_0, from theta_0 / cos(theta_0) = l_s / b, P2 (12) [rad].

    .. math::

        \frac{\theta_0}{\cos\theta_0} = \frac{l_s}{b}

    the zero of the static force (11), solved by Brent's method.

    Parameters
    ----------
    sidewall : Sidewall
        One sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses the arc length l_s [m] and the belt width b [m] (any ratio l_s / b > 0).
        A Sidewall holds scalars, as every function of this module takes them: arrays go
        in ``omega`` and ``theta``; for a sweep over sidewall parameters, call once per
        sidewall (``dataclasses.replace(SIDEWALL_TABLE_1, length=...)``).

    Returns
    -------
    theta_0 : float
        Half-angle of the unloaded arc [rad], in (0, pi/2).

    Raises
    ------
    ValueError
        If ``sidewall`` is not one sidewall with a scalar, positive length and width.
    """
    try:
        ratio = float(sidewall.length) / float(sidewall.width)
    except (AttributeError, TypeError, ValueError, ZeroDivisionError):
        ratio = np.nan
    if not (np.isfinite(ratio) and ratio > 0):
        raise ValueError("sidewall must be one Sidewall (tyrewave.parameters.Sidewall) with a scalar length l_s > 0 "
                         "and width b > 0 [m]; for several sidewalls call once for each; "
                         f"got {type(sidewall).__name__} {sidewall!r:.80}")
    return brentq(lambda t: t / np.cos(t) - ratio, 1e-12, np.pi / 2 - 1e-15, xtol=1e-15, rtol=1e-15)


def angle_under_load(force, sidewall):
    r"""The angle at which the section bears a static force per length ``force`` [N/m], P2 (19).

    A compressive load (force < 0) opens the angle towards pi/2, where the
    section bears its largest load, -P b. Raises ValueError beyond it.

    .. math::

        \frac{F}{P b} = \frac{l_s\cos\theta}{b\,\theta} - 1

    solved for theta by Brent's method on (0, pi/2).

    Parameters
    ----------
    force : float
        Static force per unit length of belt [N/m], scalar, > -P b (negative:
        compressive, the tyre loaded).
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Needs a pressure P > 0 [Pa].

    Returns
    -------
    theta : float
        Half-angle of the arc under the load [rad], in (0, pi/2].

    Raises
    ------
    ValueError
        If the pressure is not > 0 or ``force <= -P b``.
    """
    P, ls, b = sidewall.pressure, sidewall.length, sidewall.width
    try:
        force = float(force)
    except (TypeError, ValueError):
        raise ValueError(f"force must be one static force per length [N/m], a scalar (for several loads call once "
                         f"for each), got {force!r}") from None
    if not np.isfinite(force):
        raise ValueError(f"force must be a finite static force per length [N/m], got {force!r}")
    if P <= 0:
        raise ValueError("angle_under_load needs pressure > 0 [Pa]")
    if force <= -P * b:
        raise ValueError(f"force must exceed -P b = {-P * b:.4g} N/m, the largest compressive load (theta = pi/2)")
    return brentq(lambda t: ls * np.cos(t) / t - b - force / P, 1e-12, np.pi / 2, xtol=1e-15, rtol=1e-15)


def cavity_volume(theta, sidewall):
    r"""Cavity cross-section per unit length of belt, P2 (13) [m^2].

    The rectangle b x height plus the two circular segments of the bulging
    sidewalls: ``b l_s (sin(theta)/theta + (l_s/b) (1/(2 theta)) (1 - sin(2 theta)/(2 theta)))``.

    .. math::

        V = b l_s\left(\frac{\sin\theta}{\theta}
        + \frac{l_s}{b}\,\frac{1}{2\theta}\left(1 - \frac{\sin 2\theta}{2\theta}\right)\right)

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    V : ndarray or float, shape of theta
        Cross-sectional area of the cavity [m^2] (volume per unit length of belt).
    """
    t = _angle(theta)
    b, ls = sidewall.width, sidewall.length
    return b * ls * (np.sin(t) / t + (ls / b) / (2 * t) * (1 - np.sin(2 * t) / (2 * t)))


def cavity_volume_slope(theta, sidewall):
    r"""dV/d theta, P2 (14) [m^2/rad]: the slope of the cavity cross-section with the angle.

    ``(b l_s / theta^2)(theta cos theta - sin theta)(1 - l_s cos theta / (b theta))``.

    Zero at the equilibrium angle: small motions about it leave the volume
    unchanged, and so do not drive the air in the cavity.

    .. math::

        \frac{dV}{d\theta} = \frac{b l_s}{\theta^2}(\theta\cos\theta - \sin\theta)
        \left(1 - \frac{l_s\cos\theta}{b\,\theta}\right)

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    dV_dtheta : ndarray or float, shape of theta
        Slope of the cavity cross-section with the angle [m^2/rad].
    """
    t = _angle(theta)
    b, ls = sidewall.width, sidewall.length
    return b * ls / t**2 * (t * np.cos(t) - np.sin(t)) * (1 - ls * np.cos(t) / (b * t))


def tension_stiffness(theta, sidewall):
    r"""Static stiffness of one sidewall from its pressure-borne tension, P2 (15)-(17) [N/m^2].

    ``K_T = (1/2)(dF/d theta) / (d height / d theta)
    = -(P/2)(theta sin theta + cos theta)/(theta cos theta - sin theta)``.
    P2 (16), the two derivatives, is misprinted (see the errata); (17) is right.
    Complex with the tension loss factor.

    .. math::

        K_T = \frac{\tfrac12\,dF/d\theta}{d\hat w/d\theta}
        = -\frac{P}{2}\,\frac{\theta\sin\theta + \cos\theta}{\theta\cos\theta - \sin\theta}
        \,(1 + i\eta_T)

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses P [Pa] and the tension loss factor eta_T [-].

    Returns
    -------
    K_T : ndarray of complex, shape of theta
        Stiffness per unit length of belt of one sidewall [N/m^2], Re > 0 on
        (0, pi/2].

    Notes
    -----
    The derivatives of (16) are printed with a product for a sum and without l_s
    (erratum ``P2-eq16-derivatives``); their ratio (17), implemented here, is
    right. Time convention ``exp(+i omega t)``, waves ``exp(-i k y)``
    (:mod:`tyrewave.conventions`): a lossy modulus is ``E (1 + i eta)`` and the
    roots are the outgoing ones, ``Im k <= 0``; the signs of the imaginary parts
    depend on it.
    """
    t = _angle(theta)
    K = -(sidewall.pressure / 2) * (t * np.sin(t) + np.cos(t)) / (t * np.cos(t) - np.sin(t))
    return complex_modulus(K, sidewall.tension_loss_factor)


def tension_stiffness_small_angle(theta, sidewall):
    r"""P2 (18): ``K_T = P (6 + 3 theta^2 - theta^4) / (4 theta^3)``, real [N/m^2].

    .. math::

        K_T \approx \frac{P}{4\theta^3}(6 + 3\theta^2 - \theta^4)

    the small-angle series (7) of (17), without the loss factor.

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    K_T : ndarray or float, shape of theta
        Stiffness per unit length of belt of one sidewall [N/m^2], real.
    """
    t = _angle(theta)
    return sidewall.pressure * (6 + 3 * t**2 - t**4) / (4 * t**3)


def tension_stiffness_aspect(sidewall):
    r"""P2 (20): ``K_T = (3P/2)(b/l_s)^3`` at the equilibrium angle, the cubic law of the aspect ratio [N/m^2].

    .. math::

        K_T \approx \frac{3P}{2}\left(\frac{b}{l_s}\right)^3

    (18) at the small equilibrium angle theta_0 ~ l_s / b of (12).

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    K_T : float
        Stiffness per unit length of belt of one sidewall [N/m^2], real.
    """
    return 1.5 * sidewall.pressure * (sidewall.width / sidewall.length) ** 3


def arc_bending_stiffness(theta, sidewall):
    r"""Stiffness of the pinned arc in bending, P2 (22)-(25) [N/m^2], complex with the bending loss factor.

    ``K_b = 16 B_s theta^3 / (l_s^3 (4 theta + 2 theta cos 2 theta - 3 sin 2 theta))``:
    the complementary energy of the moment ``M = F R (cos - cos theta)`` of a
    force along the chord. At small angles ``30 B_s / (theta^2 l_s^3)``; P2 (26)
    prints 32 (see :func:`arc_bending_stiffness_small_angle`).

    .. math::

        K_b = \frac{16 B_s (1 + i\eta_b)}{l_s^3}\,
        \frac{\theta^3}{4\theta + 2\theta\cos 2\theta - 3\sin 2\theta}

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses B_s [N m], l_s [m] and the bending loss factor eta_b [-].

    Returns
    -------
    K_b : ndarray of complex, shape of theta
        Bending stiffness per unit length of belt of one sidewall [N/m^2].

    Notes
    -----
    The package uses (25) itself; its series starts at ``30 B_s / (theta^2 l_s^3)``,
    not the printed 32 of (26) (erratum ``P2-eq26-coefficient``).
    """
    t = _angle(theta)
    B = complex_modulus(sidewall.bending_stiffness, sidewall.bending_loss_factor)
    return 16 * B * t**3 / (sidewall.length**3 * (4 * t + 2 * t * np.cos(2 * t) - 3 * np.sin(2 * t)))


def arc_bending_stiffness_small_angle(theta, sidewall, *, coefficient=32.0):
    r"""P2 (26): ``coefficient B_s / (theta^2 l_s^3)``; the paper's 32, or 30 from the series of (25).

    .. math::

        K_b \approx \frac{c\,B_s (1 + i\eta_b)}{\theta^2 l_s^3}, \qquad c = 32 \text{ (printed) or } 30

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    coefficient : float, optional
        The numerator c [-]: 32.0 (default) as printed in (26), 30.0 the correct
        leading term of the series of (25) (erratum ``P2-eq26-coefficient``).

    Returns
    -------
    K_b : ndarray of complex, shape of theta
        Bending stiffness per unit length of belt of one sidewall [N/m^2].
    """
    t = _angle(theta)
    B = complex_modulus(sidewall.bending_stiffness, sidewall.bending_loss_factor)
    return coefficient * B / (t**2 * sidewall.length**3)


def sidewall_tension(theta, sidewall):
    r"""Static membrane tension N_y = P R = P l_s / (2 theta) [N/m], P2 (2), (9), (56).

    .. math::

        N_y = P R = \frac{P l_s}{2\theta}

    the static part of (9) and the N_y of (56).

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    N_y : ndarray or float, shape of theta
        Tension per unit length of the sidewall's edge [N/m], real (the tension
        loss factor is applied where it is used).
    """
    return sidewall.pressure * arc_radius(theta, sidewall)


def tension_wave_speed(sidewall, *, theta=None):
    r"""Speed of the tension (membrane) wave across the sidewall, c_T = (N_y / mu_s)^(1/2), P2 after (59) [m/s].

    .. math::

        c_T = \sqrt{N_y / \mu_s}, \qquad N_y = P R_s \quad \text{(P2 (2))}

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).

    Returns
    -------
    float
        c_T [m/s], with the lossless tension (0 at 0 bar).
    """
    t = _theta0(sidewall, theta)
    return float(np.sqrt(np.real(sidewall_tension(t, sidewall)) / sidewall.mass_per_area))


def tangential_stiffness(sidewall, *, theta=None, poisson_ratio=0.5):
    r"""Stiffness of one sidewall to a circumferential slip of the belt edge over the rim [N/m^2] (not in P2).

    When the belt moves round by v relative to the rim, the sidewall shears in its own surface:
    every meridian, of length l_s, tilts by v / l_s. Two things resist it, per unit length of belt:
    the rubber's in-plane shear, ``G_s t_s / l_s`` with ``G_s = E_s / (2 (1 + nu))``, and the
    membrane tension N_y of P2 (2), which the tilt turns into a restoring force ``N_y v / l_s``
    (a string under tension displaced at one end):

    .. math::

        K_t = \frac{G_s t_s + N_y}{l_s}, \qquad G_s = \frac{E_s}{2(1 + \nu)}, \quad N_y = \frac{P l_s}{2\theta}

    P2 models the sidewall's radial stiffness only; the closed ring (:mod:`tyrewave.ring`) needs this
    one too, for the belt's rigid translation on its sidewalls (the ring order n = 1) moves the
    belt round relative to the rim at 90 degrees from the force. The arc's curvature is left out
    (the shear is taken over the straightened meridian).

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`): l_s, E_s, t_s, P and the bending loss
        factor, taken as the rubber's loss in shear.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; the unloaded equilibrium angle theta_0
        of P2 (12) by default.
    poisson_ratio : float, optional
        nu of the sidewall rubber [-], in [0, 0.5]; 0.5 (incompressible rubber, G = E / 3) by default.

    Returns
    -------
    complex
        K_t per unit length of belt [N/m^2], ``Im K_t >= 0`` (the rubber's shear complex with the
        bending loss factor, the tension with the tension loss factor), under ``exp(+i omega t)``.
    """
    nu = float(poisson_ratio)
    if not 0.0 <= nu <= 0.5:
        raise ValueError(f"poisson_ratio must be in [0, 0.5], got {poisson_ratio!r}")
    t = _theta0(sidewall, theta)
    shear = complex_modulus(sidewall.modulus / (2 * (1 + nu)) * sidewall.thickness, sidewall.bending_loss_factor)
    tension = complex_modulus(sidewall_tension(t, sidewall), sidewall.tension_loss_factor)
    return complex((shear + tension) / sidewall.length)


#: Below this angle [rad] the energy mass is evaluated from its series (its closed form loses digits as theta^-4).
_SERIES_BELOW = 0.1


def _energy_mass_coefficient(t):
    """m_dyn / (mu_s l_s) of one sidewall by Rayleigh's principle, closed form or series [-]."""
    t = np.asarray(t, dtype=float)
    closed = (4 * t**3 + 3 * t**2 * np.sin(2 * t) + 9 * t * np.cos(2 * t) + 3 * t - 6 * np.sin(2 * t)) / (
        12 * t * (t * np.cos(t) - np.sin(t)) ** 2)
    series = (3 / (10 * t**2) + 61 / 350 + 143 * t**2 / 15750 + 589 * t**4 / 1010625
              + 961 * t**6 / 26276250)
    return np.where(t < _SERIES_BELOW, series, closed)


#: The forms of the sidewall's dynamic mass (:func:`dynamic_mass`) and of K_s below the ring frequency.
_MASS_FORMS = ("energy", "equilibrium", "paper")


def dynamic_mass(theta, sidewall, *, form="energy"):
    r"""Dynamic mass of one sidewall per unit length of belt, as the belt edge feels it [kg/m].

    .. math::

        m_{dyn} = \frac{\mu_s\int_0^{l_s}|\partial\mathbf r/\partial\theta|^2\,ds}{(d\hat w/d\theta)^2}
        = \mu_s l_s\,\frac{4\theta^3 + 3\theta^2\sin 2\theta + 9\theta\cos 2\theta + 3\theta
        - 6\sin 2\theta}{12\theta(\theta\cos\theta - \sin\theta)^2}

    (``form="energy"``; below theta = 0.1 rad its series, which the closed form
    loses digits to).

    Parameters
    ----------
    theta : array_like
        Half-angle of the sidewall arc [rad], in (0, pi/2].
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`); uses mu_s [kg/m^2]
        and l_s [m] (m_s = mu_s l_s / 2 for the other forms).
    form : {"energy", "equilibrium", "paper"}
        ``"energy"`` (default): Rayleigh's principle on the arc's own motion. The
        arc, of fixed length l_s, stays circular; its hub end is fixed and its
        belt end moves radially only (the chord stays perpendicular to the belt,
        the two sidewalls holding the belt symmetrically), so the half-angle
        theta is the one coordinate and the belt displacement is
        ``w = (d height / d theta) delta theta`` (P2 (3), (5)). The kinetic
        energy of the arc, ``T = (1/2) mu_s int_0^l_s |dr/dt|^2 ds``, is then
        ``(1/2) m_dyn w_dot^2`` with

        ``m_dyn = mu_s int |dr/dtheta|^2 ds / (d height/dtheta)^2
        = mu_s l_s (4 theta^3 + 3 theta^2 sin 2theta + 9 theta cos 2theta + 3 theta - 6 sin 2theta)
        / (12 theta (theta cos theta - sin theta)^2)``,

        about ``mu_s l_s (3 / (10 theta^2) + 61/350)`` = ``m_s (3/(5 theta^2) + 61/175)``
        at small angles (derived in :func:`tyrewave.derivations.sidewall_dynamic_mass`);
        the radial motion of the arc's points gives 2/7 mu_s l_s of it there (what
        (1) writes as m_s w_ddot), the lateral bulge the rest.
        ``"equilibrium"``: the lumped equilibrium of P2 (1)-(2), (10) with the derived
        ratio w_s/w (:func:`displacement_ratio`), ``m_s (1 - (w_s/w) cot theta)``, as
        printed for both sidewalls (see Notes). ``"paper"``: the mass coefficient of
        P2 (27) as printed, ``m_s (1 + 3 (6 - 5 theta^2 + theta^4) / (theta^2 (6 - theta^2)))``.
        ``"exact"`` is the former name of ``"equilibrium"`` and is deprecated.

    Returns
    -------
    ndarray
        m_dyn [kg/m], real, shape of theta: the force the sidewall's inertia puts on the belt edge is
        ``m_dyn w_ddot`` per unit length, ``-omega^2 m_dyn w`` under ``exp(+i omega t)``.

    Notes
    -----
    P2 (10) is the force of both sidewalls: it comes from the vertical
    equilibrium (1) of the belt, held by ``2 N_y cos theta``, with the
    horizontal equilibrium (2) of one arc. (15) halves the static part to give
    one sidewall's stiffness (17), but (27) adds the inertia term of (10)
    whole, and with the ratio (8) of the misprinted (6). We believe that the
    mass term of (27) is incorrect because (i) it counts both sidewalls' inertia
    in one sidewall's K_s, which the coupled belt then takes twice (2 K_s / b,
    P1 (9)), and (ii) a lumped equilibrium that holds the arc circular does
    not conserve energy: the force one arc's lateral inertia passes to the
    belt, ``-(m_s/2)(w_s/w) cot theta w_ddot`` from (1)-(2), is not the virtual-work
    conjugate ``m_s (w_s/w)^2 w_ddot`` of that inertia. The kinetic energy of the same
    deformation that gives the stiffnesses (17) and (25) has neither fault.
    At the equilibrium angle of the P1 Table 1 sidewall (theta_0 = 0.537 rad) it
    gives 1.36 kg/m, against 5.29 kg/m for (27) as printed (2.65 halved) and
    1.82 kg/m for the equilibrium form (0.91 halved). Errata ``P2-eq27-mass`` and
    ``P2-eq6-ratio`` of :mod:`tyrewave.errata`; the book's sidewall_static chapter
    derives the energy form.
    """
    t = _angle(theta)
    if form == "exact":
        warnings.warn("dynamic_mass(form='exact') is deprecated: it is the lumped equilibrium mass, now "
                      "form='equilibrium'; the default is the kinetic-energy mass form='energy'",
                      DeprecationWarning, stacklevel=2)
        form = "equilibrium"
    m = sidewall.modal_mass
    if form == "energy":
        return sidewall.mass_per_area * sidewall.length * _energy_mass_coefficient(t)
    if form == "equilibrium":
        return m * (1 - displacement_ratio(t) / np.tan(t))
    if form == "paper":
        return m * (1 + 3 * (6 - 5 * t**2 + t**4) / (t**2 * (6 - t**2)))
    raise ValueError(f"form must be 'energy', 'equilibrium' or 'paper', got {form!r}")


def dynamic_stiffness(omega, sidewall, *, theta=None, form="energy"):
    r"""Input dynamic stiffness of one sidewall below its ring frequency, after P2 (27) [N/m^2].

    .. math::

        K_s(\omega) = K_b(\theta) + K_T(\theta) - \omega^2 m_{dyn}(\theta)

    with K_b of (25) (:func:`arc_bending_stiffness`), K_T of (17)
    (:func:`tension_stiffness`) and the mass of :func:`dynamic_mass`; with
    ``form="paper"``, (27) as printed,

    .. math::

        K_s = \frac{32 B_s}{l_s^3\theta_0^2} + \frac{P}{4\theta_0^3}(6 + 3\theta_0^2 - \theta_0^4)
        - \frac{3\omega^2 m_s}{\theta_0^2}\,\frac{6 - 5\theta_0^2 + \theta_0^4}{6 - \theta_0^2} - \omega^2 m_s

    (B_s and the tension term complex with their loss factors).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`).
    theta : float, optional
        Sidewall angle [rad], in (0, pi/2]; the unloaded equilibrium angle (12) by default.
    form : {"energy", "equilibrium", "paper"}
        ``"energy"`` (default): K_b of (25) + K_T of (17) - omega^2 times the
        kinetic-energy mass of one sidewall (:func:`dynamic_mass`);
        ``"equilibrium"``: the same stiffnesses with the lumped equilibrium mass of
        (10) (the former default, ``"exact"``, deprecated); ``"paper"``: (27) as
        printed, the small-angle forms (18), (26) and the mass of (10) with (8).

    Returns
    -------
    ndarray of complex
        K_s per unit length of belt [N/m^2] under ``exp(+i omega t)``, shape of
        omega; valid below :func:`ring_frequency`. ``Im K_s >= 0`` (passive) with
        loss factors >= 0.

    Notes
    -----
    We believe that the mass term of P2 (27) is incorrect because it carries
    the inertia of both sidewalls, from (10), into one sidewall's stiffness,
    with the misprinted ratio (6); see :func:`dynamic_mass`. The default form
    takes one sidewall's mass from its kinetic energy, which lowers the mass
    term of the P1 Table 1 sidewall by a factor 3.9 from (27) as printed.
    Errata ``P2-eq27-mass``, ``P2-eq6-ratio`` and, for the paper form's 32,
    ``P2-eq26-coefficient``. The mass enters as ``-omega^2 m`` because of the
    time convention ``exp(+i omega t)``; a loss factor enters as ``+i eta``.
    """
    w = _validate.frequency(omega)
    t = _theta0(sidewall, theta)
    if form == "exact":
        warnings.warn("dynamic_stiffness(form='exact') is deprecated: it used the lumped equilibrium mass, now "
                      "form='equilibrium'; the default is the kinetic-energy mass form='energy'",
                      DeprecationWarning, stacklevel=2)
        form = "equilibrium"
    if form in ("energy", "equilibrium"):
        K = arc_bending_stiffness(t, sidewall) + tension_stiffness(t, sidewall)
    elif form == "paper":
        K = arc_bending_stiffness_small_angle(t, sidewall) + complex_modulus(
            tension_stiffness_small_angle(t, sidewall), sidewall.tension_loss_factor)
    else:
        raise ValueError(f"form must be 'energy', 'equilibrium' or 'paper', got {form!r}")
    return K - w**2 * dynamic_mass(t, sidewall, form=form)


def own_resonance(sidewall, *, theta=None, form=None, mass_form=None):
    r"""The sidewall's own resonance below its ring frequency [Hz]: where Re K_s of (27) passes through zero.

    K_s is linear in omega^2 (:func:`dynamic_stiffness`), so its real part passes through
    zero at

    .. math::

        f_s = \frac{1}{2\pi}\sqrt{\frac{\mathrm{Re}\,K_s(0)}{m_{dyn}}}

    the dip of P2 Figures 7 and 8. ``form`` names K_s as :func:`dynamic_stiffness` does,
    its static stiffness and its mass together; ``mass_form`` keeps the static stiffness
    (25) + (17) and changes the mass alone, as :func:`tyrewave.coupled.winkler_resonance`
    does for the belt in P2 (64).

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).
    form : {"energy", "equilibrium", "paper"}, optional
        The K_s of :func:`dynamic_stiffness` in that form: the zero of
        ``Re dynamic_stiffness(omega, sidewall, form=form)``. ``"energy"`` (the default)
        and ``"equilibrium"``: (25) + (17) on the mass of :func:`dynamic_mass` in that
        form; ``"paper"``: (27) as printed, the small-angle (26) + (18) on the printed mass.
    mass_form : {"energy", "equilibrium", "paper"}, optional
        Instead of ``form``: the static stiffness (25) + (17) kept, on the dynamic mass of
        :func:`dynamic_mass` in that form (what the mass alone moves; for ``"energy"`` and
        ``"equilibrium"`` the same as ``form``).

    Returns
    -------
    f : float
        Frequency [Hz] at which ``Re K_s`` passes through zero.

    Raises
    ------
    ValueError
        If both ``form`` and ``mass_form`` are given, or either is not one of the three.

    Notes
    -----
    In tyrewave 0.1.0 ``form="paper"`` meant what ``mass_form="paper"`` means now: the exact
    static stiffness (25) + (17) on the printed mass of (27), the zero of no K_s that
    :func:`dynamic_stiffness` computes. The two differ only through the static stiffness,
    the printed (26), (18) against (25), (17).
    """
    t = _theta0(sidewall, theta)
    if form is not None and mass_form is not None:
        raise ValueError(f"own_resonance takes form (the K_s of dynamic_stiffness) or mass_form (the mass alone, "
                         f"the stiffness (25) + (17) kept), not both; got form={form!r}, mass_form={mass_form!r}")
    if mass_form is None:
        form = "energy" if form is None else form
        K0, mass = dynamic_stiffness(0.0, sidewall, theta=t, form=form), form
    elif mass_form in _MASS_FORMS:
        K0, mass = dynamic_stiffness(0.0, sidewall, theta=t), mass_form
    else:
        raise ValueError(f"mass_form must be one of {_MASS_FORMS}, got {mass_form!r}")
    return float(np.sqrt(float(np.real(K0)) / dynamic_mass(t, sidewall, form=mass)) / (2 * np.pi))


@_validate.keyword_only("theta", ("sidewall", "theta"))
def ring_frequency(sidewall, *, theta=None):
    """Ring frequency of the sidewall arc, P2 (28) [Hz]: ``(1 / (2 pi R)) sqrt(E_s / rho_s)``.

    Below it the curved, inextensible membrane model of this module holds;
    above it the straightened sidewall of P2 section 3.

    .. math::

        f_r = \\frac{1}{2\\pi R}\\sqrt{\\frac{E_s}{\\rho_s}} = \\frac{\\theta_0}{\\pi l_s}\\sqrt{\\frac{E_s}{\\rho_s}}

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses E_s [N/m^2] (real part: no loss factor), rho_s [kg/m^3] and l_s [m].
    theta : float, optional, keyword-only
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`). Passed
        positionally, ``ring_frequency(sidewall, theta)``, it still works and warns
        (``DeprecationWarning``; the positional form goes in the next release).

    Returns
    -------
    f_r : float
        Ring frequency [Hz], > 0.
    """
    t = _theta0(sidewall, theta)
    return np.sqrt(sidewall.modulus / sidewall.density) / (2 * np.pi * arc_radius(t, sidewall))


# ------------------------------------------------------------------ above the ring frequency: P2 section 3
def _theta0(sidewall, theta):
    return equilibrium_angle(sidewall) if theta is None else float(_angle(theta))


def _normal_wavenumber(k, kx):
    """k' = sqrt(k^2 - k_x^2), P2 (59)-(61): the wavenumber across the sidewall of an oblique wave.

    The outgoing root (Im k' <= 0): where k_x > k the wave is evanescent, k' = -i sqrt(k_x^2 - k^2).
    Every function taking ``kx`` comes through here: a k_x that is not real is a ValueError naming it.
    """
    kx = _validate.wavenumber(kx, name="kx")
    return outgoing_root(np.sqrt(np.asarray(k, dtype=complex) ** 2 - kx**2))


def _line_stiffness(omega, mu, k, kx, length, *, form="exact"):
    """Input and transfer stiffness of a strip of length l, fixed at the far end, for one wave type [N/m^2].

    The wave of free wavenumber k (``omega^2 mu / k^2`` is its stiffness T: N_y for the
    membrane, E_s t_s for the rod), driven along the belt with the trace wavenumber k_x,
    crosses the strip as ``exp(-i k_x x - i k' y)`` with ``k' = (k^2 - k_x^2)^(1/2)`` (P2 (59)).
    The force at the edge is T dw/dy, so (time convention ``exp(+i omega t)``)::

        K = i T k' (1 + alpha) / (1 - alpha),   K_T = -i T k' 2 alpha^(1/2) / (1 - alpha),

    ``alpha = exp(-2 i k' l)``; statically ``T / l``. ``form="paper"`` is P2 (57)-(58),
    (62)-(63) as printed, ``i omega^2 mu / k'`` in place of ``i T k'``: the two agree only at
    ``k_x = 0``; with an evanescent field (k_x > k, ``k' = -i k_e``) the printed form is a
    mass, ``-omega^2 mu / k_e``, where the field's edge force is a stiffness ``T k_e``
    (see the errata). At ``k_x = 0`` both are P2 (36) and (54) as stiffnesses.
    """
    kn = _normal_wavenumber(k, kx)
    a = np.exp(-2j * kn * length)
    if form == "exact":
        Z = 1j * omega**2 * mu / k**2 * kn
    elif form == "paper":
        Z = 1j * omega**2 * mu / kn
    else:
        raise ValueError(f"form must be 'exact' or 'paper', got {form!r}")
    return Z * (1 + a) / (1 - a), -Z * 2 * np.exp(-1j * kn * length) / (1 - a)


def longitudinal_wavenumber(omega, sidewall):
    r"""k_L = omega sqrt(rho_s / E_s) [rad/m], P2 (36); E_s complex with the sidewall's loss factor.

    .. math::

        k_L = \omega\sqrt{\frac{\rho_s}{E_s(1 + i\eta_b)}}

    the in-plane (longitudinal) wave of the straightened sidewall (the alpha of (36)).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Uses E_s [N/m^2], rho_s [kg/m^3] and, for the modulus, the bending loss
        factor eta_b [-] (one rubber-cord material).

    Returns
    -------
    k_L : ndarray of complex, shape of omega
        The outgoing root [rad/m], ``Im k_L <= 0`` under ``exp(+i omega t)``.
    """
    w = _validate.frequency(omega)
    E = complex_modulus(sidewall.modulus, sidewall.bending_loss_factor)
    return outgoing_root(w * np.sqrt(sidewall.density / E))


@_validate.dropped_keyword("theta", "the in-plane rod does not depend on the sidewall's angle")
def longitudinal_stiffness(omega, sidewall, *, kx=0.0, form="exact"):
    r"""In-plane input and transfer stiffness K_N, K_NT of the straightened sidewall, P2 (36), (61)-(63) [N/m^2].

    The rod of length l_s and thickness t_s fixed at the hub; ``kx`` is the belt
    wavenumber along the tyre (P2 (59)-(62)): above k_L the in-plane wave across
    the sidewall is evanescent, ``k'_L = -i k_e``, and its edge force is the
    stiffness ``E_s t_s k_e`` (coth-like), not the mass of the printed (62)
    (``form="paper"``, see :func:`_line_stiffness`). The in-plane field is taken as
    one scalar wave of speed ``(E_s / rho_s)^(1/2)``, as in P2. The loss factor of the
    moduli is the sidewall's bending loss factor (one rubber-cord material).

    .. math::

        K_N = i T k'_L\,\frac{1 + \alpha}{1 - \alpha}, \quad
        K_{NT} = -i T k'_L\,\frac{2\alpha^{1/2}}{1 - \alpha}, \quad
        T = E_s t_s, \quad k'_L = (k_L^2 - k_x^2)^{1/2}, \quad \alpha = e^{-2 i k'_L l_s}

    At ``kx = 0`` this is (36), ``K_N = i omega Z_N``; statically ``K_N -> E_s (1 + i eta_b) t_s / l_s``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    kx : array_like, optional
        Wavenumber of the belt motion along the tyre [rad/m], real, scalar or
        broadcastable with omega: 0 (default) under a pad, where the belt moves in
        phase; a belt wave's wavenumber elsewhere (the oblique waves of P2 (59)-(63)).
    form : {"exact", "paper"}
        ``"exact"`` (default): the edge force ``i T k'`` above; ``"paper"``: the
        printed ``i omega^2 mu_s / k'`` of (57), (62) in its place (erratum
        ``P2-eq57-oblique``; the two agree at ``kx = 0``).

    Returns
    -------
    K_N, K_NT : ndarray of complex, shape of omega (broadcast with kx)
        Force put in at the belt edge, and at the hub, per unit displacement of
        the belt edge along the rod, the hub held [N/m^2]; statically
        ``K_NT -> -E_s (1 + i eta_b) t_s / l_s``.

    Notes
    -----
    Unlike its siblings this takes no ``theta``: the rod's E_s, t_s, rho_s and l_s do
    not depend on the angle (the angle enters the transfer paths of
    :func:`straight_stiffness` as cos^2 theta_0 only). The ``theta=`` it once accepted and
    ignored still passes, with a ``DeprecationWarning`` (removed in the next release).

    Errata ``P2-eq57-oblique`` (the printed edge force of the oblique waves) and
    ``P2-eq61-symbol`` ((61) prints k_t for k_L, (62) omega_2 for omega^2).
    Time convention ``exp(+i omega t)``, waves ``exp(-i k y)``
    (:mod:`tyrewave.conventions`): a lossy modulus is ``E (1 + i eta)`` and the
    roots are the outgoing ones, ``Im k <= 0``; the signs of the imaginary parts
    depend on it.
    """
    w = _validate.frequency(omega, allow_zero=False)
    return _line_stiffness(w, sidewall.mass_per_area, longitudinal_wavenumber(w, sidewall), kx, sidewall.length,
                           form=form)


def out_of_plane_wavenumbers(omega, sidewall, *, theta=None):
    r"""Roots k_1 (travelling) and k_2 = -i k_e (evanescent) of P2 (39) [rad/m], shape omega.shape + (2,).

    ``k^4 + chi_y k^2 - k_by^4 = 0`` with ``chi_y = N_y / B_s``, ``N_y = P l_s / (2 theta_0)``
    (P2 (38), (56)) and ``k_by^4 = omega^2 mu_s / B_s``; complex with the loss factors.

    .. math::

        k_{1,2}^2 = -\frac{\chi_y}{2} \pm \sqrt{\frac{\chi_y^2}{4} + k_{by}^4}, \qquad
        \chi_y = \frac{N_y(1 + i\eta_T)}{B_s(1 + i\eta_b)}, \quad
        k_{by}^4 = \frac{\omega^2\mu_s}{B_s(1 + i\eta_b)}

    P2 (40), the roots of (39) for the strip equation (37).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).

    Returns
    -------
    k : ndarray of complex, shape omega.shape + (2,)
        ``k[..., 0] = k_1``, the travelling root, and ``k[..., 1] = k_2 = -i k_e``,
        the evanescent one [rad/m]; outgoing roots, ``Im k <= 0`` under
        ``exp(+i omega t)`` (waves ``exp(-i k y)`` across the sidewall).
    """
    w = _validate.frequency(omega)
    t = _theta0(sidewall, theta)
    B, N = _moduli(t, sidewall)
    chi, kb4 = N / B, w**2 * sidewall.mass_per_area / B
    root = np.sqrt(chi**2 / 4 + kb4)
    return outgoing_root(np.sqrt(np.stack([-chi / 2 + root, -chi / 2 - root], axis=-1)))


def _moduli(theta, sidewall):
    """Complex B_s (1 + i eta) [N m] and N_y (1 + i eta_N) [N/m] of the sidewall at the angle theta (P2 (38))."""
    return (complex_modulus(sidewall.bending_stiffness, sidewall.bending_loss_factor),
            complex_modulus(sidewall_tension(theta, sidewall), sidewall.tension_loss_factor))


def _strip(omega, sidewall, theta, kx):
    """The straightened strip across the sidewall: normal wavenumbers, complex B_s and N_y, length."""
    w = _validate.frequency(omega, allow_zero=False)
    t = _theta0(sidewall, theta)
    k = _normal_wavenumber(out_of_plane_wavenumbers(w, sidewall, theta=t), np.asarray(kx)[..., None])
    B, N = _moduli(t, sidewall)
    return k, B, N, sidewall.length


def out_of_plane_stiffness(omega, sidewall, *, theta=None, kx=0.0, form="exact"):
    r"""Input and transfer stiffness K_Q, K_QT of the straightened sidewall in bending and tension [N/m^2].

    The pinned strip of length l_s across the sidewall (P2 (37)-(53)): with
    ``form="exact"`` the first column of :func:`out_of_plane_stiffness_matrix`; with
    ``form="paper"`` P2 (50) and (53) as printed,

    .. math::

        K_Q = B_s k_1 k_e\left\{\frac{i k_e (1 + \alpha)(k_1^2 + \chi_y)}{(k_e^2 + k_1^2)(1 - \alpha)}
        - \frac{k_1 (k_e^2 + \chi_y)}{k_e^2 + k_1^2}\right\}, \quad
        K_{QT} = -2 B_s\,\frac{i k_1 k_e^2 e^{-i k_1 l_s}(k_1^2 + \chi_y)}{(1 - \alpha)(k_e^2 + k_1^2)}

    with ``alpha = exp(-2 i k_1 l_s)``, k_1 and k_2 = -i k_e the normal wavenumbers of
    (39) (with (59) at ``kx != 0``).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`).
    theta : float, optional
        Sidewall angle [rad], in (0, pi/2] (sets the tension N_y = P l_s / (2 theta)); theta_0 by default.
    kx : array_like
        Belt wavenumber along the tyre [rad/m], real, scalar or broadcastable
        with omega (oblique waves, P2 (59)-(60)); 0 by default.
    form : {"exact", "paper"}
        ``"exact"``: the pinned strip solved directly: four waves (both roots, both
        directions), w = 1 and zero moment at the belt edge, w = 0 and zero moment at
        the hub; force ``F = -(Q + N_y dw/dy)`` at each end (P1 (27)).
        ``"paper"``: P2 (50) and (53) as printed, which keep only the evanescent wave
        from the belt edge. Derived from (45)-(49), the second term of (50) has
        ``k_e^2 - chi_y`` (= k_1^2), not ``k_e^2 + chi_y``; with that correction it
        equals the exact form once ``k_e l_s`` is a few (see the errata). (48) also
        drops the minus sign of P1 (27).

    Returns
    -------
    K_Q, K_QT : ndarray of complex, shape of omega (broadcast with kx)
        Force per unit length at the belt edge and at the hub per unit belt
        displacement [N/m^2], under ``exp(+i omega t)``; ``K_Q -> N_y / l_s``
        statically, ``K_QT -> -N_y / l_s`` (the force put in at the hub to hold it).

    Notes
    -----
    Erratum ``P2-eq50-sign`` (the sign of chi_y in (50), and (48)'s dropped minus
    sign); the exact form is the corrected one. The book's sidewall_dynamic
    chapter derives (44)-(53).
    """
    if form == "exact":
        # the first column of out_of_plane_stiffness_matrix: the belt edge displaced, the hub held
        k, B, N, l = _strip(omega, sidewall, theta, kx)
        col0 = _strip_forces(k, B, N, l, kx, np.array([1.0, 0.0]))
        return col0[..., 0], -col0[..., 1]
    if form == "paper":
        k, B, N, l = _strip(omega, sidewall, theta, kx)
        k1, ke = k[..., 0], 1j * k[..., 1]  # k_2 = -i k_e
        chi = N / B
        a = np.exp(-2j * k1 * l)
        KQ = B * k1 * ke * (1j * ke * (1 + a) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - a))
                            - k1 * (ke**2 + chi) / (ke**2 + k1**2))
        KQT = -2 * B * 1j * k1 * ke**2 * np.exp(-1j * k1 * l) * (k1**2 + chi) / ((1 - a) * (ke**2 + k1**2))
        return KQ, KQT
    raise ValueError(f"form must be 'exact' or 'paper', got {form!r}")


def _strip_forces(k, B, N, l, kx, ends):
    """Forces at both ends of the pinned strip for end displacements ``ends = (w(0), w(l))``.

    w(y) = sum_j c_j exp(s_j (y - y_j)): each root once from the belt edge (y_j = 0, s = -i k) and
    once from the hub (y_j = l, s = +i k), so that no exponential grows (Im k <= 0). Zero moment
    (w'' = 0) at both pinned ends. Returns ``-(Q + N w')`` at y = 0 and at y = l, with
    ``Q = -B (w''' - kx^2 w')``, shape ``k.shape[:-1] + (2,)``.
    """
    kk = np.stack([k[..., 0], -k[..., 0], k[..., 1], -k[..., 1]], axis=-1)
    s = -1j * kk
    origin = np.array([0.0, l, 0.0, l])
    def E(y):
        return np.exp(s * (y - origin))
    rows = np.stack([E(0.0), s**2 * E(0.0), E(l), s**2 * E(l)], axis=-2)  # w(0), w''(0), w(l), w''(l)
    rhs = np.zeros(rows.shape[:-1], dtype=complex)
    rhs[..., 0], rhs[..., 2] = ends
    c = np.linalg.solve(rows, rhs[..., None])[..., 0]
    kx2 = np.asarray(kx)[..., None] ** 2  # kx may vary with frequency (a belt wave's wavenumber)
    def force(y):
        return np.sum(c * (B * (s**3 - kx2 * s) - N * s) * E(y), axis=-1)
    return np.stack([force(0.0), force(l)], axis=-1)


def out_of_plane_stiffness_matrix(omega, sidewall, *, theta=None, kx=0.0):
    r"""The 2 x 2 dynamic stiffness matrix of the pinned strip across the sidewall [N/m^2].

    Entry (i, j) is the force put in at end i (0: belt edge, 1: hub) per unit
    displacement of end j, the other end held: symmetric by reciprocity, even
    with damping. K_Q is entry (0, 0) and P2's K_QT entry (1, 0) (statically -N_y / l_s).

    The strip carries the belt's wave ``exp(-i k_x x)``; across it

    .. math::

        B_s\left(\partial_y^2 - k_x^2\right)^2 w - N_y\left(\partial_y^2 - k_x^2\right) w - \omega^2\mu_s w = 0,

    P2 (37) with the normal wavenumbers ``k' = (k^2 - k_x^2)^(1/2)`` of (59) for both
    roots of (39), each wave once from either end (no exponential grows). Pinned
    ends, ``w'' = 0``; the force at an end is ``Q + N_y w'`` along its outward
    normal, ``Q = -B_s (w''' - k_x^2 w')`` (P2 (49), P1 (27)).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).
    kx : array_like, optional
        Wavenumber of the belt motion along the tyre [rad/m], real, scalar or
        broadcastable with omega: 0 (default) under a pad, where the belt moves in
        phase; a belt wave's wavenumber elsewhere (the oblique waves of P2 (59)-(63)).

    Returns
    -------
    K : ndarray of complex, shape omega.shape + (2, 2) (broadcast with kx)
        The stiffness matrix per unit length of belt [N/m^2], ``K[..., i, j]``,
        under ``exp(+i omega t)``; statically ``(N_y / l_s) [[1, -1], [-1, 1]]``.
    """
    k, B, N, l = _strip(omega, sidewall, theta, kx)
    col0 = _strip_forces(k, B, N, l, kx, np.array([1.0, 0.0]))
    col1 = _strip_forces(k, B, N, l, kx, np.array([0.0, 1.0]))
    # the force put in at the hub end is +(Q + N w') there (the outward normal is -y at y = 0, +y at y = l)
    col0[..., 1] *= -1
    col1[..., 1] *= -1
    return np.stack([col0, col1], axis=-1)


def out_of_plane_wavenumbers_approx(omega, sidewall, *, theta=None, printed=False):
    r"""P2 (43a, b), lossless: ``k_1^2 = k_t^2 k_b^2 / (k_t^2 + k_b^2)`` and ``k_2^2 = -(chi + k_b^2)`` [rad/m].

    P2 (43b) prints ``k_2^2 = -chi k_b^2 / (chi + k_b^2)`` (``printed=True``), which
    swaps the two limits (41b) and (42b): it tends to -k_b^2 where tension rules
    and to -chi where bending does. ``-(chi + k_b^2)`` has the right limits (and
    k_e^2 = k_1^2 + chi exactly).

    .. math::

        k_1^2 = \frac{k_{ty}^2 k_{by}^2}{k_{ty}^2 + k_{by}^2}, \qquad
        k_2^2 = -(\chi_y + k_{by}^2), \qquad
        k_{ty}^2 = \frac{\omega^2\mu_s}{N_y}, \quad k_{by}^2 = \omega\sqrt{\frac{\mu_s}{B_s}}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0.
        (At omega = 0, k_1 = 0.)
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).
    printed : bool, optional
        False (default): the corrected (43b); True: (43b) as printed (erratum
        ``P2-eq43b-limits``).

    Returns
    -------
    k : ndarray of complex, shape omega.shape + (2,)
        ``k[..., 0] = k_1`` (real, > 0) and ``k[..., 1] = k_2 = -i k_e`` [rad/m],
        the outgoing roots under ``exp(+i omega t)``; lossless.
    """
    w = _validate.frequency(omega)
    t = _theta0(sidewall, theta)
    N, B, mu = sidewall_tension(t, sidewall), sidewall.bending_stiffness, sidewall.mass_per_area
    kt2, kb2, chi = w**2 * mu / N, w * np.sqrt(mu / B), N / B
    ke2 = chi * kb2 / (chi + kb2) if printed else chi + kb2
    # (43a) as k_t^2 / (1 + k_t^2 / k_b^2), with k_t^2 / k_b^2 = omega sqrt(mu B) / N: no 0 / 0 at omega = 0
    k1 = np.sqrt(kt2 / (1.0 + w * np.sqrt(mu * B) / N))
    return np.stack([k1 + 0j, -1j * np.sqrt(ke2)], axis=-1)


def out_of_plane_limits(omega, sidewall, *, theta=None):
    r"""The tension (54) and bending (55) limits of K_Q [N/m^2], each as printed.

    (55) is twice the bending limit of the pinned strip (see the errata): the
    exact :func:`out_of_plane_stiffness` tends to half of it.

    .. math::

        K_Q^{(54)} = \frac{i\omega^2\mu_s}{k_t}\,\frac{1 + \alpha_t}{1 - \alpha_t}, \qquad
        K_Q^{(55)} = \frac{i\omega^2\mu_s}{k_b}\left(\frac{1 + \alpha_b}{1 - \alpha_b} + i\right), \qquad
        \alpha = e^{-2 i k l_s}

    with ``k_t = omega (mu_s / N_y)^(1/2)`` and ``k_b = (omega^2 mu_s / B_s)^(1/4)``,
    N_y and B_s complex with their loss factors.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).

    Returns
    -------
    tension, bending : ndarray of complex, shape of omega
        The tension limit (54) and the bending limit (55), as printed, per unit
        length of belt [N/m^2] under ``exp(+i omega t)``.

    Notes
    -----
    Erratum ``P2-eq55-half``: the corrected bending limit is half of (55).
    """
    w = _validate.frequency(omega, allow_zero=False)
    t = _theta0(sidewall, theta)
    mu, l = sidewall.mass_per_area, sidewall.length
    B, N = _moduli(t, sidewall)
    kt = outgoing_root(w * np.sqrt(mu / N))
    kb = outgoing_root((w**2 * mu / B) ** 0.25)
    def ratio(k):
        return (1 + np.exp(-2j * k * l)) / (1 - np.exp(-2j * k * l))
    return 1j * w**2 * mu / kt * ratio(kt), 1j * w**2 * mu / kb * (ratio(kb) + 1j)


def regime_frequency(sidewall, *, theta=None):
    r"""Where tension gives way to bending across the sidewall, k_t = k_b, P2 (56) [Hz].

    ``omega = N_y / sqrt(B_s mu_s)`` with ``N_y = P l_s / (2 theta_0)``.

    .. math::

        \omega = \frac{N_y}{\sqrt{B_s\mu_s}}, \qquad N_y = \frac{P l_s}{2\theta_0}

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).

    Returns
    -------
    f : float
        ``omega / (2 pi)`` [Hz], lossless; below it tension rules the strip, above
        it bending.
    """
    t = _theta0(sidewall, theta)
    return sidewall_tension(t, sidewall) / np.sqrt(sidewall.bending_stiffness * sidewall.mass_per_area) / (2 * np.pi)


def transfer_contributions(omega, sidewall, *, theta=None, kx=0.0, form="exact"):
    r"""The two terms of the transfer stiffness (58) [N/m^2]: tension ``-K_QT sin^2`` and longitudinal ``-K_NT cos^2``.

    The out-of-plane part in the tension limit (54), as in P2 (57)-(58) and
    Figure 12; each is the force the path delivers to the hub per unit belt
    displacement (statically ``N_y / l_s sin^2`` and ``E_s t_s / l_s cos^2``).
    ``kx`` and ``form`` as for :func:`straight_stiffness` (the oblique waves of (59)-(63)).

    .. math::

        \frac{F_T}{w} = \underbrace{-K_{QT}\sin^2\theta_0}_{\text{tension}}
        \;\underbrace{-\,K_{NT}\cos^2\theta_0}_{\text{longitudinal}}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).
    kx : array_like, optional
        Wavenumber of the belt motion along the tyre [rad/m], real, scalar or
        broadcastable with omega: 0 (default) under a pad, where the belt moves in
        phase; a belt wave's wavenumber elsewhere (the oblique waves of P2 (59)-(63)).
    form : {"exact", "paper"}
        As for :func:`straight_stiffness`.

    Returns
    -------
    tension, longitudinal : ndarray of complex, shape of omega (broadcast with kx)
        The two paths' forces at the hub per unit radial belt displacement [N/m^2],
        under ``exp(+i omega t)``.

    Notes
    -----
    Erratum ``P2-eq58-sign``: both paths carry one sign (P2 (58) prints
    ``-K_QT sin^2 + K_NT cos^2``); ``P2-eq57-oblique`` for ``kx != 0``.
    """
    w = _validate.frequency(omega, allow_zero=False)
    t = _theta0(sidewall, theta)
    _, KQT = _tension_strip(w, sidewall, t, kx, form)
    _, KNT = longitudinal_stiffness(w, sidewall, kx=kx, form=form)
    return -KQT * np.sin(t) ** 2, -KNT * np.cos(t) ** 2


def _tension_strip(w, sidewall, t, kx, form="exact"):
    """K_Q, K_QT of the strip across the sidewall in the tension limit (54), with the oblique k' of (60)."""
    _, N = _moduli(t, sidewall)
    kt = outgoing_root(w * np.sqrt(sidewall.mass_per_area / N))
    return _line_stiffness(w, sidewall.mass_per_area, kt, kx, sidewall.length, form=form)


def straight_stiffness(omega, sidewall, *, theta=None, kx=0.0, form="exact", bending=True):
    r"""Input and transfer dynamic stiffness above the ring frequency, P2 (34)-(35), (57)-(58), (62) [N/m^2].

    ``F / w = K_Q sin^2 theta_0 + K_N cos^2 theta_0`` and
    ``F_T / w = -(K_QT sin^2 theta_0 + K_NT cos^2 theta_0)``. With ``bending=False``
    the out-of-plane part is the tension limit (54), which makes these (57)-(58)
    and, with ``kx`` above k_L, (62)-(63) (corrected: the evanescent rod is a
    stiffness ``E_s t_s k_e``, not the printed mass; see :func:`_line_stiffness`).

    .. math::

        \frac{F}{w} = K_Q\sin^2\theta_0 + K_N\cos^2\theta_0, \qquad
        \frac{F_T}{w} = -\left(K_{QT}\sin^2\theta_0 + K_{NT}\cos^2\theta_0\right)

    Both paths are the same straight strip, inclined at theta_0 at the belt and
    at the hub alike, so a radial belt displacement reaches the hub through
    both with the same sign: statically ``F_T / w = N_y / l_s sin^2 + E_s t_s /
    l_s cos^2``. P2 (58) prints ``-K_QT sin^2 + K_NT cos^2``, which with one
    sign convention for K_QT and K_NT sets the two against each other; its
    minus sign belongs to the K_QT of (53), whose (48) drops the minus sign of
    P1 (27) (see the errata).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`).
    theta : float, optional
        Sidewall angle [rad], in (0, pi/2]; theta_0 by default.
    kx : array_like
        Wavenumber of the belt motion along the tyre [rad/m], real, scalar or
        broadcastable with omega: 0 under a pad (the belt moves in phase), a
        belt wave's wavenumber elsewhere (P2 (59)-(62)).
    form : {"exact", "paper"}
        ``"exact"``: the oblique membrane and rod waves with their edge force
        ``i T k'`` (:func:`_line_stiffness`), the pinned strip solved exactly.
        ``"paper"``: as printed: ``i omega^2 mu / k'`` for the oblique waves ((57),
        (62)) and (50), (53) for the strip (see :func:`out_of_plane_stiffness`).
        The two agree at ``kx = 0`` except for the strip's (50).
    bending : bool
        Keep the strip's bending (False: the tension limit (54) of (57)-(58)).

    Returns
    -------
    K_input, K_transfer : ndarray of complex
        Force put into the sidewall at the belt edge, and force delivered to
        the hub, per unit radial belt displacement, per unit length [N/m^2],
        under ``exp(+i omega t)``, shape of omega (broadcast with kx). The strip
        is symmetric, so the hub end's own stiffness equals K_input.

    Notes
    -----
    Errata ``P2-eq58-sign`` (the relative sign of (58)), ``P2-eq57-oblique`` (the
    edge force of the oblique waves, (57)-(63)), ``P2-eq61-symbol`` and, for the
    strip, ``P2-eq50-sign``; the book's sidewall_dynamic chapter derives them.
    """
    w = _validate.frequency(omega, allow_zero=False)
    t = _theta0(sidewall, theta)
    KN, KNT = longitudinal_stiffness(w, sidewall, kx=kx, form=form)  # P2 (36), (61)
    if bending:
        KQ, KQT = out_of_plane_stiffness(w, sidewall, theta=t, kx=kx, form=form)
    else:
        KQ, KQT = _tension_strip(w, sidewall, t, kx, form)  # P2 (54), (60)
    s2, c2 = np.sin(t) ** 2, np.cos(t) ** 2
    return KQ * s2 + KN * c2, -(KQT * s2 + KNT * c2)


# ------------------------------------------------------------------ which model holds, and P2's own choice above
@_validate.keyword_only("theta", ("omega", "sidewall", "theta"))
def above_ring_frequency(omega, sidewall, *, theta=None):
    """Which sidewall model holds at each frequency: the one switch between P2 section 2 and section 3.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    theta : float, optional, keyword-only
        Sidewall angle [rad], in (0, pi/2]; theta_0 by default (it sets the arc radius of the
        ring frequency). Passed positionally it still works and warns (``DeprecationWarning``).

    Returns
    -------
    ndarray of bool, omega's shape
        True where the straightened sidewall of P2 section 3 holds
        (:func:`straight_stiffness`), at and above the ring frequency (28):
        ``omega >= 2 pi f_r``, the ring frequency itself on the straightened side;
        False below it, where the curved membrane of P2 section 2 holds
        (:func:`dynamic_stiffness`).
    """
    w = _validate.frequency(omega)
    return w >= 2 * np.pi * ring_frequency(sidewall, theta=theta)


def tension_limit_stiffness(omega, sidewall, *, belt_wave_speed=BELT_WAVE_SPEED, theta=None):
    """P2's straightened sidewall in the tension limit under a belt wave of speed c_x, P2 (57)-(62) [N/m^2].

    The choice P2 computes its Figures 7, 8, 14 and 15 with above the ring frequency: the
    out-of-plane part in the tension limit (54) and the belt motion a wave
    ``k_x = omega / c_x`` with c_x = 100 m/s (:data:`tyrewave.parameters.BELT_WAVE_SPEED`).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    sidewall : Sidewall
    belt_wave_speed : float, optional
        c_x, the speed of the belt wave along the tyre [m/s].
    theta : float, optional
        Sidewall angle [rad]; theta_0 by default.

    Returns
    -------
    K_input, K_transfer : ndarray of complex
        :func:`straight_stiffness` with ``kx = omega / c_x`` and ``bending=False``.
    """
    w = _validate.frequency(omega, allow_zero=False)
    return straight_stiffness(w, sidewall, theta=theta, kx=w / belt_wave_speed, bending=False)


def paper_spectrum(omega, sidewall, *, belt_wave_speed=BELT_WAVE_SPEED, theta=None):
    """The sidewall's stiffness across its ring frequency as P2 plots it in Figures 7, 8, 14 and 15 [N/m^2].

    Below the ring frequency (28) the curved sidewall (27) with the exact geometry and one
    sidewall's kinetic-energy mass (:func:`dynamic_stiffness`); at and above it P2's
    straightened sidewall (34)-(35), (57)-(58) with its out-of-plane part in the tension limit
    (54) under a belt wave of speed c_x, k_x = omega / c_x, P2 (59)-(62)
    (:func:`tension_limit_stiffness`). The switch is :func:`above_ring_frequency`.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    belt_wave_speed : float, optional
        c_x [m/s], > 0; P2's 100 m/s (:data:`tyrewave.parameters.BELT_WAVE_SPEED`) by default.
    theta : float, optional
        Half-angle of the sidewall arc [rad], in (0, pi/2]; by default the unloaded
        equilibrium angle theta_0 of P2 (12) (:func:`equilibrium_angle`).

    Returns
    -------
    K_input, K_transfer : ndarray of complex, shape of omega
        The input stiffness per unit length of belt, and the transfer stiffness, which the
        curved model does not define: NaN below the ring frequency. Under ``exp(+i omega t)``.
    """
    w = _validate.frequency(omega, allow_zero=False)
    if not belt_wave_speed > 0:
        raise ValueError(f"belt_wave_speed must be > 0 [m/s], got {belt_wave_speed!r}")
    above = above_ring_frequency(w, sidewall, theta=theta)
    K_in = np.full(w.shape, np.nan, dtype=complex)
    K_tr = np.full(w.shape, np.nan, dtype=complex)
    K_in[~above] = dynamic_stiffness(w[~above], sidewall, theta=theta)
    if np.any(above):
        K_in[above], K_tr[above] = tension_limit_stiffness(w[above], sidewall, belt_wave_speed=belt_wave_speed,
                                                           theta=theta)
    return K_in, K_tr
