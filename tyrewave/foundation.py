"""The foundation under the one-dimensional belt: P1 (9), (39)-(46), and the exact plate strip's K_y(omega).

Below :mod:`tyrewave.belt` and :mod:`tyrewave.crossbelt`, which both use it:
the belt's complex moduli in x and in y, the cross-belt wavenumber of mode m,
the sidewalls' modal stiffness and the stiffness per area that mode m puts
under the belt (m = 0: the sidewalls only, P1 (9)): P1's K_m of (44), or the exact
orthotropic Mindlin strip's K_y(omega) (``form="plate"``, :func:`tyrewave.derivations.plate_reduction`).
Time convention
``exp(+i omega t)``, lossy moduli ``X (1 + i eta)`` (:mod:`tyrewave.conventions`).
"""

import numpy as np

from . import _validate
from .conventions import beam_moduli

__all__ = ["belt_moduli", "cross_moduli", "cross_wavenumber", "sidewall_modal_stiffness", "modal_stiffness"]


def belt_moduli(belt):
    """The belt's complex moduli along its length, P1 Appendix A.

    Parameters
    ----------
    belt : Belt
        Uses ``bending_stiffness``, ``shear_stiffness``, ``tension`` and the three loss factors.

    Returns
    -------
    B, s, N : complex
        ``B_x (1 + i eta_1)`` [N m], the shear compliance ``1 / (S_x (1 + i eta_2))``
        [m/N] (0 for a belt rigid in shear) and ``N_x (1 + i eta_3)`` [N/m].
    """
    return beam_moduli(belt.bending_stiffness, belt.shear_stiffness, belt.tension,
                       belt.bending_loss_factor, belt.shear_loss_factor, belt.tension_loss_factor)


def cross_moduli(belt):
    """The belt's complex moduli across its width (P1 section 4), with the belt's loss factors.

    Parameters
    ----------
    belt : Belt
        Uses ``bending_stiffness_y``, ``shear_stiffness_y``, ``tension_y`` and the three loss factors.

    Returns
    -------
    B_y, s_y, N_y : complex
        ``B_y (1 + i eta_1)`` [N m], ``1 / (S_y (1 + i eta_2))`` [m/N] (0 for S_y = inf)
        and ``N_y (1 + i eta_3)`` [N/m].
    """
    return beam_moduli(belt.bending_stiffness_y, belt.shear_stiffness_y, belt.tension_y,
                       belt.bending_loss_factor, belt.shear_loss_factor, belt.tension_loss_factor)


@_validate.keyword_only("m", ("m", "belt"))
def cross_wavenumber(belt, *, m):
    r"""Cross-belt wavenumber of mode m, P1 (42), (44) (its l_y is the width b: errata P1-eq44-sidewall-sign).

    .. math::

        k_y = \frac{m\pi}{b}

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the width b [m].
    m : int
        Cross-belt mode order, an integer ``>= 0`` (the old positional call
        ``cross_wavenumber(m, belt)`` warns).

    Returns
    -------
    float
        k_y [rad/m].
    """
    m = _validate.mode_order(m)
    return m * np.pi / belt.width


@_validate.keyword_only("m", ("m", "belt", "sidewall_stiffness"))
def sidewall_modal_stiffness(belt, sidewall_stiffness, *, m):
    r"""Modal stiffness per area of both sidewalls for mode m, P1 (45)-(46), corrected: errata P1-eq44-sidewall-sign.

    Both edges move with the mode's edge amplitude (``|psi_m(+-b/2)| = 1``), so the sidewalls' line
    stiffness K_s projects onto mode m as

    .. math::

        K_{s,m} = \frac{2K_s}{b}\ (m = 0), \quad \frac{4K_s}{b}\ (m > 0),

    the mode's norm being b/2 instead of b for m > 0; for m = 0 it is the ``i omega Z_s / b`` of
    P1 (9)-(10). It enters (44) with a plus sign: the sidewalls push back on the belt.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the width b [m].
    sidewall_stiffness : array_like
        K_s of one sidewall [N/m^2], finite with ``Im K_s >= 0`` (passive).
    m : int
        Cross-belt mode order, an integer ``>= 0`` (the old positional call
        ``sidewall_modal_stiffness(m, belt, K_s)`` warns).

    Returns
    -------
    ndarray of complex, shape of sidewall_stiffness
        K_s,m [N/m^3].
    """
    m = _validate.mode_order(m)
    ks = _validate.sidewall_stiffness(sidewall_stiffness)
    return (2.0 if m == 0 else 4.0) * ks / belt.width


