"""The wave-speed experiments of P1 section 5, made virtual.

The model supplies the transfer functions from the force on the excitation pad
to each transducer; broadband random excitation and a noise floor (seeded) turn
them into the block spectra an analyser averages; the analyser's estimates
(averaged cross- and auto-spectra, coherence) give the phase between two
positions, and the phase slope gives the wave speeds, P1 (50)-(54).

Time convention ``exp(+i omega t)``, waves ``exp(-i k x)``: a wave travelling
from x_1 to x_2 = x_1 + dx arrives with the phase ``-k dx``; the *phase delay*
of P1 (50) is ``phi = k dx``, positive and growing with frequency.

Two departures from the infinite belt of the earlier chapters, both for
showing where the method fails:

* ``ring=True``: the belt closed on itself, circumference 2 pi R. Every wave
  also arrives after going round the tyre, once, twice, ...: the method of
  images sums these. At low frequency, where the attenuation round the tyre is
  small, the arrivals build standing waves (the belt's resonances) and the
  phase no longer grows as k dx.
* ``excitation="point"``: the pad as a point force on the midline instead of a
  line force across the width. It drives the cross-belt modes of P1 section 4
  as well, which cut on one after another (m = 2 first, lower on the uninflated
  test tyre than on the inflated belt): several waves at once, each with its own
  speed.
"""

from dataclasses import dataclass

import numpy as np

from . import _validate
from . import belt as _belt
from . import crossbelt as _crossbelt
from . import ring as _ring
from .parameters import P1_EXPERIMENT

__all__ = [
    "radial_mobility",
    "rotation_response",
    "analyser_estimate",
    "phase_delay",
    "fit_phase_slope",
    "phase_speed_from_phase",
    "VirtualMeasurement",
    "virtual_experiment",
    "ring_ripple",
    "ring_ripple_frequency",
    "PAPER_SPAN_HZ",
]

#: The analyser span of P1 section 5, "0-6.4 kHz" [Hz] (:data:`tyrewave.parameters.P1_EXPERIMENT`).
PAPER_SPAN_HZ = P1_EXPERIMENT.span


def _check_positions(x):
    x = np.asarray(_validate.position(x))
    if np.any(x < 0):
        raise ValueError("transducer positions must be >= 0 m from the pad")
    return x


def _modes(excitation, m_max):
    if excitation == "line":
        return [0]
    if excitation == "point":
        return list(range(0, _validate.mode_order(m_max) + 1, 2))
    raise ValueError(f"excitation must be 'line' or 'point', got {excitation!r}")


def _response(omega, belt, x, *, quantity, ring, excitation, m_max, sidewall_stiffness):
    w = _validate.frequency(omega, allow_zero=False)[..., None]
    x = _check_positions(x)
    if ring and np.any(x > 2 * np.pi * belt.radius):
        raise ValueError(f"on the ring, positions must be within the circumference "
                         f"2 pi R = {2 * np.pi * belt.radius:.3f} m")
    total = 0j
    for m in _modes(excitation, m_max):
        k, V = _belt.line_force_waves(w, belt, m=m, sidewall_stiffness=sidewall_stiffness)
        if quantity == "rotation":
            V = _belt.rotation_ratio(w[..., None], belt, k) * V / (1j * w[..., None])
        parity = -1 if quantity == "rotation" else 1  # the rotation is odd in x
        weight = _crossbelt.modal_force(m=m) / (belt.width if excitation == "point" else 1.0)
        for p in (0, 1):
            kp = k[..., p]
            wave = _ring.image_sum(kp, x, 2 * np.pi * belt.radius, parity=parity) if ring else np.exp(-1j * kp * x)
            total = total + weight * V[..., p] * wave
    return total


