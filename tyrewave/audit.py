"""An equation-by-equation audit of the papers: dimensions, symbols, notation, numbers, references.

Every numbered equation (and every formula stated in the text) is held here as
sympy, in the form the package and the errata hold to be right and, where the
paper prints something else, in the printed form too. :func:`dimension_check`
splits each side of an equation into its additive terms and says whether all
terms have one SI dimension; factors inside a term (``1 + N_x/S_x``, the
argument of an exponential) are checked on the way. Where an equation can be
derived from others, its ``check`` returns derived minus held, which simplifies
to zero. What the checks find, and what a careful reading finds besides (a
wrong symbol, an equation referred to by the wrong number, a reference's
details), is a :class:`Finding`; a finding that is an erratum of
:mod:`tyrewave.errata` names it instead of repeating it.

Structure, per paper (P1 and P2 each have the same four pieces):

* ``UNITS[paper]``: the SI dimension of every symbol, as a (kg, m, s) exponent
  tuple, from the paper's nomenclature and definitions (P2 reuses R, b, K_T, M
  and N_y with other meanings than P1's, hence one table per paper);
* ``EQUATIONS[paper]``: the :class:`Equation` records, numbered ones in order with
  the formulas of the text between them;
* ``FINDINGS[paper]``: the :class:`Finding` records;
* ``APPENDIX[paper]``: the paper's own nomenclature, symbol by symbol (P2 has none).

``CROSS_REFERENCES["P2"]`` lists where P2 cites P1 and whether it points at the
right thing.

Time convention ``exp(+i omega t)``, waves ``exp(-i k x)``
(:mod:`tyrewave.conventions`): d/dt -> i omega, d/dx -> -i k.
"""

from dataclasses import dataclass, replace
from fractions import Fraction
from typing import Callable, Optional

import numpy as np
import sympy as sp

from . import coupled as _coupled
from . import derivations as _derivations
from . import sidewall as _sidewall
from .belt import rotational_cut_on
from .crossbelt import rotational_cut_on_frequency
from .parameters import SIDEWALL_MODULUS_SECTION_3, SIDEWALL_TABLE_1, TABLE_1, TABLE_1_ROWS

__all__ = ["SEVERITIES", "UNITS", "Equation", "Finding", "DimensionError", "DimensionCheck", "dimension",
           "dimension_check", "format_dimension", "parse_unit", "harmonic", "symbol", "EQUATIONS", "FINDINGS",
           "APPENDIX", "equation", "finding_id", "symbolic_residual", "summary", "equations_markdown",
           "findings_markdown", "table_1_units_markdown", "appendix_markdown", "CROSS_REFERENCES",
           "cross_references_markdown"]

#: The kinds of finding, most serious first.
SEVERITIES = ("sign/formula", "typo", "numerical", "inconsistency")


# --------------------------------------------------------------------------- dimensions
def _dim(kg=0, m=0, s=0):
    return (Fraction(kg), Fraction(m), Fraction(s))


_ONE = _dim()
_M, _KG, _S = _dim(m=1), _dim(kg=1), _dim(s=1)
_NEWTON = _dim(1, 1, -2)


def _mul(*dims):
    return tuple(sum(c) for c in zip(*dims, strict=True)) if dims else _ONE


def _pow(d, p):
    return tuple(Fraction(p) * c for c in d)


def _u(*factors):
    """A dimension from (unit, power) pairs or units: _u(N, (M, -2)) = N m^-2."""
    out = _ONE
    for f in factors:
        unit, p = f if isinstance(f[0], tuple) else (f, 1)
        out = _mul(out, _pow(unit, p))
    return out


_PA = _u(_NEWTON, (_M, -2))  # pressure, stress, modulus [N/m^2]
_N_PER_M = _u(_NEWTON, (_M, -1))  # force per width, tension, shear stiffness [N/m]
_N_M = _u(_NEWTON, _M)  # bending stiffness per width [N m]
_WAVENUMBER = _pow(_M, -1)
_SPEED = _u(_M, (_S, -1))

#: The SI dimension of every symbol, by paper, as a (kg, m, s) exponent tuple of Fractions. The names
#: are those of the symbols in :data:`EQUATIONS` (and of the rows of P1 Table 1 in
#: :data:`tyrewave.parameters.TABLE_1_ROWS`); a function name (``w`` of w(x, t)) gives the dimension
#: of its value.
UNITS = {
    "P1": {
        # geometry and coordinates [m]
        "x": _M, "y": _M, "z": _M, "h": _M, "b": _M, "R": _M, "l_s": _M, "Delta_x": _M,
        "l_y": _M,  # (44) as printed: the belt width b of (42)
        # displacements [m], angles and ratios [-]
        "w": _M, "W": _M, "A": _M, "w_m": _M, "w_n": _M,  # w_n: (42) as printed, for w_m
        "alpha_x": _ONE, "beta_x": _ONE, "alpha_px": _ONE, "beta_px": _ONE, "alpha_1x": _ONE, "alpha_2x": _ONE,
        "beta_1x": _ONE, "beta_2x": _ONE, "theta": _ONE, "Phi": _ONE, "phi_x": _ONE, "phi_y": _ONE,
        "eta_1": _ONE, "eta_2": _ONE, "eta_3": _ONE, "m": _ONE, "p": _ONE, "phi": _ONE,
        # stresses and moduli [N/m^2]
        "sigma_x": _PA, "sigma_bar_x": _PA, "E_x": _PA, "E_y": _PA, "G": _PA,
        "P": _PA,  # inflation pressure (21) and the pressure P(x, y) on the belt (38)-(46)
        "P_m": _PA,  # modal pressure of (43)-(46), (48)
        "K_s": _PA,  # sidewall stiffness per length [N/m per m]
        # per width of belt
        "N_x": _N_PER_M, "N_y": _N_PER_M, "N_s": _N_PER_M, "S_x": _N_PER_M, "S_y": _N_PER_M,
        "Q": _N_PER_M, "F": _N_PER_M, "T'_x": _N_PER_M, "T'_y": _N_PER_M,
        "M": _NEWTON,  # bending moment per width
        "B_x": _N_M, "B_y": _N_M, "B_s": _N_M, "B_xy": _N_M, "B'_x": _N_M, "B'_y": _N_M,
        "I": _pow(_M, 3), "I_x": _pow(_M, 3), "I_y": _pow(_M, 3),  # second moment of area per width
        "I'": _pow(_M, 3),  # (14), (20) as printed, for I_x
        "rho": _u(_KG, (_M, -3)),
        "mu_x": _u(_KG, (_M, -2)), "mu": _u(_KG, (_M, -2)), "mu'": _u(_KG, (_M, -2)),
        # foundation: impedance per length of both sidewalls, stiffness per area under the belt
        "Z_s": _u(_KG, (_M, -1), (_S, -1)),
        "K_m": _u(_NEWTON, (_M, -3)),
        # frequency, time, wavenumbers, speeds
        "omega": _pow(_S, -1), "t": _S,
        "chi": _pow(_M, -2),
        "k": _WAVENUMBER, "k_tx": _WAVENUMBER, "k_bx": _WAVENUMBER, "k_sx": _WAVENUMBER, "k_cx": _WAVENUMBER,
        "k_cl": _WAVENUMBER, "k_p": _WAVENUMBER, "k_1": _WAVENUMBER, "k_2": _WAVENUMBER, "k_mx": _WAVENUMBER,
        "k_m": _WAVENUMBER, "k_sy": _WAVENUMBER, "k_cy": _WAVENUMBER, "k_by": _WAVENUMBER, "k_b": _WAVENUMBER,
        "k_rx": _WAVENUMBER,  # (35) as printed, for k_tx
        "Delta_omega": _pow(_S, -1), "Delta_phi": _ONE,
        "c_B": _SPEED, "c_sx": _SPEED, "c_cx": _SPEED, "c_tx": _SPEED, "c_p": _SPEED, "c_g": _SPEED,
        # the point force, mobility, accelerations of section 5
        "F_0": _NEWTON, "Y_m": _u(_SPEED, (_NEWTON, -1)),
        "a_1": _u(_M, (_S, -2)), "a_2": _u(_M, (_S, -2)), "a_3": _u(_M, (_S, -2)), "a_4": _u(_M, (_S, -2)),
    },
    # P2 reuses R (the arc's radius, not the belt's), b (the belt width, and in (65)-(66) the pad diameter,
    # held as b_p), K_T (one sidewall's static stiffness in (15)-(21), the transfer stiffness from (58)), M
    # (the arc's bending moment in (22)-(24), the hub mass in (66), held as M_hub) and N_y (the sidewall's
    # tension, P1's cross-belt tension): every symbol per unit length of belt where the paper's is.
    "P2": {
        # geometry of the section [m], angles [-]
        "x": _M, "y": _M, "l_s": _M, "b": _M, "R": _M, "t_s": _M,
        "l": _M,  # (36), (62) as printed, for l_s
        "b_p": _M,  # the pad diameter of (65)-(66), printed b
        "theta": _ONE, "theta_0": _ONE, "delta_theta": _ONE,
        # displacements [m], the cavity [m^2 per length]
        "w": _M, "w_s": _M, "u": _M, "w_hat": _M, "w_hat_s": _M, "w_1": _M, "A": _M, "B": _M,
        "V": _pow(_M, 2),
        # forces, tension, shear per length of belt [N/m]; the pressure [N/m^2]
        "F": _N_PER_M, "F_T": _N_PER_M, "N_y": _N_PER_M, "Q": _N_PER_M, "Q_1": _N_PER_M, "Q_2": _N_PER_M,
        "N_1": _N_PER_M, "N_2": _N_PER_M, "P": _PA,
        "F_Tp": _NEWTON,  # (65): the force the pad's patch of both sidewalls passes to the hub, printed F_T
        # moment and complementary energy per length [N], bending stiffness per width [N m]
        "M": _NEWTON, "C": _NEWTON, "B_s": _N_M,
        "B_y": _N_M,  # (42) as printed, for B_s
        # masses
        "m_s": _u(_KG, (_M, -1)), "mu_s": _u(_KG, (_M, -2)), "mu_x": _u(_KG, (_M, -2)),
        "zeta_s": _u(_KG, (_M, -2)),  # (57), (58), (63) as printed, for mu_s
        "M_hub": _KG, "rho_s": _u(_KG, (_M, -3)), "E_s": _PA,
        # stiffnesses per length [N/m^2], impedances per length [N s/m^2]
        "K_T": _PA, "K_s": _PA, "K_b": _PA, "K_Q": _PA, "K_QT": _PA, "K_N": _PA, "K_NT": _PA,
        "Z_a": _u(_KG, (_M, -1), (_S, -1)), "Z_N": _u(_KG, (_M, -1), (_S, -1)),
        "Z_NT": _u(_KG, (_M, -1), (_S, -1)),
        # wavenumbers [1/m], chi [1/m^2], wave ratios [-]
        "k": _WAVENUMBER, "k_L": _WAVENUMBER, "k_t": _WAVENUMBER, "k_b": _WAVENUMBER, "k_ty": _WAVENUMBER,
        "k_by": _WAVENUMBER, "k_1": _WAVENUMBER, "k_2": _WAVENUMBER, "k_e": _WAVENUMBER, "k_x": _WAVENUMBER,
        "k'": _WAVENUMBER, "k'_t": _WAVENUMBER, "k'_L": _WAVENUMBER,
        "chi_y": _pow(_M, -2), "chi": _pow(_M, -2),  # chi: (50) as printed
        "alpha": _ONE, "alpha_t": _ONE, "alpha_L": _ONE, "r": _ONE,
        # frequency, time, speeds, accelerations
        "omega": _pow(_S, -1), "f": _pow(_S, -1), "f_r": _pow(_S, -1), "t": _S,
        "omega_2": _pow(_S, -1),  # (62) as printed, for omega^2, read as a frequency
        "c_T": _SPEED, "c_L": _SPEED,
        "a_1": _u(_M, (_S, -2)), "a_2": _u(_M, (_S, -2)), "a_3": _u(_M, (_S, -2)), "a_4": _u(_M, (_S, -2)),
    },
}

#: Symbols that may be negative or complex, by paper; the others are positive in the checks.
_SIGNED = {
    "P1": {"x", "y", "z", "w", "W", "A", "w_m", "w_n", "alpha_x", "beta_x", "alpha_px", "beta_px", "alpha_1x",
           "alpha_2x", "beta_1x", "beta_2x", "theta", "Q", "M", "F", "F_0", "P", "P_m", "sigma_x", "k", "k_p",
           "k_1", "k_2", "k_mx", "T'_x", "T'_y", "mu'", "K_m", "Z_s", "phi", "a_1", "a_2", "a_3", "a_4", "Y_m",
           "K_s", "Phi", "chi"},
    "P2": {"x", "y", "w", "w_s", "u", "w_1", "A", "B", "F", "F_T", "F_Tp", "Q", "Q_1", "Q_2", "N_1",
           "N_2", "M", "C", "K_T", "K_s", "K_b", "K_Q", "K_QT", "K_N", "K_NT", "Z_N", "Z_NT", "k_1", "k_2",
           "k'", "k'_t", "k'_L", "alpha", "alpha_t", "alpha_L", "r", "delta_theta", "a_1", "a_2", "a_3", "a_4"},
}
_CACHE = {}


def symbol(name, paper="P1"):
    """The sympy symbol of ``name`` in ``paper``, positive unless the paper gives it a sign.

    Parameters
    ----------
    name : str
        A symbol of the paper's ``UNITS`` table, e.g. ``"B_x"`` (``KeyError`` for another).
    paper : {"P1", "P2"}, optional
        Whose ``UNITS`` to use; "P1" by default.

    Returns
    -------
    sympy.Symbol
        The same object on every call (cached), so that expressions built from it compare.
    """
    key = (paper, name)
    if key not in _CACHE:
        if name not in UNITS[paper]:
            raise KeyError(f"{name!r} has no dimension in UNITS[{paper!r}]")
        _CACHE[key] = sp.Symbol(name, positive=True) if name not in _SIGNED[paper] else sp.Symbol(name)
    return _CACHE[key]


def _function(name, paper="P1"):
    if name not in UNITS[paper]:
        raise KeyError(f"{name!r} has no dimension in UNITS[{paper!r}]")
    return sp.Function(name)


class DimensionError(ValueError):
    """Terms of different dimension added, or a dimensional argument to exp, cos, ..."""


def format_dimension(d):
    """A dimension as SI text: in newtons where it has mass and time (N m^-2, N s m^-2), else kg^a m^b s^c.

    Parameters
    ----------
    d : tuple of Fraction
        The (kg, m, s) exponents, e.g. from :func:`dimension`.

    Returns
    -------
    str
        The unit, e.g. ``"N m^-2"``; ``"1"`` for a dimensionless quantity.
    """
    kg, m, s = d
    if kg != 0 and s != 0:
        parts = [("N", kg), ("m", m - kg), ("s", s + 2 * kg)]
    else:
        parts = [("kg", kg), ("m", m), ("s", s)]
    text = " ".join(u if p == 1 else f"{u}^{p}" for u, p in parts if p != 0)
    return text or "1"


def dimension(expr, paper="P1"):
    """The SI dimension (kg, m, s) of a sympy expression built from the symbols of ``UNITS[paper]``.

    Parameters
    ----------
    expr : sympy.Expr
        Numbers, the paper's symbols and fields (:func:`symbol`), and sums, products, powers,
        derivatives, integrals, sums over an index, Dirac deltas and elementary functions of them.
    paper : {"P1", "P2"}, optional
        Whose ``UNITS`` to use; "P1" by default.

    Returns
    -------
    tuple of Fraction
        The (kg, m, s) exponents (all 0 for a dimensionless expression).

    Raises
    ------
    DimensionError
        Where terms of different dimension are added, or a transcendental function, a
        non-numeric power or a summation index gets a dimensional argument.
    """
    units = UNITS[paper]
    if expr.is_Number or expr in (sp.I, sp.pi, sp.E):
        return _ONE
    if isinstance(expr, sp.Symbol):
        return units[expr.name]
    if isinstance(expr, sp.core.function.AppliedUndef):
        for a in expr.args:
            dimension(a, paper)
        return units[expr.func.__name__]
    if isinstance(expr, sp.Add):
        dims = {dimension(a, paper) for a in expr.args}
        if len(dims) > 1:
            raise DimensionError(f"terms of {expr} have " + " and ".join(sorted(format_dimension(d) for d in dims)))
        return dims.pop()
    if isinstance(expr, sp.Mul):
        return _mul(*(dimension(a, paper) for a in expr.args))
    if isinstance(expr, sp.Pow):
        base, e = expr.args
        if e.is_Rational:
            return _pow(dimension(base, paper), Fraction(int(e.p), int(e.q)))
        if dimension(base, paper) != _ONE or dimension(e, paper) != _ONE:
            raise DimensionError(f"{expr}: a symbolic power of a dimensional quantity")
        return _ONE
    if isinstance(expr, sp.Subs):  # a derivative evaluated at a point: w''(0)
        for v, pt in zip(expr.variables, expr.point, strict=True):
            if pt != 0 and dimension(pt, paper) != dimension(v, paper):
                raise DimensionError(f"{expr}: {v} evaluated at a point of another dimension")
        return dimension(expr.expr, paper)
    if isinstance(expr, sp.Derivative):
        out = dimension(expr.expr, paper)
        for v, n in expr.variable_count:
            out = _mul(out, _pow(dimension(v, paper), -int(n)))
        return out
    if isinstance(expr, sp.Integral):
        out = dimension(expr.function, paper)
        for lim in expr.limits:
            v, bounds = lim[0], lim[1:]
            for bd in bounds:
                if dimension(bd, paper) != dimension(v, paper):
                    raise DimensionError(f"{expr}: a limit of {v} of another dimension")
            out = _mul(out, dimension(v, paper))
        return out
    if isinstance(expr, sp.Sum):
        for lim in expr.limits:
            if dimension(lim[0], paper) != _ONE:
                raise DimensionError(f"{expr}: a dimensional summation index")
        return dimension(expr.function, paper)
    if isinstance(expr, sp.DiracDelta):
        return _pow(dimension(expr.args[0], paper), -1)
    if isinstance(expr, (sp.Abs, sp.re, sp.im, sp.conjugate)):
        return dimension(expr.args[0], paper)
    if isinstance(expr, sp.arg):
        dimension(expr.args[0], paper)
        return _ONE
    if isinstance(expr, sp.Function):  # exp, cos, sin, ...: dimensionless argument and value
        for a in expr.args:
            if dimension(a, paper) != _ONE:
                raise DimensionError(f"{expr}: the argument of {expr.func.__name__} has dimension "
                                     f"{format_dimension(dimension(a, paper))}")
        return _ONE
    raise TypeError(f"no dimension rule for {type(expr).__name__}: {expr}")


