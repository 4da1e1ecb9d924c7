r"""The belt closed on its circumference 2 pi R: ring modes, the image sum, curvature and the free hub.

Beyond P1 and P2. The earlier chapters treat the belt as infinite; P2's rig (section 5) hung a
real tyre, closed on itself, on a 30 kg hub from rubber ropes. This module closes the belt.
Time convention ``exp(+i omega t)``, waves ``exp(-i k x)`` (:mod:`tyrewave.conventions`): a
damped wave has ``Im k <= 0``, a passive mobility ``Re Y >= 0``, a mass enters as ``-omega^2 m``.

Waves and modes
---------------
A line force p per width at x = 0 on the infinite belt gives ``w(x) = (1/2 pi) int e^{-ikx} / D(k) dk``,
D the belt's dynamic stiffness per area for the wave ``exp(-ikx)`` (:func:`tyrewave.belt.dynamic_stiffness`).
Closed on the circumference ``L = 2 pi R`` the belt responds at x to the force and to all its images,
x + jL; by Poisson's summation formula that sum of waves is a sum of ring orders n,

.. math::

    w(x) = \sum_{j=-\infty}^{\infty} w_\infty(x + jL)
         = \frac{p}{L}\left[\frac{1}{D(0)} + 2\sum_{n=1}^{\infty}\frac{\cos(n x / R)}{D(n / R)}\right],

order n fitting n whole wavelengths round the belt (``k_n = n / R``). The image sum is summed in
closed form over the two waves of P1 (34) (``method="images"``); the modal sum is truncated at
``n_modes`` orders, with its tail summed in closed form on the asymptote ``D -> (S_x + N_x) k^2``
(``method="modes"``). The two are the same function: the tests check it.

Curvature (``curvature=True``)
------------------------------
The flat closure bends a straight belt round the ring. The curved one is the in-plane ring of
Love's *Treatise on the Mathematical Theory of Elasticity* and Soedel's *Vibrations of Shells and
Plates* (the ring chapters): radial w and circumferential v, membrane strain ``(w + v') / R``,
change of curvature ``(n^2 W + n V) / R^2`` for ``w = W cos n theta``, ``v = V sin n theta``, the hoop
tension ``N_x = P R`` of the inflation pressure with the pressure a follower load, a radial foundation
``K = 2 K_s / b`` and a circumferential one ``K_t' = 2 K_t / b``
(:func:`tyrewave.sidewall.tangential_stiffness`). Per order, the energy gives

.. math::

    \mathbf{A}_n = \begin{bmatrix} Q + \frac{E_m}{R^2} + \frac{N n^2}{R^2} + K - \omega^2\mu &
    \frac{Q}{n} + \frac{(E_m + N) n}{R^2} \\ \cdot &
    \frac{Q}{n^2} + \frac{(E_m + N) n^2}{R^2} + K_t' - \omega^2\mu \end{bmatrix},

with ``Q = k^2 S (B k^2 - omega^2 rho I) / (S + B k^2 - omega^2 rho I)`` at ``k = n / R``, the
Timoshenko belt's bending-and-shear term of P1: with the section's rotation kept in the ring's energy
and eliminated, B k^4 becomes Q exactly, nothing else changing (so high orders tend to P1's belt); E_m
is the belt's membrane stiffness per width. Its limits: n = 1 with ``W = -V`` is the rigid translation
(no strain, only the foundations: ``K + K_t' - 2 omega^2 mu``); n >= 2 are bending modes;
``E_m -> inf`` gives Love's inextensional ring ``omega^2 = n^2 [B (n^2 - 1)^2 / R^4 + N (n^2 - 1) / R^2
+ K + K_t' / n^2] / (mu (n^2 + 1))``; an external pressure ``N = -(n^2 - 1) B / R^2`` buckles it
(Levy's ring); ``n -> inf`` tends to the flat belt. :func:`tyrewave.derivations.ring_order_matrix`
derives A_n from the energy.

The free hub
------------
A rigid hub of mass M on the two sidewalls, the rim translating by u along the force: the foundations
see ``w - u cos theta``, ``v + u sin theta``. The radial sidewall, whose stiffness carries its own inertia,
is a two-port (P2 (65), :func:`tyrewave.coupled.pad_stiffness` at k_x = 0): its input stiffness holds the
belt, its transfer stiffness passes force to the rim, its hub-end stiffness holds the rim (all three the
static K_s(0) at 0 Hz); the circumferential one is a spring. Only order n = 1 couples to u (a 3 x 3 system), and with
curvature tyre and hub have a rigid-body mode at 0 Hz: far below every resonance the whole rig moves
as one body, as P2 measured.
"""

from typing import NamedTuple

import numpy as np
from scipy.optimize import brentq

from . import _validate
from . import belt as _belt
from . import coupled as _coupled
from . import crossbelt as _crossbelt
from . import sidewall as _sidewall
from .foundation import belt_moduli, sidewall_modal_stiffness
from .parameters import BELT_MODULUS_X, HUB_MASS, PAD_DIAMETER, PAD_MASS, RUBBER_DENSITY, SPEED_OF_SOUND_AIR

__all__ = [
    "METHODS", "image_sum", "membrane_stiffness", "order_receptance", "natural_frequencies", "point_mobility",
    "modal_overlap", "overlap_frequency", "acceleration_ratio", "hub_acceleration_ratio", "hub_force_ratio",
    "input_accelerance", "wheel_hop_frequency", "cavity_frequencies", "RigResponse", "rig_response",
    "rig_mass",
]

METHODS = ("modes", "images")

#: Default number of ring orders of the modal sum (n = 0 ... n_modes).
N_MODES = 200

#: The step of ln f of the natural frequencies' scan for sign changes (120 points a decade: roots of one order
#: closer than 2 % apart, which only the straightened sidewall's resonances bring, can hide from it), and the
#: steps of the Illinois method that refines each sign change (it converges superlinearly: 10 steps reach
#: 1e-11 from a bracket 2 % wide, on every configuration of tests/test_ring.py; 8 do not).
_SCAN_STEP = np.log(10.0) / 120
_ILLINOIS_STEPS = 10


# ---------------------------------------------------------------------------------------------------------
# checks


def _orders(n_max, name="n_max"):
    if isinstance(n_max, bool) or not isinstance(n_max, (int, np.integer)) or n_max < 1:
        raise ValueError(f"{name} must be an integer >= 1 (the highest ring order), got {n_max!r}")
    return int(n_max)


def _method(method):
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    return method


def _hub(hub_mass):
    """None (the hub held) or a mass M >= 0 [kg]; inf is the held hub."""
    if hub_mass is None:
        return None
    try:
        M = float(hub_mass)
    except (TypeError, ValueError):
        raise ValueError(f"hub_mass must be a mass >= 0 [kg] or None (the hub held), got {hub_mass!r}") from None
    if np.isnan(M) or M < 0:
        raise ValueError(f"hub_mass must be a mass >= 0 [kg] or None (the hub held), got {hub_mass!r}")
    return None if np.isinf(M) else M


