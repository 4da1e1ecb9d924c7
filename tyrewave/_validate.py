"""Input checks shared by the physics modules: clear ValueErrors, never NaNs."""

import numbers

import numpy as np


def frequency(omega, *, allow_zero=True):
    """Angular frequency as a float array; ``ValueError`` unless finite and >= 0 (> 0)."""
    try:
        w = np.asarray(omega, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"omega must be real angular frequencies [rad/s], got {omega!r}") from None
    bad = ~np.isfinite(w) | ((w < 0) if allow_zero else (w <= 0))
    if np.any(bad):
        rng = "[0, inf)" if allow_zero else "(0, inf)"
        raise ValueError(
            f"omega must be finite angular frequencies in {rng} rad/s; got {w[bad].ravel()[:3]}"
        )
    return w


def mode_order(m):
    """Cross-belt mode order: an integer >= 0."""
    if isinstance(m, bool) or not isinstance(m, numbers.Integral) or m < 0:
        raise ValueError(f"m must be an integer >= 0 (number of half-wavelengths across the belt), got {m!r}")
    return int(m)


def sidewall_stiffness(value):
    """Sidewall dynamic stiffness per length [N/m^2]: finite, Im >= 0 (passive)."""
    try:
        k = np.asarray(value, dtype=complex)
    except (TypeError, ValueError):
        raise ValueError(f"sidewall_stiffness must be numbers [N/m^2], got {value!r}") from None
    if np.any(~np.isfinite(k)):
        raise ValueError("sidewall_stiffness must be finite [N/m^2]; got NaN or inf")
    if np.any(k.imag < 0):
        raise ValueError(
            "sidewall_stiffness must have Im >= 0 (a passive stiffness under exp(+i omega t)); "
            f"got {k[k.imag < 0].ravel()[:3]}"
        )
    return k


def position(x):
    """Distance along the belt [m]: finite real numbers."""
    try:
        xx = np.asarray(x, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"x must be real distances along the belt [m], got {x!r}") from None
    if np.any(~np.isfinite(xx)):
        raise ValueError("x must be finite distances along the belt [m]; got NaN or inf")
    return xx