def radial_mobility(omega, belt, x, *, ring=False, excitation="line", m_max=20, sidewall_stiffness=0.0):
    r"""Radial velocity at positions x per force on the pad at x = 0, P1 (34) (and (47)-(49) for a point force).

    Each wave of :func:`tyrewave.belt.line_force_waves` arrives as ``V_p exp(-i k_p x)``; on the
    ring of circumference ``L = 2 pi R`` (not in P1: the method of images) as

    .. math::

        V_p \frac{e^{-ik_p x} + e^{-ik_p (L - x)}}{1 - e^{-ik_p L}}

    and a point force adds the even modes with their modal forces (49) divided by b.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``; broadcast against x along a new last axis.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); R is the ring's radius.
    x : array_like
        Positions from the pad along the midline [m], ``>= 0`` (and at most ``2 pi R`` with
        ``ring``).
    ring : bool, optional
        Close the belt into a ring of circumference 2 pi R (method of images); False (the
        infinite belt) by default.
    excitation : {"line", "point"}, optional
        A line force per width (m = 0 only, the default), or a point force on the midline (the
        even modes m = 0 ... m_max, P1 (47)-(49)).
    m_max : int, optional
        Highest mode order summed for a point force, an integer ``>= 0``; 20 by default (unused
        for a line force).
    sidewall_stiffness : array_like, optional
        K_s of one sidewall [N/m^2], as for :func:`tyrewave.belt.wavenumbers`; 0 by default.

    Returns
    -------
    ndarray of complex, shape ``omega.shape + x.shape``
        [m s^-1 / (N m^-1)] for a line force, [m s^-1 / N] for a point force, under
        ``exp(+i omega t)``. Acceleration is ``i omega`` times it.
    """
    return _response(omega, belt, x, quantity="velocity", ring=ring, excitation=excitation, m_max=m_max,
                     sidewall_stiffness=sidewall_stiffness)


def rotation_response(omega, belt, x, *, ring=False, excitation="line", m_max=20, sidewall_stiffness=0.0):
    """Bending rotation beta at positions x per force on the pad, for P1 (54).

    The rotation of each wave is :func:`tyrewave.belt.rotation_ratio` times its displacement
    (P1 (5), (25)); on the ring its images enter with the opposite sign, the rotation being odd
    in x. The difference of two longitudinal accelerometers on either face of the belt at one
    position, P1 (54), is ``-omega^2 h beta`` with h their distance across the thickness: it
    measures beta and cancels any longitudinal motion of the neutral axis.

    Parameters
    ----------
    omega, belt, x, ring, excitation, m_max, sidewall_stiffness
        As for :func:`radial_mobility` (omega [rad/s] ``> 0``, x [m] ``>= 0``).

    Returns
    -------
    ndarray of complex, shape ``omega.shape + x.shape``
        beta per force [rad / (N m^-1)] for a line force, [rad / N] for a point force, under
        ``exp(+i omega t)``.
    """
    return _response(omega, belt, x, quantity="rotation", ring=ring, excitation=excitation, m_max=m_max,
                     sidewall_stiffness=sidewall_stiffness)


def analyser_estimate(H, *, averages=40, noise=0.01, seed=0, combine=None):
    """What an FFT analyser estimates from random excitation: H1 between channels, and coherence.

    Parameters
    ----------
    H : ndarray of complex, shape ``(n_freq, n_channels)``
        Transfer functions from the force to each transducer.
    averages : int
        Number of blocks averaged, ``>= 1``.
    noise : float
        Noise floor of each channel, relative to that channel's RMS level over
        the span, ``>= 0``; independent complex Gaussian noise in every block.
    seed : int
        Seed of the random force and noise (numpy.random.default_rng).
    combine : ndarray, shape ``(2, n_channels)``, optional
        Linear combinations of the channels to compare (e.g. the differences of
        P1 (54)); default: channel 0 against channel 1.

    Returns
    -------
    H21, coherence : ndarray, shape ``(n_freq,)``
        ``S_12 / S_11`` (the H1 estimate of signal 2 relative to signal 1) and
        ``|S_12|^2 / (S_11 S_22)``, both averaged over the blocks.
    """
    if int(averages) != averages or averages < 1:
        raise ValueError(f"averages must be an integer >= 1, got {averages!r}")
    if not np.isfinite(noise) or noise < 0:
        raise ValueError(f"noise must be >= 0 (relative to the signal's RMS), got {noise!r}")
    H = np.asarray(H, dtype=complex)
    rng = np.random.default_rng(seed)
    n_f, n_c = H.shape
    C = (np.array([[1.0] + [0.0] * (n_c - 1), [0.0, 1.0] + [0.0] * (n_c - 2)]) if combine is None
         else np.asarray(combine))
    floor = noise * np.sqrt(np.mean(np.abs(H) ** 2, axis=0))
    S11 = S22 = 0.0
    S12 = 0j
    def cn(*shape):
        return (rng.standard_normal(shape) + 1j * rng.standard_normal(shape)) / np.sqrt(2)
    for _ in range(int(averages)):
        F = cn(n_f, 1)
        X = H * F + floor * cn(n_f, n_c)
        s1, s2 = X @ C[0], X @ C[1]
        S11 = S11 + np.abs(s1) ** 2
        S22 = S22 + np.abs(s2) ** 2
        S12 = S12 + np.conj(s1) * s2
    return S12 / S11, np.abs(S12) ** 2 / (S11 * S22)