def _stiffness_value(value, name):
    """A stiffness given by the caller: finite, Re >= 0, Im >= 0 (passive)."""
    try:
        v = complex(value)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be a finite stiffness with Re >= 0 and Im >= 0, got {value!r}") from None
    if not (np.isfinite(v.real) and np.isfinite(v.imag)) or v.real < 0 or v.imag < 0:
        raise ValueError(f"{name} must be a finite stiffness with Re >= 0 and Im >= 0, got {value!r}")
    return v


def _positions(x, belt):
    """Positions round the ring, reduced to [0, L] and taken symmetric (the response is even in x)."""
    L = 2 * np.pi * belt.radius
    x = np.abs(np.asarray(_validate.position(x), dtype=float))
    x = np.mod(x, L)
    return np.minimum(x, L - x)


# ---------------------------------------------------------------------------------------------------------
# the belt's stiffness per order


def membrane_stiffness(belt, *, modulus=BELT_MODULUS_X, density=RUBBER_DENSITY):
    r"""The belt's membrane (hoop) stiffness per width, ``E_m = E_x h = mu_x c_L^2`` [N/m].

    The belt's thickness from its mass, ``h = mu_x / rho``, times P1 Table 1's E_x: the stiffness of
    the longitudinal wave of P1 (15), ``c_L = (E_x / rho)^(1/2)``
    (:func:`tyrewave.belt.longitudinal_wave_speed`). Complex with the belt's bending loss factor
    (the same cords in the same rubber carry bending and stretching).

    .. math::

        E_m = \mu_x c_L^2 (1 + i\eta_1) = \frac{\mu_x E_x}{\rho}(1 + i\eta_1)

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`): mu_x and the bending loss factor.
    modulus : float, optional
        E_x [N/m^2], > 0; P1 Table 1's 3.2e8 by default.
    density : float, optional
        rho [kg/m^3], > 0; P1 Table 1's rubber, 1.6e3, by default.

    Returns
    -------
    complex
        E_m [N/m] (3.2e6 N/m for TABLE_1).
    """
    c = _belt.longitudinal_wave_speed(modulus, density)
    return complex(belt.mass_per_area * c**2 * (1 + 1j * belt.bending_loss_factor))


def _sidewall_ks(w, belt, sidewall, m, options, kx=None):
    """K_s of one sidewall on w (0 without a sidewall) [N/m^2]."""
    if sidewall is None:
        if options:
            raise ValueError(f"the sidewall options {sorted(options)} need a sidewall (sidewall=None is the bare "
                             "belt)")
        return np.zeros(np.shape(w), dtype=complex)
    return _coupled.sidewall_stiffness(w, belt, sidewall, m=m, kx=kx, **options)


def _hub_end(w, belt, sidewall, K, options):
    """The sidewalls' transfer and hub-end stiffness per area [N/m^3], the rim moving as a whole (k_x = 0).

    The sidewall with its inertia is a two-port between belt and rim (:func:`tyrewave.coupled.pad_stiffness`,
    P2 (65)): its input stiffness K is the foundation under the belt; what it passes to the rim, and the rim's
    own end, are its transfer and hub-end stiffness. Without a sidewall there is nothing between belt and rim.
    """
    if sidewall is None:
        return np.zeros(np.shape(w), complex), np.zeros(np.shape(w), complex)
    model, bending = options.get("model", "switch"), options.get("bending", True)
    _, K_tr, K_hub = _coupled.pad_stiffness(w, sidewall, pad_diameter=0.5, model=model, bending=bending)  # per length
    return 2 * K_tr / belt.width, 2 * K_hub / belt.width


def _tangential(belt, sidewall, tangential_stiffness, m):
    """K_t' per area of both sidewalls for mode m [N/m^3]."""
    if tangential_stiffness is None:
        Kt = 0.0 if sidewall is None else _sidewall.tangential_stiffness(sidewall)
    else:
        Kt = _stiffness_value(tangential_stiffness, "tangential_stiffness")
    return sidewall_modal_stiffness(belt, Kt, m=m)


def _membrane(belt, membrane_stiffness_value):
    if membrane_stiffness_value is None:
        return membrane_stiffness(belt)
    return _stiffness_value(membrane_stiffness_value, "membrane_stiffness")


def _terms(w, belt, n, m, Ks, form):
    """The flat belt's D(k_n) [N/m^3] and its bending-and-shear part Q, on broadcast w, n, K_s."""
    R = belt.radius
    k = n / R
    a, b, c = _belt.dispersion_coefficients(w, belt, m=m, sidewall_stiffness=Ks, form=form)
    B, s, N = belt_moduli(belt)
    Rk = B * k**2 - w**2 * belt.rotary_inertia
    D = B * (a * k**4 + b * k**2 + c) / (1.0 + s * Rk)
    Q = k**2 * Rk / (1.0 + s * Rk)
    return D, Q


def _curved_matrix(w, belt, n, m, Ks, Kt, Em, form):
    """The entries A_ww, A_wv, A_vv of the curved ring's order n (n >= 1) [N/m^3]."""
    D, Q = _terms(w, belt, n, m, Ks, form)
    N = belt.tension * (1 + 1j * belt.tension_loss_factor)
    R2 = belt.radius**2
    Aww = D + Em / R2
    Awv = Q / n + (Em + N) * n / R2
    Avv = Q / n**2 + (Em + N) * n**2 / R2 + Kt - w**2 * belt.mass_per_area
    return Aww, Awv, Avv


