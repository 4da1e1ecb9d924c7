"""The belt on its sidewalls, attenuation around it and force at the hub, P2 sections 4-5.

The belt of P1 (:mod:`tyrewave.belt`, :mod:`tyrewave.crossbelt`) is given the
sidewall of P2 (:mod:`tyrewave.sidewall`) as its foundation: K_s, the dynamic
stiffness per unit length of ONE sidewall [N/m^2], now a function of frequency
and, above the sidewall's ring frequency, of the wavenumber of the belt motion
it carries. Time convention as everywhere in the package: ``exp(+i omega t)``,
waves ``exp(-i k x)``, so a passive K_s has ``Im K_s >= 0`` and a damped wave
``Im k <= 0`` (:mod:`tyrewave.conventions`).

Two sidewall models, and the switch between them (``model``):

* ``"below"``: the curved, inextensible membrane of P2 section 2, (27): the
  pressure and bending stiffness less omega^2 times the mass the bulging arcs
  lend the belt edge. It does not depend on the belt's wavenumber.
* ``"above"``: the straightened sidewall of P2 section 3, (34)-(35) with the
  oblique waves (59)-(62): the belt wave ``exp(-i k_x x)`` drives the sidewall
  with the trace wavenumber k_x. For a wave of the belt, k_x is that wave's own
  wavenumber, which depends on K_s: the pair is solved as a fixed point
  (k_x -> K_s(k_x) -> root 1 of the belt with that K_s -> k_x), mostly by the
  secant method in a few steps, with a bracket and continuation where it needs
  them (the sidewall can change the belt's wavenumber by tens of per cent just
  above the ring frequency). ``belt_wave_speed`` replaces the fixed point
  by P2's own choice k_x = omega / c_x (c_x = 100 m/s in its Figures 14, 15).
* ``"switch"`` (default): "below" up to the ring frequency (28), "above"
  from it, as P2 does. Neither holds between the first across-sidewall
  resonance (about 200 Hz, :func:`gap_frequencies`) and the ring frequency,
  where bending waves cross the curved sidewall (P2 section 1); the switch
  shows as a jump in K_s at the ring frequency, and the figures shade the band.

The fixed point uses the trace wavenumber |Re k| of the belt's root 1 (its
travelling wave; the slow decay along the belt is not carried into the
sidewall, which keeps K_s passive; the sidewall sees k_x^2, so the sign does
not matter) and lets root 2, the near field, see the same K_s: a polynomial
dispersion relation per frequency, as in P1. A mode below its cut-on (the
free belt's root 1 decays faster than it turns, |Im k| > |Re k|) has no
travelling wave; it moves nearly in phase over its decay length, as at its
cut-on, and the sidewall is taken at k_x = 0 there.

Just above a cut-on, and where a sidewall resonance in k_x makes K_s negative,
the fixed point can have several roots, and the one the secant method heads
for can vanish as frequency rises (a fold: k_x then jumps to the other branch,
as the physics does). Where both waves decay faster than they turn, the label
"root 1" (the larger Re k^2) can pass to the other wave as k_x moves, and the
travelling wave's root is then a root of root 2's equation. Wherever the secant
method does not converge, a bracket is scanned for and refined by Brent's
method (:func:`_above`): the root of the more travelling wave nearest the
neighbouring frequency's solution, so every physical input gets an answer,
continuous with the free belt's travelling wave along a sweep.

The fixed point makes the dispersion relation (P2 Figure 17) and a fast
mobility (``method="roots"``). The line-force problem is also solved exactly
(``method="integral"``): a Fourier integral over the wavenumber k of the belt's
response, with the straightened sidewall taken at every k. Near the force the
two agree within some ten per cent above about 1 kHz; half the circumference
away they differ by much more (the coupled chapter compares them), so
:func:`attenuation` uses the integral by default.

Under a pad the belt moves in phase over the pad's length (k_x = 0): the
sidewalls there are a two-port between the belt and the hub (:func:`pad_stiffness`),
which gives the hub's acceleration (P2 (65)-(66)).
"""

from dataclasses import dataclass, fields, replace

import numpy as np
from scipy.optimize import brentq

from . import _validate
from . import belt as _belt
from . import crossbelt as _crossbelt
from . import sidewall as _sidewall
from .analysis import geometric_mean
from .foundation import belt_moduli, modal_stiffness
# the test rig of P2 section 5, re-exported here under its old names
from .parameters import HUB_MASS, PAD_DIAMETER, PAD_MASS, belt_tension_from_pressure

__all__ = [
    "MODELS", "METHODS", "HUB_MASS", "PAD_DIAMETER", "PAD_MASS", "Options", "at_pressure", "sidewall_stiffness",
    "wavenumbers", "input_mobility", "transfer_mobility", "winkler_resonance", "cut_on_frequencies",
    "cut_on_frequency",
    "belt_sidewall_resonance", "gap_frequencies", "attenuation", "pad_stiffness", "hub_acceleration_ratio",
    "wheel_hop_frequency", "input_accelerance", "local_stiffness", "hub_force_ratio", "band_attenuation",
    "added_pad_mass",
]

MODELS = ("switch", "below", "above")

#: Fixed-point tolerance on the belt wavenumber (relative), the secant method's iteration limit (it
#: converges in under 30 steps where it converges at all) and the points of the scan for a bracket.
_TOL, _MAX_ITER, _N_SCAN = 1e-10, 30, 400

#: A step of ln k_x between neighbouring frequencies larger than this many times the step of ln omega
#: (or of 1e-3) is a jump between branches, re-solved by continuation.
_JUMP = 4.0


@dataclass(frozen=True, kw_only=True)
class Options:
    """How the sidewall enters the belt: the keyword arguments every function here with ``**options`` accepts.

    A keyword that is neither one of these nor one of the function's own is a ValueError
    naming it and the valid ones.

    model : {"switch", "below", "above"}
        The sidewall model (module docstring).
    belt_wave_speed : float or None
        None: k_x self-consistent with the belt's own wave; a speed c_x [m/s]:
        k_x = omega / c_x, P2's choice for Figures 14 and 15.
    bending : bool
        Above the ring frequency keep the sidewall's bending (the pinned strip
        solved exactly); False is P2's tension limit (54), i.e. (57) and (62),
        which needs a pressure above zero.
    sidewall_form : {"exact", "paper"}
        The straightened sidewall's forms (:func:`tyrewave.sidewall.straight_stiffness`):
        ``"paper"`` takes P2 section 3 as printed, the oblique waves' ``i omega^2 mu_s / k'``
        of (57), (62) among them, to show what the printed forms change.
    form : {"plate", "eliminated", "paper"}
        The belt's dispersion form for a mode m > 0 (:func:`tyrewave.belt.dispersion_coefficients`):
        ``"plate"`` (default), the exact plate strip, the package's default (:mod:`tyrewave.crossbelt` says
        why); for m = 0 all three are the same belt on the sidewalls. ``method="integral"`` solves the belt's
        own equations, so it takes ``"plate"`` or ``"eliminated"``.
    """

    model: str = "switch"
    belt_wave_speed: float | None = None
    bending: bool = True
    sidewall_form: str = "exact"
    form: str = _validate.DEFAULT_BELT_FORM

    def __post_init__(self):
        if self.model not in MODELS:
            raise ValueError(f"model must be one of {MODELS}, got {self.model!r}")
        c = self.belt_wave_speed
        if c is not None and not (np.isfinite(c) and c > 0):
            raise ValueError(f"belt_wave_speed must be a positive, finite speed [m/s] or None, got {c!r}")
        if self.sidewall_form not in ("exact", "paper"):
            raise ValueError(f"sidewall_form must be 'exact' or 'paper', got {self.sidewall_form!r}")
        object.__setattr__(self, "form", _validate.belt_form(self.form))