@dataclass(frozen=True)
class DimensionCheck:
    """The verdict of :func:`dimension_check`: the dimension of each additive term."""

    consistent: bool
    terms: tuple  #: (term, dimension text or the error) for each additive term of each side
    dimension: Optional[tuple]  #: the common dimension, where consistent

    def __str__(self):
        if self.consistent:
            return f"consistent, {format_dimension(self.dimension)}"
        return "inconsistent: " + "; ".join(f"{t}: {d}" for t, d in self.terms)


def dimension_check(sides, paper="P1"):
    """Whether every additive term of every side of an equation has the same dimension.

    Parameters
    ----------
    sides : tuple of sympy.Expr or Equation
        The sides of an equation (``lhs, rhs``, or more for a chain ``a = b = c``); zero
        sides are skipped. An :class:`Equation` is checked in its held form.
    paper : str
        Whose ``UNITS`` to use.

    Returns
    -------
    DimensionCheck
    """
    if isinstance(sides, Equation):
        sides, paper = sides.sides, sides.paper
    terms, dims, ok = [], set(), True
    for side in sides:
        for term in sp.Add.make_args(sp.sympify(side)):
            if term == 0:
                continue
            try:
                d = dimension(term, paper)
            except DimensionError as err:
                ok = False
                terms.append((term, f"error: {err}"))
                continue
            dims.add(d)
            terms.append((term, format_dimension(d)))
    ok = ok and len(dims) == 1
    return DimensionCheck(ok, tuple(terms), dims.pop() if ok else None)


def parse_unit(text):
    """A unit as written in P1 Table 1 ("N/m^2", "N m", "kg/m^3", "-") as a (kg, m, s) dimension.

    Parameters
    ----------
    text : str
        Products of N, m, kg, s and Pa with integer or fractional powers (``^p``), at most one
        ``/``; ``"-"``, an em dash or nothing for a dimensionless quantity.

    Returns
    -------
    tuple of Fraction
        The (kg, m, s) exponents.
    """
    base = {"N": _NEWTON, "m": _M, "kg": _KG, "s": _S, "Pa": _PA}
    if text.strip() in ("-", "—", ""):
        return _ONE
    num, _, den = text.partition("/")
    out = _ONE
    for part, sign in ((num, 1), (den, -1)):
        for tok in part.split():
            u, _, p = tok.partition("^")
            out = _mul(out, _pow(base[u], sign * Fraction(p or 1)))
    return out


def harmonic(expr, waves, paper="P1"):
    """Replace every derivative of the fields by its factor for a harmonic wave, and the fields by 1.

    Under ``exp(+i omega t)``, waves ``exp(-i k x)``: d/dt -> i omega, d/dx -> -i k.

    Parameters
    ----------
    expr : sympy.Expr
        An expression in the paper's fields (undefined functions such as ``w(x, t)``) and their
        derivatives.
    waves : dict
        ``{variable: factor}``, e.g. ``{x: -I k, t: I omega}`` for ``exp(i omega t - i k x)``; a
        cross-belt ``cos(k_m y)`` or ``exp(-i k_m y)`` both give ``{y: -I k_m}`` for even orders.
    paper : {"P1", "P2"}, optional
        The paper (unused by the substitution, kept for a uniform signature); "P1" by default.

    Returns
    -------
    sympy.Expr
        expr with each derivative ``d^n f / d v^n`` replaced by ``waves[v]**n`` and each field by 1.
    """
    def factor(d):
        f = 1
        for v, n in d.variable_count:
            f *= waves[v] ** n
        return f * d.expr

    out = expr.replace(lambda e: isinstance(e, sp.Derivative), factor)
    return out.replace(lambda e: isinstance(e, sp.core.function.AppliedUndef), lambda e: 1)


# --------------------------------------------------------------------------- records
@dataclass(frozen=True)
class Equation:
    """One equation of a paper, held as sympy."""

    paper: str  #: "P1"
    label: str  #: "(17)" for a numbered equation, "text, after (7)" for a formula in the text
    where: str  #: section
    sides: tuple  #: the form the package and the errata hold to be right, side by side
    printed: Optional[tuple] = None  #: the printed form, where it differs
    check: Optional[Callable[[], object]] = None  #: derived minus held; simplifies to 0
    note: str = ""  #: what the check derives from, or how the equation was checked by hand

    @property
    def numbered(self):
        return self.label.startswith("(")


@dataclass(frozen=True)
class Finding:
    """A slip of the paper, quoted."""

    paper: str  #: "P1"
    where: str  #: section, equation, table or reference
    quote: str  #: the source text, exactly (as in the papers' markdown)
    finding: str  #: what is wrong and what is right
    severity: str  #: one of SEVERITIES
    erratum: Optional[str] = None  #: the id in tyrewave.errata.ERRATA, when the finding is an erratum
    equation: Optional[str] = None  #: the label of the Equation it concerns, if any
    units: bool = False  #: the printed form fails the dimension check (and the held form passes)
    claim: Optional[str] = None  #: the id in tyrewave.claims.CLAIMS that tests the number, if any

    def __post_init__(self):
        if self.severity not in SEVERITIES:
            raise ValueError(f"severity must be one of {SEVERITIES}, got {self.severity!r}")


# --------------------------------------------------------------------------- P1's equations
_s = symbol
x, y, z, t, h, b = (_s(n) for n in ("x", "y", "z", "t", "h", "b"))
w = _function("w")
P = _function("P")
Bx, Sx, Nx, mux, rho, I, Ix, om, k = (_s(n) for n in ("B_x", "S_x", "N_x", "mu_x", "rho", "I", "I_x", "omega", "k"))
Zs, Phi, chi = _s("Z_s"), _s("Phi"), _s("chi")
ktx, kbx, ksx, kcx = (_s(n) for n in ("k_tx", "k_bx", "k_sx", "k_cx"))
alpha, beta = _function("alpha_x"), _function("beta_x")
Q, Mf = _function("Q"), _function("M")
_D = sp.Derivative
_d_x = {x: -sp.I * k}
_K = sp.I * om * Zs / b  # the foundation per area of (10): K = i omega Z_s / b = 2 K_s / b


def _to_derivations(expr):
    """P1 symbols -> the symbols of :mod:`tyrewave.derivations` (rho I -> rhoI, i omega Z_s / b -> K)."""
    d = _derivations.symbols()
    return sp.sympify(expr).subs({Zs: d["K"] * b / (sp.I * om)}).subs(
        {Bx: d["B"], Sx: d["S"], Nx: d["N"], mux: d["mu"], rho: d["rhoI"] / I, om: d["omega"], k: d["k"],
         b: d["b"], _s("k_1"): d["k1"], _s("k_2"): d["k2"], _s("F"): d["F"]})


def _defs(phi_sym=Phi):
    """Phi, chi and the characteristic wavenumbers (11)-(14) in the primary parameters."""
    return {phi_sym: Nx / Sx, chi: Nx / Bx, ksx: sp.sqrt(om**2 * mux / Sx), kcx: sp.sqrt(om**2 * rho * I / Bx),
            kbx: (om**2 * mux / Bx) ** sp.Rational(1, 4), ktx: sp.sqrt(om**2 * mux / Nx)}


def _lhs(e):
    return e.sides[0] - e.sides[1]


# (8), (10), (16), (17): the equation of motion, held as the package derives it (errata P1-eq10-foundation,
# P1-eq17-sign); w = w(x) after exp(+i omega t).
_w4, _w2, _w0 = _D(w(x), (x, 4)), _D(w(x), (x, 2)), w(x)
_EQ8 = (-_w4 * (1 + Nx / Sx) + _w2 * (Nx / Bx - om**2 * rho * I / Bx * (1 + Nx / Sx) - mux * om**2 / Sx)
        + _w0 * (mux * om**2 / Bx - om**4 * rho * I * mux / (Sx * Bx)), 0)
_EQ10_PRINTED = (-_w4 * (1 + Nx / Sx) + _w2 * (Nx / Bx - om**2 * rho * I / Bx * (1 + Nx / Sx) - mux * om**2 / Sx)
                 + _w0 * (mux * om**2 / Bx - sp.I * om * Zs / (b * Bx) - om**4 * rho * I * mux / (Sx * Bx)), 0)
_EQ10 = (-_w4 * (1 + Nx / Sx) + _w2 * (Nx / Bx - om**2 * rho * I / Bx * (1 + Nx / Sx) - mux * om**2 / Sx + _K / Sx)
         + _w0 * (mux * om**2 / Bx - _K / Bx - om**4 * rho * I * mux / (Sx * Bx) + _K * om**2 * rho * I / (Sx * Bx)), 0)
_EQ16_PRINTED = (-_w4 * (1 + Phi) + _w2 * (chi - (1 + Phi) * kcx**2 - ksx**2)
                 + (kbx**4 - ksx**2 * kcx**2 - sp.I * om * Zs / (b * Bx)) * _w0, 0)
_EQ16 = (-_w4 * (1 + Phi) + _w2 * (chi - (1 + Phi) * kcx**2 - ksx**2 + _K / Sx)
         + (kbx**4 - ksx**2 * kcx**2 - _K / Bx + _K * kcx**2 / Sx) * _w0, 0)
_EQ17_PRINTED = (k**4 * (1 + Phi) + k**2 * (chi - (1 + Phi) * kcx**2 - ksx**2)
                 + (kbx**4 - ksx**2 * kcx**2 - sp.I * om * Zs / (b * Bx)), 0)
_EQ17 = (k**4 * (1 + Phi) + k**2 * (chi - (1 + Phi) * kcx**2 - ksx**2 + _K / Sx)
         - (kbx**4 - ksx**2 * kcx**2 - _K / Bx + _K * kcx**2 / Sx), 0)


def _check_8():
    derived, _ = _derivations.equation_8()
    return sp.simplify(_to_derivations(harmonic(_EQ8[0], _d_x)) - derived)


def _check_10():
    derived = _derivations.foundation_terms()["derived"]  # normalised to +(1 + Phi) k^4
    return sp.simplify(_to_derivations(harmonic(_EQ10[0], _d_x)) + derived)


def _check_16():
    return sp.simplify((_EQ16[0] - _EQ10[0]).subs(_defs()))


def _check_17():
    from16 = -harmonic(_EQ16[0], _d_x)  # d/dx -> -ik, then times -1 to make the k^4 coefficient 1 + Phi
    return sp.simplify((_EQ17[0] - from16).subs(_defs()))


def _check_2():
    E = _s("E_x")
    sigma = -E * z * _D(beta(x), x)  # plane sections turn by the bending rotation beta (Timoshenko)
    return sp.simplify((sp.integrate(sigma * z, (z, -h / 2, h / 2)) + Bx * _D(beta(x), x)).subs(Bx, E * h**3 / 12))


def _check_1():
    sb = _s("sigma_bar_x")
    return sp.integrate(sb, (z, -h / 2, h / 2)) - sb * h  # a uniform mean stress across the thickness


def _check_15():
    return sp.simplify(sp.sqrt((om**2 * rho * I / Bx).subs(Bx, _s("E_x") * I)) - om * sp.sqrt(rho / _s("E_x")))


def _speed(k_of_omega, held):
    return lambda: sp.simplify(om / k_of_omega - held)


def _check_24():
    M6 = -Bx * _D(beta(x, t), x)  # (6)
    Q_from_4 = _D(M6, x).doit() + rho * I * _D(beta(x, t), (t, 2))  # (4): Q = dM/dx + rho I beta_tt
    return sp.simplify(Q_from_4 - (-Bx * _D(beta(x, t), (x, 2)) + rho * I * _D(beta(x, t), (t, 2))))


def _check_25():
    kp, a_p, b_p = _s("k_p"), _s("alpha_px"), _s("beta_px")
    # (24) for one wave exp(i omega t - i k_p x): S alpha_p = B k_p^2 beta_p - omega^2 rho I beta_p
    eq = Sx * a_p - harmonic(-Bx * _D(beta(x, t), (x, 2)) + rho * I * _D(beta(x, t), (t, 2)),
                             {x: -sp.I * kp, t: sp.I * om}) * b_p
    ratio = sp.solve(eq, b_p)[0] / a_p
    return sp.simplify(ratio - Sx / Bx / (kp**2 - om**2 * rho * I / Bx))


def _check_27():
    th = _s("theta")
    q, n = sp.symbols("Q_0 N_0")
    lhs26 = -(q * sp.cos(th) + n * sp.sin(th))
    return sp.series(lhs26, th, 0, 2).removeO() - (-(q + n * th))  # theta = dw/dx for a small angle


def _shear(key):
    def check():
        solved, printed = _derivations.shear_angles()[key]
        return sp.simplify(solved - printed)
    return check


def _check_30():
    k1, k2, b1 = _s("k_1"), _s("k_2"), _s("beta_1x")
    kc2 = om**2 * rho * I / Bx
    from_24 = Bx / Sx * ((k1**2 - kc2) * b1 + (k2**2 - kc2) * (-b1))  # (24) at x = 0, beta_2 = -beta_1 (28)
    return sp.simplify(from_24 - Bx / Sx * (k1**2 * b1 + k2**2 * (-b1)))


def _check_33():
    kp, a_p, b_p = _s("k_p"), _s("alpha_px"), _s("beta_px")
    w33 = -1 / (sp.I * kp) * (a_p + b_p) * sp.exp(-sp.I * kp * x)
    return sp.simplify(sp.diff(w33, x) - (a_p + b_p) * sp.exp(-sp.I * kp * x))  # (5) for each wave


def _check_34():
    return sp.simplify(_derivations.line_force_solution() - _derivations.equation_34_printed())


def _check_35():
    # an infinite string: w = W exp(-i k_t |x|); the force balance at x = 0 is F = -2 N dw/dx(0+)
    W, F = _s("W"), _s("F")
    Wsol = sp.solve(F + 2 * Nx * (-sp.I * ktx) * W, W)[0]
    return sp.simplify((sp.I * om * Wsol / F - ktx / (2 * om * mux)).subs(ktx, om * sp.sqrt(mux / Nx)))


def _check_36():
    d = _derivations.symbols()
    Y34 = (_derivations.equation_34_printed() / d["F"]).subs(d["x"], 0)
    kb = (d["omega"] ** 2 * d["mu"] / d["B"]) ** sp.Rational(1, 4)
    euler = Y34.subs({d["N"]: 0, d["rhoI"]: 0, d["k1"]: kb, d["k2"]: -sp.I * kb})  # roots of B k^4 = mu omega^2
    return sp.simplify(sp.limit(euler, d["S"], sp.oo) - kb * (1 - sp.I) / (4 * d["omega"] * d["mu"]))


def _check_37():
    W, F = _s("W"), _s("F")  # a beam in shear only: S d^2w/dx^2 = mu w_tt, a string of tension S
    Wsol = sp.solve(F + 2 * Sx * (-sp.I * ksx) * W, W)[0]
    return sp.simplify((sp.I * om * Wsol / F - ksx / (2 * om * mux)).subs(ksx, om * sp.sqrt(mux / Sx)))


# (38)-(44): the belt as a plate
By, Sy, Ny, Iy, Bxy = (_s(n) for n in ("B_y", "S_y", "N_y", "I_y", "B_xy"))
phx, phy, ksy, kcy, kby, mu2 = (_s(n) for n in ("phi_x", "phi_y", "k_sy", "k_cy", "k_by", "mu"))
Bpx, Bpy, Tpx, Tpy, mup = (_s(n) for n in ("B'_x", "B'_y", "T'_x", "T'_y", "mu'"))
kmx, km, m_, Km, Ks = _s("k_mx"), _s("k_m"), _s("m"), _s("K_m"), _s("K_s")
_wxy = w(x, y)
_EQ38 = (Bx * _D(_wxy, (x, 4)) * (1 + phx) + By * _D(_wxy, (y, 4)) * (1 + phy)
         - _D(_wxy, (x, 2)) * (Nx - Bx * (ksx**2 + kcx**2 * (1 + phx)))
         - _D(_wxy, (y, 2)) * (Ny - By * (ksy**2 + kcy**2 * (1 + phy))) + 2 * Bxy * _D(_wxy, (x, 2), (y, 2))
         - _wxy * (om**2 * mu2 - om**2 * rho * Ix * ksx**2 - om**2 * rho * Iy * ksy**2), P(x, y))
_EQ41 = (Bpx * _D(_wxy, (x, 4)) + 2 * Bxy * _D(_wxy, (x, 2), (y, 2)) + Bpy * _D(_wxy, (y, 4)) - Tpx * _D(_wxy, (x, 2))
         - Tpy * _D(_wxy, (y, 2)) - mup * om**2 * _wxy, P(x, y))
_DEFS_39_40 = {Bpx: Bx * (1 + phx), Bpy: By * (1 + phy), Tpx: Nx - Bx * (ksx**2 + kcx**2 * (1 + phx)),
               Tpy: Ny - By * (ksy**2 + kcy**2 * (1 + phy)), mup: mu2 - rho * Ix * ksx**2 - rho * Iy * ksy**2}
_EQ44 = ((Bpx * kmx**4 + Bpy * (m_ * sp.pi / b) ** 4 + Tpx * kmx**2 + Tpy * (m_ * sp.pi / b) ** 2 - mup * om**2 + Km)
         * _s("w_m"), 0)
_EQ44_PRINTED = ((Bpx * kmx**4 + Bpy * (m_ * sp.pi / _s("l_y")) ** 4 + Tpx * kmx**2
                  + Tpy * (m_ * sp.pi / _s("l_y")) ** 2 - mup * om**2 - Km) * _s("w_m"), 0)


def _check_38():
    one_d = (_EQ38[0] - _EQ38[1]).subs({By: 0, Ny: 0, Bxy: 0, Iy: 0}).subs({mu2: mux, Ix: I, phx: Nx / Sx}).subs(
        {ksx: sp.sqrt(om**2 * mux / Sx), kcx: sp.sqrt(om**2 * rho * I / Bx)}).subs(P(x, y), 0)
    eq8 = -Bx * _EQ8[0]  # (8) times -B_x
    waves = {x: -sp.I * k, y: -sp.I * km}
    return sp.simplify(harmonic(one_d, waves) - harmonic(eq8, waves))


def _check_41():
    return sp.simplify((_EQ41[0] - _EQ38[0]).subs(_DEFS_39_40).doit())