class _Orders:
    """Everything of the ring that depends on frequency and order but not on position (computed when needed)."""

    def __init__(self, omega, belt, n_max, *, m, sidewall, curvature, hub_mass, tangential_stiffness,
                 membrane_stiffness, form, options):
        self.belt, self.m, self.form = belt, _validate.mode_order(m), _validate.belt_form(form)
        self.curvature, self.hub_mass = bool(curvature), _hub(hub_mass)
        if self.hub_mass is not None and self.m != 0:
            raise ValueError(f"a free hub couples to the m = 0 belt only (the rim moves uniformly across the "
                             f"width), got m={m!r}")
        self.w = _validate.frequency(omega, allow_zero=False)
        self.n = np.arange(_orders(n_max, "n_modes") + 1)
        self.Ks = _sidewall_ks(self.w, belt, sidewall, self.m, dict(options))
        self.K = sidewall_modal_stiffness(belt, self.Ks, m=self.m)
        self.Kt = _tangential(belt, sidewall, tangential_stiffness, self.m)
        self.K_transfer, self.K_hub = _hub_end(self.w, belt, sidewall, self.K, options)
        self.Em = _membrane(belt, membrane_stiffness)
        self._hub_cache = None

    def flat(self, n):
        """The flat closure's r_n = 1 / D(n / R) on the orders n (last axis) [m^3/N]."""
        return 1.0 / _terms(self.w[..., None], self.belt, n, self.m, self.Ks[..., None], self.form)[0]

    def held(self, n):
        """r_n of the flat or curved ring with the hub held, on the orders n (last axis) [m^3/N]."""
        if not self.curvature:
            return self.flat(n)
        W, Ks = self.w[..., None], self.Ks[..., None]
        nn = np.maximum(n, 1)
        Aww, Awv, Avv = _curved_matrix(W, self.belt, nn, self.m, Ks, self.Kt, self.Em, self.form)
        breathing = 1.0 / (_terms(W, self.belt, 0, self.m, Ks, self.form)[0] + self.Em / self.belt.radius**2)
        return np.where(n == 0, breathing, Avv / (Aww * Avv - Awv**2))

    def radial(self, n):
        """r_n of the model (curved or flat, with the free hub on order 1) on the orders n [m^3/N]."""
        r = self.held(n)
        if self.hub_mass is not None:
            r = np.where(n == 1, self.hub[0][..., None], r)
        return r

    @property
    def hub(self):
        """First column of the inverse of order 1's system (W, V, u) per unit generalised force [m^3/N]."""
        if self._hub_cache is None:
            self._hub_cache = self._hub_block()
        return self._hub_cache

    def _hub_block(self):
        belt, w, Kt = self.belt, self.w, self.Kt
        K_tr, K_hub = self.K_transfer, self.K_hub
        shape = w.shape
        zero = np.zeros(shape, complex)
        if self.curvature:
            Aww, Awv, Avv = _curved_matrix(w, belt, 1, self.m, self.Ks, Kt, self.Em, self.form)
        else:
            Aww = _terms(w, belt, 1, self.m, self.Ks, self.form)[0]
        if self.hub_mass is None:  # the rim held: u = 0
            if self.curvature:
                det = Aww * Avv - Awv**2
                return Avv / det, -Awv / det, zero
            return 1.0 / Aww, zero, zero
        Huu = K_hub + (Kt if self.curvature else 0.0) - w**2 * self.hub_mass / (belt.width * np.pi * belt.radius)
        if not self.curvature:
            det = Aww * Huu - K_tr**2
            return Huu / det, zero, K_tr / det
        H = np.empty(shape + (3, 3), dtype=complex)
        H[..., 0, 0], H[..., 0, 1], H[..., 0, 2] = Aww, Awv, -K_tr
        H[..., 1, 0], H[..., 1, 1], H[..., 1, 2] = Awv, Avv, Kt
        H[..., 2, 0], H[..., 2, 1], H[..., 2, 2] = -K_tr, Kt, Huu
        e = np.zeros(shape + (3, 1), dtype=complex)
        e[..., 0, 0] = 1.0
        h = np.linalg.solve(H, e)[..., 0]
        return h[..., 0], h[..., 1], h[..., 2]

    def hub_displacement(self):
        """u per line force per width [m / (N m^-1)]: ``(2 / L) h_31``."""
        return 2.0 / (2 * np.pi * self.belt.radius) * self.hub[2]

    def hub_force(self):
        """Force the sidewalls deliver to the hub per force on the belt, F_hub / F [-]."""
        h11, h21, h31 = self.hub
        Kt = self.Kt if self.curvature else 0.0
        return self.K_transfer * h11 - self.K_hub * h31 - Kt * (h21 + h31)

    def _cosine_sum(self, coefficients, n, theta):
        """``(1 / L) sum_n eps_n c_n cos(n theta)`` over the orders n (last axis of c), at the angles theta."""
        eps = np.where(n == 0, 1.0, 2.0)
        return (coefficients * eps) @ np.cos(n[:, None] * theta[None, :]) / (2 * np.pi * self.belt.radius)

    def modal_sum(self, x):
        """w(x) per line force per width, by the truncated modal sum with its closed-form tail [m / (N m^-1)].

        Past the last order N the receptance is taken as ``c_2 / n^2 + c_4 / n^4``: c_2 of the
        asymptote ``D -> (S_x + N_x) k^2``, c_4 so that order N itself is matched, and both tails are
        summed in closed form (``sum cos(n t) / n^2`` and ``/ n^4`` are Bernoulli polynomials in t).
        """
        belt, n = self.belt, self.n
        R = belt.radius
        theta = np.ravel(x) / R  # in [0, pi]
        r = self.radial(n)
        w = self._cosine_sum(r, n, theta)
        _, s, N = belt_moduli(belt)
        N_last = n[-1]
        c2 = R**2 * s / (1.0 + s * N)  # r_n -> c2 / n^2: 1 / ((S + N) k^2)
        c4 = (r[..., -1] - c2 / N_last**2) * N_last**4
        nn = n[1:, None]
        t = theta[None, :]
        tail2 = np.pi**2 / 6 - np.pi * theta / 2 + theta**2 / 4 - np.sum(np.cos(nn * t) / nn**2, axis=0)
        tail4 = (np.pi**4 / 90 - np.pi**2 * theta**2 / 12 + np.pi * theta**3 / 12 - theta**4 / 48
                 - np.sum(np.cos(nn * t) / nn**4, axis=0))
        L = 2 * np.pi * R
        w = w + (2.0 / L) * (c2 * tail2 + c4[..., None] * tail4)
        return w.reshape(self.w.shape + np.shape(x))

    def image_sum(self, x):
        """w(x) per line force per width by the images of the infinite belt, corrected order by order [m / (N m^-1)]."""
        belt, w = self.belt, self.w
        L = 2 * np.pi * belt.radius
        k, V = _belt.line_force_waves(w, belt, m=self.m, sidewall_stiffness=self.Ks, form=self.form)
        xs = np.ravel(x)
        total = sum(V[..., p, None] * image_sum(k[..., p, None], xs[None, :], L) for p in (0, 1))
        total = total / (1j * w[..., None])
        if self.curvature:
            n = self.n
        elif self.hub_mass is not None:
            n = np.array([1])
        else:
            n = None
        if n is not None:
            total = total + self._cosine_sum(self.radial(n) - self.flat(n), n, xs / belt.radius)
        return total.reshape(w.shape + np.shape(x))

    def displacement(self, x, method):
        return self.modal_sum(x) if _method(method) == "modes" else self.image_sum(x)