def at_pressure(belt, sidewall, pressure):
    r"""The belt and sidewall inflated to ``pressure`` [Pa]: pressure acts on both alike.

    The belt's tension N_x = P R (P1 (21)); its cross-belt tension N_y is the
    sidewall's membrane tension P l_s / (2 theta_0) (P2 (2), (56)), which is
    what pulls on the belt edges; the sidewall's pressure stiffness (17) and
    tension across it follow from its ``pressure``. The geometry (theta_0) does
    not change with pressure. At 2 bar these differ a little from the presets, which take
    Table 1's N_x and its sidewall tension N_s for N_y (:data:`tyrewave.parameters.TABLE_1`).

    .. math::

        N_x = P R, \qquad N_y = \frac{P l_s}{2\theta_0}

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    pressure : float
        Inflation (gauge) pressure P [Pa], finite, >= 0.

    Returns
    -------
    belt, sidewall : Belt, Sidewall
        Copies (:func:`dataclasses.replace`) with the belt's ``tension`` N_x and
        ``tension_y`` N_y [N/m] and the sidewall's ``pressure`` [Pa] set.
    """
    try:
        p = float(pressure)
    except (TypeError, ValueError):
        raise ValueError(f"pressure must be a gauge pressure >= 0 [Pa], got {pressure!r}") from None
    if not np.isfinite(p) or p < 0:
        raise ValueError(f"pressure must be a finite gauge pressure >= 0 [Pa], got {pressure!r}")
    s = replace(sidewall, pressure=p)
    t0 = _sidewall.equilibrium_angle(s)
    b = replace(belt, tension=float(belt_tension_from_pressure(p, belt.radius)),
                tension_y=float(_sidewall.sidewall_tension(t0, s)))
    return b, s


#: The keyword arguments of :class:`Options`, in their order.
_OPTION_NAMES = tuple(f.name for f in fields(Options))


def _options(options, function, also=()):
    """:class:`Options` from the ``**options`` of the public ``function``; ValueError on an unknown key.

    ``also`` names the keywords of ``function`` that pass through ``**options`` to another function
    (``method``, ``f_max``, ...): they are valid there and are not options.
    """
    unknown = sorted(set(options) - set(_OPTION_NAMES) - set(also))
    if unknown:
        valid = ", ".join(_OPTION_NAMES) + " (tyrewave.coupled.Options)" + "".join(f", {a}" for a in also)
        raise ValueError(f"{function}() got unknown keyword(s) {', '.join(map(repr, unknown))}; "
                         f"the valid ones are {valid}")
    return Options(**{k: v for k, v in options.items() if k in _OPTION_NAMES})


def _passive(Ks):
    """K_s with the round-off of a lossless sidewall cleared from Im K_s (it must not look active)."""
    return np.where((Ks.imag < 0) & (Ks.imag > -1e-9 * np.abs(Ks)), Ks.real + 0j, Ks)


def _above(w, belt, sidewall, m, opt, kx=None):
    """K_s above the ring frequency on the angular frequencies w (> 0, 1-D), and the k_x it was taken at.

    Without a given k_x or belt wave speed, k_x = q solves ``h(q) = |Re k_1(omega; K_s(omega, q))| - q = 0``
    per frequency, taking the root continuous with the free belt's travelling wave:

    1. The secant method from the free belt's wave, all frequencies at once (plain substitution can
       fall into a two-cycle near a mode's cut-on, where root 1 turns from evanescent to travelling).
       It converges in a few steps at nearly every frequency.
    2. Where it does not, h has no root near the start: where both waves decay faster than they
       turn, the label root 1 (the larger Re k^2) passes to the other wave as q moves and h jumps;
       or the root has merged with another and gone (a fold, at a sidewall resonance in q). There,
       in ascending frequency, ``P(q) = h_1(q) h_2(q)``, continuous in q through a swap of the labels
       and zero wherever either wave is self-consistent, is scanned on ``[0, 4 max(q_0, |k_free|)]``;
       Brent's method refines the sign change nearest q_0 of those where the matching wave is the
       more travelling of the two (the larger ``|Re k| / |k|``: not the near field's own zero,
       unless it is the only one). q_0 is the solution at the nearest frequency already solved with
       a travelling wave (a sweep's neighbour), else the free belt's |Re k_1|. The wave found may be
       root 2. With damping the near field's zero is always there to find; should the scan find no
       sign change at all, the grid's smallest residual is taken.
    3. Continuation: where several self-consistent roots coexist (a fold near a sidewall resonance
       brings two more), the secant from the free belt's wave can land on another branch than the
       neighbouring frequency's. Along the sweep, in ascending frequency, a step of ln q larger than
       ``_JUMP`` times the step of ln omega is re-solved as in 2 with q_0 the neighbour's root, so the
       solution follows its branch until the branch itself ends.
    """
    lossless = sidewall.bending_loss_factor == 0 and sidewall.tension_loss_factor == 0

    def straight(w, q):
        K = _sidewall.straight_stiffness(w, sidewall, kx=q, bending=opt.bending, form=opt.sidewall_form)[0]
        # a lossless sidewall is real: near its resonances in k_x (|K_s| up to 1e16 N/m^2) the round-off
        # of Im K_s outgrows what _passive clears
        return K.real + 0j if lossless else _passive(K)

    if kx is not None:
        return straight(w, kx), np.broadcast_to(kx, w.shape)
    if opt.belt_wave_speed is not None:
        kx = w / opt.belt_wave_speed
        return straight(w, kx), kx
    def waves(w, q):
        return _belt.wavenumbers(w, belt, m=m, sidewall_stiffness=straight(w, q), form=opt.form)
    k_free = _belt.wavenumbers(w, belt, m=m, form=opt.form)[..., 0]  # the free belt's wave to start from
    # a mode below its cut-on (root 1 decays faster than it turns) moves in phase along the belt
    # over its decay length, as at its cut-on (k = 0): the sidewall is taken at k_x = 0 there
    travelling = np.abs(k_free.imag) <= np.abs(k_free.real)
    q = np.where(travelling, np.abs(k_free.real), 0.0)
    i = np.flatnonzero(travelling)
    # |Re k_1|: below a cut-on the near-field pair has Re k of either sign; the sidewall sees k_x^2
    def h(j, q):
        return np.abs(waves(w[j], q)[..., 0].real) - q
    q[i], solved = _secant(h, i, q[i], np.abs(k_free[i]))
    k_wave = np.where(travelling, k_free, 0j)  # the self-consistent wave at each frequency (complex k)
    k_wave[i[solved]] = waves(w[i[solved]], q[i[solved]])[..., 0]
    for n in i[~solved][np.argsort(w[i[~solved]])]:  # ascending: a sweep's neighbour is solved first
        near = i[solved]
        k0 = k_wave[near[np.argmin(np.abs(np.log(w[near] / w[n])))]] if near.size else k_free[n]
        q[n], k_wave[n], _ = _bracketed(lambda q, n=n: waves(np.full(q.shape, w[n]), q), k0,
                                        4 * max(abs(k0), abs(k_free[n])))
        solved[np.searchsorted(i, n)] = True
    # 3. continuation: where several roots coexist the secant may land on another branch than the
    # neighbour's; a jump larger than the sweep explains is re-solved nearest the neighbour's wave
    order = i[np.argsort(w[i])]
    for prev, n in zip(order[:-1], order[1:], strict=True):
        if abs(np.log(q[n] / q[prev])) > _JUMP * max(abs(np.log(w[n] / w[prev])), 1e-3):
            root, k, found = _bracketed(lambda q, n=n: waves(np.full(q.shape, w[n]), q), k_wave[prev],
                                        4 * max(q[prev], abs(k_free[n])))
            if found and abs(k - k_wave[prev]) < abs(k_wave[n] - k_wave[prev]):
                q[n], k_wave[n] = root, k
    return straight(w, q), q