def phase_delay(H21):
    r"""The phase delay of P1 (50), ``phi = k dx``, from a measured transfer function.

    .. math::

        \phi = -\mathrm{unwrap}(\arg H_{21})

    Under ``exp(+i omega t)`` a wave arrives at the second position with the factor
    ``exp(-i k dx)``, so the delay is minus the phase, unwrapped from the first line.

    Parameters
    ----------
    H21 : array_like of complex
        Transfer function of signal 2 relative to signal 1 (:func:`analyser_estimate`), along the
        frequency axis (the last axis), lines ascending.

    Returns
    -------
    ndarray of float, shape of H21
        phi [rad], unwrapped along the last axis.
    """
    return -np.unwrap(np.angle(H21))


@_validate.keyword_only("weights", ("f", "phi", "dx", "band", "weights"))
def fit_phase_slope(f, phi, dx, band, *, weights=None):
    r"""Group speed from the phase slope over a band, P1 (52)-(53), with its standard error.

    A straight line ``phi = a + b omega`` is fitted by (weighted) least squares to the phase delay
    in the band, and

    .. math::

        c_g = \frac{d\omega}{d\phi}\,\Delta x = \frac{\Delta x}{b}

    The standard error follows from the scatter of the residuals about the line.

    Parameters
    ----------
    f : array_like
        Analyser lines [Hz].
    phi : array_like
        Phase delay at each line [rad] (:func:`phase_delay`), of f's shape.
    dx : float
        Transducer spacing Delta x [m], ``> 0``.
    band : tuple of float
        ``(f_lo, f_hi)`` [Hz], holding at least 3 lines of f (``ValueError`` otherwise).
    weights : array_like, optional
        Weight of each line, ``>= 0`` (e.g. the coherence), of f's shape; equal weights by
        default. Keyword (the old positional call warns).

    Returns
    -------
    c_g, sigma : float
        The group speed and its standard error [m/s].
    """
    if not dx > 0:
        raise ValueError(f"dx (the transducer spacing) must be > 0 m, got {dx!r}")
    f, phi = np.asarray(f, dtype=float), np.asarray(phi, dtype=float)
    sel = (f >= band[0]) & (f <= band[1])
    if sel.sum() < 3:
        raise ValueError(f"the band {band} Hz holds fewer than 3 frequency lines")
    w = 2 * np.pi * f[sel]
    wt = np.ones_like(w) if weights is None else np.asarray(weights, dtype=float)[sel]
    A = np.column_stack([np.ones_like(w), w]) * np.sqrt(wt)[:, None]
    coef, *_ = np.linalg.lstsq(A, phi[sel] * np.sqrt(wt), rcond=None)
    resid = phi[sel] * np.sqrt(wt) - A @ coef
    dof = max(sel.sum() - 2, 1)
    cov = np.linalg.inv(A.T @ A) * (resid @ resid) / dof
    slope, sigma_slope = coef[1], np.sqrt(cov[1, 1])
    return dx / slope, dx * sigma_slope / slope**2