def _check_44():
    # (41) with the sidewall's pressure moved to the left, P = -K_m w (erratum P1-eq44-sidewall-sign),
    # w = w_m exp(-i k_mx x) cos(m pi y / b), the twist term B_xy dropped as the text says
    lhs = (_EQ41[0] + Km * _wxy).subs(Bxy, 0)
    return sp.simplify(harmonic(lhs, {x: -sp.I * kmx, y: -sp.I * m_ * sp.pi / b}) * _s("w_m") - _EQ44[0])


def _check_46():
    wm = _s("w_m")
    out = []
    for mm in range(4):  # cos for even m, sin for odd m (Figure 9); the deltas sit on the belt's edges
        shape = sp.cos(mm * sp.pi * y / b) if mm % 2 == 0 else sp.sin(mm * sp.pi * y / b)
        norm = sp.integrate(shape**2, (y, -b / 2, b / 2))
        edges = Ks * wm * (shape.subs(y, b / 2) ** 2 + shape.subs(y, -b / 2) ** 2)
        out.append(sp.simplify(edges / norm - (4 if mm > 0 else 2) * Ks / b * wm))
    return sp.Matrix(out)


def _check_49():
    F0 = _s("F_0")
    out = []
    for mm in (0, 2, 4):
        shape = sp.cos(mm * sp.pi * y / b)
        Pm = sp.integrate(F0 * sp.DiracDelta(x) * sp.DiracDelta(y) * shape, (y, -b / 2, b / 2)) / sp.integrate(
            shape**2, (y, -b / 2, b / 2))
        out.append(sp.simplify(Pm - (1 if mm == 0 else 2) * F0 * sp.DiracDelta(x) / b))
    return sp.Matrix(out)


_kw = sp.Function("k")(om)  # k(omega) of a dispersive wave, for (50)-(53)
_phi_w = _kw * _s("Delta_x")  # (50)


def _check_51():
    cp = _s("c_p")
    phi = (om / cp) * _s("Delta_x")  # non-dispersive: k = omega / c_p
    return sp.simplify(_s("Delta_x") / sp.diff(phi, om) - cp)


def _check_52():
    return sp.simplify(sp.diff(_phi_w, om) - sp.diff(_kw, om) * _s("Delta_x"))


def _check_53():
    return sp.simplify(_s("Delta_x") / sp.diff(_phi_w, om) - 1 / sp.diff(_kw, om))  # d omega/dk = 1/(dk/d omega)


def _check_54():
    kk, dx = _s("k_b"), _s("Delta_x")
    a1, a2 = sp.symbols("A_1 A_2")  # the two transducers of a pair (top and bottom of the belt)
    a3, a4 = a1 * sp.exp(-sp.I * kk * dx), a2 * sp.exp(-sp.I * kk * dx)  # the same wave Delta_x further on
    return sp.simplify((a3 - a4) / (a1 - a2) - sp.exp(-sp.I * kk * dx))  # a phase delay of k Delta_x


_wxt = w(x, t)
_alpha_sum = sp.Sum(_s("alpha_px") * sp.exp(-sp.I * _s("k_p") * x), (_s("p"), 1, 2))
_beta_sum = sp.Sum(_s("beta_px") * sp.exp(-sp.I * _s("k_p") * x), (_s("p"), 1, 2))
_F, _k1, _k2, _kp = _s("F"), _s("k_1"), _s("k_2"), _s("k_p")
_kc2 = kcx**2


def _cos():
    return sp.cos(m_ * sp.pi * y / b)


def _sin():
    return sp.sin(m_ * sp.pi * y / b)


_wm, _wn, _Pm = _s("w_m"), _s("w_n"), _s("P_m")
_even, _odd = (m_, 0, sp.oo), (m_, 1, sp.oo)  # m = 0, 2, 4, ... and m = 1, 3, 5, ...: for dimensions only
_edges = sp.DiracDelta(y - b / 2) + sp.DiracDelta(y + b / 2)
_delta_xy = sp.DiracDelta(x) * sp.DiracDelta(y)

_P1 = []


def _eq(label, where, sides, printed=None, check=None, note=""):
    _P1.append(Equation("P1", label, where, tuple(sides), tuple(printed) if printed else None, check, note))


_eq("(1)", "2.1", (Nx, _s("sigma_bar_x") * h), check=_check_1,
    note="the mean stress times the thickness: the integral of a uniform stress across h")
_eq("(2)", "2.1", (Mf(x), sp.Integral(_s("sigma_x") * z, (z, -h / 2, h / 2)), -Bx * _D(beta(x), x)),
    printed=(Mf(x), sp.Integral(_s("sigma_x") * z, (z, -h / 2, h / 2)), -Bx * _D(w(x), (x, 2))), check=_check_2,
    note="moment of sigma = -E z d(beta)/dx with B_x = E h^3/12; the printed w'' is the Euler-Bernoulli case alpha = 0")
_eq("(3)", "2.1", (_D(Q(x, t), x) + Nx * _D(_wxt, (x, 2)), mux * _D(_wxt, (t, 2))),
    note="vertical equilibrium of the element of Figure 2; checked through (8)")
_eq("(4)", "2.1", (Q(x, t) - _D(Mf(x, t), x), rho * I * _D(beta(x, t), (t, 2))),
    note="rotational equilibrium; with M = -B beta' it is the Timoshenko moment equation rho I beta_tt = B beta'' + Q")
_eq("(5)", "2.1", (_D(w(x), x), alpha(x) + beta(x)), note="kinematics; checked through (8) and (33)")
_eq("(6)", "2.1", (Mf(x), -Bx * _D(beta(x), x)), note="the moment of the bending rotation; checked through (2) and (8)")
_eq("(7)", "2.1", (Q(x), Sx * alpha(x)), note="shear law; checked through (8)")
_eq("text: S_x = G h", "2.1, after (7)", (Sx, _s("G") * h),
    note="shear stiffness per width of a layer of shear modulus G")
_eq("(8)", "2.1", _EQ8, check=_check_8,
    note="(3)-(7) for w = W exp(-ikx): the determinant of tyrewave.derivations equals (8)")
_eq("(9)", "2.1", (_D(Q(x, t), x) + Nx * _D(_wxt, (x, 2)), mux * _D(_wxt, (t, 2)) + Zs * _D(_wxt, t) / b),
    note="(3) with the sidewalls' impedance per length Z_s spread over the width b")
_eq("(10)", "2.1", _EQ10, printed=_EQ10_PRINTED, check=_check_10,
    note="(3)-(7) with the foundation of (9), K = i omega Z_s / b: tyrewave.derivations.foundation_terms")
_eq("text: Phi", "2.1, after (10)", (Phi, Nx / Sx), note="dimensionless")
_eq("text: chi", "2.1, after (10)", (chi, Nx / Bx), note="not dimensionless: m^-2, a wavenumber squared")
_eq("(11)", "2.1", (ktx**2, om**2 * mux / Nx), note="the string's wavenumber; speed (22)")
_eq("(12)", "2.1", (kbx**4, om**2 * mux / Bx), note="the Euler beam's wavenumber; speed (18)")
_eq("(13)", "2.1", (ksx**2, om**2 * mux / Sx), note="the shear beam's wavenumber; speed (19)")
_eq("(14)", "2.1", (kcx**2, om**2 * rho * Ix / Bx), note="the rotational wave's; speed (20)")
_eq("(15)", "2.1", (_s("k_cl"), om * sp.sqrt(rho / _s("E_x"))), check=_check_15,
    note="(14) with B_x = E_x I_x, a homogeneous symmetric section")
_eq("(16)", "2.1", _EQ16, printed=_EQ16_PRINTED, check=_check_16,
    note="(10) with Phi, chi and (11)-(14) substituted")
_eq("(17)", "2.1", _EQ17, printed=_EQ17_PRINTED, check=_check_17,
    note="(16) with d/dx -> -ik, times -1; equal to the package's derived dispersion relation")
_eq("(18)", "2.2", (_s("c_B"), sp.sqrt(om) * (Bx / mux) ** sp.Rational(1, 4)),
    printed=(_s("c_B"), sp.sqrt(om * (Bx / mux) ** sp.Rational(1, 4))),
    check=_speed((om**2 * mux / Bx) ** sp.Rational(1, 4), sp.sqrt(om) * (Bx / mux) ** sp.Rational(1, 4)),
    note="omega / k_bx with (12)")
_eq("(19)", "2.2", (_s("c_sx"), sp.sqrt(Sx / mux)), check=_speed(sp.sqrt(om**2 * mux / Sx), sp.sqrt(Sx / mux)),
    note="omega / k_sx with (13); the untensioned belt's (with N_x the limit is sqrt((S_x + N_x)/mu_x))")
_eq("(20)", "2.2", (_s("c_cx"), sp.sqrt(Bx / (rho * Ix))), printed=(_s("c_cx"), sp.sqrt(Bx / (rho * _s("I'")))),
    check=_speed(sp.sqrt(om**2 * rho * Ix / Bx), sp.sqrt(Bx / (rho * Ix))), note="omega / k_cx with (14)")
_eq("(21)", "2.3", (Nx, _s("P") * _s("R")),
    note="the hoop tension of a thin cylinder: 2 N_x balances P on the diameter 2 R")
_eq("(22)", "2.3", (_s("c_tx"), sp.sqrt(Nx / mux)), check=_speed(sp.sqrt(om**2 * mux / Nx), sp.sqrt(Nx / mux)),
    note="omega / k_tx with (11)")
_eq("(23)", "3", (alpha(x), _alpha_sum), note="the shear angle as two waves; beta_x likewise")
_eq("(23), beta_x", "3", (beta(x), _beta_sum), note="the bending rotation as two waves")
_eq("(24)", "3", (Q(x, t), Sx * alpha(x, t), -Bx * _D(beta(x, t), (x, 2)) + rho * I * _D(beta(x, t), (t, 2))),
    check=_check_24, note="(4) with (6) and (7)")
_eq("(25)", "3", (_s("beta_px") / _s("alpha_px"), Sx / Bx / (_kp**2 - kcx**2)), check=_check_25,
    note="(24) for one wave exp(i omega t - i k_p x)")
_eq("(26)", "3", (_F / 2, -(Q(x) * sp.cos(_s("theta")) + Nx * sp.sin(_s("theta")))),
    note="vertical force balance of the half belt at x = 0 (Figure 7)")
_eq("(27)", "3", (_F / 2, -(Q(x) + Nx * _D(w(x), x))), check=_check_27,
    note="(26) to first order in theta, theta = dw/dx")
_eq("(28)", "3", (beta(x).subs(x, 0), 0), note="symmetry: no bending rotation under the force")
_eq("(29)", "3", (alpha(x).subs(x, 0), -_F / (2 * (Sx + Nx))), check=_shear("alpha"),
    note="(5), (7), (27), (28): tyrewave.derivations.shear_angles")
_eq("(30)", "3", (alpha(x).subs(x, 0), Bx / Sx * sp.Sum(_kp**2 * _s("beta_px"), (_s("p"), 1, 2))), check=_check_30,
    note="(24) at x = 0: the k_cx^2 term vanishes by (28)")
_eq("(31)", "3", (_s("alpha_2x"), -_s("alpha_1x") * (_k2**2 - _kc2) / (_k1**2 - _kc2)), check=_shear("alpha_2"),
    note="(25) and (28) (or (30)): tyrewave.derivations.shear_angles")
_eq("text: alpha_x = alpha_x1 + alpha_x2", "3, after (31)", (alpha(x).subs(x, 0), _s("alpha_1x") + _s("alpha_2x")),
    note="the two waves' shear angles")
_eq("(32)", "3", (_s("alpha_1x"), -_F / (2 * (Sx + Nx)) * (_k1**2 - _kc2) / (_k1**2 - _k2**2)), check=_shear("alpha_1"),
    note="(31) in (29): tyrewave.derivations.shear_angles")
_eq("(33)", "3", (w(x), sp.Sum(-1 / (sp.I * _kp) * (_s("alpha_px") + _s("beta_px")) * sp.exp(-sp.I * _kp * x),
                                (_s("p"), 1, 2))), check=_check_33, note="(5) integrated wave by wave")
_Y34 = (om * _F / (2 * (Sx + Nx) * (_k1**2 - _k2**2))
        * (1 / _k1 * ((_k1**2 - _kc2) + Sx / Bx) * sp.exp(-sp.I * _k1 * x)
           - 1 / _k2 * ((_k2**2 - _kc2) + Sx / Bx) * sp.exp(-sp.I * _k2 * x)))
_eq("(34)", "3", (_D(w(x, t), t), _Y34), check=_check_34,
    note="the line-force problem solved: tyrewave.derivations.line_force_solution")
_eq("(35)", "3", (_D(w(x, t), t) / _F, ktx / (2 * om * mux)),
    printed=(_D(w(x, t), t) / _F, _s("k_rx") / (2 * om * mux)), check=_check_35,
    note="an infinite string under a line force; the printed k_rx is undefined (dimensions pass)")
_eq("(36)", "3", (_D(w(x, t), t) / _F, kbx / (4 * om * mux) * (1 - sp.I)), check=_check_36,
    note="(34) at x = 0 for N = 0, rho I = 0, S -> infinity, k_1 = k_b, k_2 = -i k_b")
_eq("(37)", "3", (_D(w(x, t), t) / _F, ksx / (2 * om * mux)), check=_check_37,
    note="a beam in shear only (a string of tension S_x); with N_x the limit of (34) is 1/(2 sqrt((S_x + N_x) mu_x))")
_eq("(38)", "4", _EQ38, check=_check_38, note="its one-dimensional case is -B_x times (8)")
_eq("(39)", "4", (Tpx, Nx - Bx * (ksx**2 + kcx**2 * (1 + phx))),
    note="definitions; phi_x = N_x/S_x, B'_x = B_x(1 + phi_x)")
_eq("(39), mu'", "4", (mup, mu2 - rho * Ix * ksx**2 - rho * Iy * ksy**2), note="mu'; the text drops its last term")
_eq("(39), B'_x", "4", (Bpx, Bx * (1 + phx)), note="B'_x (B'_y likewise)")
_eq("(40)", "4", (ksy**2, om**2 * mux / Sy), note="(13) across the belt; k_cy, k_by likewise (12), (14)")
_eq("(41)", "4", _EQ41, check=_check_41, note="(38) with (39)-(40)")
_eq("text: k_m = pi m / b", "4, after (41)", (km, m_ * sp.pi / b), note="the cross-belt wavenumber")
_eq("text: w_m = A exp(-i k_mx x) cos(k_m y)", "4, after (41)",
    (w(x, y), _s("A") * sp.exp(-sp.I * kmx * x) * sp.cos(km * y)),
    printed=(w(x, y), _s("A") * sp.exp(-sp.I * km * x) * sp.cos(km * y)), note="the chosen displacement form")
_eq("(42)", "4", (w(x, y), sp.Sum(_wm * _cos() * sp.exp(-sp.I * kmx * x), _even)
                  + sp.Sum(_wm * _sin() * sp.exp(-sp.I * kmx * x), _odd)),
    printed=(w(x, y), sp.Sum(_wn * _cos() * sp.exp(-sp.I * kmx * x), _even)
             + sp.Sum(_wm * _sin() * sp.exp(-sp.I * kmx * x), _odd)),
    note="the edges y = +-b/2 are maxima of cos (even m) and sin (odd m), as the text says")
_eq("(43)", "4", (P(x, y), sp.Sum(_Pm * _cos() * sp.exp(-sp.I * kmx * x), _even)
                  + sp.Sum(_Pm * _sin() * sp.exp(-sp.I * kmx * x), _odd)), note="as (42)")
_eq("(44)", "4", _EQ44, printed=_EQ44_PRINTED, check=_check_44,
    note="(41) for the mode of (42) with the sidewall's pressure -K_m w moved to the left")
_eq("(45)", "4", (P(x, y), -Ks * _edges * w(x, y)),
    printed=(P(x, y), Ks * _edges * sp.Sum(_wm * sp.exp(-sp.I * kmx * x), (m_, 0, 3))),
    note="the sidewalls' pressure on the belt: -K_s w at the two edges")
_eq("(46)", "4", (sp.Integral(_Pm * _cos() ** 2, (y, -b / 2, b / 2)),
                  Ks * sp.Integral(_edges * _wm * _cos() ** 2, (y, -b / 2, b / 2))), check=_check_46,
    note="projected, with the deltas on the belt's edges: P_m = 4 K_s w_m / b (m > 0), 2 K_s w_m / b (m = 0)")
_eq("text: P_m = 4 K_s w_m / b", "4, after (46)", (_Pm, 4 * Ks / b * _wm),
    note="m > 0; 2 K_s / b for m = 0; K_m = P_m / w_m [N/m^3]")
_eq("(47)", "4", (_s("Y_m"), _D(_function("w_m")(x, t), t) / _s("F_0")),
    note="definition; the modal input mobility per width is b Y_m, the unit of (35)")
_eq("(48)", "4", (_s("F_0") * _delta_xy, sp.Sum(_function("P_m")(x) * _cos(), _even)),
    printed=(_s("F_0") / b * _delta_xy, sp.Sum(_Pm * _cos(), _even)),
    note="a point force is the pressure F_0 delta(x) delta(y); the printed delta(x, y) is read as delta(x) delta(y)")
_eq("(49)", "4", (_Pm, 2 * _s("F_0") * sp.DiracDelta(x) / b), printed=(_Pm, 2 * _s("F_0") / b), check=_check_49,
    note="(48) projected on cos(m pi y / b): P_0 = F_0 delta(x)/b, P_m = 2 F_0 delta(x)/b")
_eq("(50)", "5", (_s("phi"), _s("k") * _s("Delta_x")), note="a phase delay over Delta x")
_eq("text: k = omega / c_p", "5, before (51)", (_s("k"), om / _s("c_p")), note="a non-dispersive wave")
_eq("(51)", "5", (_s("c_p"), _s("Delta_omega") / _s("Delta_phi") * _s("Delta_x")),
    check=_check_51, note="the phase slope of (50) with k = omega / c_p")
