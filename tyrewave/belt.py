"""The belt wave model: P1 (Pinnington & Briscoe 2002) sections 2-3, and mode m of section 4.

A tensioned Timoshenko beam, per unit width, optionally on the sidewalls as
a foundation. Cross-belt mode m > 0 is the same beam on the foundation that
the mode's cross-belt stiffness and the sidewalls make
(:func:`tyrewave.foundation.modal_stiffness`). Time convention ``exp(+i omega t)``, waves ``exp(-i k x)``
(:mod:`tyrewave.conventions`): the roots kept have ``Im k <= 0`` and, where
real, ``Re k > 0``; lossy moduli are ``X (1 + i eta)``.

Root 1 and root 2
-----------------
The dispersion relation is a quadratic in ``k^2``. Root 1 is the wave that
propagates at low frequency (tension, then bending, then shear); root 2 is the
evanescent bending near field at low frequency that becomes the propagating
"rotational" wave above its cut-on. At each frequency, root 1 is the solution
``k^2`` with the larger real part. The label depends on that frequency alone
(a scalar and an array give the same roots) and the branches it makes are
continuous in frequency wherever a wave travels. Below the belt/sidewall
resonance on a stiff foundation both waves decay faster than they turn; there,
with a lossless tension and a lossy bending stiffness, the two ``Re k^2`` can
meet and the labels swap between the two near fields. The mobility, a sum over
both waves, does not notice; the coupled model's fixed point takes the more
travelling wave (:mod:`tyrewave.coupled`). tests/test_belt.py checks both
statements with and without sidewalls.
"""

from collections import namedtuple

import numpy as np

from . import _validate
from .conventions import complex_modulus, outgoing_root
from .foundation import belt_moduli as _moduli
from .foundation import modal_stiffness, sidewall_modal_stiffness
from .parameters import BELT_MODULUS_X, RUBBER_DENSITY

__all__ = [
    "longitudinal_wave_speed",
    "CharacteristicWavenumbers",
    "characteristic_wavenumbers",
    "dispersion_coefficients",
    "wavenumbers",
    "phase_speed",
    "group_speed",
    "rotation_ratio",
    "line_force_waves",
    "input_mobility",
    "transfer_mobility",
    "string_mobility",
    "bending_mobility",
    "shear_mobility",
    "crossover_frequencies",
    "rotational_cut_on",
]

CharacteristicWavenumbers = namedtuple(
    "CharacteristicWavenumbers", ["tension", "bending", "shear", "rotational"]
)
CharacteristicWavenumbers.__doc__ = """k_t, k_b, k_s, k_c of P1 (11)-(14) [rad/m], outgoing roots."""


def _foundation(w, belt, m, sidewall_stiffness, y_rotary_inertia=False, form="plate"):
    """Stiffness per area under the belt and its omega-slope: 2 K_s / b for m = 0 (P1 (9), (46)),
    plus the cross-belt stiffness of mode m (P1 (39)-(44), or the plate's K_y for form="plate") [N/m^3]."""
    return modal_stiffness(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, y_rotary_inertia=y_rotary_inertia,
                           form=form)


def characteristic_wavenumbers(omega, belt):
    r"""The tension, bending, shear and rotational wavenumbers, P1 (11)-(14).

    .. math::

        k_{tx}^2 = \frac{\omega^2\mu_x}{N_x}, \quad k_{bx}^4 = \frac{\omega^2\mu_x}{B_x}, \quad
        k_{sx}^2 = \frac{\omega^2\mu_x}{S_x}, \quad k_{cx}^2 = \frac{\omega^2\rho I}{B_x}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses N_x, B_x, S_x with their loss factors
        (complex moduli ``X (1 + i eta)``), mu_x and rho I.

    Returns
    -------
    CharacteristicWavenumbers
        ``tension`` k_t (inf where N_x = 0), ``bending`` k_b, ``shear`` k_s (0 for S_x = inf) and
        ``rotational`` k_c [rad/m], each an ndarray of complex of omega's shape, the outgoing root
        (``Im k <= 0``, :func:`tyrewave.conventions.outgoing_root`).
    """
    w = _validate.frequency(omega)
    B, s, N = _moduli(belt)
    mu, rhoI = belt.mass_per_area, belt.rotary_inertia
    if belt.tension == 0:
        k_t = np.full(w.shape, np.inf, dtype=complex)
    else:
        k_t = outgoing_root(np.sqrt(w**2 * mu / N + 0j))
    k_b = outgoing_root((w**2 * mu / B + 0j) ** 0.25)
    k_s = outgoing_root(np.sqrt(w**2 * mu * s + 0j))
    k_c = outgoing_root(np.sqrt(w**2 * rhoI / B + 0j))
    return CharacteristicWavenumbers(k_t, k_b, k_s, k_c)