def _secant(h, i, q, scale):
    """The secant method on ``h(i, q) = 0`` from q for each index i: the q, and a mask of those converged."""
    q_old, h_old = q, h(i, q)
    q = np.maximum(q_old + h_old, 0.0)
    done = np.zeros(q.shape, bool)
    a = np.arange(q.size)  # the entries still iterating
    for _ in range(_MAX_ITER):
        ha = h(i[a], q[a])
        converged = np.abs(ha) <= _TOL * np.maximum(scale[a], q[a])
        done[a[converged]] = True
        a, ha = a[~converged], ha[~converged]
        if not a.size:
            break
        with np.errstate(divide="ignore", invalid="ignore"):
            slope = (ha - h_old[a]) / (q[a] - q_old[a])
        secant = np.isfinite(slope) & (slope < 0)
        step = np.where(secant, -ha / np.where(secant, slope, 1.0), 0.5 * ha)
        q_old[a], h_old[a] = q[a], ha
        q[a] = np.maximum(q[a] + step, 0.0)
    return q, done


def _bracketed(waves, k0, q_max):
    """The self-consistent q on ``[0, q_max]`` whose wave is nearest k0, by Brent's method.

    ``waves(q)`` gives both roots of the belt with the sidewall at k_x = q, shape ``q.shape + (2,)``;
    k0 is the (complex) wavenumber of the wave to continue, a neighbouring frequency's or the free
    belt's. The window of 10 % about |Re k0| is scanned finely first (two roots close to a fold lie
    within one cell of the wide scan), then ``[0, q_max]``. Of the zeros of ``P = h_1 h_2`` those
    where the matching wave is the more travelling of the two count (not the near field's own
    zero, unless it is the only one); a sign change of P at a pole of K_s(q) (a sidewall resonance),
    where the waves jump without a zero, is dropped. Returns q, its wave's k and True; or, with no
    zero, the grid's smallest residual, its root 1 and False.
    """
    q_c = abs(k0.real)
    grids = [np.linspace(0.9 * q_c, 1.1 * q_c, _N_SCAN)] if q_c > 0 else []
    grids.append(np.linspace(0.0, q_max, _N_SCAN))
    def h_at(x):
        return np.abs(waves(np.array([x]))[0].real) - x
    for q in grids:
        k = waves(q)
        h = np.abs(k.real) - q[:, None]
        P = h[:, 0] * h[:, 1]  # continuous in q, though the labels of the two roots may swap
        s = np.flatnonzero(np.sign(P[1:]) != np.sign(P[:-1]))
        if not s.size:
            continue
        j = np.argmin(np.abs(h[s]), axis=-1)  # the wave that matches at each sign change
        cos = np.abs(k[s].real) / np.abs(k[s])
        keep = cos[np.arange(s.size), j] >= cos[np.arange(s.size), 1 - j]
        s = s[keep] if np.any(keep) else s
        found = []
        for n in s:
            r = brentq(lambda x: float(np.prod(h_at(x))), q[n], q[n + 1], xtol=1e-3 * _TOL * q_max)
            hr = h_at(r)
            if np.min(np.abs(hr)) <= 1e-6 * max(r, q_max / _N_SCAN):  # a zero, not a pole
                found.append((r, waves(np.array([r]))[0][np.argmin(np.abs(hr))]))
        if found:
            r, k = min(found, key=lambda rk: abs(rk[1] - k0))
            return r, k, True
    q = grids[-1]
    h = np.abs(waves(q).real) - q[:, None]
    r = q[np.argmin(np.min(np.abs(h), axis=-1))]
    return r, waves(np.array([r]))[0][0], False


def _regimes(omega, sidewall, model):
    """Validated angular frequencies and the mask of those on the straightened sidewall ("above")."""
    if model not in MODELS:
        raise ValueError(f"model must be one of {MODELS}, got {model!r}")
    w = _validate.frequency(omega, allow_zero=(model != "above"))
    if model == "switch":
        return w, _sidewall.above_ring_frequency(w, sidewall)
    return w, np.full(w.shape, model == "above")


def _solve(omega, belt, sidewall, m, opt, *, kx=None):
    """K_s on omega under the options, and a mask of the frequencies on the "above" model."""
    w, above = _regimes(omega, sidewall, opt.model)
    m = _validate.mode_order(m)
    Ks = np.empty(w.shape, dtype=complex)
    Ks[~above] = _sidewall.dynamic_stiffness(w[~above], sidewall)
    if np.any(above):
        k = None if kx is None else np.broadcast_to(kx, w.shape)[above]
        Ks[above] = _above(w[above], belt, sidewall, m, opt, kx=k)[0]
    return Ks, above


def sidewall_stiffness(omega, belt, sidewall, *, m=0, kx=None, **options):
    r"""The dynamic stiffness K_s of one sidewall that mode m of the belt sees, P2 (27), (34), (62) [N/m^2].

    .. math::

        K_s(\omega) = \begin{cases} K_s^{(27)}(\omega) & \text{below the ring frequency (28)} \\
        F/w\,(\omega, k_x) \text{ of (34)} & \text{from it} \end{cases}

    (:func:`tyrewave.sidewall.dynamic_stiffness` and the input stiffness of
    :func:`tyrewave.sidewall.straight_stiffness`), with k_x the belt wave's own
    wavenumber, found as a fixed point, unless ``kx`` or ``belt_wave_speed`` fixes it.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0`` (``> 0`` with ``model="above"``).
    belt : Belt
        The belt of P1 whose wave drives the sidewall above its ring frequency.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    m : int
        Cross-belt mode order of the belt wave (its wavenumber is k_x), >= 0.
    kx : array_like, optional
        The wavenumber along the belt at which to take the sidewall above its
        ring frequency [rad/m], real (0: the belt moving in phase, as under a
        pad or at a cut-on); by default the belt wave's own (see :class:`Options`).
    **options
        ``model``, ``belt_wave_speed``, ``bending``, ``sidewall_form``, ``form``: see :class:`Options`;
        any other keyword is a ValueError that names it and these.

    Returns
    -------
    ndarray of complex, shape of omega
        K_s per unit length of belt for one sidewall [N/m^2], ``Im K_s >= 0`` (passive).

    Notes
    -----
    Time convention ``exp(+i omega t)``, waves ``exp(-i k x)``
    (:mod:`tyrewave.conventions`): a passive K_s has ``Im K_s >= 0``, a damped
    wave ``Im k <= 0``, a mobility ``Re Y >= 0``; the signs of the imaginary parts
    and phases depend on it.
    """
    if kx is not None:
        kx = _validate.wavenumber(kx, name="kx")
    return _solve(omega, belt, sidewall, m, _options(options, "sidewall_stiffness"), kx=kx)[0]