_eq("(52)", "5", (sp.diff(_phi_w, om), sp.diff(_kw, om) * _s("Delta_x")), check=_check_52, note="(50) differentiated")
_eq("text: c_g = d omega / dk", "5, before (53)", (_s("c_g"), 1 / sp.diff(_kw, om)), note="d omega / dk")
_eq("(53)", "5", (_s("c_g"), _s("Delta_x") / sp.diff(_phi_w, om)), check=_check_53, note="(52) inverted")
_ratio54 = (_s("a_3") - _s("a_4")) / (_s("a_1") - _s("a_2"))
_eq("(54)", "5", (_s("phi"), -sp.arg(_ratio54), _s("k") * _s("Delta_x")),
    printed=(_s("phi"), -sp.arg(_ratio54), _s("k_b") * _s("Delta_x")), check=_check_54,
    note="the ratio of the pairs' differences is exp(-i k Delta_x) under exp(+i omega t): a delay k Delta_x, "
         "for whichever wave turns the section")

_EQUATIONS_P1 = tuple(_P1)

#: The equations of each paper, numbered ones in order with the formulas of the text between them.
EQUATIONS = {"P1": _EQUATIONS_P1}


# --------------------------------------------------------------------------- P2's equations
def _named(expr, paper="P2", **rename):
    """Put the symbols of a :mod:`tyrewave.derivations` result in the audit's, matched by name (or ``rename``)."""
    expr = sp.sympify(expr)
    subs = {}
    for s_ in expr.free_symbols:
        if s_.name in rename:
            subs[s_] = rename[s_.name]
        elif s_.name in UNITS[paper]:
            subs[s_] = symbol(s_.name, paper)
    return expr.xreplace(subs)


def _zero(*residuals):
    """Residuals simplified (exponentials rewritten first), as one number or a column."""
    out = [sp.simplify(sp.simplify(sp.sympify(r)).rewrite(sp.exp)) for r in residuals]
    return out[0] if len(out) == 1 else sp.Matrix(out)