def dispersion_coefficients(omega, belt, *, m=0, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""Coefficients of the dispersion relation ``a k^4 + b k^2 + c = 0``, P1 (17), corrected: see errata P1-eq17-sign.

    With ``Phi = N_x/S_x``, ``chi = N_x/B_x``, the characteristic wavenumbers (11)-(14) and the
    foundation per area K (``2 K_s / b`` for m = 0, P1 (9); the mode's K_m for m > 0),
    ``form="eliminated"`` is

    .. math::

        a = 1 + \Phi, \quad
        b = \chi - (1 + \Phi) k_{cx}^2 - k_{sx}^2 + \frac{K}{S_x}, \quad
        c = -(k_{bx}^4 - k_{sx}^2 k_{cx}^2) + \frac{K}{B_x}\left(1 - \frac{\omega^2\rho I}{S_x}\right)

    and ``form="paper"`` drops ``K / S_x`` from b and ``-K omega^2 rho I / (B_x S_x)`` from c (P1 (10), (17) and
    (44) keep the foundation in the constant term only). ``form="plate"``, the default
    (:mod:`tyrewave.crossbelt` says why), is the exact orthotropic Mindlin plate strip under P1's mode shapes
    (42): the same a, b, c as ``"eliminated"`` with the plate's foundation ``K = K_y(omega) + K_s,m``
    (:func:`tyrewave.foundation.modal_stiffness`), for psi_y eliminated from the plate's 3x3 system leaves
    exactly the Timoshenko belt in x on that foundation (:func:`tyrewave.derivations.plate_reduction`).

    Parameters
    ----------
    omega, belt, m, sidewall_stiffness, y_rotary_inertia
        As for :func:`wavenumbers` (omega [rad/s] ``>= 0``, m an integer ``>= 0``, K_s [N/m^2]
        with ``Im K_s >= 0``).
    form : {"eliminated", "paper", "plate"}, optional
        ``"eliminated"``: the relation that follows from P1 (3)-(7) with the
        foundation of (9), the bending rotation eliminated (for a cross-belt mode m > 0 the
        mode's foundation K_m carried through the same one-dimensional elimination: not the
        exact plate), errata P1-eq10-foundation. ``"paper"``: P1 (17) with its constant term's
        sign corrected, the foundation only in the constant term. ``"plate"`` (default since tyrewave 0.2): the
        exact plate strip (above; without twist stiffness, see :func:`tyrewave.crossbelt.plate_wavenumbers`);
        for m = 0 it is ``"eliminated"``. ``"exact"``, the old name of ``"eliminated"``, still works
        with a DeprecationWarning.

    Returns
    -------
    a, b, c : ndarray of complex
        The three coefficients [-], [rad^2/m^2], [rad^4/m^4], of the broadcast shape of omega
        and ``sidewall_stiffness``.

    Notes
    -----
    P1 (17) prints the constant term as ``+(k_b^4 - k_s^2 k_c^2 - ...)``; substituting
    ``w = W exp(-i k x)`` into P1 (16) gives the opposite sign (with the printed sign a
    tensionless Euler beam would have ``k^4 = -k_b^4`` and no propagating wave), errata
    P1-eq17-sign. P1 (10) keeps only ``K / B`` of the foundation; eliminating the bending
    rotation from (3)-(7) and (9) also gives the ``K / S`` and ``-K omega^2 rho I / (B S)``
    terms, errata P1-eq10-foundation. Both are derived in :mod:`tyrewave.derivations`.
    """
    form = _validate.belt_form(form)
    w = _validate.frequency(omega)
    K, _ = _foundation(w, belt, m, sidewall_stiffness, y_rotary_inertia, form)
    B, s, N = _moduli(belt)
    mu, rhoI = belt.mass_per_area, belt.rotary_inertia
    phi, chi = N * s, N / B
    kc2 = w**2 * rhoI / B
    ks2 = w**2 * mu * s
    kb4 = w**2 * mu / B
    a = np.broadcast_to(1.0 + phi + 0j, np.broadcast(w, K).shape)
    if form in ("eliminated", "plate"):
        b = chi - (1.0 + phi) * kc2 - ks2 + K * s
        c = -(kb4 - ks2 * kc2) + (K / B) * (1.0 - w**2 * rhoI * s)
    else:
        b = chi - (1.0 + phi) * kc2 - ks2 + 0.0 * K
        c = -(kb4 - ks2 * kc2) + K / B
    return a, b, c


def _quadratic_roots(a, b, c):
    """Both roots ``k^2`` of ``a q^2 + b q + c = 0``, root 1 the larger real part."""
    sq = np.sqrt(b * b - 4.0 * a * c)
    sq = np.where((np.conj(b) * sq).real < 0, -sq, sq)  # no cancellation in b + sq
    q = -0.5 * (b + sq)
    with np.errstate(divide="ignore", invalid="ignore"):
        r1 = q / a
        r2 = np.where(q == 0, 0.0, c / q)
    swap = r2.real > r1.real
    return np.where(swap, r2, r1), np.where(swap, r1, r2)


def wavenumbers(omega, belt, *, m=0, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""Root 1 and root 2 of the belt's dispersion relation, P1 (17), corrected: see errata P1-eq17-sign.

    The roots ``k^2`` of ``a k^4 + b k^2 + c = 0`` (:func:`dispersion_coefficients`),

    .. math::

        k^2 = \frac{-b \pm \sqrt{b^2 - 4ac}}{2a},

    root 1 the one with the larger real part, each ``k`` the outgoing root of its ``k^2``. For a mode m > 0 the
    relation is P1 (44), corrected: see errata P1-eq44-sidewall-sign; with ``form="plate"`` it is the exact
    orthotropic Mindlin plate strip, still a quadratic in k^2 at each omega.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``; complex moduli from its
        loss factors.
    m : int, optional
        Cross-belt mode order, an integer ``>= 0``: 0 (default, uniform across the width, P1
        section 2) or m > 0 (P1 section 4, its foundation K_m of
        :func:`tyrewave.foundation.modal_stiffness`).
    sidewall_stiffness : array_like, optional
        K_s, dynamic stiffness per length of ONE sidewall [N/m^2], finite with ``Im K_s >= 0``
        (passive), a scalar or an array broadcastable with omega; both sidewalls load the belt
        with ``2 K_s / b`` per area (``4 K_s / b`` on a mode m > 0). 0 by default.
    form : {"eliminated", "paper", "plate"}, optional
        See :func:`dispersion_coefficients`.
    y_rotary_inertia : bool, optional
        Keep the term ``-rho I_y k_sy^2`` of mu' in P1 (39) that the paper drops (see
        :mod:`tyrewave.crossbelt`); False by default; not with ``form="plate"`` (``ValueError``).

    Returns
    -------
    k : ndarray of complex, shape ``omega.shape + (2,)``
        Root 1 and root 2 [rad/m], each with ``Im k <= 0`` (``Re k > 0`` where real) under
        ``exp(+i omega t)``, waves ``exp(-i k x)``; root 1 has the larger ``Re k^2``. (With an
        array K_s, the broadcast shape of omega and K_s, plus (2,).)

    Notes
    -----
    The book derives the relation in the chapter on the equations of motion; the sign of the
    constant term is the one substituting ``w = W exp(-i k x)`` into (16) gives.
    """
    w = _validate.frequency(omega)
    a, b, c = dispersion_coefficients(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, form=form,
                                      y_rotary_inertia=y_rotary_inertia)
    r1, r2 = _quadratic_roots(a, b, c)
    k = outgoing_root(np.sqrt(np.stack([r1, r2], axis=-1)))
    return k


def phase_speed(omega, belt, *, m=0, sidewall_stiffness=0.0):
    r"""Phase speed ``omega / Re k`` of root 1 and root 2 [m/s], P1 Figure 6.

    .. math::

        c_p = \frac{\omega}{\mathrm{Re}\,k}

    Its limits are the speeds of P1 (22) (tension), (18) (bending, corrected: see errata
    P1-eq18-units) and (19) (shear).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0`` (the limit omega -> 0 of a tensionless belt is 0, of a
        tensioned one ``sqrt(N/mu)``: evaluate near it, not at it).
    belt, m, sidewall_stiffness
        As for :func:`wavenumbers`.

    Returns
    -------
    ndarray of float, shape ``omega.shape + (2,)``
        The phase speed of root 1 and root 2 [m/s]; ``inf`` for a purely evanescent root
        (``Re k = 0``).
    """
    w = _validate.frequency(omega, allow_zero=False)
    k = wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness)
    with np.errstate(divide="ignore"):
        return w[..., None] / k.real


def group_speed(omega, belt, *, m=0, sidewall_stiffness=0.0, sidewall_stiffness_slope=0.0):
    r"""Group speed ``1 / Re(dk/d omega)`` of root 1 and root 2 [m/s], P1 (53).

    From the implicit derivative of ``a k^4 + b k^2 + c = 0`` (:func:`dispersion_coefficients`,
    primes the derivatives in omega):

    .. math::

        \frac{dk}{d\omega} = -\frac{a' k^4 + b' k^2 + c'}{4 a k^3 + 2 b k}, \quad
        c_g = \frac{1}{\mathrm{Re}\,(dk/d\omega)}

    (``a' = 0``); P1 (53) defines ``c_g = d omega / dk``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    belt, m, sidewall_stiffness
        As for :func:`wavenumbers`.
    sidewall_stiffness_slope : array_like, optional
        dK_s/d omega [N m^-2 / (rad/s)] for a frequency-dependent sidewall, broadcastable with
        omega; 0 (default) for a constant K_s.

    Returns
    -------
    ndarray of float, shape ``omega.shape + (2,)``
        The group speed of root 1 and root 2 [m/s]; ``inf`` where ``Re(dk/d omega) = 0``.
    """
    w = _validate.frequency(omega, allow_zero=False)
    k = wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness)
    a, b, c = dispersion_coefficients(w, belt, m=m, sidewall_stiffness=sidewall_stiffness)
    B, s, N = _moduli(belt)
    mu, rhoI = belt.mass_per_area, belt.rotary_inertia
    K, dK = _foundation(w, belt, m, sidewall_stiffness)
    dK = dK + sidewall_modal_stiffness(belt, sidewall_stiffness_slope, m=m)
    db = -2.0 * w * (1.0 + N * s) * rhoI / B - 2.0 * w * mu * s + dK * s
    dc = (
        -2.0 * w * mu / B
        + 4.0 * w**3 * mu * rhoI * s / B
        + (dK / B) * (1.0 - w**2 * rhoI * s)
        - (K / B) * 2.0 * w * rhoI * s
    )
    a, db, dc = (x[..., None] for x in np.broadcast_arrays(a, db, dc))
    b = b[..., None]
    dk = -(db * k**2 + dc) / (4.0 * a * k**3 + 2.0 * b * k)
    with np.errstate(divide="ignore"):
        return 1.0 / dk.real


