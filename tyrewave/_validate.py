"""Input checks shared by the physics modules: clear ValueErrors, never NaNs."""

import functools
import numbers
import warnings

import numpy as np

from .parameters import _check


def frequency(omega, *, allow_zero=True):
    """Angular frequency as a float array; ``ValueError`` unless finite and ``>= 0`` (``> 0``).

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], real.
    allow_zero : bool, optional
        Accept omega = 0 (True, the default) or require omega > 0.

    Returns
    -------
    ndarray of float, shape of omega
        omega [rad/s]. A ValueError names the valid range, ``[0, inf)`` or ``(0, inf)``.
    """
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
    """Cross-belt mode order: an integer ``>= 0`` (``ValueError`` otherwise; a bool is refused).

    Parameters
    ----------
    m : int
        The number of half-wavelengths across the belt, P1 (42).

    Returns
    -------
    int
        m.
    """
    if isinstance(m, bool) or not isinstance(m, numbers.Integral) or m < 0:
        raise ValueError(f"m must be an integer >= 0 (number of half-wavelengths across the belt), got {m!r}")
    return int(m)


def sidewall_stiffness(value):
    """Sidewall dynamic stiffness per length: finite, ``Im >= 0`` (passive under ``exp(+i omega t)``).

    Parameters
    ----------
    value : array_like
        K_s of one sidewall [N/m^2], real or complex.

    Returns
    -------
    ndarray of complex, shape of value
        K_s [N/m^2]; a ValueError for NaN, inf or ``Im K_s < 0``.
    """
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