def _build_p2():
    """P2's equations (1)-(66) and the formulas of its text, held and as printed, with their checks."""
    s, fn, D, j = (lambda n: symbol(n, "P2")), (lambda n: _function(n, "P2")), sp.Derivative, sp.I
    sin, cos, sqrt, exp, pi = sp.sin, sp.cos, sp.sqrt, sp.exp, sp.pi
    th, th0, ls, b, bp, P, R = (s(n) for n in ("theta", "theta_0", "l_s", "b", "b_p", "P", "R"))
    Ny, ms, mus, Bs, om, t, y = (s(n) for n in ("N_y", "m_s", "mu_s", "B_s", "omega", "t", "y"))
    F, FT, Q, M, C, w, ws, u = (s(n) for n in ("F", "F_T", "Q", "M", "C", "w", "w_s", "u"))
    KT, Ks, Kb, KQ, KQT, KN, KNT = (s(n) for n in ("K_T", "K_s", "K_b", "K_Q", "K_QT", "K_N", "K_NT"))
    Es, rhos, ts, kL, kt, kb, kx = (s(n) for n in ("E_s", "rho_s", "t_s", "k_L", "k_t", "k_b", "k_x"))
    k, k1, k2, ke, kty, kby, chi = (s(n) for n in ("k", "k_1", "k_2", "k_e", "k_ty", "k_by", "chi_y"))
    al, alt, alL, A, B, r = (s(n) for n in ("alpha", "alpha_t", "alpha_L", "A", "B", "r"))
    kpt, za = s("k'_t"), s("zeta_s")
    W = fn("w")
    wdd = D(W(t), (t, 2))
    dth = s("delta_theta")
    out = []

    def eq(label, where, sides, printed=None, check=None, note=""):
        out.append(Equation("P2", label, where, tuple(sides), tuple(printed) if printed else None, check, note))

    # ---- section 2: the arc below its ring frequency
    eq("text: R = l_s / (2 theta)", "2, before (1)", (R, ls / (2 * th)),
       note="the radius of an arc of length l_s and half-angle theta")
    eq("(1)", "2", (F, 2 * Ny * cos(th) - P * b + ms * wdd),
       note="vertical equilibrium of the belt (Figure 2): both sidewalls' tension, the pressure on the width b, "
            "the modal mass")
    eq("(2)", "2", (2 * sin(th) * (P * R - Ny), ms * D(fn("w_s")(t), (t, 2))),
       printed=(2 * sin(th) * (P * R - Ny), ms * D(fn("w_s")(t), t)),
       note="horizontal equilibrium of one arc: the pressure on its chord against its tension and the bulge's inertia")
    eq("text: m_s = mu_s l_s / 2", "2, after (2)", (ms, mus * ls / 2),
       note="'approximately the mass/2' of one sidewall (tyrewave.parameters.Sidewall.modal_mass)")
    h3, h4 = ls * sin(th) / th, ls * (1 - cos(th)) / (2 * th)
    Rth = ls / (2 * th)
    eq("(3)", "2", (s("w_hat"), h3), check=lambda: sp.simplify(2 * Rth * sin(th) - h3), note="the chord 2 R sin theta")
    eq("(4)", "2", (s("w_hat_s"), h4), check=lambda: sp.simplify(Rth * (1 - cos(th)) - h4),
       note="the sagitta R (1 - cos theta)")
    eq("(5)", "2", (w, D(fn("w_hat")(th), th) * dth), note="(3) perturbed")
    eq("(5), w_s", "2", (ws, D(fn("w_hat_s")(th), th) * dth), note="(4) perturbed")
    ratio6 = (th * sin(th) - 1 + cos(th)) / (2 * (th * cos(th) - sin(th)))
    eq("(6)", "2", (ws / w, ratio6), printed=(ws / w, th / 2 * (th * cos(th) + sin(th)) / (th * cos(th) - sin(th))),
       check=lambda: sp.simplify(_named(_derivations.sidewall_displacement_ratio()[0]) - ratio6),
       note="(4) over (3), both differentiated as (5) says: tyrewave.derivations.sidewall_displacement_ratio")
    eq("(7)", "2", (sin(th), th - th**3 / 6), check=lambda: sp.series(sin(th), th, 0, 4).removeO() - (th - th**3 / 6),
       note="Taylor series to third order")
    eq("(7), cos", "2", (cos(th), 1 - th**2 / 2),
       check=lambda: sp.series(cos(th), th, 0, 3).removeO() - (1 - th**2 / 2),
       note="Taylor series to second order")
    def forces():
        return _derivations.sidewall_forces()
    ratio8 = -(3 / th - th) / 4
    eq("(8)", "2", (ws / w, ratio8), printed=(ws / w, -3 / th + th),
       check=lambda: sp.simplify(_named(forces()["ratio_8"]) - ratio8),
       note="(6) with the truncations (7); the printed (8) is the printed (6) so truncated")
    N9 = P * ls / (2 * th) + ms * wdd / (2 * sin(th)) * (3 / th - th) / 4
    eq("(9)", "2", (Ny, N9), printed=(Ny, P * ls / (2 * th) + ms * wdd / (2 * sin(th)) * (3 / th - th)),
       check=lambda: sp.simplify(_named(forces()["tension_9"], a=wdd) - N9), note="(2) solved for N_y with (8)")
    F10 = cos(th) / th * (P * ls + 3 * ms * wdd / (4 * sin(th)) * (1 - th**2 / 3)) - P * b + ms * wdd
    eq("(10)", "2", (F, FT, F10),
       printed=(F, FT, cos(th) / th * (P * ls + 3 * ms * wdd / sin(th) * (1 - th**2 / 3)) - P * b + ms * wdd),
       check=lambda: sp.simplify(_named(forces()["force_10"], a=wdd) - F10),
       note="(9) in (1); the printed (10) is (1) with the printed (9): tyrewave.derivations.sidewall_forces")
    F11 = P * (ls * cos(th) / th - b)
    eq("(11)", "2.1", (F, F11), check=lambda: sp.simplify(F10.subs(wdd, 0) - F11), note="(10) static")
    eq("(12)", "2.1", (th0 / cos(th0), ls / b),
       check=lambda: sp.simplify(sp.solve(F11.subs(th, th0), ls)[0] / b - th0 / cos(th0)),
       note="(11) with F = 0")
    V13 = b * ls * (sin(th) / th + ls / b * (1 / (2 * th)) * (1 - sin(2 * th) / (2 * th)))
    eq("(13)", "2.2", (s("V"), V13), check=lambda: sp.simplify(b * h3 + 2 * Rth**2 / 2 * (2 * th - sin(2 * th)) - V13),
       note="the rectangle b times the height (3) and the two circular segments R^2 (2 theta - sin 2 theta) / 2")
    dV14 = b * ls / th**2 * (th * cos(th) - sin(th)) * (1 - ls * cos(th) / (b * th))
    eq("(14)", "2.2", (D(fn("V")(th), th), dV14), check=lambda: sp.simplify(sp.diff(V13, th) - dV14),
       note="(13) differentiated; zero at (12)")
    eq("(15)", "2.3", (KT, sp.Rational(1, 2) * D(fn("F")(th), th) / D(fn("w_hat")(th), th)),
       note="definition: one sidewall carries half of F")
    dF16, dh16 = -P * ls / (2 * th) * (sin(th) + cos(th) / th), ls / th * (cos(th) - sin(th) / th)
    eq("(16)", "2.3", (sp.Rational(1, 2) * D(fn("F")(th), th), dF16),
       printed=(sp.Rational(1, 2) * D(fn("F")(th), th), -P * ls / (2 * th) * (sin(th) * cos(th) / th)),
       check=lambda: sp.simplify(sp.diff(F11, th) / 2 - dF16), note="half of (11) differentiated")
    eq("(16), d w_hat / d theta", "2.3", (D(fn("w_hat")(th), th), dh16),
       printed=(D(fn("w_hat")(th), th), 1 / th * (cos(th) - sin(th) / th)),
       check=lambda: sp.simplify(sp.diff(h3, th) - dh16), note="(3) differentiated")
    K17 = -P / 2 * (th * sin(th) + cos(th)) / (th * cos(th) - sin(th))
    def stiff():
        return _derivations.sidewall_tension_stiffness()
    eq("(17)", "2.3", (KT, K17), check=lambda: sp.simplify(_named(stiff()["derived"]) - K17),
       note="(16) in (15): tyrewave.derivations.sidewall_tension_stiffness")
    K18 = P / (4 * th**3) * (6 + 3 * th**2 - th**4)
    eq("(18)", "2.3", (KT, K18), check=lambda: sp.simplify(_named(stiff()["small_angle"]) - K18),
       note="(17) with the truncations (7), exactly")
    eq("(19)", "2.3", (F / (P * b), ls * cos(th) / (b * th) - 1),
       check=lambda: sp.simplify(F11 / (P * b) - (ls * cos(th) / (b * th) - 1)),
       note="(11) over P b")
    K20 = 3 * P / 2 * (b / ls) ** 3
    eq("(20)", "2.3", (KT, K20), check=lambda: sp.simplify(sp.limit(th**3 * K18, th, 0) / (ls / b) ** 3 - K20),
       note="the leading term of (18) at theta_0 = l_s / b, the small-angle root of (12)")
    eq("(21)", "2.3", (KT, P * pi / 4), check=lambda: sp.simplify(K17.subs(th, pi / 2) - P * pi / 4),
       note="(17) at pi/2")
    M22 = F * R * (cos(th) - cos(th0))
    eq("(22)", "2.4", (M, M22), note="the moment of the chord force F about a point of the pinned arc (Figure 6)")
    eq("(23)", "2.4", (C, sp.Integral(M**2 / (2 * Bs) * R, (th, -th0, th0))),
       note="complementary energy, ds = R d theta")
    eq("text: w = dC/dF", "2.4, before (24)", (w, D(fn("C")(F), F)), note="Engesser-Castigliano")
    Mf = fn("M")(F)

    def check_24():
        C_ = sp.integrate(M22**2 / (2 * Bs) * R, (th, -th0, th0))
        return sp.simplify(sp.diff(C_, F) - R / Bs * sp.integrate(M22 * sp.diff(M22, F), (th, -th0, th0)))
    eq("(24)", "2.4", (w, R / Bs * sp.Integral(Mf * D(Mf, F), (th, -th0, th0))), check=check_24,
       note="(23) differentiated under the integral")
    eq("text: K_b = F / w", "2.4, before (25)", (Kb, F / w), note="definition")
    def bend():
        return _derivations.sidewall_arc_bending()
    K25 = 16 * Bs / ls**3 * th0**3 / (4 * th0 + 2 * th0 * cos(2 * th0) - 3 * sin(2 * th0))
    eq("(25)", "2.4", (Kb, K25), check=lambda: sp.simplify(_named(bend()["derived"]).subs(th, th0) - K25),
       note="(22) in (24), integrated, with R = l_s / (2 theta_0): tyrewave.derivations.sidewall_arc_bending")
    eq("(26)", "2.4", (Kb, 30 * Bs / (th0**2 * ls**3)), printed=(Kb, 32 * Bs / (th0**2 * ls**3)),
       check=lambda: sp.simplify(_named(bend()["series"]).subs(th, th0) - 30 * Bs / (th0**2 * ls**3)),
       note="the leading term of the series of (25); the truncations (7) do not reach the order it needs")
    m27 = ms * (sp.Rational(3, 5) / th0**2 + sp.Rational(61, 175))
    K27 = 30 * Bs / (ls**3 * th0**2) + K18.subs(th, th0) - om**2 * m27

    def check_27():
        mass = _named(sp.series(_derivations.sidewall_dynamic_mass()["derived"], th, 0, 1).removeO())
        return _zero(mass.subs(th, th0) - m27.subs(ms, mus * ls / 2),
                     _named(bend()["series"]).subs(th, th0) - 30 * Bs / (th0**2 * ls**3))
    eq("(27)", "2.4", (Ks, K27),
       printed=(Ks, 32 * Bs / (ls**3 * th0**2) + K18.subs(th, th0)
                - 3 * w**2 * ms / th0**2 * (6 - 5 * th0**2 + th0**4) / (6 - th0**2) - om**2 * ms),
       check=check_27, note="(26), (18) and one sidewall's kinetic-energy mass to theta^0 "
                            "(tyrewave.derivations.sidewall_dynamic_mass), m_s = mu_s l_s / 2")
    eq("(28)", "2.4", (s("f_r"), 1 / (2 * pi * R) * sqrt(Es / rhos), th0 / (pi * ls) * sqrt(Es / rhos)),
       check=lambda: sp.simplify((1 / (2 * pi * R)).subs(R, ls / (2 * th0)) - th0 / (pi * ls)),
       note="one longitudinal wavelength round a ring of the arc's radius; R = l_s / (2 theta_0)")

    # ---- section 3: the straightened sidewall
    Q1, Q2, N1, N2 = (s(n) for n in ("Q_1", "Q_2", "N_1", "N_2"))
    eq("(29)", "3", (F, Q1 * sin(th) + N1 * cos(th)), note="the belt's radial force split across and along the strip")
    eq("(30)", "3", (w, ws * sin(th) + u * cos(th)), note="the radial displacement from the strip's two")
    eq("(31)", "3", (0, ws * cos(th) - u * sin(th)), note="no axial motion of the belt edge")
    eq("(32)", "3", (FT, -Q2 * sin(th) + N2 * cos(th)),
       note="the sign of Q_2 against N_2 is fixed only at (35), where (53) gives K_QT: see (35)")
    eq("(33)", "3", (Q1, KQ * ws), note="definitions, with no motion at the base")
    eq("(33), Q_2", "3", (Q2, KQT * ws), note="")
    eq("(33), N_1", "3", (N1, KN * u), note="")
    eq("(33), N_2", "3", (N2, KNT * u), note="")
    def paths():
        return _derivations.straight_sidewall_paths()
    eq("(34)", "3", (F / w, KQ * sin(th)**2 + KN * cos(th)**2),
       check=lambda: sp.simplify(_named(paths()["input"]) - (KQ * sin(th)**2 + KN * cos(th)**2)),
       note="(29)-(33): tyrewave.derivations.straight_sidewall_paths")
    T35 = -(KQT * sin(th0)**2 + KNT * cos(th0)**2)
    eq("(35)", "3", (FT / w, T35), printed=(FT / w, -KQT * sin(th0)**2 + KNT * cos(th0)**2),
       check=lambda: sp.simplify(_named(paths()["transfer"]).subs(th, th0) - T35),
       note="(30)-(33) with K_QT and K_NT both the force the hub puts in (the convention of (36) and (53))")
    Za = ts * sqrt(Es * rhos)
    kL_ = om * sqrt(rhos / Es)
    alpha36 = exp(-2 * j * kL_ * ls)

    def check_36(key, formula):
        def check():
            L = _derivations.line_strip()
            S = L["symbols"]
            field = L[key].subs({S["T"]: Es * ts, S["kp"]: kL_, S["l"]: ls})
            return _zero(field - j * om * formula.subs(al, alpha36))
        return check
    eq("(36)", "3.1", (s("Z_N"), s("Z_a") * (1 + al) / (1 - al)), check=check_36("input", Za * (1 + al) / (1 - al)),
       note="the rod E_s t_s held at the hub: i omega Z_N is the field's edge stiffness "
            "(tyrewave.derivations.line_strip)")
    eq("(36), Z_NT", "3.1", (s("Z_NT"), -s("Z_a") * 2 * sqrt(al) / (1 - al)),
       check=check_36("transfer", -Za * 2 * exp(-j * kL_ * ls) / (1 - alpha36)),
       note="the force the hub puts in, over i omega and the belt's displacement")
    eq("text: Z_a = t_s sqrt(E_s rho_s)", "3.1, after (36)", (s("Z_a"), Za),
       note="the characteristic impedance per length")
    eq("text: alpha = exp(-2 i k_L l_s)", "3.1, after (36)", (al, exp(-2 * j * kL * ls)),
       printed=(al, exp(-2 * j * kL * s("l"))), note="a wave there and back along the sidewall")
    eq("text: k_L = omega (rho_s / E_s)^(1/2)", "3.1, after (36)", (kL, kL_), note="the longitudinal wavenumber")
    Wy = W(y)
    lhs37 = -D(Wy, (y, 4)) + chi * D(Wy, (y, 2)) + kby**4 * Wy

    def check_37():
        eps = sp.Symbol("epsilon", positive=True)
        p1 = _EQ8[0].subs(rho, 0).subs(Sx, 1 / eps).subs(eps, 0)  # P1 (8): rho I -> 0, S_x -> infinity
        p1 = p1.subs({Bx: Bs, Nx: Ny, mux: mus}).subs(x, y)
        return sp.simplify(p1 - lhs37.subs({chi: Ny / Bs, kby: (om**2 * mus / Bs) ** sp.Rational(1, 4)}))
    eq("(37)", "3.2", (lhs37, 0), check=check_37,
       note="P1 (8) with rho I -> 0, S_x -> infinity and x -> y, B_x -> B_s, N_x -> N_y, mu_x -> mu_s")
    eq("(38)", "3.2", (chi, Ny / Bs), note="definition")
    eq("(38), k_by", "3.2", (kby**4, om**2 * mus / Bs), note="the sidewall's bending wavenumber")
    lhs39 = k**4 + chi * k**2 - kby**4
    eq("(39)", "3.2", (lhs39, 0), check=lambda: sp.simplify(-harmonic(lhs37, {y: -j * k}, "P2") - lhs39),
       note="(37) with w e^{-iky}: d/dy -> -ik, times -1")
    root = sqrt(chi**2 / 4 + kby**4)
    K2 = sp.Symbol("K2")
    def on_root(rt):
        return sp.simplify(lhs39.subs(k, sqrt(K2)).subs(K2, rt))
    eq("(40)", "3.2", (k1**2, -chi / 2 + root), check=lambda: on_root(-chi / 2 + root),
       note="the root of (39) in k^2 with +")
    eq("(40), k_2", "3.2", (k2**2, -chi / 2 - root), check=lambda: on_root(-chi / 2 - root), note="with -")
    eq("text: chi_y^2 >> 4 k_by^4", "3.2, before (41)", (chi**2, 4 * kby**4), note="tension dominates")

    def strip_limits(k_sq, which, *limits):
        """Limits of approximation / exact root of (40), tension (r -> 0) or bending (r -> oo), minus 1."""
        def check():
            sd = _derivations.strip_dispersion()
            kb_d = sd["symbols"]["kb"]
            e = sp.sympify(k_sq).subs(om, kby**2 * sqrt(Bs / mus)).subs(Ny, chi * Bs).subs(kty, kby**2 / sqrt(chi))
            e = _named(e).subs(kby, kb_d)
            rr = sp.Symbol("r", positive=True)
            ratio = sp.simplify((e / sd["roots"][which]).subs(chi, kb_d**2 / rr))
            res = [sp.limit(ratio, rr, lim) - 1 for lim in limits]
            return res[0] if len(res) == 1 else sp.Matrix(res)
        return check
    kty_ = om * sqrt(mus / Ny)
    eq("(41a)", "3.2", (k1, kty, kty_), check=strip_limits(kty_**2, 0, 0),
       note="the travelling root of (40) where tension dominates (tyrewave.derivations.strip_dispersion)")
    eq("(41b)", "3.2", (k2, -j * sqrt(chi)), check=strip_limits(-chi, 1, 0), note="the evanescent root there")
    kby_ = sqrt(om) * (mus / Bs) ** sp.Rational(1, 4)
    eq("(42a)", "3.2", (k1, kby, kby_), printed=(k1, kby, sqrt(om) * (mus / s("B_y")) ** sp.Rational(1, 4)),
       check=strip_limits(kby_**2, 0, sp.oo), note="the travelling root where bending dominates")
    eq("(42b)", "3.2", (k2, -j * kby), check=strip_limits(-kby**2, 1, sp.oo), note="the evanescent root there")
    eq("(43a)", "3.2", (k1**2, kty**2 * kby**2 / (kty**2 + kby**2)),
       check=strip_limits(kty**2 * kby**2 / (kty**2 + kby**2), 0, 0, sp.oo), note="tends to (41a) and (42a)")
    eq("(43b)", "3.2", (k2**2, -(chi + kby**2)), printed=(k2**2, -chi * kby**2 / (chi + kby**2)),
       check=strip_limits(-(chi + kby**2), 1, 0, sp.oo), note="tends to (41b) and (42b); the printed one to neither")
    w44 = A * exp(-j * k1 * y) + r * al * A * exp(j * k1 * y) + B * exp(-ke * y)
    eq("(44)", "3.2", (Wy, w44), printed=(Wy, A * exp(-j * k1 * y) + r * al * A * exp(-j * k1 * y) + B * exp(-ke * y)),
       check=lambda: sp.simplify((w44 - B * exp(-ke * y)).subs({r: -1, al: exp(-2 * j * k1 * ls)}).subs(y, ls)),
       note="the travelling part vanishes at the pinned hub y = l_s (r = -1)")
    eq("text: k_e = |k_2|", "3.2, after (44)", (ke, sp.Abs(k2)), note="")
    eq("text: alpha = exp(-2 i k_1 l_s)", "3.2, after (44)", (al, exp(-2 * j * k1 * ls)), note="")
    w45 = A * (exp(-j * k1 * y) - al * exp(j * k1 * y)) + B * exp(-ke * y)
    eq("(45)", "3.2", (Wy, w45), check=lambda: sp.simplify(w44.subs(r, -1) - w45), note="(44) with r = -1")
    eq("(46)", "3.2", (0, -Bs * D(Wy, (y, 2)).subs(y, 0)), note="no moment at the pinned belt edge")
    r47 = (k1 / ke) ** 2 * (1 - al)
    eq("(47)", "3.2", (B / A, r47),
       check=lambda: sp.simplify(sp.solve(sp.diff(w45, y, 2).subs(y, 0), B)[0] / A - r47), note="(45) in (46)")
    eq("(48)", "3.2", (F, -(Q + Ny * D(Wy, y)).subs(y, 0)), printed=(F, (Q + Ny * D(Wy, y)).subs(y, 0)),
       note="the force that holds the edge, P1 (27)'s sign (for one end, F not F/2)")
    eq("(49)", "3.2", (Q, -Bs * D(Wy, (y, 3))),
       check=lambda: sp.simplify(sp.diff(-Bs * sp.diff(Wy, y, 2), y) - (-Bs * D(Wy, (y, 3))).doit()),
       note="P1 (4) and (6) without rotary inertia, beta = dw/dy (S -> infinity): Q = dM/dy")
    def strip():
        return _derivations.pinned_strip()

    def to_strip(expr):
        """The audit's symbols in tyrewave.derivations.pinned_strip's: e^{-i k_1 l_s} = h, alpha = h^2."""
        S = strip()["symbols"]
        e = sp.sympify(expr).xreplace({exp(-j * k1 * ls): S["h"], exp(j * k1 * ls): 1 / S["h"], sqrt(al): S["h"]})
        e = e.xreplace({al: S["h"]**2})
        return e.xreplace({k1: S["k1"], ke: S["ke"], Bs: S["Bs"], chi: S["chi"], kb: S["kb"]})
    K50 = Bs * k1 * ke * (j * ke * (1 + al) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - al))
                          - k1 * (ke**2 - chi) / (ke**2 + k1**2))
    eq("(50)", "3.2", (KQ, K50),
       printed=(KQ, Bs * k1 * ke * (j * ke * (1 + al) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - al))
                                    - k1 * (ke**2 + s("chi")) / (ke**2 + k1**2))),
       check=lambda: sp.simplify(strip()["K_Q"] - to_strip(K50)),
       note="(45)-(49) at y = 0 over w(0): tyrewave.derivations.pinned_strip")
    F51 = Bs * A * (j * k1 * (exp(-j * k1 * ls) + al * exp(j * k1 * ls)) * (k1**2 + chi))
    eq("(51)", "3.2", (fn("F")(ls), F51), printed=(fn("F")(1), F51),
       check=lambda: sp.simplify(strip()["force_at_hub"] - to_strip(F51)),
       note="-(Q + N_y w') at y = l_s from the travelling part of (45): P1 (27)'s sign, not (48)'s")
    eq("(52)", "3.2", (W(0), A * (1 - al + B / A)), check=lambda: sp.simplify(w45.subs(y, 0) - A * (1 - al + B / A)),
       note="(45) at y = 0")
    K53 = -2 * Bs * j * k1 * ke**2 * exp(-j * k1 * ls) * (k1**2 + chi) / ((1 - al) * (ke**2 + k1**2))
    eq("(53)", "3.2", (KQT, K53), check=lambda: sp.simplify(strip()["K_QT"] - to_strip(K53)),
       note="minus (51) over (52) with (47): the force the hub puts in")

    def check_54():
        S = strip()["symbols"]
        h = S["h"]
        lim = sp.limit(sp.simplify(strip()["K_QT"].subs(strip()["exact"])
                                   / (-j * S["Bs"] * S["ke"]**2 * S["k1"] * 2 * h / (1 - h**2))), S["ke"], sp.oo)
        return sp.Matrix([strip()["tension_limit"] - 1, lim - 1,
                          sp.simplify((j * Ny * kt - j * om**2 * mus / kt).subs(Ny, om**2 * mus / kt**2))])
    eq("(54)", "3.2", (KQ, j * om**2 * mus / kt * (1 + al) / (1 - al)), check=check_54,
       note="(50) and (53) as k_e -> infinity with chi_y = k_e^2 - k_1^2 (exact), N_y = B_s chi_y, "
            "N_y k_t^2 = omega^2 mu_s")
    eq("(54), K_QT", "3.2", (KQT, -j * om**2 * mus / kt * 2 * sqrt(al) / (1 - al)), note="checked with (54)")
    K55 = j * om**2 * mus / (2 * kb) * ((1 + al) / (1 - al) + j)
    K55T = -j * om**2 * mus / (2 * kb) * 2 * sqrt(al) / (1 - al)

    def check_55(which):
        def check():
            S = strip()["symbols"]
            if which == "input":
                derived = strip()["bending_K_Q"]
                held = K55
            else:
                derived = strip()["K_QT"].subs({S["chi"]: 0}).subs({S["k1"]: S["kb"], S["ke"]: S["kb"]})
                held = K55T
            return sp.simplify(derived - to_strip(held.subs(mus, Bs * kb**4 / om**2)))
        return check
    eq("(55)", "3.2", (KQ, K55), printed=(KQ, j * om**2 * mus / kb * ((1 + al) / (1 - al) + j)),
       check=check_55("input"),
       note="(50) at k_1 = k_e = k_b, chi_y = 0, omega^2 mu_s = B_s k_b^4")
    eq("(55), K_QT", "3.2", (KQT, K55T), printed=(KQT, -j * om**2 * mus / kb * 2 * sqrt(al) / (1 - al)),
       check=check_55("transfer"), note="(53) there")
    om56 = Ny / sqrt(Bs * mus)
    eq("(56)", "3.2", (om, om56),
       check=lambda: sp.simplify(sp.solve(sp.Eq(om**2 * mus / Ny, om * sqrt(mus / Bs)), om)[0] - om56),
       note="k_t = k_b: omega^2 mu_s / N_y = omega (mu_s / B_s)^(1/2)")
    eq("(56), N_y", "3.2", (Ny, P * ls / (2 * th0)),
       check=lambda: sp.simplify((P * R).subs(R, ls / (2 * th0)) - P * ls / (2 * th0)),
       note="(2) static at theta_0: N_y = P R")
    alt_, alL_ = exp(-2 * j * kt * ls), exp(-2 * j * kL * ls)
    K57 = j * om**2 * mus * ((1 + alt) / (1 - alt) * sin(th0)**2 / kt + (1 + alL) / (1 - alL) * cos(th0)**2 / kL)

    def check_57():
        KQ54 = j * om**2 * mus / kt * (1 + alt) / (1 - alt)
        KN36 = j * om * Za * (1 + alL) / (1 - alL)
        return sp.simplify((KQ54 * sin(th0)**2 + KN36 * cos(th0)**2 - K57).subs({mus: rhos * ts, kL: kL_}))
    eq("(57)", "3.2", (Ks, K57), printed=(Ks, K57.subs(mus, za)), check=check_57,
       note="(34) with (54) and i omega Z_N of (36), mu_s = rho_s t_s: normal incidence, k_x = 0")
    eq("(57), alpha_t", "3.2", (alt, alt_), note="")
    eq("(57), alpha_L", "3.2", (alL, alL_), note="")
    K58 = 2 * j * om**2 * mus * (sqrt(alt) / (1 - alt) * sin(th0)**2 / kt + sqrt(alL) / (1 - alL) * cos(th0)**2 / kL)

    def check_58():
        KQT54 = -j * om**2 * mus / kt * 2 * sqrt(alt) / (1 - alt)
        KNT36 = j * om * (-Za * 2 * sqrt(alL) / (1 - alL))
        return sp.simplify((-(KQT54 * sin(th0)**2 + KNT36 * cos(th0)**2) - K58).subs({mus: rhos * ts, kL: kL_}))
    eq("(58)", "3.2", (KT, K58),
       printed=(KT, 2 * j * om**2 * za * (sqrt(alt) / (1 - alt) * sin(th0)**2 / kt
                                          - sqrt(alL) / (1 - alL) * cos(th0)**2 / kL)),
       check=check_58, note="(35) held with (54) and i omega Z_NT of (36)")
    eq("(58), condition", "3.2", (om, s("c_L") * kx), printed=(om, s("c_L") / k),
       note="the longitudinal wave crosses the sidewall while k_x < k_L; (62) takes over for k_L < k_x")
    kp_ = s("k'")

    def check_59():
        K_ = sp.Symbol("K_")
        kp2 = sp.solve(sp.Eq(Ny * (K_ + kx**2), mus * om**2), K_)[0]
        return sp.simplify(kp2.subs(mus, Ny * k**2 / om**2) - (k**2 - kx**2))
    eq("(59)", "3", (kp_, sqrt(k**2 - kx**2)), check=check_59,
       note="a membrane of tension N_y carrying exp(-i k_x x - i k' y): N_y (k'^2 + k_x^2) = mu_s omega^2")
    eq("text: c_T = sqrt(P l_s / (2 theta_0 mu_s))", "3, after (59)", (s("c_T"), sqrt(P * ls / (2 * th0 * mus))),
       check=lambda: sp.simplify(sqrt(Ny / mus).subs(Ny, P * ls / (2 * th0)) - sqrt(P * ls / (2 * th0 * mus))),
       note="sqrt(N_y / mu_s) with (56)")
    eq("(60)", "3", (kpt, sqrt(kt**2 - kx**2)),
       check=lambda: sp.simplify(sqrt(k**2 - kx**2).subs(k, kt) - sqrt(kt**2 - kx**2)),
       note="(59) for the tension wave")
    kpL = -j * sqrt(kx**2 - kL**2)
    eq("(61)", "3", (s("k'_L"), -j * ke, kpL), printed=(s("k'_L"), -j * ke, -j * sqrt(kx**2 - kt**2)),
       check=lambda: sp.simplify(kpL**2 - (kL**2 - kx**2)),
       note="(59) for the longitudinal wave where k_x > k_L, Im k' < 0")
    K62 = j * Ny * kpt * (1 + alt) / (1 - alt) * sin(th0)**2 + Es * ts * ke * (1 + alL) / (1 - alL) * cos(th0)**2

    def check_62():
        L = _derivations.line_strip()
        S = L["symbols"]
        ev = L["input_formula"].subs(S["kp"], -j * S["ke"])
        a_ = exp(-2 * S["ke"] * S["l"])
        Kt = j * Ny * kpt * (1 + alt) / (1 - alt)
        KL = Es * ts * ke * (1 + alL) / (1 - alL)
        return _zero(L["input"] - L["input_formula"], ev - S["T"] * S["ke"] * (1 + a_) / (1 - a_),
                     Kt * sin(th0)**2 + KL * cos(th0)**2 - K62)
    eq("(62)", "3", (Ks, K62),
       printed=(Ks, j * om**2 * mus / kpt * (1 + alt) / (1 - alt) * sin(th0)**2
                - s("omega_2") * mus / ke * (1 + alL) / (1 - alL) * cos(th0)**2),
       check=check_62, note="(34) with the strip's edge stiffness i T k' (1 + alpha)/(1 - alpha) "
                            "(erratum P2-eq57-oblique), T = N_y, k' = k'_t and T = E_s t_s, k' = -i k_e")
    eq("(62), alpha_t", "3", (alt, exp(-2 * j * kpt * ls)), printed=(alt, exp(-2 * j * kpt * s("l"))), note="")
    eq("(62), alpha_L", "3", (alL, exp(-2 * ke * ls)), printed=(alL, exp(-2 * ke * s("l"))), note="exp(-2 i k'_L l_s)")
    K63 = (j * Ny * kpt * 2 * sqrt(alt) / (1 - alt) * sin(th0)**2
           + Es * ts * ke * 2 * sqrt(alL) / (1 - alL) * cos(th0)**2)

    def check_63():
        L = _derivations.line_strip()
        S = L["symbols"]
        ev = L["transfer_formula"].subs(S["kp"], -j * S["ke"])
        KQT_ = -j * Ny * kpt * 2 * sqrt(alt) / (1 - alt)
        KNT_ = -Es * ts * ke * 2 * sqrt(alL) / (1 - alL)
        return _zero(L["transfer"] - L["transfer_formula"],
                     ev + S["T"] * S["ke"] * 2 * exp(-S["ke"] * S["l"]) / (1 - exp(-2 * S["ke"] * S["l"])),
                     -(KQT_ * sin(th0)**2 + KNT_ * cos(th0)**2) - K63)
    eq("(63)", "3", (KT, K63),
       printed=(KT, -2 * om**2 * za * (j * sqrt(alt) / (1 - alt) * sin(th0)**2 / kt
                                       + sqrt(alL) * cos(th0)**2 / (1 - alL * ke))),
       check=check_63, note="(35) held with the strip's transfer -i T k' 2 alpha^(1/2)/(1 - alpha), as (62)")

    # ---- sections 4 and 5
    mux_ = s("mu_x")
    f64 = 1 / (2 * pi) * sqrt(2 * Ks / (b * mux_))

    def check_64():
        d = _derivations.symbols()
        Kp = sp.Symbol("K_s", positive=True)
        const = _derivations.foundation_cut_on()["constant"]
        at = const.subs(d["K"], 2 * Kp / d["b"]).subs(d["omega"], 2 * pi * f64.subs({Ks: Kp, mux_: d["mu"], b: d["b"]}))
        return sp.simplify(at)
    eq("(64)", "4", (s("f"), f64), printed=(s("f"), 1 / (2 * pi) * sqrt(2 * Ks / (b * mus))), check=check_64,
       note="the k = 0 root of the belt on the foundation K = 2 K_s / b (tyrewave.derivations.foundation_cut_on)")
    eq("(65)", "5.2", (2 * bp * KT, s("F_Tp") / s("w_1")), printed=(2 * b * KT, FT / s("w_1")),
       note="both sidewalls under a pad of diameter b_p; F_T here is the force [N] they pass to the hub")
    Mh = s("M_hub")
    r66 = 2 * bp * KT / (2 * bp * Ks - om**2 * Mh)

    def check_66():
        w1, w4 = sp.symbols("w_1 w_4")
        w4_ = sp.solve(sp.Eq(-om**2 * Mh * w4, 2 * bp * KT * w1 - 2 * bp * Ks * w4), w4)[0]
        return sp.simplify(w4_ / w1 - r66)
    eq("(66)", "5.2", (s("a_4") / s("a_1"), r66), printed=(s("a_4") / s("a_1"), KT / (Ks - om**2 * Mh)), check=check_66,
       note="the hub mass M on the two-port of the sidewalls under the pad, driven by the pad's displacement")
    eq("text: wheel hop 2 b_p K_s = omega^2 M", "5.2, after (66)", (2 * bp * Ks, om**2 * Mh),
       printed=(Ks, om**2 * Mh), note="the denominator of (66) vanishes")
    return tuple(out)


