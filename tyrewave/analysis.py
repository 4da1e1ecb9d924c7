"""Small analysis helpers the figures, the claims and the coupled model share (no plotting, no physics).

Time convention ``exp(+i omega t)``, waves ``exp(-i k x)`` (:mod:`tyrewave.conventions`):
a root with ``Re k > 0`` travels towards +x, and ``|Im k|`` is its decay per metre.
"""

import numpy as np

__all__ = ["travelling", "geometric_mean", "band_centre", "local_maxima", "matched_difference"]


def travelling(k):
    """Where a wave travels rather than decays: ``Re k > |Im k|``.

    Parameters
    ----------
    k : array_like of complex
        Wavenumbers [rad/m], outgoing roots (:func:`tyrewave.conventions.outgoing_root`).

    Returns
    -------
    ndarray of bool, k's shape
        True where ``Re k > 0`` and ``|Im k| < Re k``: the wave turns its phase by more than
        a radian in the distance over which it decays by a factor e (a phase speed
        ``omega / Re k`` is then meaningful, P1 Figure 6).
    """
    k = np.asarray(k, dtype=complex)
    return (k.real > 0) & (np.abs(k.imag) < k.real)


def geometric_mean(values):
    """Geometric mean of the moduli, ``exp(mean(ln |values|))``.

    Parameters
    ----------
    values : array_like
        Real or complex numbers, none zero; the moduli are averaged in log (the
        typical level of a spectrum over a band of logarithmically spaced frequencies).

    Returns
    -------
    float
        ``exp(mean(ln |v|))``, in the unit of ``values``.
    """
    return float(np.exp(np.mean(np.log(np.abs(values)))))


def band_centre(f_low, f_high):
    """The geometric centre of a frequency band, ``sqrt(f_low f_high)``, where a statement about the band is checked.

    Parameters
    ----------
    f_low, f_high : float
        The band's ends [Hz], ``0 < f_low <= f_high``.

    Returns
    -------
    float
        The centre [Hz]: the middle of the band on a logarithmic frequency axis.
    """
    if not 0 < f_low <= f_high:
        raise ValueError(f"the band needs 0 < f_low <= f_high [Hz], got {f_low!r} and {f_high!r}")
    return float(np.sqrt(f_low * f_high))



def local_maxima(x, values):
    """Where the modulus of a sampled curve has an interior local maximum (a hump or a peak).

    Parameters
    ----------
    x : array_like of float
        The abscissae (e.g. frequency [Hz]), ascending, at least 3.
    values : array_like
        The curve at x, real or complex (its modulus is taken).

    Returns
    -------
    ndarray of float
        The x of every sample larger than both its neighbours, ascending, in x's unit; empty if the
        modulus has no interior maximum (it rises or falls throughout).
    """
    x = np.asarray(x, dtype=float)
    v = np.abs(np.asarray(values))
    if x.ndim != 1 or x.size < 3 or v.shape != x.shape or np.any(np.diff(x) <= 0):
        raise ValueError("x must be ascending with at least 3 samples, and values of its shape")
    return x[1:-1][(v[1:-1] > v[:-2]) & (v[1:-1] > v[2:])]


def matched_difference(k, k_ref):
    """Per frequency, the larger relative difference of two root pairs, the roots paired to make it smallest.

    Parameters
    ----------
    k, k_ref : array_like of complex, shape (n, 2)
        Root 1 and root 2 [rad/m] at n frequencies, e.g. of two forms of :func:`tyrewave.belt.wavenumbers`;
        k_ref the reference, none zero.

    Returns
    -------
    ndarray of float, shape (n,)
        ``max_j |k_j - k_ref,j| / |k_ref,j|`` [-] with the pairing (same or swapped labels) that gives the
        smaller value, so that a swap of the labels root 1 / root 2 is not counted as a difference.
    """
    k, k_ref = np.asarray(k, dtype=complex), np.asarray(k_ref, dtype=complex)

    def rel(a, b):
        return np.abs(a - b) / np.abs(b)

    same = np.maximum(rel(k[:, 0], k_ref[:, 0]), rel(k[:, 1], k_ref[:, 1]))
    swapped = np.maximum(rel(k[:, 1], k_ref[:, 0]), rel(k[:, 0], k_ref[:, 1]))
    return np.minimum(same, swapped)