def image_sum(k, x, circumference, *, parity=1):
    r"""The arrivals of one wave ``exp(-i k |x|)`` at x on a ring of circumference L, summed in closed form [-].

    Every image of the source at ``x + jL`` sends its wave; summed over j,

    .. math::

        \sum_{j=-\infty}^{\infty} \sigma_j e^{-ik|x + jL|} = \frac{e^{-ikx} \pm e^{-ik(L - x)}}{1 - e^{-ikL}},
        \qquad 0 \le x \le L,

    a geometric series that converges for a damped wave (``Im k < 0``); the sign is ``parity``: + for a
    quantity even in x (the displacement), - for an odd one (the bending rotation), whose images from
    the other side arrive with the opposite sign.

    Parameters
    ----------
    k : array_like
        Wavenumber [rad/m], ``Im k < 0`` (the outgoing root, :mod:`tyrewave.conventions`).
    x : array_like
        Position [m], in [0, L], broadcastable with k.
    circumference : float
        L = 2 pi R [m], > 0.
    parity : {1, -1}, optional
        +1 (default) for an even quantity, -1 for an odd one.

    Returns
    -------
    ndarray of complex
        The sum [-], of the broadcast shape of k and x, under ``exp(+i omega t)``.
    """
    L = float(circumference)
    if not (np.isfinite(L) and L > 0):
        raise ValueError(f"circumference must be a positive length [m], got {circumference!r}")
    x = np.asarray(x, dtype=float)
    if np.any((x < 0) | (x > L)):
        raise ValueError(f"x must lie in [0, circumference] = [0, {L:.4g}] m")
    if parity not in (1, -1):
        raise ValueError(f"parity must be 1 or -1, got {parity!r}")
    return (np.exp(-1j * k * x) + parity * np.exp(-1j * k * (L - x))) / (1.0 - np.exp(-1j * k * L))


_RING_DOC = """
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), closed on its circumference 2 pi R.
    m : int, optional
        Cross-belt mode order, an integer >= 0; 0 (the line-excited belt) by default.
    sidewall : Sidewall or None, optional
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), whose K_s of
        :func:`tyrewave.coupled.sidewall_stiffness` holds the belt: the mobilities take every order on the
        same K_s(omega), at the infinite belt's own wavenumber, as the image sum does; the natural
        frequencies take order n at k_x = n / R. The two are the same below the sidewall's ring frequency
        and differ above it. None (the default) is the bare belt.
    curvature : bool, optional
        The curved ring (module docstring) instead of the flat closure; False by default.
    tangential_stiffness : complex, optional
        K_t of one sidewall [N/m^2], for curvature: by default
        :func:`tyrewave.sidewall.tangential_stiffness` of the sidewall (0 without one).
    membrane_stiffness : complex, optional
        E_m [N/m], for curvature: by default :func:`membrane_stiffness`.
    form : {"plate", "eliminated", "paper"}, optional
        The belt's form for m > 0 (:func:`tyrewave.belt.dispersion_coefficients`).
    **options
        The sidewall's options (:class:`tyrewave.coupled.Options`: ``model``, ``belt_wave_speed``,
        ``bending``, ``sidewall_form``), with a sidewall only."""

_RIG_DOC = """
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), closed on its circumference 2 pi R.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`).
    hub_mass : float or None, optional
        The hub's mass M [kg], >= 0; P2's 30 kg by default; None holds the hub.
    curvature : bool, optional
        The curved ring (default True: only it has the rigid-body mode of tyre and hub together;
        the flat closure's order 1 carries the straight belt's ``B / R^4 + N / R^2``).
    method : {"images", "modes"}, optional
        The image sum with the curved and hub orders added (default) or the modal sum.
    n_modes : int, optional
        Orders of the modal sum and of the corrections, >= 1; 200 by default.
    tangential_stiffness, membrane_stiffness
        As for :func:`point_mobility`.
    **options
        The sidewall's options (:class:`tyrewave.coupled.Options`)."""

def _fill(function):
    """Put the shared parameter descriptions into a docstring's {RING}, {RIG} and {RIG_NO_METHOD}."""
    no_method = _RIG_DOC.replace("""    method : {"images", "modes"}, optional
        The image sum with the curved and hub orders added (default) or the modal sum.
""", "")
    function.__doc__ = (function.__doc__.replace("{RING}", _RING_DOC.strip("\n"))
                        .replace("{RIG_NO_METHOD}", no_method.strip("\n")).replace("{RIG}", _RIG_DOC.strip("\n")))
    return function




@_fill
def order_receptance(omega, belt, n_max, *, m=0, sidewall=None, curvature=False, hub_mass=None,
                     tangential_stiffness=None, membrane_stiffness=None, form="plate", **options):
    r"""The radial receptance of each ring order n = 0 ... n_max, per unit pressure of that order [m^3/N].

    For the flat closure ``r_n = 1 / D(n / R)``; curved, ``r_n = [A_n^{-1}]_{ww}`` (module docstring);
    with a free hub, order 1's from the 3 x 3 system with the hub. A line force p per width at x = 0
    moves order n by ``W_n = eps_n p r_n / L`` (``eps_0 = 1``, ``eps_n = 2``):

    .. math::

        w(x) = \frac{p}{L} \sum_{n=0}^{\infty} \varepsilon_n r_n \cos\frac{n x}{R}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    n_max : int
        Highest order, >= 1.
    hub_mass : float or None, optional
        None (default): the hub held; a mass M >= 0 [kg]: the free hub (m = 0 only).
{RING}

    Returns
    -------
    ndarray of complex, shape ``omega.shape + (n_max + 1,)``
        r_n [m / (N m^-2)], under ``exp(+i omega t)``.
    """
    return _Orders(omega, belt, n_max, m=m, sidewall=sidewall, curvature=curvature, hub_mass=hub_mass,
                   tangential_stiffness=tangential_stiffness, membrane_stiffness=membrane_stiffness, form=form,
                   options=options).radial(np.arange(_orders(n_max) + 1))


@_fill
def point_mobility(omega, belt, x, *, m=0, sidewall=None, method="modes", curvature=False, hub_mass=None,
                   n_modes=N_MODES, tangential_stiffness=None, membrane_stiffness=None, form="plate", **options):
    r"""Velocity at distance x round the ring per line force per width at x = 0 [m s^-1 / (N m^-1)].

    The line-force response of the closed belt, as a sum over ring orders or over the infinite belt's
    images (module docstring): the two are the same function.

    .. math::

        Y(x) = \frac{i\omega}{L}\sum_{n=0}^{\infty}\varepsilon_n r_n\cos\frac{nx}{R}
             = \sum_{p=1,2} V_p\,\frac{e^{-ik_px} + e^{-ik_p(L - x)}}{1 - e^{-ik_pL}} + \ldots

    with V_p, k_p of P1 (34) (:func:`tyrewave.belt.line_force_waves`) and, with curvature or a free
    hub, the difference of the curved (or hub-loaded) orders from the flat ones added order by order.
    For m > 0 the mode's share of a point force on the midline (P1 (49),
    :func:`tyrewave.crossbelt.modal_mobility`).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    x : array_like
        Distance round the ring from the force [m], finite (taken modulo 2 pi R, the response is even).
    method : {"modes", "images"}, optional
        The modal sum over ``n_modes`` orders with its tail in closed form (default), or the image sum.
    hub_mass : float or None, optional
        None (default): the hub held; a mass M >= 0 [kg]: the free hub (m = 0 only).
    n_modes : int, optional
        Orders of the modal sum (and, with the images, of the corrections), >= 1; 200 by default.
{RING}

    Returns
    -------
    ndarray of complex, shape ``omega.shape + x.shape``
        Y [m s^-1 / (N m^-1)] under ``exp(+i omega t)``; ``Re Y(0) >= 0`` with damping (passive).
    """
    orders = _Orders(omega, belt, n_modes, m=m, sidewall=sidewall, curvature=curvature, hub_mass=hub_mass,
                     tangential_stiffness=tangential_stiffness, membrane_stiffness=membrane_stiffness, form=form,
                     options=options)
    xs = _positions(x, belt)
    w = orders.displacement(xs, method)
    factor = 1j * orders.w.reshape(orders.w.shape + (1,) * xs.ndim) * _crossbelt.modal_force(m=orders.m)
    return factor * w