def phase_speed_from_phase(f, phi, dx):
    r"""Phase speed from a phase delay unwrapped from 0 Hz, P1 (50)-(51).

    .. math::

        c_p = \frac{\omega\,\Delta x}{\phi}

    (P1 (51) writes it as the phase slope of a non-dispersive wave).

    Parameters
    ----------
    f : array_like
        Analyser lines [Hz].
    phi : array_like
        Phase delay at each line [rad], broadcastable with f, unwrapped from 0 Hz.
    dx : float
        Transducer spacing Delta x [m], ``> 0``.

    Returns
    -------
    ndarray of float
        c_p [m/s], of the broadcast shape of f and phi; inf or NaN where phi = 0.
    """
    if not dx > 0:
        raise ValueError(f"dx (the transducer spacing) must be > 0 m, got {dx!r}")
    w = 2 * np.pi * np.asarray(f, dtype=float)
    with np.errstate(divide="ignore", invalid="ignore"):
        return w * dx / np.asarray(phi, dtype=float)


@dataclass(frozen=True)
class VirtualMeasurement:
    """The result of a virtual wave-speed experiment."""

    f: np.ndarray  #: analyser lines [Hz]
    phase: np.ndarray  #: measured phase delay between the two positions [rad]
    coherence: np.ndarray  #: coherence of the two signals compared [-]
    model_phase: np.ndarray  #: phase delay of root 1 of the infinite belt, Re(k1) dx [rad]
    dx: float  #: spacing [m]
    method: str  #: "radial" or "longitudinal"

    def group_speed(self, band):
        """Group speed and its standard error from the phase slope in ``band``, P1 (52)-(53).

        Parameters
        ----------
        band : tuple of float
            ``(f_lo, f_hi)`` [Hz], as for :func:`fit_phase_slope`; the lines weighted by the coherence.

        Returns
        -------
        c_g, sigma : float
            The group speed and its standard error [m/s].
        """
        return fit_phase_slope(self.f, self.phase, self.dx, band, weights=self.coherence)


def virtual_experiment(belt, *, method="radial", first=P1_EXPERIMENT.first, spacing=P1_EXPERIMENT.spacing,
                       averages=P1_EXPERIMENT.averages, noise=P1_EXPERIMENT.noise, seed=P1_EXPERIMENT.seed,
                       ring=True, excitation="line", span=PAPER_SPAN_HZ, lines=800, m_max=20,
                       common_mode=1.0):
    """Simulate the wave-speed measurement of P1 section 5, (50)-(54), on the model belt.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), e.g. ``P1_TEST_TYRE``.
    method : {"radial", "longitudinal"}, optional
        Two radial accelerometers at ``first`` and ``first + spacing`` (P1 Figure 12,
        (50)-(53)), the default; or two pairs of longitudinal accelerometers on either face at
        those positions, each pair subtracted, P1 Figure 14, (54). The longitudinal channels also
        carry a longitudinal wave of the neutral axis (speed ``sqrt(E_x / rho)`` of P1 (15),
        Table 1), which the differences cancel.
    first : float, optional
        Distance of the first position from the pad [m], ``>= 0``; P1: 0.3 m (the default).
    spacing : float, optional
        The spacing dx [m], ``> 0``; P1: 0.15 m (the default).
    averages, noise, seed
        See :func:`analyser_estimate`.
    ring, excitation, m_max
        See :func:`radial_mobility` (here ``ring=True`` by default).
    span : float, optional
        Analyser span [Hz], ``> 0``; P1: 0-6.4 kHz (the default, :data:`PAPER_SPAN_HZ`).
    lines : int, optional
        Number of analyser lines, ``>= 1``, at ``span / lines`` to ``span``; 800 by default.
    common_mode : float, optional
        Amplitude of the neutral axis's longitudinal wave relative to the rotation's at each
        frequency [-], ``>= 0``; 1 by default. Only with ``method="longitudinal"``.

    Returns
    -------
    VirtualMeasurement
        The lines [Hz], the measured phase delay [rad] and coherence [-], root 1's phase delay
        ``Re(k_1) dx`` of the infinite belt [rad], the spacing [m] and the method.
    """
    if not spacing > 0:
        raise ValueError(f"spacing must be > 0 m, got {spacing!r}")
    if not first >= 0:
        raise ValueError(f"first (the distance of the first transducer from the pad) must be >= 0 m, got {first!r}")
    if method not in ("radial", "longitudinal"):
        raise ValueError(f"method must be 'radial' or 'longitudinal', got {method!r}")
    f = np.linspace(span / lines, span, int(lines))
    w = 2 * np.pi * f
    x = np.array([first, first + spacing])
    kw = dict(ring=ring, excitation=excitation, m_max=m_max)
    if method == "radial":
        H = 1j * w[:, None] * radial_mobility(w, belt, x, **kw)
        combine = None
    else:
        beta = rotation_response(w, belt, x, **kw)
        c_l = _belt.longitudinal_wave_speed()  # P1 (15), E_x and rho of P1 Table 1: the neutral axis's rod wave
        # the axis motion as large as the rotation at each line: a level set over the whole span would
        # be set by the ring's lowest resonances and, through the channels' noise floor, bury the mid band
        scale = common_mode * np.sqrt(np.mean(np.abs(beta) ** 2, axis=1, keepdims=True))
        axis = scale * np.exp(-1j * w[:, None] * x / c_l)
        # a1, a2 on the two faces at x1; a3, a4 at x2: face accelerations -+ (h/2) beta plus the axis motion
        H = np.stack([axis[:, 0] + beta[:, 0], axis[:, 0] - beta[:, 0],
                      axis[:, 1] + beta[:, 1], axis[:, 1] - beta[:, 1]], axis=1) * (-(w[:, None] ** 2))
        combine = np.array([[1.0, -1.0, 0.0, 0.0], [0.0, 0.0, 1.0, -1.0]])  # a1 - a2 and a3 - a4
    H21, coh = analyser_estimate(H, averages=averages, noise=noise, seed=seed, combine=combine)
    k1 = _belt.wavenumbers(w, belt)[:, 0]
    return VirtualMeasurement(f, phase_delay(H21), coh, k1.real * spacing, float(spacing), method)