def wavenumbers(omega, belt, sidewall, *, m=0, **options):
    """Root 1 and root 2 of mode m of the belt on its sidewalls (P2 Figure 17) [rad/m].

    :func:`tyrewave.belt.wavenumbers` with K_s of :func:`sidewall_stiffness`;
    shape ``omega.shape + (2,)``, ``Im k <= 0`` under ``exp(+i omega t)``.
    The sidewalls enter the belt's dispersion relation (P1 (17), (44)) as the
    foundation ``K = 2 K_s / b`` for m = 0 and ``4 K_s / b`` for m > 0 (P1 (9),
    (46); the sign of (44) corrected, erratum ``P1-eq44-sidewall-sign``).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    m : int, optional
        Cross-belt mode order, >= 0 (0, the default: the line-excited belt).
    **options
        ``model``, ``belt_wave_speed``, ``bending``, ``sidewall_form``, ``form``: see :class:`Options`;
        any other keyword is a ValueError that names it and these.

    Returns
    -------
    k : ndarray of complex, shape omega.shape + (2,)
        Root 1 (``k[..., 0]``, the travelling wave above the cut-on) and root 2
        (``k[..., 1]``, the near field) [rad/m], outgoing roots (``Im k <= 0``).
    """
    opt = _options(options, "wavenumbers")
    return _belt.wavenumbers(omega, belt, m=m, sidewall_stiffness=_solve(omega, belt, sidewall, m, opt)[0],
                             form=opt.form)


METHODS = ("roots", "integral")

#: Wavenumber grid of the Fourier integral, in units of the free belt's |k_1|: linear to
#: ``_K_LINEAR`` with ``_N_LINEAR`` points (through the poles), then geometric to ``_K_MAX``.
_K_LINEAR, _N_LINEAR, _K_MAX, _N_TAIL = 4.0, 6000, 200.0, 2000


def _cos_transform(k, f, x):
    """``int f(k) cos(k x) dk`` over the grid k, f linear between nodes: Filon's rule (exact for the cosine).

    Stable for any ``h x``: the interval terms are written with half-angle sines.
    """
    a, b, h = k[:-1], k[1:], np.diff(k)
    fa, fb = f[:-1], f[1:]
    if x == 0:
        return np.sum(0.5 * (fa + fb) * h)
    c, sh = np.cos(0.5 * (a + b) * x), np.sin(0.5 * h * x)
    d_sin = 2 * c * sh / x  # sin(b x) - sin(a x), over x
    d_cos = -2 * np.sin(0.5 * (a + b) * x) * sh / x**2  # (cos(b x) - cos(a x)) / x^2
    return np.sum(fa * d_sin + (fb - fa) / h * (h * np.sin(b * x) / x + d_cos))


def _integral_mobility_at(w, belt, sidewall, m, xs, opt):
    """``b w_dot_m(x) / F_0`` at one frequency by the Fourier integral over k, the sidewall at each k.

    The belt's equations (P1 (3)-(7), (9)) for ``w = W exp(-i k x)`` with the modal foundation
    ``K(k)`` give ``D(k) W = p``, ``D = k^2 G + N k^2 - omega^2 mu + K(k)`` with
    ``G = (B k^2 - omega^2 rho I) / (1 + (B k^2 - omega^2 rho I) / S)``; D is even in k, so
    ``w(x) = (1 / pi) int_0^inf cos(k x) / D(k) dk`` per unit p.
    """
    B, sx, N = belt_moduli(belt)
    k1 = float(np.abs(_belt.wavenumbers(w, belt, m=m, form=opt.form)[0]))
    k = np.concatenate([np.linspace(0.0, _K_LINEAR * k1, _N_LINEAR, endpoint=False),
                        np.geomspace(_K_LINEAR * k1, _K_MAX * k1, _N_TAIL)])
    Ks = _passive(_sidewall.straight_stiffness(np.full(k.shape, w), sidewall, kx=k, bending=opt.bending,
                                               form=opt.sidewall_form)[0])
    K, _ = modal_stiffness(np.full(k.shape, w), belt, m=m, sidewall_stiffness=Ks, form=opt.form)
    R = B * k**2 - w**2 * belt.rotary_inertia
    D = k**2 * R / (1 + sx * R) + N * k**2 - w**2 * belt.mass_per_area + K
    f = 1.0 / D
    return np.array([1j * w * _cos_transform(k, f, abs(float(x))) / np.pi for x in xs]) * _crossbelt.modal_force(m=m)


def transfer_mobility(omega, belt, sidewall, x, *, m=0, method="roots", **options):
    r"""Modal mobility ``b w_dot_m(x) / F_0`` of the belt on its sidewalls, P1 (34), (47)-(49) [m s^-1 / (N m^-1)].

    For m = 0 the velocity at x per line force per unit width of a line-excited
    belt (P2 Figure 16); for even m > 0 the mode's share of a point force on the
    midline (twice the line mobility of the mode, P1 (49)).

    With ``method="integral"``, for the straightened sidewall whose stiffness
    depends on the wavenumber k of the belt's response,

    .. math::

        w(x) = \frac{1}{\pi}\int_0^\infty \frac{\cos kx}{D(k)}\,dk, \qquad
        D(k) = k^2 G + N_x k^2 - \omega^2\mu_x + K(k), \quad
        G = \frac{B_x k^2 - \omega^2\rho I}{1 + (B_x k^2 - \omega^2\rho I)/S_x}

    per unit line force, ``K(k)`` the modal foundation of the sidewalls at ``k_x = k``
    and the velocity ``i omega w`` (P1 (3)-(7), (9)), times the modal force of P1 (49).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``>= 0`` (``> 0`` with ``method="integral"``
        or ``model="above"``).
    belt, sidewall : Belt, Sidewall
        The belt of P1 and the sidewall of P2 (:mod:`tyrewave.parameters`).
    x : float
        Distance from the force along the belt [m], finite.
    m : int
        Cross-belt mode order, >= 0.
    method : {"roots", "integral"}
        ``"roots"``: P1 (34) with the roots of the dispersion relation on the
        K_s of :func:`sidewall_stiffness` (the sidewall at the belt wave's own
        wavenumber, for every wave): fast. ``"integral"``: the line-force
        problem solved exactly with the sidewall of P2 section 3 taken at every
        wavenumber k of the belt's response, a Fourier integral over k per
        frequency (Filon's rule on a grid through the poles): the reference
        solution above the ring frequency, some 20 ms a frequency. Below the
        ring frequency the sidewall does not depend on k and both are (34).
    **options
        ``model``, ``belt_wave_speed`` (only with ``"roots"``), ``bending``, ``sidewall_form``, ``form``:
        see :class:`Options`; any other keyword is a ValueError that names it and these.

    Returns
    -------
    Y : ndarray of complex, shape of omega
        ``b w_dot_m(x) / F_0`` [m s^-1 / (N m^-1)] under ``exp(+i omega t)``
        (velocity ``i omega w``).
    """
    return _mobility(omega, belt, sidewall, m, [x], method, _options(options, "transfer_mobility"))[..., 0]