# ---------------------------------------------------------------------------------------------------------
# natural frequencies


def _lossless(belt, sidewall):
    return belt.lossless(), (None if sidewall is None else sidewall.lossless())


def _flat_omega2(belt, k, K):
    """The lower root omega^2 of the lossless flat belt's D(k, omega) = 0 at a constant foundation K."""
    B, S = belt.bending_stiffness, belt.shear_stiffness
    s = 0.0 if np.isinf(S) else 1.0 / S
    N, mu, rhoI = belt.tension, belt.mass_per_area, belt.rotary_inertia
    c2 = mu * s * rhoI
    c1 = k**2 * rhoI + (N * k**2 + K) * s * rhoI + mu * (1 + s * B * k**2)
    c0 = B * k**4 + (N * k**2 + K) * (1 + s * B * k**2)
    if c2 == 0:
        return c0 / c1
    return (c1 - np.sqrt(c1**2 - 4 * c2 * c0)) / (2 * c2)


def _characteristic(f, n, belt, sidewall, m, curvature, hub_mass, Kt, Em, form, options):
    """A real function of f [Hz] and order n whose zeros are the lossless natural frequencies.

    Every entry is multiplied by ``1 + (B k^2 - omega^2 rho I) / S``, which clears the Timoshenko belt's
    pole from D and Q and leaves a function without poles of the belt (the sidewall's remain).
    """
    w = 2 * np.pi * np.asarray(f, dtype=float)
    n = np.asarray(n)
    kx = np.broadcast_to(n / belt.radius, np.broadcast(w, n).shape)
    w = np.broadcast_to(w, kx.shape)
    Ks = np.real(_sidewall_ks(w, belt, sidewall, m, dict(options), kx=None if sidewall is None else kx)) + 0j
    K = np.real(sidewall_modal_stiffness(belt, Ks, m=m))
    if hub_mass is not None:
        K_tr, K_hub = (np.real(k) for k in _hub_end(w, belt, sidewall, K, options))
    B, s, N = (np.real(v) for v in belt_moduli(belt))
    R2 = belt.radius**2
    a, b, c = _belt.dispersion_coefficients(w, belt, m=m, sidewall_stiffness=Ks, form=form)
    Rk = B * kx**2 - w**2 * belt.rotary_inertia
    scale = 1.0 + s * Rk
    D = np.real(B * (a * kx**4 + b * kx**2 + c))  # D (1 + s R)
    if not curvature:
        if hub_mass is None:
            return D
        Huu = K_hub - w**2 * hub_mass / (belt.width * np.pi * belt.radius)
        return np.where(n == 1, D * Huu - K_tr**2 * scale, D)
    nn = np.maximum(n, 1)
    Q = kx**2 * Rk  # Q (1 + s R)
    Aww = D + Em / R2 * scale
    Awv = Q / nn + (Em + N) * nn / R2 * scale
    Avv = Q / nn**2 + ((Em + N) * nn**2 / R2 + Kt - w**2 * belt.mass_per_area) * scale
    det = Aww * Avv - Awv**2
    if hub_mass is not None:  # rows 1 and 2 of the 3 x 3 (W, V, u) times the scale
        Huu = K_hub + Kt - w**2 * hub_mass / (belt.width * np.pi * belt.radius)
        Kk, Kh = K_tr * scale, Kt * scale
        det3 = Aww * (Avv * Huu - Kh * Kt) - Awv * (Awv * Huu + Kh * K_tr) - Kk * (Awv * Kt + Avv * K_tr)
        det = np.where(n == 1, det3, det)
    return np.where(n == 0, Aww, det)