def rotation_ratio(omega, belt, k):
    r"""Bending rotation per displacement, beta / w, of a free wave exp(-i k x), P1 (5) and (25).

    With ``-i k w = alpha + beta`` (5) and ``beta / alpha = S_x / (B_x (k^2 - k_cx^2))`` (25, from
    the rotational equilibrium (4), (6), (7)):

    .. math::

        \frac{\beta}{w} = \frac{-i k S_x}{S_x + B_x k^2 - \omega^2 \rho I}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses B_x, S_x (with their loss factors)
        and rho I.
    k : array_like of complex
        A root of the dispersion relation at omega [rad/m] (:func:`wavenumbers`), broadcastable
        with omega.

    Returns
    -------
    ndarray of complex
        beta / w [rad/m], of the broadcast shape of omega and k. The shear angle is then
        ``alpha = -i k w - beta`` (P1 (5)).
    """
    w = _validate.frequency(omega)
    B, s, _ = _moduli(belt)
    k = np.asarray(k, dtype=complex)
    return -1j * k / (1.0 + s * (B * k**2 - w**2 * belt.rotary_inertia))


def line_force_waves(omega, belt, *, m=0, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""The two waves a line force per width at x = 0 radiates into x > 0, P1 (23)-(34).

    The velocity amplitudes of P1 (34):

    .. math::

        V_{1,2} = \pm\frac{\omega}{2(S_x + N_x)(k_1^2 - k_2^2)}\,
        \frac{1}{k_p}\left[(k_p^2 - k_{cx}^2) + \frac{S_x}{B_x}\right]

    (written with 1/S_x so that a belt rigid in shear is exact).

    Parameters
    ----------
    omega, belt, m, sidewall_stiffness, form, y_rotary_inertia
        As for :func:`wavenumbers`; omega > 0 for the amplitudes to be finite.

    Returns
    -------
    k : ndarray of complex, shape ``omega.shape + (2,)``
        Root 1 and root 2 [rad/m].
    V : ndarray of complex, shape ``omega.shape + (2,)``
        Velocity amplitude of each wave at x = 0 per unit line force per width
        [m s^-1 / (N m^-1)], so that the velocity at x is ``sum_p V_p exp(-i k_p |x|)`` (P1 (34))
        under ``exp(+i omega t)``. The bending rotation of wave p is
        ``rotation_ratio(omega, belt, k_p) V_p / (i omega)``.
    """
    w = _validate.frequency(omega)
    k = wavenumbers(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, form=form, y_rotary_inertia=y_rotary_inertia)
    B, s, N = _moduli(belt)
    kc2 = w**2 * belt.rotary_inertia / B
    k1, k2 = k[..., 0], k[..., 1]
    with np.errstate(divide="ignore", invalid="ignore"):
        pref = w / (2.0 * (1.0 + N * s) * (k1**2 - k2**2))
        def amp(kp):
            return (s * (kp**2 - kc2) + 1.0 / B) / kp
        V = np.stack([pref * amp(k1), -pref * amp(k2)], axis=-1)
    return k, V


def transfer_mobility(omega, belt, x, *, m=0, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""Velocity at x per line force per width at x = 0, P1 (34) [m s^-1 / (N m^-1)].

    .. math::

        \frac{\dot w(x)}{F} = \frac{\omega}{2(S_x + N_x)(k_1^2 - k_2^2)} \sum_{p=1,2} \frac{\pm 1}{k_p}
        \left[(k_p^2 - k_{cx}^2) + \frac{S_x}{B_x}\right] e^{-i k_p |x|}

    (+ for root 1, - for root 2), written with 1/S_x so that ``S_x = inf`` is exact.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    x : array_like
        Distance from the line force [m], finite, broadcastable with omega; the response is
        symmetric, ``|x|`` is used.
    m, sidewall_stiffness, form, y_rotary_inertia
        As for :func:`wavenumbers`; mode m > 0 is the belt on its modal foundation (for a point
        force, see :func:`tyrewave.crossbelt.modal_mobility`).

    Returns
    -------
    ndarray of complex
        Mobility per width [m s^-1 / (N m^-1)] of the broadcast shape of omega and x, under
        ``exp(+i omega t)``. At ``omega = 0`` the static limit: 0 on a foundation (sidewalls or
        a mode m > 0), ``1 / (2 sqrt(N mu))`` (the string) on a tensioned belt, ``inf``
        otherwise.

    Notes
    -----
    P1 (34) as printed, re-derived from (23)-(33) in the book. Each wave obeys (24)-(25),
    ``S alpha_p = B (k_p^2 - k_c^2) beta_p``; P1 (30) is their sum at x = 0, where
    ``sum_p beta_p = 0`` by (28), so its missing ``k_c^2`` term is zero there and (30) is right
    as printed. For ``form="plate"`` (34) is exact too: without twist psi_y has no x-derivative,
    so it needs no condition at x = 0 and the line-force problem is the belt's on the foundation K_y.
    """
    w = _validate.frequency(omega)
    xx = np.abs(_validate.position(x))
    k, V = line_force_waves(w, belt, m=m, sidewall_stiffness=sidewall_stiffness, form=form,
                            y_rotary_inertia=y_rotary_inertia)
    B, s, N = _moduli(belt)
    K = np.broadcast_to(_foundation(w, belt, m, sidewall_stiffness, y_rotary_inertia, form)[0], w.shape)
    with np.errstate(invalid="ignore"):
        Y = V[..., 0] * np.exp(-1j * k[..., 0] * xx) + V[..., 1] * np.exp(-1j * k[..., 1] * xx)
    if np.any(w == 0):
        if belt.tension > 0:
            static = 1.0 / (2.0 * np.sqrt(N * belt.mass_per_area))
        else:
            static = np.inf + 0j
        static = np.where(K != 0, 0.0, static)  # on a foundation (sidewalls or a mode m > 0)
        Y = np.where(w == 0, static, Y)
    return Y


def input_mobility(omega, belt, *, m=0, sidewall_stiffness=0.0, form="plate", y_rotary_inertia=False):
    r"""Input mobility per width of a line force on the belt, P1 (34) at x = 0 [m s^-1 / (N m^-1)].

    .. math::

        Y = \frac{\omega}{2(S_x + N_x)(k_1^2 - k_2^2)} \left\{\frac{(k_1^2 - k_{cx}^2) + S_x/B_x}{k_1}
        - \frac{(k_2^2 - k_{cx}^2) + S_x/B_x}{k_2}\right\}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt, m, sidewall_stiffness, form, y_rotary_inertia
        As for :func:`wavenumbers`.

    Returns
    -------
    ndarray of complex, shape of omega
        Y [m s^-1 / (N m^-1)], under ``exp(+i omega t)``; ``Re Y >= 0`` for a passive belt. The
        static limit at omega = 0 as for :func:`transfer_mobility`.
    """
    return transfer_mobility(omega, belt, 0.0, m=m, sidewall_stiffness=sidewall_stiffness, form=form,
                             y_rotary_inertia=y_rotary_inertia)


def string_mobility(omega, belt):
    r"""Input mobility of an infinite tensioned string, P1 (35), corrected: see errata P1-eq35-symbol.

    .. math::

        \frac{\dot w}{F} = \frac{k_{tx}}{2\omega\mu_x} = \frac{1}{2\sqrt{N_x\mu_x}}

    The low-frequency asymptote of :func:`input_mobility`; P1 (35) prints ``k_rx`` where the
    tension wavenumber k_tx of (11) is meant.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), with tension N_x ``> 0`` [N/m]
        (``ValueError`` otherwise); uses N_x with its loss factor and mu_x.

    Returns
    -------
    ndarray of complex, shape of omega
        ``1 / (2 sqrt(N_x mu_x))`` [m s^-1 / (N m^-1)].
    """
    w = _validate.frequency(omega)
    if belt.tension == 0:
        raise ValueError("string_mobility needs tension > 0 [N/m]")
    N = complex_modulus(belt.tension, belt.tension_loss_factor)
    return np.broadcast_to(1.0 / (2.0 * np.sqrt(N * belt.mass_per_area)), w.shape)


def bending_mobility(omega, belt):
    r"""Input mobility of an infinite Euler beam, P1 (36).

    .. math::

        \frac{\dot w}{F} = \frac{k_{bx}}{4\omega\mu_x}(1 - i)

    The mid-frequency asymptote of :func:`input_mobility`, with k_bx of (12).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses B_x with its loss factor and mu_x.

    Returns
    -------
    ndarray of complex, shape of omega
        [m s^-1 / (N m^-1)], under ``exp(+i omega t)`` (phase -45 deg for a lossless beam).
    """
    w = _validate.frequency(omega, allow_zero=False)
    k_b = characteristic_wavenumbers(w, belt).bending
    return k_b * (1.0 - 1j) / (4.0 * w * belt.mass_per_area)


def shear_mobility(omega, belt):
    r"""Input mobility of an infinite shear beam, P1 (37).

    .. math::

        \frac{\dot w}{F} = \frac{k_{sx}}{2\omega\mu_x} = \frac{1}{2\sqrt{S_x\mu_x}}

    The high-frequency asymptote of :func:`input_mobility`, with k_sx of (13).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), with a finite shear stiffness S_x [N/m]
        (``ValueError`` for ``S_x = inf``); uses S_x with its loss factor and mu_x.

    Returns
    -------
    ndarray of complex, shape of omega
        ``1 / (2 sqrt(S_x mu_x))`` [m s^-1 / (N m^-1)].
    """
    w = _validate.frequency(omega)
    if np.isinf(belt.shear_stiffness):
        raise ValueError("shear_mobility needs a finite shear_stiffness [N/m]")
    S = complex_modulus(belt.shear_stiffness, belt.shear_loss_factor)
    return np.broadcast_to(1.0 / (2.0 * np.sqrt(S * belt.mass_per_area)), w.shape)


def crossover_frequencies(belt):
    r"""Frequencies [Hz] where the lossless characteristic wavenumbers P1 (11)-(13) meet.

    .. math::

        f_{tb} = \frac{N_x}{2\pi\sqrt{\mu_x B_x}}\ (k_{tx} = k_{bx}), \quad
        f_{bs} = \frac{S_x}{2\pi\sqrt{\mu_x B_x}}\ (k_{bx} = k_{sx})

    Below the first the belt behaves as a string, above the second as a shear beam (P1 sections
    2.2-3, the asymptotes (35)-(37)); the paper's own placings of these ends disagree, errata
    P1-regime-boundaries-inconsistent.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the real N_x, S_x, B_x and mu_x.

    Returns
    -------
    dict of str to float
        ``"tension-bending"``: f_tb [Hz] (0 for a tensionless belt); ``"bending-shear"``: f_bs
        [Hz] (inf for a belt rigid in shear).
    """
    root = np.sqrt(belt.mass_per_area * belt.bending_stiffness)
    return {
        "tension-bending": belt.tension / root / (2 * np.pi),
        "bending-shear": belt.shear_stiffness / root / (2 * np.pi),
    }


def rotational_cut_on(belt):
    r"""Cut-on frequency of the rotational wave (root 2) [Hz], P1 (17), corrected: see errata P1-eq17-sign.

    Where the constant term of (17) vanishes, ``k_bx^4 = k_sx^2 k_cx^2`` (lossless, no sidewall;
    independent of the tension):

    .. math::

        f_c = \frac{1}{2\pi}\sqrt{\frac{S_x}{\rho I}}

    P1 Figure 4 and section 2.2 print 1.5 kHz; errata P1-fig4-cut-on.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses the real S_x and rho I.

    Returns
    -------
    float
        f_c [Hz]; ``inf`` without shear flexibility (``S_x = inf``) or rotary inertia
        (``rho I = 0``).
    """
    if belt.rotary_inertia == 0 or np.isinf(belt.shear_stiffness):
        return np.inf
    return np.sqrt(belt.shear_stiffness / belt.rotary_inertia) / (2 * np.pi)


def longitudinal_wave_speed(modulus=BELT_MODULUS_X, density=RUBBER_DENSITY):
    r"""Speed of a longitudinal (rod) wave, P1 (15): the speed the rotational wave approaches in a symmetric section.

    .. math::

        c_l = \sqrt{E / \rho}

    Parameters
    ----------
    modulus : float, optional
        Young's modulus E [N/m^2], > 0; the belt's E_x of P1 Table 1 by default
        (:data:`tyrewave.parameters.BELT_MODULUS_X`).
    density : float, optional
        Density rho [kg/m^3], > 0; the tyre rubber's of P1 Table 1 by default
        (:data:`tyrewave.parameters.RUBBER_DENSITY`).

    Returns
    -------
    float
        c_l [m/s].
    """
    if not (np.isfinite(modulus) and modulus > 0):
        raise ValueError(f"modulus must be finite and > 0 [N/m^2], got {modulus!r}")
    if not (np.isfinite(density) and density > 0):
        raise ValueError(f"density must be finite and > 0 [kg/m^3], got {density!r}")
    return float(np.sqrt(modulus / density))