_EQUATIONS_P2 = _build_p2()
EQUATIONS["P2"] = _EQUATIONS_P2


# --------------------------------------------------------------------------- P1's nomenclature (Appendix A)
#: The paper's own nomenclature: (symbol as printed, meaning as printed, the symbol of UNITS it names).
APPENDIX = {
    "P1": (
        ("B_x", "bending stiffness/width of the belt ( = B_x(1 + i eta_1))", "B_x"),
        ("S_x", "shear stiffness/width of the belt ( = S_x(1 + i eta_2))", "S_x"),
        ("N_x", "tensile force/width of the belt ( = N_x(1 + i eta_3))", "N_x"),
        ("mu_x", "mass/area", "mu_x"),
        ("rho", "density of belt material", "rho"),
        ("I", "second moment of area of the belt", "I"),
        ("eta_1", "bending", "eta_1"),
        ("eta_2", "shear loss factors", "eta_2"),
        ("eta_3", "tensile loss factor", "eta_3"),
        ("Z_y", "impedance/length", "Z_s"),
    ),
    "P2": (),  # P2 has no nomenclature: its symbols are defined in the text (UNITS["P2"] gives them all)
}

#: Coordinates and indices, which a nomenclature need not list.
_COORDINATES = {"x", "y", "z", "t", "m", "p"}


def symbols_used(paper="P1", numbered_only=True):
    """The names of the symbols and fields in the held forms of a paper's equations.

    Parameters
    ----------
    paper : {"P1", "P2"}, optional
        The paper, a key of :data:`EQUATIONS`; "P1" by default.
    numbered_only : bool, optional
        Only the numbered equations (True, the default), or the formulas of the text as well.

    Returns
    -------
    set of str
        The symbol and field names.
    """
    names = set()
    for e in EQUATIONS[paper]:
        if numbered_only and not e.numbered:
            continue
        for side in e.sides:
            expr = sp.sympify(side)
            names |= {s.name for s in expr.free_symbols}
            names |= {f.func.__name__ for f in expr.atoms(sp.core.function.AppliedUndef)}
    return names


def _missing_from_appendix(paper="P1"):
    listed = {ours for _, _, ours in APPENDIX[paper]}
    return sorted(symbols_used(paper) - listed - _COORDINATES)


# --------------------------------------------------------------------------- numbers the findings quote
_ROWS = {(r[1], r[3]): r[4] for r in TABLE_1_ROWS}
_E_X, _E_Y, _B_X, _B_Y, _I_TAB = (_ROWS[k] for k in (("E_x", "Static"), ("E_y", "Static"), ("B_x", "Static"),
                                                     ("B_y", "Static"), ("I", "Note")))
_S_100, _S_1K, _S_5K = (_ROWS[("S_x", f)] for f in ("100 Hz", "1000 Hz", "5000 Hz"))
_C_CX = float(np.sqrt(TABLE_1.bending_stiffness / TABLE_1.rotary_inertia))
_C_SX = float(np.sqrt(TABLE_1.shear_stiffness / TABLE_1.mass_per_area))
_C_L = float(np.sqrt(_E_X / _ROWS[("rho", "Note")]))
_SHEAR_TENSION = float(np.sqrt(1 + TABLE_1.tension / TABLE_1.shear_stiffness))
_F_ROT_0 = rotational_cut_on(TABLE_1)
_F_ROT_2 = rotational_cut_on_frequency(TABLE_1, m=2)


def _f(v):
    return f"{v:.3g}".replace("e+0", "e").replace("e+", "e")


# --------------------------------------------------------------------------- P1's findings
_FINDINGS_P1 = (
    # the errata, linked
    Finding("P1", "section 2.1, eq. (2)",
            r"$$M = \int_{-h/2}^{h/2} \sigma_x z dz = -B_x \frac{\partial^2 w}{\partial x^2}, \tag{2}$$",
            "The Euler-Bernoulli moment; the Timoshenko belt's is (6).", "sign/formula", erratum="P1-eq2-moment",
            equation="(2)"),
    Finding("P1", "section 2.1, eq. (10)",
            r"- \frac{i \omega Z_s}{b B_x} - \frac{\omega^4 \rho I \mu_x}{S_x B_x} \right) = 0. \tag{10}",
            "Two foundation terms missing (also in (16), (17)).", "sign/formula", erratum="P1-eq10-foundation",
            equation="(10)"),
    Finding("P1", "section 2.1, eq. (16)",
            r"\left( k_{bx}^4 - k_{sx}^2 k_{cx}^2 - \frac{i\omega Z_s}{bB_x} \right) w = 0. \tag{16}",
            "(10) in the normalised parameters: the same two foundation terms missing.", "sign/formula",
            erratum="P1-eq10-foundation", equation="(16)"),
    Finding("P1", "section 2.1, eq. (17)",
            r"k^4 (1 + \Phi) + k^2 (\chi - (1 + \Phi)k_{cx}^2 - k_{sx}^2) + \left( k_{bx}^4",
            "The constant term's sign.", "sign/formula", erratum="P1-eq17-sign", equation="(17)"),
    Finding("P1", "section 2.2, eq. (18)",
            r"$$c_B = \sqrt{\omega \left( \frac{B_x}{\mu_x} \right)^{1/4}} \tag{18}$$",
            "A bracket misplaced: the printed form is not a speed.", "sign/formula", erratum="P1-eq18-units",
            equation="(18)", units=True),
    Finding("P1", "section 2.2, Figure 4",
            "The “rotational” wave (described as real root 2) cuts on 1.5 kHz",
            "The model's cut-on is " + _f(_F_ROT_0) + " Hz.", "numerical", erratum="P1-fig4-cut-on",
            claim="P1-2.2-rotational-cut-on"),
    Finding("P1", "section 2.3, after eq. (21)",
            "A tyre of 0.3 m radius and pressure equal to 2 bar, gives a value of  $N_x = 5.4 \\times 10^4$  N/m.",
            "2e5 Pa x 0.3 m is 6.0e4 N/m.", "numerical", erratum="P1-eq21-arithmetic", equation="(21)",
            claim="P1-2.3-tension-from-pressure"),
    Finding("P1", "Table 1, note", r"belt diameter  $R = 0.3 \text{ m}$",
            "The radius (as (21) uses it).", "typo", erratum="P1-table1-radius"),
    Finding("P1", "sections 2.3, 3, 6", "It can now be seen that the tension wave dominates below 200 Hz",
            "The regime boundaries are placed in three places.", "inconsistency",
            erratum="P1-regime-boundaries-inconsistent", claim="P1-2.3-tension-dominates-200"),
    Finding("P1", "section 3, eq. (35)", r"$$\frac{\dot{w}}{F} = \frac{k_{rx}}{2\omega\mu_x}. \tag{35}$$",
            "k_rx is undefined; the tension wavenumber k_tx of (11) is meant.", "typo", erratum="P1-eq35-symbol",
            equation="(35)"),
    Finding("P1", "section 4, eq. (44)",
            r"T'_y \left(\frac{m\pi}{l_y}\right)^2 - \mu' \omega^2 - K_m \right\} w_m = 0. \quad (44)",
            "The sidewall's sign, and l_y for b.", "sign/formula", erratum="P1-eq44-sidewall-sign", equation="(44)"),
    Finding("P1", "section 4, eq. (48)",
            r"$$\frac{F_0}{b} \delta(x, y) = \sum_{m=0,2,4,\dots} P_m \cos\left(\frac{m\pi y}{b}\right) \tag{48}$$",
            "The 1/b gives the wrong units.", "sign/formula", erratum="P1-eq48-prefactor", equation="(48)",
            units=True),
    # new: symbols and notation
    Finding("P1", "section 2.1, eq. (4) and the sentence after it",
            "where  $\\rho I_x$  is the rotary inertia/unit width and  $\\beta_x$  is the rotation angle due "
            "to bending.",
            "(4) writes rho I and beta; the sentence defines rho I_x and beta_x, and (8)-(10), (24) keep rho I "
            "while (14) writes rho I_x. One quantity, two names in one paragraph (and I' in (14)'s text and (20), "
            "I in Table 1 and Appendix A).", "inconsistency", equation="(4)"),
    Finding("P1", "section 2.1 after eq. (14); eq. (20)",
            "which is a function of bending stiffness  $B_x$  and second moment of area  $I'$",
            "I' for the I_x of (14) (also in (20), sqrt(B_x / rho I')). A prime marks the modified quantities "
            "B'_x, T'_x, mu' of (39); here it means nothing.", "typo", equation="(20)"),
    Finding("P1", "section 2.1 after eq. (10); section 4 before eq. (39)",
            "The non-dimensional parameters are defined as in equation (16), extended to the  $y$  direction:",
            "Phi and chi are defined after (10), not in (16), which only uses them; chi = N_x / B_x is not "
            "non-dimensional but m^-2 (its dimension check above); and section 4 renames Phi as phi_x.",
            "inconsistency", equation="text: chi"),
    Finding("P1", "section 4, before eq. (38)",
            "The wave equation for two dimensions can be extended from the non-dimensional expression in equation (8)",
            "(8) is not non-dimensional (its terms are m^-3). (38) is -B_x times (8) extended to y (the check of "
            "(38)), in N/m^2.", "inconsistency", equation="(38)"),
    Finding("P1", "section 4, before eq. (38)", "$u$  the mass/area and density  $\\rho$  are unaltered:",
            "u for mu; (38) then writes mu and (40) mu_x for the same mass per area.", "typo", equation="(38)"),
    Finding("P1", "section 4, after eq. (41)",
            "The chosen displacement form is  $w_m = A \\exp(-ik_m x) \\cos(k_m y)$  where  $k_{m,x}$  is the "
            "wavenumber",
            "The x wavenumber is k_mx: k_m = pi m / b is the cross-belt one, so exp(-i k_m x) would make the mode "
            "travel with its cross-belt wavenumber. The text's k_{m,x} is written k_mx in (42)-(44).", "typo",
            equation="text: w_m = A exp(-i k_mx x) cos(k_m y)"),
    Finding("P1", "section 4, eq. (42)", r"\sum_{m=0,2,4,\dots} w_n \cos\left(\frac{m\pi y}{b}\right)",
            "w_n for w_m in the even sum.", "typo", equation="(42)"),
    Finding("P1", "section 4, after eq. (44)",
            "the fourth order differential equation in  $k_{mx}$  is obtained for each mode order  $m$",
            "(44) is an algebraic equation, a polynomial of fourth order in k_mx (a quadratic in k_mx^2, as (17)), "
            "not a differential equation.", "inconsistency", equation="(44)"),
    Finding("P1", "section 4, eqs. (44)-(46)",
            "the modal force  $P_m$  contribution from the sidewalls is: for  $m > 0$ ,  $P_m = 4K_s/b \\cdot w_m$",
            "K_m of (44) is never defined. It is P_m / w_m of this sentence, 4 K_s / b (m > 0) and 2 K_s / b "
            "(m = 0) [N/m^3], and for m = 0 it is K = i omega Z_s / b = 2 K_s / b of (10): the check of (46).",
            "inconsistency", equation="text: P_m = 4 K_s w_m / b"),
    Finding("P1", "section 4, before eq. (45)",
            "The total pressure per unit belt length  $P(x, y)$  only comes from the displacement of the sidewall",
            "P(x, y) is a pressure, per unit area of belt [N/m^2], as in (38), (41) and (45) (their dimension "
            "checks); a force per unit belt length would be N/m.", "inconsistency", equation="(45)"),
    Finding("P1", "section 4, eq. (45)", r"\sum_{0,1,2,3} w_m e^{-ik_{mx}x}, \quad (45)",
            "The sum is not the edge displacement: it drops the mode shapes cos(m pi y/b), sin(m pi y/b) at "
            "y = +-b/2 (+-1), which (46) then carries as cos^2. The pressure is -K_s [delta(y - b/2) + delta(y + b/2)] "
            "w(x, y); its sign is erratum P1-eq44-sidewall-sign. The sum's limits '0,1,2,3' stand for all m.",
            "inconsistency", equation="(45)"),
    Finding("P1", "section 4, before eq. (46)", "If equations (44) and (45) are both multiplied by",
            "(43) and (45): (46) projects the pressure's expansion (43) (left) and the sidewalls' pressure (45) "
            "(right); (44) holds mode by mode and does not depend on y.", "typo", equation="(46)"),
    Finding("P1", "section 4, eq. (49)",
            r"$$P_0 = \frac{F_0}{b} \Big|_{m=0}, \quad P_m = \frac{2F_0}{b} \Big|_{m>0} \tag{49}$$",
            "In (43), (46) and (48) P_m is a pressure [N/m^2]; F_0 / b is a force per width [N/m]. Projecting the "
            "point force F_0 delta(x) delta(y) gives P_0 = F_0 delta(x) / b, P_m = 2 F_0 delta(x) / b (the check "
            "of (49)); the printed values are the strengths of these line loads, the integrals of P_m over x.",
            "inconsistency", equation="(49)", units=True),
    Finding("P1", "section 3, before eq. (23) and eq. (27)",
            "By taking a symmetrical section half the normal force on the beam produces a shear force/width,  $Q_x$",
            "Q_x here and in (26)-(27), Q in (3), (4), (7), (24); likewise theta_x ('for a small angle theta_x') "
            "for the theta of (26).", "inconsistency", equation="(27)"),
    Finding("P1", "section 3, after eq. (31)", r"where  $\alpha_x = \alpha_{x1} + \alpha_{x2}$ .",
            "The wave index moves: alpha_px, beta_px in (23), (25), alpha_1x, alpha_2x in (31), alpha_x1, alpha_x2 "
            "here and in (32).", "inconsistency", equation="text: alpha_x = alpha_x1 + alpha_x2"),
    Finding("P1", "section 3, before eq. (24)",
            "The shear force causes shear and bending therefore from equations (4)–(6):",
            "(24) is (4) with (6) and (7) (Q = S_x alpha_x is (7)); (5) is not used: equations (4), (6), (7).",
            "typo", equation="(24)"),
    Finding("P1", "section 3, before eq. (32)",
            "Substitution into equation (31) gives the shear rotation for the first wave type:",
            "(32) follows from substituting (31) into alpha_x = alpha_x1 + alpha_x2 and (29), not into (31).",
            "typo", equation="(32)"),
    Finding("P1", "section 5, eqs. (50) and (39)",
            "the phase delay  $\\phi$  in travelling a distance  $\\Delta x$  between accelerometers",
            "phi is the measured phase here, phi_x = N_x / S_x in (39), and Phi = N_x / S_x in (16)-(17): one letter, "
            "two quantities, and one quantity under two letters.", "inconsistency", equation="(50)"),
    Finding("P1", "section 5, eq. (54)",
            r"$$\phi = \text{phase} \left( \frac{a_3 - a_4}{a_1 - a_2} \right) = k_b \Delta x, \tag{54}$$",
            "(54) names the bending wavenumber, but the text applies it above 500 Hz to 'the non-dispersive "
            "rotational waves monitored' at 140 m/s. The phase is k Delta_x of whichever wave turns the section. "
            f"(20) gives the rotational wave {_f(_C_CX)} m/s and (19) the shear wave {_f(_C_SX)} m/s (Table 1, "
            f"1 kHz S_x); the 140 m/s wave is the shear wave. Section 6's 'close to that of a longitudinal wave' "
            f"({_f(_C_L)} m/s from (15)) fits neither.", "inconsistency", equation="(54)",
            claim="P1-5-longitudinal-rotational"),
    # new: formulas against their own limits and numbers
    Finding("P1", "section 3, eq. (37)",
            "Above 2000 Hz, the belt behaves as an infinite belt in shear, i.e., the mobility/width",
            "(37) is the limit of (34) for an untensioned belt. The belt of Figure 8 carries N_x; then the "
            "high-frequency limit of (34) is 1/(2 sqrt((S_x + N_x) mu_x)), and (37) is sqrt(1 + N_x/S_x) = "
            f"{_SHEAR_TENSION:.3f} times it. (35) keeps the tension, so the three asymptotes mix two belts.",
            "inconsistency", equation="(37)", claim="P1-3-eq37-shear-regime"),
    Finding("P1", "section 4, Figures 10 and 11", "At 3 kHz a hump indicates the cut on of the rotational wave.",
            "Of the m = 2 mode. Two paragraphs before, the m = 2 rotational wave 'cuts on at 1.5 kHz' (Figure 10); "
            f"the model puts it at {_f(_F_ROT_2)} Hz.", "numerical", claim="P1-4-hump-3k"),
    # new: Table 1
    Finding("P1", "Table 1 and section 2.2",
            "Three values are given for the shear stiffness on account of the viscoelastic stiffening effect "
            "with increasing frequency;",
            f"The three values are {_f(_S_100)} (100 Hz), {_f(_S_1K)} (1 kHz) and {_f(_S_5K)} N/m (5 kHz): the "
            "stiffness falls by half between 100 Hz and 1 kHz before it rises, which is not a stiffening with "
            "frequency. The 1 kHz value, the one used, is the lowest.", "inconsistency"),
    Finding("P1", "Table 1", "Young's modulus\t$E_y$\tBelt, y\tStatic\t7.50 E 8",
            f"E_y / E_x = {_E_Y / _E_X:.2f} but B_y / B_x = {_B_Y / _B_X:.3f}; for one section B is E times the "
            f"same second moment, so the ratios should agree. With the note's I, E_x I = {_f(_E_X * _I_TAB)} N m "
            f"against B_x = {_f(_B_X)} N m, E_y I = {_f(_E_Y * _I_TAB)} N m against B_y = {_f(_B_Y)} N m. Only "
            "E_x is used (in (15)).", "inconsistency"),
    Finding("P1", "Table 1 and section 6", "Realistic loss factors of 0.15 were used in the modelling",
            "Table 1 lists eta_1 = 0.15 for the sidewall, while Appendix A makes eta_1 the belt's bending loss "
            "factor (on B_x), and eta_2 = 0.25 for the belt rubber in shear; no eta_3 is given, although "
            "Appendix A puts it on N_x. The preset's choice is documented in tyrewave.parameters.TABLE_1.",
            "inconsistency"),
    Finding("P1", "section 2.2", "dominated by the stiffening wires or chords within",
            "cords (the steel cords of section 2.2), not chords.", "typo"),
    # new: Appendix A
    Finding("P1", "Appendix A", "$Z_y$\timpedance/length",
            "Z_s in (9), (10), (16), (17); and it is the impedance per length of both sidewalls (section 2.1).",
            "typo"),
    Finding("P1", "Appendix A", "$I$\tsecond moment of area of the belt",
            "Per unit width, m^3, as Table 1's note has it ('Second moment of area of the cross-section/width: "
            "I = 10^-6 m^3'); the text writes I_x and I'.", "inconsistency"),
    Finding("P1", "Appendix A", "$B_x$\tbending stiffness/width of the belt ( $= B_x(1 + i\\eta_1)$ )",
            "The same symbol for the real stiffness and the complex one that contains it (likewise S_x, N_x).",
            "inconsistency"),
    Finding("P1", "Appendix A", "## APPENDIX A: NOMENCLATURE",
            "Lists 10 symbols; the numbered equations use " + str(len(_missing_from_appendix())) + " more that it "
            "omits: " + ", ".join(_missing_from_appendix()) + ".", "inconsistency"),
    # new: text
    Finding("P1", "section 5", "The experimental set-up comprised of a treated (and latter on a treadless) tyre",
            "treaded (and later on a treadless) tyre: two sentences before, section 5 says 'an empty treaded tyre'.",
            "typo"),
    Finding("P1", "section 5", "The input fore applied to the tyre was measured using a Kistler type 9041 force guage",
            "input force; force gauge.", "typo"),
    # new: references
    Finding("P1", "references, ref. 2", "F. BÖHM *Ingenieur-Archiv* **11 966**, 82–103. Mechanik des Gurtelreifens.",
            "The year 1966 printed as a volume ('11 966'), the volume missing, the last page and the umlaut "
            "wrong: Ingenieur-Archiv 35 (1966) 82–101, 'Mechanik des Gürtelreifens' (doi:10.1007/BF00536182), "
            "as the citing literature gives it.", "typo"),
    Finding("P1", "references, ref. 3", "T. L. RICHARD'S 1991",
            "T. L. Richards.", "typo"),
    Finding("P1", "references, ref. 5", "L. CREMER, M. A. HECKL and E. E. UNGAR 1998",
            "The second edition is of 1988 (Springer-Verlag, Berlin), by L. Cremer and M. (Manfred) Heckl, "
            "translated and revised by E. E. Ungar; the book's own bibliography has 1988.", "typo"),
)