@_fill
def natural_frequencies(belt, n_max, *, m=0, sidewall=None, curvature=False, hub_mass=None,
                        tangential_stiffness=None, membrane_stiffness=None, form="plate", **options):
    r"""The ring's natural frequencies, orders n = 0 ... n_max: where n whole wavelengths of root 1 fit round it [Hz].

    Lossless (the belt's and the sidewall's loss factors set to 0). Flat: the root of ``D(n / R, omega) =
    0``, the sidewall taken at ``k_x = n / R``: there root 1 of P1 (17) on the sidewall has ``Re k_1 = n /
    R`` (below the ring frequency, :func:`tyrewave.coupled.wavenumbers`). Above the sidewall's ring
    frequency its stiffness resonates in omega and k_x, and ``D(n / R, omega)`` has roots of the sidewall's
    own modes too: the lowest root is taken, which there can be a sidewall's mode rather than the belt's
    (and an order can come out below the one before it). It matters little: there the modal overlap is above
    1 (:func:`modal_overlap`) and the modes have merged; ``model="below"`` continues the curved membrane
    instead, whose roots rise with n. Curved: the lowest root of ``det A_n = 0`` (the bending branch; n = 0
    is the breathing mode, the membrane's hoop stiffness on the foundation). A rigid-body mode is 0 Hz: the
    bare flat belt's n = 0, the bare curved ring's n = 1.
    With a free hub, entry n = 1 is the lowest elastic mode of tyre and hub together (the hub against the
    belt), their rigid-body mode being at 0 Hz.

    Parameters
    ----------
    n_max : int
        The highest order, an integer >= 1.
    hub_mass : float or None, optional
        None (default): the hub held; a mass M >= 0 [kg]: the free hub (m = 0 only).
{RING}

    Returns
    -------
    ndarray of float, shape ``(n_max + 1,)``
        f_n [Hz], entry n for order n.
    """
    n_max = _orders(n_max)
    m = _validate.mode_order(m)
    M = _hub(hub_mass)
    if M is not None and m != 0:
        raise ValueError(f"a free hub couples to the m = 0 belt only, got m={m!r}")
    b0, s0 = _lossless(belt, sidewall)
    Kt = _tangential(b0, s0, tangential_stiffness, m).real
    Em = _membrane(b0, membrane_stiffness).real
    n = np.arange(n_max + 1)
    # the scan's top: the flat belt's order n_max on four times the largest foundation it can see
    Ks0 = 0.0 if s0 is None else float(np.real(_sidewall.dynamic_stiffness(0.0, s0)))
    K0 = abs(float(np.real(sidewall_modal_stiffness(b0, Ks0, m=m)))) + Em / b0.radius**2 + Kt
    top = np.sqrt(max(_flat_omega2(b0, n_max / b0.radius, 4 * K0), 1.0)) / (2 * np.pi)
    # a fixed logarithmic step from 10 mHz, so that an order's roots do not depend on n_max
    grid = np.exp(np.arange(np.log(1e-2), np.log(4 * top + 200.0) + _SCAN_STEP, _SCAN_STEP))

    def F(f, nn):
        return _characteristic(f, nn, b0, s0, m, curvature, M, Kt, Em, form, options)

    values = F(grid[None, :], n[:, None])
    # every sign change is a root or a pole (of the sidewall's stiffness): bisect them all at once
    i, j = np.nonzero(np.sign(values[:, :-1]) * np.sign(values[:, 1:]) < 0)
    lo, hi = np.log(grid[j]), np.log(grid[j + 1])
    v_lo, v_hi = values[i, j], values[i, j + 1]
    side = np.zeros(lo.shape)  # the Illinois variant of regula falsi: halve the value of an end kept twice
    for _ in range(_ILLINOIS_STEPS):
        mid = np.where(v_hi != v_lo, (lo * v_hi - hi * v_lo) / (v_hi - v_lo), 0.5 * (lo + hi))
        mid = np.clip(mid, np.minimum(lo, hi), np.maximum(lo, hi))
        v_mid = F(np.exp(mid), n[i])
        left = np.sign(v_mid) == np.sign(v_lo)  # the root lies between mid and hi
        lo, v_lo = np.where(left, mid, lo), np.where(left, v_mid, v_lo)
        hi, v_hi = np.where(left, hi, mid), np.where(left, v_hi, v_mid)
        v_hi = np.where(left & (side > 0), 0.5 * v_hi, v_hi)
        v_lo = np.where(~left & (side < 0), 0.5 * v_lo, v_lo)
        side = np.where(left, 1.0, -1.0)
    roots = np.exp(np.where(np.abs(v_lo) < np.abs(v_hi), lo, hi))
    scale = np.maximum(np.abs(values[i, j]), np.abs(values[i, j + 1]))
    real = np.abs(F(roots, n[i])) <= 1e-6 * scale
    i, roots = i[real], roots[real]
    out = np.full(n.shape, np.nan)
    for order in n:
        if values[order, 0] < 0 and not (M is not None and order == 1):
            out[order] = 0.0  # a rigid-body mode
            continue
        candidates = roots[i == order]
        if candidates.size:
            out[order] = candidates.min()
    if np.any(np.isnan(out)):  # every physical ring has its modes below the scan's top; say which did not
        missing = np.nonzero(np.isnan(out))[0]
        raise RuntimeError(f"no natural frequency found below {grid[-1]:.0f} Hz for orders {missing.tolist()}")
    return out


# ---------------------------------------------------------------------------------------------------------
# modal overlap


def modal_overlap(omega, belt, *, m=0, sidewall=None, **options):
    r"""The modal overlap factor of the ring: half-power bandwidth over the spacing of its orders [-].

    A ring order n resonates where root 1 fits n wavelengths round the belt, ``Re k_1 = n / R``; the
    orders are ``c_g / R`` apart in omega (c_g the group speed), and a mode's half-power bandwidth is
    twice its temporal decay rate, ``2 c_g |Im k_1|``. Their ratio does not depend on c_g:

    .. math::

        M(\omega) = \frac{2 c_g |\mathrm{Im}\,k_1|}{c_g / R} = 2R\,|\mathrm{Im}\,k_1(\omega)|
                  = \frac{|\mathrm{Im}\,k_1| L}{\pi}

    and a wave that has gone once round the belt keeps ``exp(-pi M)`` of its amplitude. Where M > 1
    the modes overlap and the closed belt responds as the infinite one: P1's "above 400 Hz the tyre
    appears to be of infinite extent", P2's "a modal model would no longer be appropriate".
    Each order counts once (its sine twin is not driven by a force at x = 0); counting both doubles M.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`).
    m : int, optional
        Cross-belt mode order, >= 0; 0 by default.
    sidewall : Sidewall or None, optional
        The sidewall (root 1 of :func:`tyrewave.coupled.wavenumbers`), or None (the bare belt).
    **options
        The sidewall's options (:class:`tyrewave.coupled.Options`), with a sidewall only.

    Returns
    -------
    ndarray of float, shape of omega
        M [-], >= 0 (0 without damping where root 1 travels). Below a cut-on, where root 1 does not
        travel, it is large and means no mode at all.
    """
    w = _validate.frequency(omega, allow_zero=False)
    if sidewall is None:
        if options:
            raise ValueError(f"the sidewall options {sorted(options)} need a sidewall")
        k1 = _belt.wavenumbers(w, belt, m=m)[..., 0]
    else:
        k1 = _coupled.wavenumbers(w, belt, sidewall, m=m, **options)[..., 0]
    return 2 * belt.radius * np.abs(k1.imag)


def overlap_frequency(belt, *, m=0, sidewall=None, level=1.0, f_min=10.0, f_max=5000.0, n=2000, **options):
    """The lowest frequency [Hz] above which the modal overlap factor stays at or above ``level``.

    Above it the belt's resonances have merged: the closed belt behaves as an infinite one
    (:func:`modal_overlap`). Searched on a logarithmic axis.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`).
    m : int, optional
        Cross-belt mode order, >= 0; 0 by default.
    sidewall : Sidewall or None, optional
        The sidewall, or None (the bare belt).
    level : float, optional
        The overlap factor taken as merged [-], > 0; 1 by default.
    f_min, f_max : float, optional
        The search range [Hz], ``0 < f_min < f_max``.
    n : int, optional
        Number of frequencies, >= 2.
    **options
        The sidewall's options, with a sidewall only.

    Returns
    -------
    float
        The frequency [Hz], in [f_min, f_max]: f_min if M >= level everywhere, f_max if M < level near f_max.
    """
    if not (np.isfinite(level) and level > 0):
        raise ValueError(f"level must be a positive overlap factor, got {level!r}")
    if not (0 < f_min < f_max and np.isfinite(f_max)):
        raise ValueError(f"the search range must satisfy 0 < f_min < f_max [Hz], got {f_min!r}, {f_max!r}")
    f = np.geomspace(f_min, f_max, int(n))
    M = modal_overlap(2 * np.pi * f, belt, m=m, sidewall=sidewall, **options)
    below = np.nonzero(M < level)[0]
    return float(f_min) if below.size == 0 else float(f[min(below[-1] + 1, f.size - 1)])


