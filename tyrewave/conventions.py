"""The one time convention of tyrewave, the complex modulus and the root choice.

Every module of the package imports its signs from here.

Time convention
---------------
Harmonic quantities carry the factor ``exp(+i omega t)``, as in both papers
(Pinnington & Briscoe 2002, after eq. (7)). A free wave is written
``w = W exp(-i k x)``, P1 eq. (17), so that

* a wave with real ``k > 0`` travels towards ``+x``;
* a wave that decays towards ``+x`` has ``Im k < 0``;
* a lossy modulus is ``E (1 + i eta)`` (P1 Appendix A), which makes every
  root of a damped structure satisfy ``Im k < 0`` once it is chosen by
  :func:`outgoing_root`;
* a velocity is ``i omega`` times a displacement.

The choice of root
------------------
Of each pair ``+k, -k`` of a dispersion relation the package keeps the one
that describes a wave in ``x > 0`` radiated by a source at ``x = 0``: the root
with ``Im k < 0`` (it decays away from the source); where ``Im k = 0`` (no
damping, a propagating wave) the root with ``Re k > 0`` (it carries energy
away from the source, in this convention).
"""

import numpy as np

__all__ = ["TIME_CONVENTION", "complex_modulus", "beam_moduli", "outgoing_root", "velocity_from_displacement"]

#: The harmonic factor every complex amplitude of the package carries.
TIME_CONVENTION = "exp(+i omega t), waves exp(-i k x)"


def complex_modulus(modulus, loss_factor):
    """Complex modulus ``modulus * (1 + i loss_factor)``.

    Parameters
    ----------
    modulus : array_like
        Real part of a stiffness, tension or modulus [any unit].
    loss_factor : array_like
        Loss factor eta [-], ``>= 0``.

    Returns
    -------
    ndarray of complex
        ``modulus * (1 + 1j * loss_factor)``, the sign that dissipates energy
        under ``exp(+i omega t)`` (P1 Appendix A).
    """
    return np.asarray(modulus) * (1.0 + 1j * np.asarray(loss_factor))


def beam_moduli(bending, shear, tension, bending_loss, shear_loss, tension_loss):
    r"""Complex bending stiffness, shear compliance and tension of a beam, P1 Appendix A.

    .. math::

        B = B_0(1 + i\eta_1), \quad s = \frac{1}{S_0(1 + i\eta_2)}, \quad N = N_0(1 + i\eta_3)

    The shear enters as a compliance so that a beam rigid in shear (``S_0 = inf``) is exact.

    Parameters
    ----------
    bending : float
        Bending stiffness B_0 [N m] (per width for the belt).
    shear : float
        Shear stiffness S_0 [N/m], ``> 0``; ``inf`` for a beam rigid in shear.
    tension : float
        Tension N_0 [N/m].
    bending_loss, shear_loss, tension_loss : float
        Loss factors eta_1, eta_2, eta_3 [-], ``>= 0``.

    Returns
    -------
    B, s, N : complex
        ``B_0 (1 + i eta_1)`` [N m], ``1 / (S_0 (1 + i eta_2))`` [m/N] (0 for ``S_0 = inf``) and
        ``N_0 (1 + i eta_3)`` [N/m], under ``exp(+i omega t)``.
    """
    s = 0.0 if np.isinf(shear) else 1.0 / complex_modulus(shear, shear_loss)
    return complex_modulus(bending, bending_loss), s, complex_modulus(tension, tension_loss)


def outgoing_root(k):
    """Choose, of ``+k`` and ``-k``, the root of a wave in ``x > 0``.

    Parameters
    ----------
    k : array_like of complex
        Either root of a pair ``+-k`` [rad/m].

    Returns
    -------
    ndarray of complex
        The root with ``Im k < 0``; where ``Im k == 0``, the root with
        ``Re k >= 0``. Waves ``exp(-i k x)`` with these roots decay or travel
        towards ``+x`` under ``exp(+i omega t)``.
    """
    k = np.asarray(k, dtype=complex)
    flip = (k.imag > 0) | ((k.imag == 0) & (k.real < 0))
    return np.where(flip, -k, k)


def velocity_from_displacement(omega, displacement):
    """Velocity amplitude ``i omega w`` of a displacement amplitude ``w``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s].
    displacement : array_like of complex
        Displacement amplitude [m].

    Returns
    -------
    ndarray of complex
        Velocity amplitude [m/s], under ``exp(+i omega t)``.
    """
    return 1j * np.asarray(omega) * np.asarray(displacement)