def _mobility(omega, belt, sidewall, m, xs, method, opt):
    """The modal mobility of the belt on its sidewalls at the distances xs, by either method.

    The one route to it (:func:`transfer_mobility`, :func:`input_mobility`, :func:`attenuation`):
    shape omega.shape + (len(xs),), the sidewall solved once for all the distances.
    """
    if method not in METHODS:
        raise ValueError(f"method must be one of {METHODS}, got {method!r}")
    if method == "roots":
        return _roots_mobility(omega, belt, m, xs, _solve(omega, belt, sidewall, m, opt)[0], opt.form)
    if opt.belt_wave_speed is not None:
        raise ValueError("belt_wave_speed applies to method='roots'; the integral takes the sidewall at every k")
    if opt.form == "paper":
        raise ValueError("method='integral' solves the belt's equations (P1 (3)-(7)): form must be 'plate' or "
                         "'eliminated', got 'paper'")
    return _integral_mobility_spectrum(omega, belt, sidewall, m, xs, opt)


def _roots_mobility(omega, belt, m, xs, Ks, form):
    """P1 (34), (47)-(49) with the roots of mode m on the given K_s, at the distances xs: omega.shape + (len(xs),)."""
    return np.stack([_crossbelt.modal_mobility(omega, belt, x, m=m, sidewall_stiffness=Ks, form=form) for x in xs],
                    axis=-1)


def _integral_mobility_spectrum(omega, belt, sidewall, m, xs, opt):
    """The integral method over a spectrum (:func:`_integral_mobility_at` at each frequency), at the distances
    xs: shape omega.shape + (len(xs),)."""
    w, above = _regimes(omega, sidewall, opt.model)
    m = _validate.mode_order(m)
    xs = [float(_validate.position(x)) for x in xs]
    out = np.empty(w.shape + (len(xs),), dtype=complex)
    below = ~above
    if np.any(below):  # the curved sidewall does not depend on k: (34) is exact
        out[below] = _roots_mobility(w[below], belt, m, xs, _sidewall.dynamic_stiffness(w[below], sidewall),
                                     opt.form)
    flat = out.reshape(-1, len(xs))
    for i in np.flatnonzero(above.ravel()):
        flat[i] = _integral_mobility_at(float(w.ravel()[i]), belt, sidewall, m, xs, opt)
    return out


def input_mobility(omega, belt, sidewall, *, m=0, method="roots", **options):
    """Input mobility of mode m of the belt on its sidewalls, P2 Figure 18 [m s^-1 / (N m^-1)].

    :func:`transfer_mobility` at x = 0; ``Re >= 0`` with damping (passive).
    Below the belt/sidewall resonance it is a stiffness (phase near +90 deg).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    m : int, optional
        Cross-belt mode order, >= 0 (0, the default: the line-excited belt).
    method : {"roots", "integral"}, optional
        As for :func:`transfer_mobility`; ``"roots"`` by default.
    **options
        ``model``, ``belt_wave_speed`` (only with ``"roots"``), ``bending``, ``sidewall_form``, ``form``:
        see :class:`Options`; any other keyword is a ValueError that names it and these.

    Returns
    -------
    Y : ndarray of complex, shape of omega
        ``b w_dot_m(0) / F_0`` [m s^-1 / (N m^-1)], P1 (34) at x = 0 (P1 (47)-(49)
        for m > 0). The phase of +90 deg of a stiffness is that of
        ``exp(+i omega t)``.
    """
    return _mobility(omega, belt, sidewall, m, [0.0], method, _options(options, "input_mobility"))[..., 0]


def winkler_resonance(belt, sidewall, *, mass_form=None):
    r"""The belt/sidewall resonance of P2 (64) [Hz]: ``(1 / 2 pi) sqrt(2 K_s / (b mu_x))``.

    The belt's mass per width ``b mu_x`` on the static stiffness of its two
    sidewalls (Re K_s at 0 Hz, (27)): below it the sidewalls hold the belt as a
    Winkler foundation of ``2 K_s / b`` per area and no wave propagates. P2
    prints mu_s (the sidewall's mass per area) and "2 K_s / m"; the belt's
    mass and ``2 K_s / b`` are meant (the errata, ``P2-eq64-mass``).

    .. math::

        f = \frac{1}{2\pi}\sqrt{\frac{2\,\mathrm{Re}\,K_s(0)}{b\mu_x + 2 m_{dyn}}}

    (``m_dyn = 0`` for the printed (64), corrected).

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
        Uses b [m] and mu_x [kg/m^2].
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        K_s(0) = (25) + (17) at theta_0 (:func:`tyrewave.sidewall.dynamic_stiffness`).
    mass_form : {None, "energy", "equilibrium", "paper"}
        None: (64), the sidewalls massless. Otherwise the two sidewalls' dynamic
        mass of :func:`tyrewave.sidewall.dynamic_mass` in that form joins the belt's,
        ``sqrt(2 K_s(0) / (b mu_x + 2 m_dyn))``: with ``"energy"`` (the package's
        default) the cut-on :func:`belt_sidewall_resonance` gives below the ring frequency.

    Returns
    -------
    f : float
        Resonance frequency [Hz].
    """
    K0 = float(np.real(_sidewall.dynamic_stiffness(0.0, sidewall)))
    m = 0.0 if mass_form is None else float(_sidewall.dynamic_mass(_sidewall.equilibrium_angle(sidewall), sidewall,
                                                                   form=mass_form))
    return float(np.sqrt(2 * K0 / (belt.width * belt.mass_per_area + 2 * m)) / (2 * np.pi))


def _lossless(belt, sidewall):
    return belt.lossless(), sidewall.lossless()