# --------------------------------------------------------------------------- numbers P2's findings quote
_SW = SIDEWALL_TABLE_1
_THETA0_TABLE = float(np.degrees(_sidewall.equilibrium_angle(_SW)))
_RING_FIG12 = float(_sidewall.ring_frequency(_SW))  # E_s = 6.7e7 N/m^2 of P2 Figure 12, rho_s of P1 Table 1
_RING_3E7 = float(_sidewall.ring_frequency(replace(_SW, modulus=SIDEWALL_MODULUS_SECTION_3)))  # P2 section 3.2
_RESONANCE = float(_coupled.belt_sidewall_resonance(TABLE_1, _SW))
_COS2_TABLE = float(np.cos(_sidewall.equilibrium_angle(_SW)) ** 2)

# --------------------------------------------------------------------------- P2's findings
_FINDINGS_P2 = (
    # the errata, linked
    Finding("P2", "section 2, eq. (6)",
            r"\frac{w_s}{w} = \frac{\theta}{2} "
            r"\left(\frac{\theta \cos \theta + \sin \theta}{\theta \cos \theta - \sin \theta} \right). \quad (6)",
            "(3)-(5) give (theta sin theta - 1 + cos theta) / (2 (theta cos theta - sin theta)), about -3/(4 theta): "
            "the printed ratio is four times that at small angles.", "sign/formula", erratum="P2-eq6-ratio",
            equation="(6)"),
    Finding("P2", "section 2, eq. (8)", r"\frac{w_s}{w} \approx -\frac{3}{\theta} + \theta. \quad (8)",
            "The printed (6) with the truncations (7), exactly; the derived (6) so truncated is -(3/theta - theta)/4.",
            "sign/formula", erratum="P2-eq6-ratio", equation="(8)"),
    Finding("P2", "section 2, eq. (9)",
            r"N_y \approx \frac{Pl_s}{2\theta} + \frac{m_s \ddot{w}}{2 \sin \theta} "
            r"\left(\frac{3}{\theta} - \theta \right). \quad (9)",
            "(2) solved for N_y with the printed (8); with the derived ratio the inertia term is a quarter of this.",
            "sign/formula", erratum="P2-eq6-ratio", equation="(9)"),
    Finding("P2", "section 2, eq. (10)",
            r"\left(Pl_s + \frac{3m_s \ddot{w}}{\sin \theta} \left(1 - \frac{\theta^2}{3} \right) \right) "
            r"- Pb + m_s \ddot{w}. \quad (10)",
            "(1) with the printed (9): the 3 m_s becomes 3 m_s / 4 with the derived ratio (the check of (10)). (10) is "
            "the force of both sidewalls, which (27) adds to one sidewall's stiffness (erratum P2-eq27-mass).",
            "sign/formula", erratum="P2-eq6-ratio", equation="(10)"),
    Finding("P2", "section 2.3, eq. (16)", r"-\frac{Pl_s}{2\theta} \left(\sin\theta \frac{\cos\theta}{\theta} \right)",
            "A product for the sum sin theta + cos theta / theta.", "sign/formula", erratum="P2-eq16-derivatives",
            equation="(16)"),
    Finding("P2", "section 2.3, eq. (16)",
            r"\frac{d\hat{w}}{d\theta} = \frac{1}{\theta} "
            r"\left(\cos\theta - \frac{\sin\theta}{\theta} \right) \tag{16}",
            "The factor l_s is missing: as printed the slope of a height is dimensionless. (17), the ratio, is right.",
            "sign/formula", erratum="P2-eq16-derivatives", equation="(16), d w_hat / d theta", units=True),
    Finding("P2", "section 2.4, eq. (26)", r"$$K_b \approx \frac{32B_s}{\theta_0^2 l_s^3}. \tag{26}$$",
            "The series of (25) starts with 30, not 32; (27) carries the 32.", "sign/formula",
            erratum="P2-eq26-coefficient", equation="(26)", claim="P2-2-eq26-small-angle"),
    Finding("P2", "section 2.4, eq. (27)",
            r"\frac{(6 - 5\theta_0^2 + \theta_0^4)}{(6 - \theta_0^2)} - \omega^2 m_s. \tag{27}",
            "The mass term: one sidewall's kinetic-energy mass is m_s (3/(5 theta_0^2) + 61/175) to order theta^0 "
            "(the check of (27)); the printed leading term 3 m_s / theta_0^2 is five times it.", "sign/formula",
            erratum="P2-eq27-mass", equation="(27)"),
    Finding("P2", "section 3.2, eq. (43b)", r"k_2^2 = -\frac{\chi_y k_{by}^2}{(\chi_y + k_{by}^2)} \tag{43b}",
            "The printed interpolation tends to the wrong limit on both sides (the checks of (43b) held and "
            "tyrewave.derivations.strip_dispersion).", "sign/formula", erratum="P2-eq43b-limits", equation="(43b)"),
    Finding("P2", "section 3.2, eq. (44)", r"$$w = Ae^{-ik_1y} + r\alpha Ae^{-ik_1y} + Be^{-k_e y}, \tag{44}$$",
            "The reflected wave travels back, e^{+i k_1 y}; (45) has it right.", "sign/formula",
            erratum="P2-eq44-reflected", equation="(44)"),
    Finding("P2", "section 3.2, eq. (48), against P1 (27)",
            r"$$F = \left(Q + N_y \frac{dw}{dy}\right) \Big|_{y=0} \tag{48}$$",
            "The reference is to the right equation: P1 (27) is F/2 = -(Q + N_x dw/dx), the force that holds the "
            "section (F/2 there for each half of the belt, F here for the one end). (48) drops its minus sign; "
            "(50), (51) and (53) are worked with it, P1's sign, not (48)'s (their checks).", "sign/formula",
            erratum="P2-eq50-sign", equation="(48)"),
    Finding("P2", "section 3.2, eq. (50)", r"- \frac{k_1(k_e^2 + \chi)}{(k_e^2 + k_1^2)} \right\}. \tag{50}",
            "k_e^2 - chi_y in the second term (the check of (50)); chi also lacks its subscript y.", "sign/formula",
            erratum="P2-eq50-sign", equation="(50)"),
    Finding("P2", "section 3.2, eq. (55)",
            r"K_Q = \frac{i\omega^2 \mu_s}{k_b} \left(\frac{1 + \alpha}{1 - \alpha} + i\right)",
            "Twice the bending limit of (50): the factor k_1^2 / (k_e^2 + k_1^2) = 1/2 is lost.", "sign/formula",
            erratum="P2-eq55-half", equation="(55)"),
    Finding("P2", "section 3.2, eq. (55)",
            r"K_{QT} = \frac{-i\omega^2 \mu_s}{k_b} \frac{2\alpha^{1/2}}{1 - \alpha}. \tag{55}",
            "Likewise twice the bending limit of (53).", "sign/formula", erratum="P2-eq55-half",
            equation="(55), K_QT"),
    Finding("P2", "section 3, eq. (35)",
            r"$$\frac{F_T}{w} = -K_{QT} \sin^2 \theta_0 + K_{NT} \cos^2 \theta_0. \tag{35}$$",
            "With K_QT and K_NT both the force the hub puts in ((36) and (53) define them so), the two paths push the "
            "hub the same way: -(K_QT sin^2 + K_NT cos^2).", "sign/formula", erratum="P2-eq58-sign", equation="(35)"),
    Finding("P2", "section 3.2, eq. (58)",
            r"K_T = 2i\omega^2 \zeta_s \left[\frac{\alpha_t^{1/2}}{(1 - \alpha_t)} \frac{\sin^2 \theta_0}{k_t} "
            r"- \frac{\alpha_L^{1/2}}{(1 - \alpha_L)} \frac{\cos^2 \theta_0}{k_L} \right]",
            "The relative minus sign of (35) (the check of (58) derives the held form from (35), (54), (36)).",
            "sign/formula", erratum="P2-eq58-sign", equation="(58)"),
    Finding("P2", "section 3, eq. (61)", r"k'_L = -ik_e = -i(k_x^2 - k_t^2)^{1/2}. \tag{61}",
            "k_L for k_t: (59) with k = k_L.", "typo", erratum="P2-eq61-symbol", equation="(61)"),
    Finding("P2", "section 3, eq. (62)", r"- \frac{\omega_2\mu_s}{k_e}",
            "omega_2 for omega^2: read as a frequency, the term is N s/m^2 against the N/m^2 of the first.", "typo",
            erratum="P2-eq61-symbol", equation="(62)", units=True),
    Finding("P2", "section 3, eq. (62)",
            "The input sidewall stiffness K_s , shown in equation (57) then becomes for $k_L < k_x$",
            "(57) with k' for k is right only at normal incidence: the oblique strip's edge stiffness is "
            "i T k' (1 + alpha)/(1 - alpha), T = N_y or E_s t_s, and where k' = -i k_e it is a stiffness "
            "T k_e coth(k_e l_s), not the mass -omega^2 mu_s / k_e (the check of (62)).", "sign/formula",
            erratum="P2-eq57-oblique", equation="(62)"),
    Finding("P2", "section 3, eq. (63)", r"K_T = -2\omega^2\zeta_s \left[",
            "As (62): the transfer through the oblique strip is -i T k' 2 alpha^(1/2)/(1 - alpha) for each path "
            "(the check of (63)).", "sign/formula", erratum="P2-eq57-oblique", equation="(63)"),
    Finding("P2", "section 4, eq. (64)", r"$$f = \frac{1}{2\pi} \sqrt{\frac{2K_s}{b\mu_s}}, \tag{64}$$",
            "The belt's mass per area mu_x, not the sidewall's mu_s (the check of (64)); the text's '2 K_s/m' "
            "is 2 K_s / b per area.", "sign/formula", erratum="P2-eq64-mass", equation="(64)", claim="P2-4-eq64"),
    Finding("P2", "section 5.2, eq. (66)", r"$$\frac{a_4}{a_1} = \frac{K_T}{K_s - \omega^2 M}, \tag{66}$$",
            "Stiffnesses per length against omega^2 M, a stiffness: 2 b_p K_T / (2 b_p K_s - omega^2 M) (the check of "
            "(66)).", "sign/formula", erratum="P2-eq66-units", equation="(66)", units=True),
    Finding("P2", "section 5.2, after eq. (66)",
            r"occurs when $K_s = \omega^2 M$, seen between 15 and 30 Hz in Figure 24",
            "2 b_p K_s = omega^2 M, the zero of (66)'s denominator.", "sign/formula", erratum="P2-eq66-units",
            equation="text: wheel hop 2 b_p K_s = omega^2 M", units=True, claim="P2-5-wheel-hop-2bar"),
    Finding("P2", "section 4, after Figure 17", "are seen between 300 Hz and 1.6 Hz",
            "1.6 kHz.", "numerical", erratum="P2-sec4-kHz", claim="P2-4-cut-on-m6-highest"),
    # new: a wrong symbol, a first derivative for a second, a misplaced bracket
    Finding("P2", "section 2, eq. (2)", r"$$2 \sin \theta (PR - N_y) = m_s \dot{w}_s, \tag{2}$$",
            "A first derivative for the second: the bulge's inertia force is m_s times its acceleration, as (9) "
            "carries it (m_s w''). As printed the right side is kg/s, the left N/m.", "typo", equation="(2)",
            units=True),
    Finding("P2", "section 2.4, eq. (27)", r"- \frac{3w^2 m_s}{\theta_0^2}",
            "w (the belt's displacement) for omega: as printed the term is kg m, not a stiffness per length (N/m^2); "
            "the last term has omega^2.", "typo", equation="(27)", units=True),
    Finding("P2", "section 3.2, eq. (42a)", r"\left(\frac{\mu_s}{B_y} \right)^{1/4}",
            "B_y for B_s: (38) defines k_by with the sidewall's B_s; B_y is the belt's cross-belt stiffness of "
            "P1 (38).",
            "typo", equation="(42a)"),
    Finding("P2", "section 3.2, after eq. (38)", "The mass/area of the belt is μ_s",
            "Of the sidewall: mu_s is the sidewall's mass per area (mu_s = rho_s t_s, the check of (57)); "
            "the belt's is P1's mu_x.", "typo", equation="(38), k_by"),
    Finding("P2", "section 3.2, eqs. (57), (58), (63)", r"K_s = i\omega^2 \zeta_s",
            "zeta_s for mu_s, here and in (58) and (63); (62) writes mu_s.", "typo", equation="(57)"),
    Finding("P2", "section 3.2, eq. (58)", r"\omega > \frac{c_L}{k}",
            "c_L / k is m^2/s, not a frequency. (58) holds while the longitudinal wave crosses the sidewall, k_x < "
            "k_L, i.e. omega > c_L k_x; (62) takes over 'for k_L < k_x'.", "sign/formula",
            equation="(58), condition", units=True),
    Finding("P2", "section 3, eq. (63)", r"\left(\frac{\alpha_L^{1/2} \cos^2\theta_0}{1 - \alpha_L k_e} \right)",
            "A bracket misplaced: (1 - alpha_L) k_e. As printed 1 - alpha_L k_e adds a number and a wavenumber.",
            "sign/formula", equation="(63)", units=True),
    Finding("P2", "section 3, eq. (63)", r"\frac{i\alpha_t^{1/2}}{(1 - \alpha_t)} \frac{\sin^2\theta_0}{k_t}",
            "k_t for the k'_t of (62). And (63) is not (58) carried on: (58) as printed, with k_t -> k'_t and "
            "k_L -> -i k_e, is minus (63) (with the bracket mended), so neither sign convention of (35) gives (63)'s "
            "pair of signs.", "typo", equation="(63)"),
    Finding("P2", "section 3.1, after eq. (36)", r"$$\alpha = \exp(-i2k_L l),$$",
            "l for l_s (and 'a wave travelling 2l'): l is not defined.", "typo",
            equation="text: alpha = exp(-2 i k_L l_s)"),
    Finding("P2", "section 3, after eq. (62)", r"where $\alpha_t = e^{-2ik'_t l}$",
            "l for l_s, as after (36).", "typo", equation="(62), alpha_t"),
    Finding("P2", "section 3, after eq. (62)", r"$\alpha_L = \exp(-2k_e l)$",
            "l for l_s.", "typo", equation="(62), alpha_L"),
    # new: equations and figures referred to by the wrong number or name
    Finding("P2", "section 3.2, before eq. (51)",
            "The transfer dynamic stiffness is found by setting $y = 1$ in equation (48)",
            "y = l_s, the hub end of the strip (the sidewall is l_s long, not 1 m). (51) is moreover -(Q + N_y dw/dy) "
            "there, the sign of P1 (27), not of (48) (the check of (51)).", "typo", equation="(51)"),
    Finding("P2", "section 3, after eq. (63)", "greatly attenuated at the hub when $y = 1$",
            "y = l_s, as before (51).", "typo"),
    Finding("P2", "section 3.2, before eq. (58)",
            "The transfer dynamic stiffness K_T is given from equations (35), (36) and (55)",
            "(54), the tension limit: (58)'s out-of-plane term has k_t and no bending (the check of (58) uses (54)). "
            "(57), the input stiffness beside it, is rightly 'from equations (34), (36) and (54)'.", "typo",
            equation="(58)"),
    Finding("P2", "section 4, against P1 Figures 9 and 10", "If a comparison is made with Figure 9 in reference [1]",
            "Figure 10: P1 Figure 9 is 'Belt modal deformation patterns'; the dispersion relations of m = 0, 2, 4, 6 "
            "without sidewall, which Figure 17 repeats with it, are P1 Figure 10 (as the next paragraph says).",
            "typo"),
    Finding("P2", "section 5.2", "These trends were modelled using the expressions in equations (64) and (65)",
            "(66) is the ratio modelled (Figure 25) and holds the wheel hop; (65) only defines the pad's transfer "
            "stiffness.", "typo", equation="(66)"),
    Finding("P2", "section 3.2, Figure 12", "The longitudinal wave component is about an order of magnitude greater "
            "than the pressure wave component.",
            "The tension wave component: Figure 12's legend has 'tension contribution'; the pressure only sets its "
            "tension N_y (56).", "typo", claim="P2-3-longitudinal-order-of-magnitude"),
    Finding("P2", "section 5.2, Figure 23", "The 0 bar measurement depends only on the sidewall bending terms selected",
            "The 0 bar prediction (60 Hz, Figure 23): a measurement does not depend on the terms selected, and it "
            "is the theory that 'assumed' a pinned-pinned sidewall; the measured value is 80 Hz.", "typo",
            claim="P2-5-cut-on-0bar-theory"),
    # new: the sign of an inequality, and numbers that disagree
    Finding("P2", "section 3.2, after eq. (54)", "At higher frequencies, bending dominates and $k_b > k_t$",
            "k_b < k_t: by (41a), (42a) and (56), k_t^2 / k_b^2 = omega / omega_56, so above the regime change (56) "
            "the tension wavenumber is the larger. The sentence before has it right ('When tension dominates, "
            "k_t < k_b').", "sign/formula", equation="(55)"),
    Finding("P2", "section 2, after eq. (8)", "This expression has a 6% error around typical equilibrium angles of 45°",
            f"The papers' tyres have smaller angles: (12) gives theta_0 = {_THETA0_TABLE:.1f} degrees for P1 Table 1's "
            "l_s = 0.1 m, b = 0.16 m.", "numerical", equation="(8)", claim="P2-2-typical-angle-45"),
    Finding("P2", "section 2.4, eq. (28), against P1 Table 1",
            "for which the parameters chosen in Table 1 in reference [1] is around 400 Hz",
            "P1 Table 1 gives no sidewall modulus or density (only B_s, N_s, the sidewall length and the rubber's "
            f"rho). With rho_s = 1.6e3 kg/m^3 and theta_0 of its geometry, (28) gives {_RING_FIG12:.0f} Hz with the "
            f"E_s = 6.7e7 N/m^2 of Figure 12 and {_RING_3E7:.0f} Hz with the 3e7 N/m^2 of section 3.2.",
            "inconsistency", equation="(28)", claim="P2-2-ring-400"),
    Finding("P2", "sections 1-3", "below the ring frequency (about 300 Hz) of the sidewall",
            "The ring frequency is 'about 300 Hz' here, 'around 500 Hz' later in section 1, 'typically 200–400 Hz' "
            "in section 2, 'around 400 Hz' after (28), and 'at 500 Hz' twice in section 3.", "inconsistency",
            claim="P2-1-ring-500"),
    Finding("P2", "sections 1, 4 and 6", "The belt sidewall resonance at 130 Hz is the lowest",
            "The same resonance is 'about 150 Hz' a paragraph before ('the travelling wave cut on'), 'around 100 Hz' "
            f"in sections 1 and 6. The package's m = 0 cut-on, the belt on its sidewall at 2 bar, is "
            f"{_RESONANCE:.0f} Hz.",
            "inconsistency", claim="P2-4-cut-on-150"),
    Finding("P2", "section 5.1 and 5.2",
            "The large pressure dependent peak at 600 Hz is probably associated with a resonance of the hub, seen "
            "also in Figure 22.",
            "Section 5.1 puts the hub's resonance (or the belt's ring frequency) at the sharp 400 Hz peak, also "
            "'seen in Figure 22'; and a hub resonance would not depend on the pressure.", "inconsistency",
            claim="P2-5-belt-ring-400"),
    Finding("P2", "section 3, eq. (62) and the text after (63)",
            "gives a mass loading term, calculated from equation (62) as approximately μ_s/k_x",
            "(62) as printed gives the mass mu_s cos^2(theta_0) / k_e per length, k_e -> k_x for k_x >> k_L: the "
            f"cos^2(theta_0) = {_COS2_TABLE:.2f} (P1 Table 1 geometry) is dropped. The field itself gives a stiffness "
            "there, not a mass.", "inconsistency", erratum="P2-eq57-oblique", equation="(62)",
            claim="P2-3-mass-loading"),
    # new: notation
    Finding("P2", "section 2 and eqs. (15)-(21), (58), (63), (65)-(66)",
            "The input stiffness/length at the belt K_S and the transfer stiffness/length, K_T , from the belt to "
            "the hub are calculated.",
            "K_T is the transfer stiffness here and from (58) on, but (15)-(21) use it for one sidewall's static "
            "input stiffness (from its tension), which (27) adds into K_s. K_S here is the K_s of (27), (57), (62).",
            "inconsistency", equation="(15)"),
    Finding("P2", "section 3.2, before eq. (37)",
            "The out-of-plane impedances Z_Q and Z_{QT} are controlled by both tension and bending",
            "(33)-(35) and (50)-(55) are dynamic stiffnesses K_Q, K_QT, never impedances; (36) gives impedances "
            "Z_N, Z_NT, and (57) turns them into K_N = i omega Z_N without saying so (the check of (57)).",
            "inconsistency", equation="(36)"),
    Finding("P2", "section 3.2, eqs. (54)-(58)", "When tension dominates, $k_t < k_b$",
            "k_t and k_b, used from here to (63), are the k_ty, k_by of (41a), (42a) without their y; c_L of (58) is "
            "never defined (sqrt(E_s / rho_s), 'about 150 m/s').", "inconsistency", equation="(54)"),
    Finding("P2", "section 5.2, eq. (65)", "where b is the diameter of the pad.",
            "b is the belt width everywhere else (and in (64) just before), and F_T here is the force [N] under the "
            "pad, where (10) and (32) make it a force per length: as printed (65) sets N/m against N/m^2. Held with "
            "b_p and F_T in newtons.", "inconsistency", equation="(65)", units=True),
    Finding("P2", "section 5.2, eq. (66)", "where M is the hub mass of 30 kg.",
            "M is the arc's bending moment per length in (22)-(24).", "inconsistency", equation="(66)"),
    Finding("P2", "section 2, before eq. (1), against P1", "The sidewall, subjected to tension N_y",
            "P1 Table 1 writes the sidewall's tension N_s; P1's N_y is the belt's cross-belt tension ((38)-(40)). "
            "Likewise R, the arc's radius here, is the belt's radius in P1 (21).", "inconsistency", equation="(1)"),
    # new: text and references
    Finding("P2", "section 2.4", "a circular arc at length l_s and radius R", "of length l_s.", "typo"),
    Finding("P2", "section 5.2 heading", "5.2. THE EFFECT OF TYRE PRESSURE OF TRANSMISSION AROUND THE BELT",
            "ON transmission.", "typo"),
    Finding("P2", "references, ref. 2 (P1 reference 1 is the same paper)",
            "W. KROPP 1989 *Applied Acoustic* **20**, 181–192.",
            "Applied Acoustics 26 (1989) 181–192, as P1 prints it: P2 has the journal's name and the volume wrong.",
            "typo"),
    Finding("P2", "references, ref. 3 (P1 reference 4 is the same thesis)",
            "Vibration and wave tyre recognition in automotive tyres.",
            "'wave type recognition', as P1 prints the title.", "typo"),
    Finding("P2", "references, ref. 4", "P. W. A. ZEGELAAR. *SAE Paper 971101*.",
            "No year, where every other reference has one; SAE numbers its papers by year (97...: 1997).", "typo"),
    Finding("P2", "references, ref. 5", "(F. Bohm and H-P. Willumeit, editors)",
            "F. Böhm (as P1's reference 2 needs it too).", "typo"),
)