def _finite_real(value, name, quantity):
    """``value`` as a float array; ``ValueError`` naming ``name`` unless real (no imaginary part) and finite."""
    try:
        a = np.asarray(value)
        if np.iscomplexobj(a) and np.any(a.imag != 0):
            raise TypeError(name)
        a = np.asarray(a.real if np.iscomplexobj(a) else a, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be real {quantity}, got {value!r}") from None
    if np.any(~np.isfinite(a)):
        raise ValueError(f"{name} must be finite {quantity}; got NaN or inf")
    return a


def twist_stiffness(value):
    """Twist stiffness per width of the plate strip: a finite real number ``>= 0`` (``ValueError`` otherwise).

    Parameters
    ----------
    value : float
        D_xy [N m] (:func:`tyrewave.crossbelt.plate_wavenumbers`; not in the papers).

    Returns
    -------
    float
        D_xy [N m].
    """
    _check("twist_stiffness", value, low_open=False)
    return float(value)


def position(x):
    """Distance along the belt: finite real numbers (``ValueError`` otherwise).

    Parameters
    ----------
    x : array_like
        Distance along the belt [m].

    Returns
    -------
    ndarray of float, shape of x
        x [m].
    """
    return _finite_real(x, "x", "distances along the belt [m]")


def wavenumber(k, *, name="kx"):
    """Wavenumber along the belt (a trace wavenumber k_x): finite real numbers, either sign.

    Parameters
    ----------
    k : array_like
        Wavenumber [rad/m].
    name : str, optional
        The parameter's name, for the error message.

    Returns
    -------
    ndarray of float, shape of k
        k [rad/m].
    """
    return _finite_real(k, name, "wavenumbers along the belt [rad/m]")


#: The belt's dispersion forms: the foundation carried through the elimination of the rotation, P1's, or the
#: exact orthotropic Mindlin plate strip.
BELT_FORMS = ("eliminated", "paper", "plate")

#: The default form (tyrewave 0.2): the exact plate strip, which for m = 0 is "eliminated"
#: (the reason is in :mod:`tyrewave.crossbelt`).
DEFAULT_BELT_FORM = "plate"


def belt_form(form):
    """The belt's dispersion form, ``"eliminated"``, ``"paper"`` or ``"plate"``; ``"exact"``, an old name, warns.

    ``"exact"`` named the one-dimensional elimination of P1 (3)-(7) with the foundation of (9);
    for a cross-belt mode m > 0 that is not the exact plate, so it was renamed (tyrewave 0.2;
    the old name goes in the release after).

    Parameters
    ----------
    form : {"eliminated", "paper", "plate", "exact"}
        The form (see :func:`tyrewave.belt.dispersion_coefficients`); anything else raises a
        ValueError.

    Returns
    -------
    str
        ``"eliminated"``, ``"paper"`` or ``"plate"`` (``"exact"`` becomes ``"eliminated"`` with a
        DeprecationWarning).
    """
    if form == "exact":
        warnings.warn('form="exact" is now form="eliminated" (the one-dimensional elimination of the rotation, '
                      'not the exact plate); "exact" will be removed in the next release',
                      DeprecationWarning, stacklevel=3)
        return "eliminated"
    if form not in BELT_FORMS:
        raise ValueError(f"form must be one of {BELT_FORMS}, got {form!r}")
    return form


def plate_without_y_rotary_inertia(y_rotary_inertia):
    """Refuse P1's y rotary inertia option with ``form="plate"`` (the default form), which keeps rho I_y exactly.

    Parameters
    ----------
    y_rotary_inertia : bool
        The option of :func:`tyrewave.foundation.modal_stiffness`; True raises a ValueError that names it and
        the forms it applies to.

    Returns
    -------
    bool
        False (the only value the plate accepts).
    """
    if y_rotary_inertia:
        raise ValueError("y_rotary_inertia applies to the forms 'eliminated' and 'paper'; form='plate' (the default) "
                         "keeps rho I_y exactly (y_rotary_inertia must be False, or pass form='eliminated' or "
                         "form='paper')")
    return False


def keyword_only(name, legacy):
    """Decorator: the parameter ``name`` is keyword-only; the old positional calls work and warn.

    Parameters
    ----------
    name : str
        The parameter that became keyword-only (``"m"``, ``"m_max"``).
    legacy : sequence of str
        The function's positional parameters in their old order, ``name`` among them,
        e.g. ``("belt", "m")`` for the old ``cut_on_frequencies(belt, m)``.

    Returns
    -------
    callable
        A decorator. The function it wraps, called without ``name`` as a keyword,
        takes its positional arguments in the ``legacy`` order and emits a
        ``DeprecationWarning`` (the positional form goes in the release after 0.1).
    """
    legacy = tuple(legacy)

    def decorate(function):
        @functools.wraps(function)
        def wrapper(*args, **kwargs):
            if name in kwargs or not args:
                return function(*args, **kwargs)
            if len(args) > len(legacy):
                raise TypeError(f"{function.__name__}() takes at most {len(legacy)} positional arguments "
                                f"({', '.join(legacy)}), got {len(args)}")
            old = dict(zip(legacy[:len(args)], args, strict=True))
            if name not in old:
                return function(*args, **kwargs)
            warnings.warn(f"{function.__name__}: {name} as a positional argument is deprecated, pass {name}= as a "
                          "keyword (the positional form will be removed in the next release)",
                          DeprecationWarning, stacklevel=2)
            return function(**old, **kwargs)

        return wrapper

    return decorate


def dropped_keyword(name, reason):
    """Decorator: the keyword ``name``, accepted and never used, is dropped; calls that pass it work and warn.

    Parameters
    ----------
    name : str
        The keyword the function no longer takes (``"theta"``).
    reason : str
        Why it is not used, for the warning (``"the in-plane rod does not depend on the angle"``).

    Returns
    -------
    callable
        A decorator. The function it wraps, called with ``name=...``, ignores the value,
        as it always did, and emits a ``DeprecationWarning`` (the keyword goes in the
        release after 0.1); without it, the call goes straight through.
    """

    def decorate(function):
        @functools.wraps(function)
        def wrapper(*args, **kwargs):
            if name in kwargs:
                del kwargs[name]
                warnings.warn(f"{function.__name__}: {name} is not used ({reason}) and is deprecated; drop it "
                              "(it will be removed in the next release)", DeprecationWarning, stacklevel=2)
            return function(*args, **kwargs)

        return wrapper

    return decorate