@_validate.keyword_only("m", ("belt", "sidewall", "m"))
def cut_on_frequencies(belt, sidewall, *, m=0, f_max=2.0e4, first=False, **options):
    """Frequencies [Hz] where a lossless root of mode m passes through k = 0, with the sidewall of P2.

    As :func:`tyrewave.crossbelt.cut_on_frequencies`, with K_s a function of
    frequency: at k = 0 the belt moves in phase along x, so the sidewall is
    taken at k_x = 0 (exact at a cut-on), unless ``belt_wave_speed`` fixes k_x =
    omega / c_x as it does for :func:`wavenumbers`, whose roots with the same options
    then pass through k = 0 at the frequencies returned. Sign changes of the constant term
    that are poles of K_s (the sidewall's own resonances above the ring
    frequency) or the switch between the models are not roots and are dropped.

    The roots are those of the constant term of the dispersion relation (P1 (17),
    (44), the foundation ``2 K_s / b``, ``4 K_s / b`` for m > 0), on a logarithmic
    grid from 0.5 Hz to ``f_max``, refined by Brent's method.

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
        Taken lossless.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        Taken lossless.
    m : int, optional
        Cross-belt mode order, >= 0 (0 by default).
    f_max : float, optional
        Upper end of the search [Hz]; 2e4 by default.
    first : bool
        Stop at the first root.
    **options
        ``model``, ``belt_wave_speed``, ``bending``, ``sidewall_form``, ``form``: see :class:`Options`
        (without ``belt_wave_speed`` the sidewall is taken at k_x = 0, the self-consistent
        trace wavenumber at a cut-on); any other keyword is a ValueError that names it and these.

    Returns
    -------
    ndarray of float
        Ascending [Hz]. For m = 0 the first is the belt/sidewall resonance, the
        frequency below which no energy propagates along the belt.
    """
    opt = _options(options, "cut_on_frequencies")
    b, s = _lossless(belt, sidewall)
    m = _validate.mode_order(m)
    def const(f):
        w = 2 * np.pi * np.atleast_1d(np.asarray(f, dtype=float))
        # k_x = 0 at a cut-on; with a belt wave speed, _above takes k_x = omega / c_x
        Ks, _ = _solve(w, b, s, m, opt, kx=None if opt.belt_wave_speed is not None else np.zeros(w.shape))
        return np.real(_belt.dispersion_coefficients(w, b, m=m, sidewall_stiffness=Ks.real, form=opt.form)[2])

    f = np.geomspace(0.5, f_max, 6000)
    c = const(f)
    roots = []
    for i in np.nonzero(np.sign(c[1:]) != np.sign(c[:-1]))[0]:
        r = brentq(lambda x: float(const(x)[0]), f[i], f[i + 1], xtol=1e-9, rtol=1e-12)
        edge = max(abs(c[i]), abs(c[i + 1]))
        if abs(float(const(r)[0])) < 1e-6 * edge:  # a root, not a pole or the jump at the switch
            roots.append(r)
            if first:
                break
    return np.array(roots)


@_validate.keyword_only("m", ("belt", "sidewall", "m"))
def cut_on_frequency(belt, sidewall, *, m=0, **options):
    """The lowest frequency [Hz] at which mode m cuts on with the sidewall of P2 (NaN if none below 20 kHz).

    The first root of :func:`cut_on_frequencies`, found without refining the others.

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    m : int, optional
        Cross-belt mode order, >= 0 (0 by default).
    **options
        ``f_max`` [Hz] as for :func:`cut_on_frequencies`, and the options ``model``,
        ``belt_wave_speed``, ``bending``, ``sidewall_form``, ``form`` (:class:`Options`), passed on to
        it; any other keyword is a ValueError that names it and these.

    Returns
    -------
    f : float
        The cut-on frequency [Hz], or NaN if the mode does not cut on below ``f_max``.
    """
    _options(options, "cut_on_frequency", also=("f_max",))
    f = cut_on_frequencies(belt, sidewall, m=m, first=True, **options)
    return float(f[0]) if f.size else np.nan


def belt_sidewall_resonance(belt, sidewall, **options):
    """The lowest frequency at which the belt's m = 0 wave cuts on on its sidewalls [Hz].

    The first root of :func:`cut_on_frequencies`: (64) with the sidewall's
    dynamic stiffness (:func:`tyrewave.sidewall.dynamic_stiffness`, (27) with one
    sidewall's kinetic-energy mass), whose arcs lend the belt edge their mass.

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    **options
        ``f_max`` [Hz] and the options ``model``, ``belt_wave_speed``, ``bending``,
        ``sidewall_form``, ``form`` (:class:`Options`), as for :func:`cut_on_frequency`; any other
        keyword is a ValueError that names it and these.

    Returns
    -------
    f : float
        The m = 0 cut-on [Hz] (NaN if none below ``f_max``); :func:`winkler_resonance`
        with ``mass_form="energy"`` is its closed form below the ring frequency.
    """
    _options(options, "belt_sidewall_resonance", also=("f_max",))
    return cut_on_frequency(belt, sidewall, m=0, **options)


def gap_frequencies(sidewall):
    r"""The band [Hz] in which neither sidewall model holds: (first across-sidewall resonance, ring frequency).

    The lower edge is where the straightened sidewall, lossless and driven in
    phase (k_x = 0), has its first resonance across its length, Re k_1 l_s = pi
    for the travelling root of (39): from there bending and tension waves cross
    the sidewall, which the curved static model (27) does not have (P2 section
    1: "not accurate between about 200 Hz ... and the ring frequency"). The
    upper edge is the ring frequency (28).

    .. math::

        \mathrm{Re}\,k_1(2\pi f_{low})\,l_s = \pi, \qquad
        f_{high} = \frac{1}{2\pi R}\sqrt{\frac{E_s}{\rho_s}}

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.

    Returns
    -------
    f_low, f_high : float
        The edges of the band [Hz].
    """
    s = sidewall.lossless()
    def phase(f):
        return float(_sidewall.out_of_plane_wavenumbers(2 * np.pi * f, s)[0].real) * s.length - np.pi
    f_hi = 1.0
    while phase(f_hi) < 0:
        f_hi *= 2
    return float(brentq(phase, f_hi / 2 if f_hi > 1 else 1e-3, f_hi)), float(_sidewall.ring_frequency(sidewall))


def attenuation(omega, belt, sidewall, *, distance=None, method="integral", **options):
    r"""The acceleration ratio a_3 / a_2 around the belt, P2 Figures 21-23 [-].

    The m = 0 (line-excited) infinite belt on its sidewalls: the transfer
    mobility at ``distance`` (half the circumference, pi R, by default: the far
    side of the tyre) over the input mobility. An infinite belt has no
    circumferential resonances and, with a sidewall, no rigid-body motion:
    below the belt/sidewall resonance the ratio is that of the evanescent
    waves, far below 1.

    .. math::

        \frac{a_3}{a_2} = \frac{Y(x)}{Y(0)}

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    belt, sidewall : Belt, Sidewall
        The belt of P1 and the sidewall of P2 (:mod:`tyrewave.parameters`).
    distance : float, optional
        Distance around the belt from the line force to a_3 [m]; a_2 is beside it.
    method : {"integral", "roots"}
        See :func:`transfer_mobility`. The far side is where the two differ most
        (the coupled chapter compares them), so the exact integral is the
        default; ``"roots"`` is the fast approximation the explorers use.
    **options
        ``model``, ``belt_wave_speed`` (only with ``"roots"``), ``bending``, ``sidewall_form``, ``form``:
        see :class:`Options`; any other keyword is a ValueError that names it and these.

    Returns
    -------
    ndarray of complex, shape of omega
        a_3 / a_2 [-]; its phase follows ``exp(+i omega t)``.
    """
    x = np.pi * belt.radius if distance is None else _validate.position(distance)
    omega = _validate.frequency(omega, allow_zero=False)
    Y = _mobility(omega, belt, sidewall, 0, [0.0, x], method, _options(options, "attenuation"))
    return Y[..., 1] / Y[..., 0]