# ---------------------------------------------------------------------------------------------------------
# P2's rig: the free hub





def _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness, options):
    if sidewall is None:
        raise ValueError("P2's rig needs a sidewall: the hub hangs on it")
    return _Orders(omega, belt, n_modes, m=0, sidewall=sidewall, curvature=curvature, hub_mass=hub_mass,
                   tangential_stiffness=tangential_stiffness, membrane_stiffness=membrane_stiffness,
                   form="plate", options=options)


class RigResponse(NamedTuple):
    """What P2's accelerometers and the hub see on the closed belt with the free hub (:func:`rig_response`)."""

    attenuation: np.ndarray  #: a_3 / a_2 round the belt [-] (:func:`acceleration_ratio`)
    hub_acceleration: np.ndarray  #: a_4 / a_1 [-] (:func:`hub_acceleration_ratio`)
    hub_force: np.ndarray  #: F_hub / F [-] (:func:`hub_force_ratio`)
    mobility: np.ndarray  #: Y(0), velocity at the pad per line force per width [m s^-1 / (N m^-1)]


@_fill
def rig_response(omega, belt, sidewall, *, hub_mass=HUB_MASS, distance=None, curvature=True, method="images",
                 n_modes=N_MODES, tangential_stiffness=None, membrane_stiffness=None, **options):
    r"""P2's rig on the closed belt in one pass: a_3 / a_2, a_4 / a_1, F_hub / F and the pad's mobility.

    The sidewall, the orders and the hub's system are solved once for all four (the explorer's speed);
    each is the same as its own function's: :func:`acceleration_ratio`, :func:`hub_acceleration_ratio`,
    :func:`hub_force_ratio` and :func:`point_mobility` at x = 0.

    .. math::

        rac{a_3}{a_2} = rac{w(\pi R)}{w(0)}, \qquad rac{a_4}{a_1} = rac{u}{w(0)}, \qquad
        Y(0) = i\omega\,rac{w(0)}{p}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    distance : float, optional
        Distance of a_3 round the belt [m]; pi R (the far side) by default.
{RIG}

    Returns
    -------
    RigResponse
        ``attenuation``, ``hub_acceleration``, ``hub_force`` [-] and ``mobility`` [m s^-1 / (N m^-1)], each of
        the shape of omega, under ``exp(+i omega t)``.
    """
    orders = _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness,
                  options)
    x = np.pi * belt.radius if distance is None else distance
    w = orders.displacement(_positions(np.array([0.0, x]), belt), method)
    return RigResponse(w[..., 1] / w[..., 0], orders.hub_displacement() / w[..., 0], orders.hub_force(),
                       1j * orders.w * w[..., 0])


@_fill
def acceleration_ratio(omega, belt, sidewall, *, hub_mass=HUB_MASS, distance=None, curvature=True,
                       method="images", n_modes=N_MODES, tangential_stiffness=None, membrane_stiffness=None,
                       **options):
    r"""a_3 / a_2 on P2's rig: radial acceleration at ``distance`` round the belt per that beside the pad [-].

    A line-force pad at x = 0 across the width, a_2 beside it, a_3 half the circumference away (P2
    Figures 21, 22), on the closed belt with the free hub: ``w(x) / w(0)`` of :func:`point_mobility`.
    Both accelerometers read radially (outward, normal to the tread), so the rigid translation of the
    whole rig far below the wheel hop gives ``a_3 / a_2 = -1`` at the far side, ``|a_3 / a_2| = 1``;
    the pad's own mass drops out of the ratio.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    distance : float, optional
        Distance of a_3 round the belt [m]; pi R (the far side) by default.
{RIG}

    Returns
    -------
    ndarray of complex, shape of omega
        a_3 / a_2 [-], its phase under ``exp(+i omega t)``.
    """
    orders = _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness,
                  options)
    x = np.pi * belt.radius if distance is None else distance
    w = orders.displacement(_positions(np.array([0.0, x]), belt), method)
    return w[..., 1] / w[..., 0]


@_fill
def hub_acceleration_ratio(omega, belt, sidewall, *, hub_mass=HUB_MASS, curvature=True, method="images",
                           n_modes=N_MODES, tangential_stiffness=None, membrane_stiffness=None, **options):
    r"""a_4 / a_1 on P2's rig: the free hub's acceleration along the force per the pad's [-].

    The pad at x = 0 drives the closed belt; the hub's translation u follows through order n = 1
    (module docstring): ``a_4 / a_1 = u / w(0)``. 1 far below the wheel hop (the rig moves as one
    body), largest at the wheel hop, where the pad point barely moves while the hub swings on the
    sidewalls (:func:`wheel_hop_frequency`). It replaces P2 (66)'s hub on the sidewalls under the pad
    alone (:func:`tyrewave.coupled.hub_acceleration_ratio`).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
{RIG}

    Returns
    -------
    ndarray of complex, shape of omega
        a_4 / a_1 [-] under ``exp(+i omega t)``; 0 with the hub held.
    """
    orders = _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness,
                  options)
    return orders.hub_displacement() / orders.displacement(np.zeros(1), method)[..., 0]


@_fill
def hub_force_ratio(omega, belt, sidewall, *, hub_mass=HUB_MASS, curvature=True, n_modes=N_MODES,
                    tangential_stiffness=None, membrane_stiffness=None, **options):
    r"""The force the sidewalls deliver to the hub per force on the belt, F_hub / F, on the closed belt [-].

    Order 1 alone carries force to the hub; per force F = p b on the belt,

    .. math::

        \frac{F_{hub}}{F} = K_T\,h_{11} - K_h\,h_{31} - K_t'\,(h_{21} + h_{31}),

    h the first column of the inverse of order 1's system (W, V, u), K_T and K_h the radial sidewalls'
    transfer and hub-end stiffness per area (a two-port), K_t' the circumferential foundation.
    With the free hub it is ``-omega^2 M u / F``, the hub's inertia force; with the hub held
    (``hub_mass=None``) the reaction at the rim, 1 statically. The counterpart of
    :func:`tyrewave.coupled.hub_force_ratio` for the infinite belt.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
{RIG_NO_METHOD}

    Returns
    -------
    ndarray of complex, shape of omega
        F_hub / F [-] under ``exp(+i omega t)``.
    """
    orders = _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness,
                  options)
    return orders.hub_force()