#: Where P2 cites P1 ("reference [1]"): P2's words, what in P1 they point at, and whether it is the right
#: thing. ``p1_equations`` are the P1 equations named, checked to exist in ``EQUATIONS["P1"]``.
CROSS_REFERENCES = {
    "P2": (
        ("Some wave equations for a tyre belt were presented in reference [1].", "P1 sections 2-4", (),
         "right: bending, shear, tension, rotary inertia and an edge impedance, as P2 says"),
        ("contributes a line impedance Z_S/length , in reference [1] equation (10)", "P1 (9), (10)", ("(9)", "(10)"),
         "right: (9) introduces Z_s (P1 writes a lower-case s) and (10) carries it"),
        ("for which the parameters chosen in Table 1 in reference [1] is around 400 Hz", "P1 Table 1", (),
         "wrong: Table 1 has no sidewall modulus or density for (28)"),
        ("The wave equation is obtained from equation (8) in reference [1]", "P1 (8)", ("(8)",),
         "right: (37) is P1 (8) with rho I -> 0 and S_x -> infinity (the check of (37))"),
        ("The out-of-plane force F is given in equation (27) in reference [1] as", "P1 (27)", ("(27)",),
         "right equation, but (48) drops its minus sign (erratum P2-eq50-sign)"),
        ("which is expected from reference [1] to be about 100 m/s", "P1 section 2.3, Figure 6", (),
         "right: 'between 200 Hz and 4 kHz the bending wave dominates with a phase speed of about 100 m/s'"),
        ("The same belt parameters are used in reference [1], and displayed in Table 1 in reference [1].",
         "P1 Table 1", (), "right"),
        ("If a comparison is made with Figure 9 in reference [1]", "P1 Figure 9", (),
         "wrong: Figure 9 is the modal deformation patterns; the dispersion relations are Figure 10"),
        ("The input mobilities defined by equations (47–49) in reference [1]", "P1 (47)-(49)", ("(47)", "(48)", "(49)"),
         "right: the modal mobility (47) and the point force projected on the modes (48)-(49)"),
        ("These are almost unchanged from Figure 10 of reference [1].", "P1 Figure 10", (),
         "right: Figure 10 shows the cut-ons of m = 2, 4, 6 without sidewall (Figure 11 the mobilities)"),
        ("These “rotational waves” are described in reference [1] as a degenerate flexural wave", "P1 section 2.1",
         (), "right: 'a degenerate bending wave ... only in-plane motion without the out-of-plane displacement'"),
    ),
}

#: The findings of each paper's audit (a finding is filed under the paper whose text it quotes).
FINDINGS = {"P1": _FINDINGS_P1, "P2": _FINDINGS_P2}


def equation(paper, label):
    """The :class:`Equation` of ``paper`` with ``label``, e.g. ``equation("P1", "(17)")``.

    Parameters
    ----------
    paper : {"P1", "P2"}
        The paper, a key of :data:`EQUATIONS`.
    label : str
        The equation's label: ``"(17)"`` for a numbered equation (P2's ``"(41a)"``), the text's
        label for a formula of the text (``KeyError`` for another).

    Returns
    -------
    Equation
        The record.
    """
    for e in EQUATIONS[paper]:
        if e.label == label:
            return e
    raise KeyError(f"{paper} has no equation {label!r}")


def finding_id(f):
    """A finding's short name: the paper and its place in that paper's list, e.g. "P1-12".

    Parameters
    ----------
    f : Finding
        A finding of :data:`FINDINGS`.

    Returns
    -------
    str
        ``"<paper>-<n>"``, n counted from 1.
    """
    return f"{f.paper}-{FINDINGS[f.paper].index(f) + 1}"


_RESIDUALS = {}


def symbolic_residual(e):
    """Derived minus held of an equation with a ``check``, simplified (cached).

    Parameters
    ----------
    e : Equation
        An equation record of :data:`EQUATIONS`.

    Returns
    -------
    sympy.Expr or sympy.Matrix or None
        What its ``check`` returns (zero where the held form follows from the others); None
        for an equation without a check.
    """
    if e.check is None:
        return None
    key = (e.paper, e.label)
    if key not in _RESIDUALS:
        _RESIDUALS[key] = e.check()
    return _RESIDUALS[key]


def _is_zero(r):
    return bool(r.is_zero_matrix) if isinstance(r, sp.MatrixBase) else sp.simplify(r) == 0


def summary(paper="P1"):
    """Counts of the audit: equations, dimension and symbolic verdicts, findings by severity.

    "equation numbers" counts the paper's numbers, "numbered equations" its numbered equations
    (P2's (41)-(43) each have two: (41a), (41b), ...).

    Parameters
    ----------
    paper : {"P1", "P2"}, optional
        The paper whose records are counted; "P1" by default.

    Returns
    -------
    dict of str to int
        The counts, by name ("equation numbers", "symbolic checks passed", "findings: typo", ...).
    """
    eqs = EQUATIONS.get(paper, ())
    numbered = {e.label.split(")")[0] + ")" for e in eqs if e.numbered}
    checked = [e for e in eqs if e.check is not None]
    fs = FINDINGS.get(paper, ())
    numbers = {int(e.label[1:].split(")")[0].rstrip("ab")) for e in eqs if e.numbered}
    return {
        "equation numbers": len(numbers),
        "numbered equations": len(numbered),
        "equation records": len(eqs),
        "formulas in the text": sum(not e.numbered for e in eqs),
        "held forms consistent in dimension": sum(dimension_check(e).consistent for e in eqs),
        "printed forms that differ": sum(e.printed is not None for e in eqs),
        "printed forms inconsistent in dimension": sum(
            e.printed is not None and not dimension_check(e.printed, paper).consistent for e in eqs),
        "symbolic checks": len(checked),
        "symbolic checks passed": sum(_is_zero(symbolic_residual(e)) for e in checked),
        "findings": len(fs),
        **{f"findings: {s}": sum(f.severity == s for f in fs) for s in SEVERITIES},
        "findings linked to an erratum": sum(f.erratum is not None for f in fs),
        "new findings": sum(f.erratum is None for f in fs),
    }


# --------------------------------------------------------------------------- renderings for the book
def _md(text):
    return str(text).replace("|", "\\|").replace("\n", " ")


def _code(text):
    return "`" + str(text).replace("`", "'") + "`"


def equations_markdown(paper="P1"):
    """The per-equation table: dimension of the held form, the printed form, the symbolic check, findings.

    Parameters
    ----------
    paper : {"P1", "P2"}, optional
        The paper whose :data:`EQUATIONS` are tabled; "P1" by default.

    Returns
    -------
    str
        A Markdown table, one row per :class:`Equation` of the paper.
    """
    by_eq = {}
    for f in FINDINGS.get(paper, ()):
        if f.equation:
            by_eq.setdefault(f.equation, []).append(f)
    rows = ["| equation | section | dimension of every term (held form) | printed form | symbolic check | "
            "findings |", "|---|---|---|---|---|---|"]
    for e in EQUATIONS[paper]:
        held = dimension_check(e)
        verdict = f"consistent, {format_dimension(held.dimension)}" if held.consistent else "**inconsistent**"
        if e.printed is None:
            printed = "as held"
        else:
            p = dimension_check(e.printed, paper)
            printed = "differs; consistent in dimension" if p.consistent else (
                "differs; **inconsistent in dimension**: " + ", ".join(sorted({d for _, d in p.terms})))
        r = symbolic_residual(e)
        check = "by hand" if r is None else ("derived − held = 0" if _is_zero(r) else "**derived − held ≠ 0**")
        links = ", ".join(finding_id(f) + (f" ({f.erratum})" if f.erratum else "") for f in by_eq.get(e.label, ()))
        name = f"{paper} {e.label}" if e.numbered else e.label
        rows.append(f"| {_md(name)} | {e.where} | {verdict} | {_md(printed)} | {check}: {_md(e.note)} | {links} |")
    return "\n".join(rows)


def findings_markdown(paper="P1"):
    """The findings grouped by severity, each with its quote, what is wrong, and its links.

    Parameters
    ----------
    paper : {"P1", "P2"}, optional
        The paper whose :data:`FINDINGS` are listed; "P1" by default.

    Returns
    -------
    str
        Markdown: a heading per severity (most serious first) and a paragraph per finding.
    """
    out = []
    fs = FINDINGS.get(paper, ())
    for s in SEVERITIES:
        group = [f for f in fs if f.severity == s]
        if not group:
            continue
        out.append(f"### {s} ({len(group)})\n")
        for f in group:
            links = []
            if f.erratum:
                links.append(f"erratum `{f.erratum}`")
            if f.claim:
                links.append(f"claim `{f.claim}`")
            if f.units:
                links.append("the printed form fails the dimension check")
            tail = f" ({'; '.join(links)})" if links else ""
            quote = " ".join(f.quote.split())
            out.append(f"**{finding_id(f)}**, {f.where}{tail}\n\n> {_code(quote)}\n\n{f.finding}\n")
    return "\n".join(out)


def table_1_units_markdown():
    """P1 Table 1's unit column against the dimension the audit gives each symbol.

    Returns
    -------
    str
        A Markdown table, one row per row of :data:`tyrewave.parameters.TABLE_1_ROWS`, with
        whether the two agree.
    """
    rows = ["| characteristic | symbol | Table 1 unit | audit's dimension | agree |", "|---|---|---|---|---|"]
    for name, sym, _, when, _, unit, _ in TABLE_1_ROWS:
        ours = UNITS["P1"][sym]
        ok = parse_unit(unit) == ours
        rows.append(f"| {name} ({when}) | {_code(sym)} | {unit} | {format_dimension(ours)} "
                    f"| {'yes' if ok else '**no**'} |")
    return "\n".join(rows)


def appendix_markdown(paper="P1"):
    """The paper's nomenclature, symbol by symbol, with the symbol the text uses and its dimension.

    Parameters
    ----------
    paper : {"P1", "P2"}, optional
        The paper whose nomenclature (:data:`APPENDIX`) is tabled; "P1" by default (P2 has
        none: a table without rows).

    Returns
    -------
    str
        A Markdown table, one row per entry of :data:`APPENDIX` for the paper.
    """
    rows = ["| printed symbol | printed meaning | symbol in the equations | dimension |", "|---|---|---|---|"]
    for printed, meaning, ours in APPENDIX[paper]:
        rows.append(f"| {_code(printed)} | {_md(meaning)} | {_code(ours)} | {format_dimension(UNITS[paper][ours])} |")
    return "\n".join(rows)


def cross_references_markdown(paper="P2"):
    """Where ``paper`` cites P1: its words, the place in P1 they point at, and the verdict.

    Parameters
    ----------
    paper : {"P2"}, optional
        The citing paper, a key of :data:`CROSS_REFERENCES`; "P2" by default.

    Returns
    -------
    str
        A Markdown table, one row per citation.
    """
    rows = ["| the citing text | points at | verdict |", "|---|---|---|"]
    for quote, target, _, verdict in CROSS_REFERENCES[paper]:
        rows.append(f"| {_code(' '.join(quote.split()))} | {target} | {_md(verdict)} |")
    return "\n".join(rows)