def band_attenuation(belt, sidewall, f_low, f_high, *, n=60, **kwargs):
    r"""Geometric mean of |a_3 / a_2| over a frequency band [-], n frequencies spaced logarithmically.

    The band's typical transmission round the belt, for comparing pressures or
    parameters past the ring frequency's resonances; keywords as for :func:`attenuation`.

    .. math::

        \bar a = \exp\left(\frac{1}{n}\sum_{j=1}^{n} \ln\left|\frac{a_3}{a_2}(2\pi f_j)\right|\right)

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    f_low, f_high : float
        Edges of the band [Hz], ``0 < f_low < f_high``.
    n : int, optional
        Number of frequencies f_j, geometrically spaced from f_low to f_high; 60 by default.
    **kwargs
        ``distance`` and ``method`` as for :func:`attenuation`, and the options ``model``,
        ``belt_wave_speed`` (only with ``method="roots"``), ``bending``, ``sidewall_form``, ``form``
        (:class:`Options`); any other keyword is a ValueError that names it and these.

    Returns
    -------
    float
        The geometric mean of |a_3 / a_2| [-], > 0.
    """
    _options(kwargs, "band_attenuation", also=("distance", "method"))
    f_low, f_high = float(f_low), float(f_high)
    if not (np.isfinite(f_low) and np.isfinite(f_high) and 0 < f_low < f_high):
        raise ValueError(f"the band must satisfy 0 < f_low < f_high [Hz], got {f_low!r}, {f_high!r}")
    a = attenuation(2 * np.pi * np.geomspace(f_low, f_high, n), belt, sidewall, **kwargs)
    return geometric_mean(a)


def _pad(pad_diameter):
    d = float(pad_diameter)
    if not np.isfinite(d) or d <= 0:
        raise ValueError(f"pad_diameter must be a positive length [m], got {pad_diameter!r}")
    return d


def _two_port(omega, sidewall, model, bending):
    """Validated omega and the per-length input, transfer and hub-end stiffness of one sidewall at k_x = 0 [N/m^2]."""
    w, above = _regimes(omega, sidewall, model)
    K_in = np.empty(w.shape, complex)
    K_tr = np.empty(w.shape, complex)
    K_in[~above] = _sidewall.dynamic_stiffness(w[~above], sidewall)
    K_tr[~above] = _sidewall.dynamic_stiffness(0.0, sidewall)
    K_hub = K_tr.copy()
    if np.any(above):
        K_in[above], K_tr[above] = _sidewall.straight_stiffness(w[above], sidewall, kx=0.0, bending=bending)
        K_hub[above] = K_in[above]
    return w, K_in, K_tr, K_hub


def pad_stiffness(omega, sidewall, *, pad_diameter=PAD_DIAMETER, model="switch", bending=True):
    """The sidewalls under a pad as a two-port between belt and hub, P2 (65) [N/m].

    Under the pad the belt moves in phase (k_x = 0) over the pad's length
    b_p, held by two sidewalls: stiffness ``2 b_p K`` (P2 (65), where "b is the
    diameter of the pad").

    * Below the ring frequency (curved membrane, (27)): input ``2 b_p K_s(omega)``;
      the membrane carries its static stiffness to the hub, so transfer and hub
      end are ``2 b_p K_s(0)`` (its inertia is the mass it lends the belt edge).
    * Above it (straightened sidewall at k_x = 0, (34)-(35), the "upper curve
      of Figure 12" with the tension path): input ``2 b_p K_in``, transfer
      ``2 b_p K_T`` (:func:`tyrewave.sidewall.straight_stiffness`); the strip is
      symmetric, so the hub end equals the input.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.
    model : {"switch", "below", "above"}, optional
        The sidewall model (module docstring); ``"switch"`` (default): the curved
        sidewall (27) below the ring frequency (28), the straightened one from it.
    bending : bool, optional
        Above the ring frequency keep the sidewall's bending (default True); False is
        P2's tension limit (54).

    Returns
    -------
    K_input, K_transfer, K_hub : ndarray of complex
        Force at the pad, force delivered to the hub (per unit pad
        displacement, hub held) and the hub end's own stiffness [N/m], shape of
        omega, under ``exp(+i omega t)``.

    Notes
    -----
    P2 (65)-(66) reuse b, the belt width, for the pad diameter, and (66) mixes
    per-length stiffnesses with a mass; the factors 2 b_p are meant (erratum
    ``P2-eq66-units``).
    """
    d = _pad(pad_diameter)
    _, *K = _two_port(omega, sidewall, model, bending)
    return tuple(2 * d * k for k in K)


def added_pad_mass(belt, *, pad_mass=PAD_MASS, pad_diameter=PAD_DIAMETER):
    """The mass the pad adds to the belt under it [kg]: ``max(m_p - mu_x b b_p, 0)``.

    P2's 0.66 kg is "the honeycomb pad and the belt with immediate contact" (section 5): the belt under the
    pad, mu_x b b_p, is already in the belt's mobility.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`): mu_x [kg/m^2] and b [m].
    pad_mass : float, optional
        m_p of the pad with the belt in contact [kg], >= 0; the rig's :data:`PAD_MASS` = 0.66 kg by default.
    pad_diameter : float, optional
        b_p [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.

    Returns
    -------
    float
        The added mass [kg], >= 0.
    """
    mp = float(pad_mass)
    if not np.isfinite(mp) or mp < 0:
        raise ValueError(f"pad_mass must be a mass >= 0 [kg], got {pad_mass!r}")
    return max(mp - belt.mass_per_area * belt.width * _pad(pad_diameter), 0.0)


def _hub_mass(hub_mass):
    M = float(hub_mass)
    if not np.isfinite(M) or M <= 0:
        raise ValueError(f"hub_mass must be a positive mass [kg], got {hub_mass!r}")
    return M


def hub_acceleration_ratio(omega, sidewall, *, hub_mass=HUB_MASS, pad_diameter=PAD_DIAMETER, model="switch",
                           bending=True):
    """The hub's acceleration per pad acceleration a_4 / a_1, P2 (66) [-].

    The hub mass M on the sidewalls under the pad, driven through them by the
    pad's displacement: ``a_4 / a_1 = 2 b_p K_T / (2 b_p K_hub - omega^2 M)``.
    P2 prints ``K_T / (K_s - omega^2 M)`` with the per-length stiffnesses,
    which mixes N/m^2 with N/m; the factors 2 b_p of (65) are meant (the
    errata). The wheel hop is the hub's resonance on the stiffness under the
    pad, :func:`wheel_hop_frequency`.

    .. math::

        \\frac{a_4}{a_1} = \\frac{2 b_p K_T}{2 b_p K_{hub} - \\omega^2 M}

    (K_T, K_hub of :func:`pad_stiffness`, per unit length; corrected form of (66),
    erratum ``P2-eq66-units``).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's :data:`HUB_MASS` = 30 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.
    model : {"switch", "below", "above"}, optional
        The sidewall model (module docstring); ``"switch"`` (default): the curved
        sidewall (27) below the ring frequency (28), the straightened one from it.
    bending : bool, optional
        Above the ring frequency keep the sidewall's bending (default True); False is
        P2's tension limit (54).

    Returns
    -------
    ndarray of complex, shape of omega
        a_4 / a_1 [-]; 1 statically (the hub follows the pad). The mass enters
        as ``-omega^2 M`` under ``exp(+i omega t)``.
    """
    M, d = _hub_mass(hub_mass), _pad(pad_diameter)
    w, _, K_tr, K_hub = _two_port(omega, sidewall, model, bending)
    return 2 * d * K_tr / (2 * d * K_hub - w**2 * M)