def ring_ripple(omega, belt, x, *, excitation="line", m_max=20):
    """How far the ring's response departs from the infinite belt's: ``|Y_ring / Y_infinite - 1|``.

    Large where waves returning round the tyre build standing waves (the belt's resonances);
    small where the damping has taken them away (P1 section 5: "no circumferential resonances").

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], ``> 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), closed on a ring of radius R.
    x : array_like
        Positions from the pad [m], in [0, 2 pi R].
    excitation, m_max
        As for :func:`radial_mobility`.

    Returns
    -------
    ndarray of float, shape ``omega.shape + x.shape``
        The ripple [-], ``>= 0``.
    """
    ring = radial_mobility(omega, belt, x, ring=True, excitation=excitation, m_max=m_max)
    free = radial_mobility(omega, belt, x, ring=False, excitation=excitation, m_max=m_max)
    return np.abs(ring / free - 1.0)


def ring_ripple_frequency(belt, x=0.0, *, tol=0.1, f_min=10.0, f_max=5000.0, n=2000):
    """The lowest frequency [Hz] above which the ring's response stays within ``tol`` of the infinite belt's.

    Above it no circumferential resonance shows, and the belt near the pad behaves as if it were of
    infinite extent (P1 sections 3, 5 and 6). Searched on a logarithmic axis (:func:`ring_ripple`
    of a line force).

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`).
    x : float or array_like, optional
        Position(s) from the pad [m], in [0, 2 pi R]; 0 (the pad) by default. For several, the
        largest ripple counts.
    tol : float, optional
        Largest ripple taken as no resonance [-], ``> 0``; 0.1 by default.
    f_min, f_max : float, optional
        The search range [Hz], ``0 < f_min < f_max``; 10 Hz and 5 kHz by default.
    n : int, optional
        Number of frequencies searched, ``>= 2``; 2000 by default.

    Returns
    -------
    float
        The frequency [Hz], in [f_min, f_max]: ``f_min`` if the ripple is below tol everywhere,
        ``f_max`` if it is not below tol near f_max.
    """
    f = np.geomspace(f_min, f_max, n)
    r = ring_ripple(2 * np.pi * f, belt, x)[..., 0] if np.ndim(x) == 0 else ring_ripple(2 * np.pi * f, belt, x).max(-1)
    above = np.nonzero(r >= tol)[0]
    return float(f_min) if above.size == 0 else float(f[min(above[-1] + 1, n - 1)])