@_fill
def input_accelerance(omega, belt, sidewall, *, pad_mass=PAD_MASS, pad_diameter=PAD_DIAMETER, hub_mass=HUB_MASS,
                      curvature=True, method="images", n_modes=N_MODES, tangential_stiffness=None,
                      membrane_stiffness=None, **options):
    r"""The pad's acceleration per force on P2's rig, P2 Figure 20, on the closed belt with the free hub [m s^-2 / N].

    As :func:`tyrewave.coupled.input_accelerance`, with the ring's point mobility: the pad spans the
    width, so the belt's point mobility is ``Y(0) / b``; the pad adds its mass less the belt under it,

    .. math::

        \frac{a}{F} = \frac{i\omega}{b / Y(0) + i\omega m_{pad}}, \qquad m_{pad} = \max(m_p - \mu_x b\,b_p, 0)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], > 0.
    pad_mass : float, optional
        m_p of the pad and the belt in immediate contact [kg], >= 0; P2's 0.66 kg by default.
    pad_diameter : float, optional
        b_p [m], > 0; P2's 0.15 m by default.
{RIG}

    Returns
    -------
    ndarray of complex, shape of omega
        a / F [m s^-2 / N] under ``exp(+i omega t)``: ``1 / (M + m_tyre)`` far below the wheel hop.
    """
    extra = _coupled.added_pad_mass(belt, pad_mass=pad_mass, pad_diameter=pad_diameter)
    orders = _rig(omega, belt, sidewall, hub_mass, curvature, n_modes, tangential_stiffness, membrane_stiffness,
                  options)
    w = orders.w
    Y = 1j * w * orders.displacement(np.zeros(1), method)[..., 0] / belt.width
    return 1j * w / (1.0 / Y + 1j * w * extra)


def wheel_hop_frequency(belt, sidewall, *, hub_mass=HUB_MASS, curvature=True, f_max=200.0,
                        tangential_stiffness=None, membrane_stiffness=None, **options):
    r"""The wheel hop on P2's rig [Hz]: the lowest antiresonance of the pad, where the hub's transmission peaks.

    The lossless pad-point receptance ``w(0) / p`` of the closed belt with the free hub is a free
    mass's ``-1 / (omega^2 m)`` far below every resonance and passes through zero where the hub, on
    the sidewalls, swings against a pad that barely moves: the peak of ``a_4 / a_1``
    (:func:`hub_acceleration_ratio`). P2 (66) puts it at ``2 b_p K_s = omega^2 M``, the hub on the
    sidewalls under the pad alone (:func:`tyrewave.coupled.wheel_hop_frequency`); here the belt spreads
    the pad's hold over the whole ring.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`).
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`).
    hub_mass : float, optional
        M [kg], > 0; P2's 30 kg by default.
    curvature : bool, optional
        The curved ring (default True).
    f_max : float, optional
        Upper end of the search [Hz], > 1; 200 Hz by default.
    tangential_stiffness, membrane_stiffness
        As for :func:`point_mobility`.
    **options
        The sidewall's options (:class:`tyrewave.coupled.Options`).

    Returns
    -------
    float
        f [Hz]; NaN-free: a ValueError says so if no antiresonance lies below f_max.
    """
    M = _hub(hub_mass)
    if M is None or M == 0:
        raise ValueError(f"hub_mass must be a positive mass [kg] for a wheel hop, got {hub_mass!r}")
    b0, s0 = _lossless(belt, sidewall)

    def receptance(f):
        orders = _rig(2 * np.pi * np.atleast_1d(f), b0, s0, M, curvature, N_MODES, tangential_stiffness,
                      membrane_stiffness, options)
        return np.real(orders.image_sum(np.zeros(1))[..., 0])

    f = np.geomspace(0.5, float(f_max), 400)
    r = receptance(f)
    up = np.nonzero((r[:-1] < 0) & (r[1:] > 0))[0]
    if up.size == 0:
        raise ValueError(f"no wheel hop below f_max = {f_max!r} Hz: raise f_max")
    j = up[0]
    return float(brentq(lambda x: float(receptance(x)[0]), f[j], f[j + 1], xtol=1e-10))


def rig_mass(belt, sidewall, *, hub_mass=HUB_MASS):
    r"""The mass P2's rig moves as one body far below the wheel hop [kg]: hub, belt and the sidewalls' share.

    In the rigid translation u every point of the ring moves by ``u cos theta`` radially and
    ``-u sin theta`` round. The belt moves with all its mass; the sidewalls' radial inertia is the dynamic mass
    m_dyn per length that each lends the belt's edge (:func:`tyrewave.sidewall.dynamic_mass`, P2 (27)), seen
    through ``cos^2 theta``, whose mean round the ring is 1/2; the circumferential sidewall is a spring:

    .. math::

        m_{rig} = M + 2\pi R\,b\,\mu_x + 2\,\pi R\,m_{dyn}

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`): mu_x, b, R.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`), its dynamic mass at theta_0.
    hub_mass : float, optional
        M [kg], >= 0; P2's 30 kg by default.

    Returns
    -------
    float
        m_rig [kg]: ``F / a`` at the pad far below the wheel hop, and ``F_hub / F -> M / m_rig``.
    """
    M = _hub(hub_mass)
    if M is None:
        raise ValueError(f"hub_mass must be a mass >= 0 [kg] (the free hub), got {hub_mass!r}")
    m_dyn = float(_sidewall.dynamic_mass(_sidewall.equilibrium_angle(sidewall), sidewall))
    L = 2 * np.pi * belt.radius
    return float(M + belt.mass_per_area * belt.width * L + m_dyn * L)


def cavity_frequencies(belt, sidewall, n_max=3, *, speed_of_sound=SPEED_OF_SOUND_AIR):
    r"""The air cavity's circumferential modes [Hz]: n acoustic wavelengths round its mean circumference.

    P2 section 5.2: "the resonance within the air cavity when the circumference of the tyre is equal to
    one acoustic wavelength". The cavity's mean radius is the belt's less half the sidewall's height
    h (P2 (3) at theta_0, :func:`tyrewave.sidewall.height`):

    .. math::

        f_n = \frac{n c}{2\pi (R - h / 2)}

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`): R.
    sidewall : Sidewall
        The sidewall (:class:`tyrewave.parameters.Sidewall`): its height at theta_0.
    n_max : int, optional
        Highest order, >= 1; 3 by default.
    speed_of_sound : float, optional
        c [m/s], > 0; 343 m/s (air at 20 degC) by default.

    Returns
    -------
    ndarray of float, shape ``(n_max + 1,)``
        f_n [Hz], entry n for order n (0 Hz for n = 0, the uniform pressure).
    """
    n_max = _orders(n_max)
    c = float(speed_of_sound)
    if not (np.isfinite(c) and c > 0):
        raise ValueError(f"speed_of_sound must be a positive speed [m/s], got {speed_of_sound!r}")
    h = float(_sidewall.height(_sidewall.equilibrium_angle(sidewall), sidewall))
    return np.arange(n_max + 1) * c / (2 * np.pi * (belt.radius - h / 2))