def hub_force_ratio(omega, belt, sidewall, *, model="switch", bending=True):
    """Force the sidewalls of the whole infinite belt deliver to a held hub, per line force on the belt [-].

    The hub collects ``2 int K_T w(x) dx`` over the belt; with a transfer stiffness that
    depends on the belt's wavenumber only the k = 0 part of the belt's motion reaches it,
    ``int w dx = p / (2 K_s / b - omega^2 mu_x)`` for a line force p per width (the belt's
    equation at k = 0). Per total force p b::

        F_hub / F = 2 K_T(k_x = 0) / (2 K_s(k_x = 0) - omega^2 mu_x b)

    1 statically (all the force reaches the hub), resonant at the belt/sidewall
    resonance: the peak P2 says Figure 25 includes, which the pad's two-port (66) lacks.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
        Uses mu_x [kg/m^2] and b [m].
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    model : {"switch", "below", "above"}, optional
        The sidewall model (module docstring); ``"switch"`` (default): the curved
        sidewall (27) below the ring frequency (28), the straightened one from it.
    bending : bool, optional
        Above the ring frequency keep the sidewall's bending (default True); False is
        P2's tension limit (54).

    Returns
    -------
    ndarray of complex, shape of omega
        F_hub / F [-], with K_s, K_T those of :func:`pad_stiffness` per unit length
        (below the ring frequency ``K_T = K_s(0)``), under ``exp(+i omega t)``.
    """
    w, K_in, K_tr, _ = _two_port(omega, sidewall, model, bending)
    return 2 * K_tr / (2 * K_in - w**2 * belt.mass_per_area * belt.width)


def wheel_hop_frequency(sidewall, *, hub_mass=HUB_MASS, pad_diameter=PAD_DIAMETER):
    r"""The wheel-hop resonance, ``2 b_p Re K_s(0) = omega^2 M`` (P2 section 5.2) [Hz].

    .. math::

        f = \frac{1}{2\pi}\sqrt{\frac{2 b_p\,\mathrm{Re}\,K_s(0)}{M}}

    the hub mass on the static stiffness of the sidewalls under the pad (P2 prints
    ``K_s = omega^2 M``; the 2 b_p of (65) are meant, erratum ``P2-eq66-units``).

    Parameters
    ----------
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
        K_s(0) = (25) + (17) at theta_0 (:func:`tyrewave.sidewall.dynamic_stiffness`).
    hub_mass : float, optional
        Hub mass M [kg], > 0; the rig's :data:`HUB_MASS` = 30 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.

    Returns
    -------
    f : float
        Wheel-hop frequency [Hz].
    """
    M = _hub_mass(hub_mass)
    K = 2 * _pad(pad_diameter) * float(np.real(_sidewall.dynamic_stiffness(0.0, sidewall)))
    return float(np.sqrt(K / M) / (2 * np.pi))


def input_accelerance(omega, belt, sidewall, *, pad_mass=PAD_MASS, pad_diameter=PAD_DIAMETER, **options):
    """Acceleration of the pad per force, the quantity of P2 Figure 20 [m s^-2 / N].

    The pad spans the belt's width, so it drives the m = 0 belt as a line
    force: the belt's point mobility is the line mobility per width over b.
    The pad adds the mass of ``pad_mass`` less the belt under it (mu_x b b_p,
    already in the belt): ``a / F = i omega / (1 / Y + i omega m_pad)``.
    The belt is infinite: no resonances of waves around the tyre.

    .. math::

        \\frac{a}{F} = \\frac{i\\omega}{1/Y + i\\omega m_{pad}}, \\qquad
        Y = \\frac{Y_{line}}{b}, \\quad m_{pad} = \\max(m_p - \\mu_x b\\,b_p, 0)

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], >= 0 (> 0 with ``model="above"``).
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    pad_mass : float, optional
        Mass m_p of the pad and the belt in immediate contact [kg], >= 0; the
        rig's :data:`PAD_MASS` = 0.66 kg by default.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.
    **options
        ``method`` as for :func:`input_mobility`, and the options ``model``, ``belt_wave_speed``
        (only with ``method="roots"``), ``bending``, ``sidewall_form``, ``form`` (:class:`Options`); any
        other keyword is a ValueError that names it and these.

    Returns
    -------
    ndarray of complex, shape of omega
        a / F [m s^-2 / N], 0 at omega = 0; ``i omega`` times the receptance,
        under ``exp(+i omega t)``.
    """
    method = options.pop("method", "roots")
    opt = _options(options, "input_accelerance", also=("method",))
    extra = added_pad_mass(belt, pad_mass=pad_mass, pad_diameter=pad_diameter)
    w = _validate.frequency(omega)
    Y = _mobility(w, belt, sidewall, 0, [0.0], method, opt)[..., 0] / belt.width
    with np.errstate(divide="ignore", invalid="ignore"):
        A = 1j * w / (1.0 / Y + 1j * w * extra)
    return np.where(w == 0, 0.0, A)


def local_stiffness(belt, sidewall, *, pad_diameter=PAD_DIAMETER):
    """Two estimates of the static stiffness under a pad [N/m]: the sidewalls alone, and with the belt's spread.

    ``"sidewalls"``: ``2 b_p K_s(0)``, P2's estimate (the 4.5e5 N/m of section
    5.1). ``"belt"``: the infinite belt's static line stiffness times b, which
    spreads the load beyond the pad along the belt (the stiffness the
    accelerance's low-frequency slope measures, :func:`input_accelerance`).

    The belt's line stiffness is ``Re(i omega b / Y)`` at 1 mHz (the inertia
    terms are then 1e-11 of the stiffness), Y the belt's input mobility
    (:func:`tyrewave.belt.input_mobility`) on the sidewalls' K_s(0).

    Parameters
    ----------
    belt : Belt
        The belt of P1 (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``.
    sidewall : Sidewall
        The sidewall of P2 (:class:`tyrewave.parameters.Sidewall`), e.g. ``SIDEWALL_TABLE_1``.
    pad_diameter : float, optional
        Diameter b_p of the pad [m], > 0; the rig's :data:`PAD_DIAMETER` = 0.15 m by default.

    Returns
    -------
    dict of str to float
        ``{"sidewalls": 2 b_p Re K_s(0), "belt": b Re(i omega / Y)}`` [N/m].
    """
    d = _pad(pad_diameter)
    K0 = _sidewall.dynamic_stiffness(0.0, sidewall)
    w = 2 * np.pi * 1e-3  # quasi-static: the inertia terms are 1e-11 of the stiffness
    Y = _belt.input_mobility(w, belt, sidewall_stiffness=K0)
    return {"sidewalls": float(2 * d * K0.real), "belt": float(np.real(1j * w * belt.width / Y))}