@_validate.keyword_only("m", ("omega", "belt", "m"))
def modal_stiffness(omega, belt, *, m, sidewall_stiffness=0.0, y_rotary_inertia=False, form="plate"):
    r"""Foundation stiffness per area that mode m puts under the belt, and its slope, P1 (39)-(40) and (44).

    P1 (44), corrected: see errata P1-eq44-sidewall-sign (the sidewalls' term moves to the left
    of (44) with a plus sign):

    .. math::

        K_m(\omega) = B'_y k_y^4 + T'_y k_y^2 + K_{s,m}, \quad B'_y = B_y(1 + \phi_y), \quad
        T'_y = N_y - B_y\left(k_{sy}^2 + k_{cy}^2(1 + \phi_y)\right)

    with ``k_y = m pi / b``, ``phi_y = N_y / S_y``, ``k_sy^2 = omega^2 mu_x / S_y``,
    ``k_cy^2 = omega^2 rho I_y / B_y`` (40) and the sidewalls' :func:`sidewall_modal_stiffness`.
    For m = 0 only the sidewalls remain, ``2 K_s / b`` of P1 (9).

    With ``form="plate"`` it is the exact foundation of the orthotropic Mindlin plate strip under P1's mode
    shapes (42), psi_y eliminated (:func:`tyrewave.derivations.plate_reduction`):

    .. math::

        K_m(\omega) = \frac{k_y^2 S_y (B_y k_y^2 - \rho I_y\omega^2)}{S_y + B_y k_y^2 - \rho I_y\omega^2}
        + N_y k_y^2 + K_{s,m}

    (written with ``1/S_y`` so that ``S_y = inf`` is exact), which has a pole where
    ``rho I_y omega^2 = S_y + B_y k_y^2`` (lossless) and tends to P1's ``B_y k_y^4 + N_y k_y^2`` for
    ``S_y -> inf``, ``rho I_y -> 0``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the cross-belt fields
        ``bending_stiffness_y``, ``shear_stiffness_y``, ``tension_y``, ``rotary_inertia_y`` with
        the belt's loss factors, mu_x and the width.
    m : int
        Cross-belt mode order, an integer ``>= 0`` (the old positional call
        ``modal_stiffness(omega, belt, m)`` warns).
    sidewall_stiffness : array_like, optional
        K_s of one sidewall [N/m^2], finite with ``Im K_s >= 0``, broadcastable with omega; 0 by
        default.
    y_rotary_inertia : bool, optional
        Keep the term ``-rho I_y k_sy^2`` of mu' in P1 (39) that the paper drops (it adds
        ``rho I_y mu_x omega^4 / S_y`` to K_m); False by default. Not with ``form="plate"``, which keeps
        rho I_y exactly (``ValueError``).
    form : {"eliminated", "paper", "plate"}, optional
        ``"eliminated"`` and ``"paper"`` share P1's K_m (they differ in how it enters the
        dispersion relation, :func:`tyrewave.belt.dispersion_coefficients`); ``"plate"`` (default): the exact
        plate's K_y(omega) above.

    Returns
    -------
    K, dK_domega : ndarray of complex
        K_m [N/m^3] and its derivative in omega at constant K_s [N/m^3 / (rad/s)], both of the
        broadcast shape of omega and K_s.
    """
    w = _validate.frequency(omega)
    ky = cross_wavenumber(belt, m=m)
    B, s, N = cross_moduli(belt)
    mu, rhoI = belt.mass_per_area, belt.rotary_inertia_y
    if _validate.belt_form(form) == "plate":
        _validate.plate_without_y_rotary_inertia(y_rotary_inertia)
        # K_y = k_y^2 A / (1 + s_y A) + N_y k_y^2, A = B_y k_y^2 - rho I_y omega^2 (S_y A / (S_y + A))
        A = B * ky**2 - rhoI * w**2
        K = ky**2 * A / (1.0 + s * A) + N * ky**2 + sidewall_modal_stiffness(belt, sidewall_stiffness, m=m)
        dK = -2.0 * rhoI * w * ky**2 / (1.0 + s * A) ** 2
        return K, np.broadcast_to(dK, np.shape(K))
    phi = N * s
    # T'_y = N_y - B_y (k_sy^2 + k_cy^2 (1 + phi_y)) with k_sy^2 = w^2 mu s_y, k_cy^2 = w^2 rho I_y / B_y
    T = N - w**2 * (B * mu * s + rhoI * (1.0 + phi))
    dT = -2.0 * w * (B * mu * s + rhoI * (1.0 + phi))
    K = B * (1.0 + phi) * ky**4 + T * ky**2 + sidewall_modal_stiffness(belt, sidewall_stiffness, m=m)
    dK = dT * ky**2
    if y_rotary_inertia:
        K = K + rhoI * mu * s * w**4
        dK = dK + 4.0 * rhoI * mu * s * w**3
    return K, np.broadcast_to(dK, np.shape(K))
