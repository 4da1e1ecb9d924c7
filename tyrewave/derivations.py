"""Symbolic derivations of P1's equations, each set beside the printed form.

The book shows these steps; the tests assert that what is derived equals what
is implemented and where it differs from what is printed. Time convention
``exp(+i omega t)``, waves ``exp(-i k x)`` (:mod:`tyrewave.conventions`).
"""

from functools import lru_cache

import sympy as sp
from sympy.calculus.euler import euler_equations

__all__ = [
    "symbols",
    "equation_8",
    "equation_16",
    "equation_17",
    "foundation_terms",
    "foundation_cut_on",
    "line_force_solution",
    "shear_angles",
    "equation_34_printed",
    "input_mobility_limits",
    "sidewall_symbols",
    "sidewall_displacement_ratio",
    "sidewall_volume_slope",
    "sidewall_tension_stiffness",
    "sidewall_arc_bending",
    "sidewall_arc_position",
    "sidewall_dynamic_mass",
    "sidewall_forces",
    "straight_sidewall_paths",
    "line_strip",
    "pinned_strip",
    "strip_dispersion",
    "plate_symbols",
    "plate_energy",
    "plate_equations",
    "plate_mode_system",
    "plate_mode_edges",
    "plate_reduction",
    "plate_cut_ons",
    "plate_twist_dispersion",
    "ring_symbols",
    "ring_energy",
    "ring_bending_term",
    "ring_order_matrix",
    "ring_hub_matrix",
]


@lru_cache(maxsize=None)
def symbols():
    """The symbols of P1 section 2, as a dict (positive where physical)."""
    names = "B S N mu rhoI omega b"
    B, S, N, mu, rhoI, omega, b = sp.symbols(names, positive=True)
    return {
        "B": B, "S": S, "N": N, "mu": mu, "rhoI": rhoI, "omega": omega, "b": b,
        "k": sp.Symbol("k"), "x": sp.Symbol("x", real=True), "K": sp.Symbol("K"),
        "F": sp.Symbol("F"), "k1": sp.Symbol("k_1"), "k2": sp.Symbol("k_2"),
    }


def _harmonic_system(with_foundation):
    """P1 (3)-(7) [and (9)] for w = W e^{-ikx}, beta = Bt e^{-ikx}: two linear equations."""
    s = symbols()
    B, S, N, mu, rhoI, w, k, K = (s[n] for n in ("B", "S", "N", "mu", "rhoI", "omega", "k", "K"))
    W, Bt = sp.symbols("W beta")
    d = -sp.I * k  # d/dx of exp(-i k x)
    alpha = d * W - Bt  # (5)
    Q = S * alpha  # (7)
    M = -B * d * Bt  # (6)
    foundation = K * W if with_foundation else 0  # 2 K_s / b per area, (9) with i omega Z_s = 2 K_s
    vertical = sp.expand(d * Q + N * d**2 * W - (-(w**2) * mu * W + foundation))  # (3), (9)
    rotational = sp.expand(Q - d * M - (-(w**2) * rhoI * Bt))  # (4)
    return vertical, rotational, W, Bt


def _dispersion(with_foundation):
    vertical, rotational, W, Bt = _harmonic_system(with_foundation)
    A = sp.Matrix([[vertical.coeff(W), vertical.coeff(Bt)], [rotational.coeff(W), rotational.coeff(Bt)]])
    return sp.expand(A.det())


def equation_8():
    """P1 (8), derived and printed, both as polynomials in k (w = W e^{-ikx}).

    Returns
    -------
    derived, printed : sympy.Expr
        ``derived`` is the determinant of (3)-(7) divided so that its k^4
        coefficient is ``-(1 + N/S)`` as in (8); ``printed`` is (8) with
        d/dx -> -i k. Their difference simplifies to 0.
    """
    s = symbols()
    B, S, N, mu, rhoI, w, k = (s[n] for n in ("B", "S", "N", "mu", "rhoI", "omega", "k"))
    det = _dispersion(False)
    lead = sp.Poly(det, k).coeff_monomial(k**4)
    derived = sp.expand(det * (-(1 + N / S)) / lead)
    printed = (
        -(k**4) * (1 + N / S)
        + (-(k**2)) * (N / B - w**2 * rhoI / B * (1 + N / S) - mu * w**2 / S)
        + (mu * w**2 / B - w**4 * rhoI * mu / (S * B))
    )
    return derived, sp.expand(printed)


def _characteristic():
    s = symbols()
    B, S, N, mu, rhoI, w = (s[n] for n in ("B", "S", "N", "mu", "rhoI", "omega"))
    return {"Phi": N / S, "chi": N / B, "ks2": w**2 * mu / S, "kc2": w**2 * rhoI / B, "kb4": w**2 * mu / B}


def equation_16():
    """P1 (16) against P1 (10): the same equation in the normalised parameters.

    Returns
    -------
    from_10, printed_16 : sympy.Expr
        (10) as printed (the sidewall written as K = i omega Z_s / b) and (16)
        with Phi, chi, k_s, k_c, k_b substituted, both with d/dx -> -i k.
        Their difference simplifies to 0.
    """
    s = symbols()
    B, S, N, mu, rhoI, w, k, K = (s[n] for n in ("B", "S", "N", "mu", "rhoI", "omega", "k", "K"))
    c = _characteristic()
    d2, d4 = -(k**2), k**4
    from_10 = (
        -d4 * (1 + N / S)
        + d2 * (N / B - w**2 * rhoI / B * (1 + N / S) - mu * w**2 / S)
        + (mu * w**2 / B - K / B - w**4 * rhoI * mu / (S * B))
    )
    printed_16 = (
        -d4 * (1 + c["Phi"])
        + d2 * (c["chi"] - (1 + c["Phi"]) * c["kc2"] - c["ks2"])
        + (c["kb4"] - c["ks2"] * c["kc2"] - K / B)
    )
    return sp.expand(from_10), sp.expand(printed_16)


def equation_17():
    """P1 (17): what substituting w = W e^{-ikx} into (16) gives, and what is printed.

    Returns
    -------
    from_16, printed : sympy.Expr
        Both normalised to the k^4 coefficient ``1 + Phi``. ``from_16 - printed``
        is ``-2 (k_b^4 - k_s^2 k_c^2 - K/B)``: the printed constant term has the
        wrong sign (the foundation written with K = i omega Z_s / b).
    """
    s = symbols()
    k, K, B = s["k"], s["K"], s["B"]
    c = _characteristic()
    const = c["kb4"] - c["ks2"] * c["kc2"] - K / B
    mid = c["chi"] - (1 + c["Phi"]) * c["kc2"] - c["ks2"]
    # (16) with d^2/dx^2 -> -k^2, d^4/dx^4 -> k^4, then multiplied by -1
    from_16 = -(-(k**4) * (1 + c["Phi"]) + (-(k**2)) * mid + const)
    printed = k**4 * (1 + c["Phi"]) + k**2 * mid + const
    return sp.expand(from_16), sp.expand(printed)


def foundation_terms():
    """The dispersion relation with the sidewall foundation, derived from (3)-(7), (9).

    Returns
    -------
    dict
        ``"derived"``: the determinant normalised to k^4 coefficient 1 + Phi;
        ``"paper"``: (17) with its sign corrected, foundation only as -K/B in
        the constant (P1 (10)); ``"difference"``: derived - paper, which is
        ``K k^2 / S - K omega^2 rho I / (B S)``.
    """
    s = symbols()
    k, S, N = s["k"], s["S"], s["N"]
    det = _dispersion(True)
    lead = sp.Poly(det, k).coeff_monomial(k**4)
    derived = sp.expand(det * (1 + N / S) / lead)
    paper, _ = equation_17()
    return {"derived": derived, "paper": paper, "difference": sp.simplify(derived - paper)}


def foundation_cut_on():
    """The k = 0 root of the belt on a foundation: P2 (64) and the unmoved rotational cut-on.

    Returns
    -------
    dict
        ``"constant"``: the constant term of the derived dispersion relation
        (:func:`foundation_terms`), factored; it vanishes where ``K = omega^2 mu``
        (the belt/sidewall resonance, with K = 2 K_s / b: P2 (64) with the belt's
        mass) and where ``omega^2 = S / rho I`` (the rotational cut-on, whatever K);
        ``"roots"``: the positive omega that make it zero.
    """
    s = symbols()
    k, w = s["k"], s["omega"]
    const = sp.factor(foundation_terms()["derived"].subs(k, 0))
    return {"constant": const, "roots": sp.solve(sp.numer(sp.together(const)), w)}


def line_force_solution():
    """Solve the line-force problem of P1 section 3 symbolically, (23)-(33).

    Two free waves ``W_p e^{-i k_p x}`` in ``x > 0`` with the rotation of (25);
    boundary conditions at ``x = 0``: beta = 0 (28) and
    ``(S + N) dw/dx = -F/2`` (27) with (5), (7).

    Returns
    -------
    sympy.Expr
        The velocity ``i omega w(x)`` for x >= 0, in terms of k_1, k_2.
    """
    s = symbols()
    B, S, N, rhoI, w, x, F, k1, k2 = (s[n] for n in ("B", "S", "N", "rhoI", "omega", "x", "F", "k1", "k2"))
    W1, W2 = sp.symbols("W_1 W_2")
    def beta(kp, Wp):
        return -sp.I * kp * S * Wp / (S + B * kp**2 - w**2 * rhoI)  # from (4)-(7)
    eqs = [
        sp.Eq(beta(k1, W1) + beta(k2, W2), 0),  # (28)
        sp.Eq((S + N) * (-sp.I * k1 * W1 - sp.I * k2 * W2), -F / 2),  # (27) with beta(0) = 0
    ]
    sol = sp.solve(eqs, [W1, W2], dict=True)[0]
    return sp.I * w * (sol[W1] * sp.exp(-sp.I * k1 * x) + sol[W2] * sp.exp(-sp.I * k2 * x))


def shear_angles():
    """The shear angles of the two waves at x = 0, solved and as printed in P1 (29), (31), (32).

    Returns
    -------
    dict of (solved, printed) pairs of sympy expressions
        ``"alpha"``: alpha_1 + alpha_2 and (29) ``-F / (2 (S + N))``;
        ``"alpha_1"``: alpha_1 and (32); ``"alpha_2"``: alpha_2 and (31) applied to (32).
        Each alpha_p = -i k_p W_p - beta_p (P1 (5)) with the W_p of the line-force solution.
    """
    s = symbols()
    B, S, N, rhoI, w, F, k1, k2 = (s[n] for n in ("B", "S", "N", "rhoI", "omega", "F", "k1", "k2"))
    W1, W2 = sp.symbols("W_1 W_2")
    def beta(kp, Wp):
        return -sp.I * kp * S * Wp / (S + B * kp**2 - w**2 * rhoI)
    sol = sp.solve(
        [beta(k1, W1) + beta(k2, W2), (S + N) * (-sp.I * k1 * W1 - sp.I * k2 * W2) + F / 2], [W1, W2], dict=True
    )[0]
    def alpha(kp, Wp):
        return -sp.I * kp * Wp - beta(kp, Wp)
    a1, a2 = sp.simplify(alpha(k1, sol[W1])), sp.simplify(alpha(k2, sol[W2]))
    kc2 = w**2 * rhoI / B
    a1_printed = -F / (2 * (S + N)) * (k1**2 - kc2) / (k1**2 - k2**2)  # (32)
    a2_printed = -a1_printed * (k2**2 - kc2) / (k1**2 - kc2)  # (31)
    return {
        "alpha": (sp.simplify(a1 + a2), -F / (2 * (S + N))),
        "alpha_1": (a1, a1_printed),
        "alpha_2": (a2, a2_printed),
    }


def equation_34_printed():
    r"""P1 (34) as printed, with ``k_cx^2 = omega^2 rho I / B`` (14).

    .. math::

        \dot w = \frac{\omega F}{2(S_x + N_x)(k_1^2 - k_2^2)} \left\{\frac{1}{k_1}\left[(k_1^2 - k_{cx}^2)
        + \frac{S_x}{B_x}\right] e^{-ik_1x} - \frac{1}{k_2}\left[(k_2^2 - k_{cx}^2)
        + \frac{S_x}{B_x}\right] e^{-ik_2x}\right\}

    Returns
    -------
    sympy.Expr
        The velocity w_dot [m/s] of a line force per width F [N/m] at x, in the symbols of
        :func:`symbols` (``B, S, N, rhoI, omega, x, F, k_1, k_2``).
    """
    s = symbols()
    B, S, N, rhoI, w, x, F, k1, k2 = (s[n] for n in ("B", "S", "N", "rhoI", "omega", "x", "F", "k1", "k2"))
    kc2 = w**2 * rhoI / B
    return (w * F / (2 * (S + N) * (k1**2 - k2**2))) * (
        (1 / k1) * ((k1**2 - kc2) + S / B) * sp.exp(-sp.I * k1 * x)
        - (1 / k2) * ((k2**2 - kc2) + S / B) * sp.exp(-sp.I * k2 * x)
    )


def input_mobility_limits():
    """P1 (34) at x = 0 as one symmetric sum over the roots, and its limits P1 (35)-(37).

    Returns
    -------
    dict of (derived, expected) pairs of sympy expressions, per unit force per width
        ``"sum"``: (34) at x = 0 and ``omega / (2 (S + N)(k_1 + k_2)) (1 - (S/B - k_c^2) / (k_1 k_2))``;
        ``"string"``: that sum for S -> oo, rho I = 0 (the tensioned Euler beam, roots of
        ``B k^4 + N k^2 - mu omega^2 = 0``), then B -> 0, and (35) with the tension wavenumber k_tx;
        ``"bending"``: S -> oo, rho I = 0, N = 0 (k_1 = k_b, k_2 = -i k_b), and (36);
        ``"shear"``: N = 0, rho I = 0 (roots of ``k^4 - k_s^2 k^2 - k_b^4 = 0``), B -> oo, and (37);
        ``"high-frequency roots"``: the omega^4 terms of the corrected (17) with k = omega kappa, divided by
        omega^4, and their factors ``((S + N) kappa^2 - mu)(B kappa^2 - rho I) / (B S)``;
        ``"high frequency"``: omega -> oo with ``k_p = omega kappa_p``, the kappa_p^2 the roots of those
        factors (``mu / (S + N)`` and ``rho I / B``), and ``1 / (2 sqrt((S + N) mu))``.
        Each pair's difference simplifies to 0. Roots with Im k <= 0 (waves exp(-i k x) under exp(+i omega t)).
    """
    s = symbols()
    B, S, N, mu, rhoI, w, x, F, k1, k2 = (
        s[n] for n in ("B", "S", "N", "mu", "rhoI", "omega", "x", "F", "k1", "k2")
    )
    kc2 = w**2 * rhoI / B
    total = w / (2 * (S + N) * (k1 + k2)) * (1 - (S / B - kc2) / (k1 * k2))
    out = {"sum": (equation_34_printed().subs({x: 0, F: 1}), total)}
    # the tensioned Euler beam, then the string
    euler = sp.limit(total.subs(rhoI, 0), S, sp.oo)
    disc = sp.sqrt(N**2 + 4 * B * mu * w**2)
    string_roots = {k1: sp.sqrt((disc - N) / (2 * B)), k2: -sp.I * sp.sqrt((disc + N) / (2 * B))}
    kt = w * sp.sqrt(mu / N)  # (11)
    out["string"] = (sp.limit(euler.subs(string_roots), B, 0, "+"), kt / (2 * w * mu))
    kb = (w**2 * mu / B) ** sp.Rational(1, 4)  # (12)
    out["bending"] = (euler.subs(N, 0).subs({k1: kb, k2: -sp.I * kb}), kb * (1 - sp.I) / (4 * w * mu))
    ks2, kb4 = w**2 * mu / S, w**2 * mu / B  # (13), (12)
    d = sp.sqrt(ks2**2 + 4 * kb4)
    shear_roots = {k1: sp.sqrt((ks2 + d) / 2), k2: -sp.I * sp.sqrt((d - ks2) / 2)}
    out["shear"] = (sp.limit(total.subs({N: 0, rhoI: 0}).subs(shear_roots), B, sp.oo), sp.sqrt(ks2) / (2 * w * mu))
    kappa = sp.Symbol("kappa", positive=True)
    from_16, _ = equation_17()
    leading = sp.factor(sp.limit(from_16.subs({s["K"]: 0, s["k"]: w * kappa}) / w**4, w, sp.oo))
    kap2 = sp.solve(leading, kappa**2) if leading.has(kappa) else []
    kap2 = [r for r in sp.solve(sp.Poly(leading, kappa).as_expr().subs(kappa**2, sp.Symbol("q")), sp.Symbol("q"))]
    kp = [sp.sqrt(r) for r in kap2]
    out["high-frequency roots"] = (leading, ((S + N) * kappa**2 - mu) * (B * kappa**2 - rhoI) / (B * S))
    high = sp.limit(total.subs({k1: w * kp[0], k2: w * kp[1]}), w, sp.oo)
    out["high frequency"] = (high, 1 / (2 * sp.sqrt((S + N) * mu)))
    return out


# --------------------------------------------------------------------------- P2 section 2: the sidewall
def sidewall_symbols():
    """The symbols of P2 section 2: theta, l_s, b, P, B_s, mu_s (positive).

    Returns
    -------
    dict of str to sympy.Symbol
        Keys ``"theta"`` (the sidewall's half-angle [rad]), ``"ls"`` (its length l_s [m]),
        ``"b"`` (the belt's width [m]), ``"P"`` (the pressure [Pa]), ``"Bs"`` (the bending
        stiffness B_s [N m]) and ``"mus"`` (the mass per area mu_s [kg/m^2]).
    """
    return dict(zip(("theta", "ls", "b", "P", "Bs", "mus"), sp.symbols("theta l_s b P B_s mu_s", positive=True),
                    strict=True))


def sidewall_displacement_ratio():
    """P2 (6): w_s/w from (3)-(5), derived, and as printed.

    Returns
    -------
    derived, printed : sympy.Expr
    """
    s = sidewall_symbols()
    t, ls = s["theta"], s["ls"]
    h = ls * sp.sin(t) / t  # (3)
    ws = ls * (1 - sp.cos(t)) / (2 * t)  # (4)
    derived = sp.simplify(sp.diff(ws, t) / sp.diff(h, t))  # (5)
    printed = t / 2 * (t * sp.cos(t) + sp.sin(t)) / (t * sp.cos(t) - sp.sin(t))
    return derived, printed


def sidewall_volume_slope():
    r"""P2 (14) against the derivative of (13), the air volume enclosed per unit length of tyre.

    .. math::

        V = b l_s\left(\frac{\sin\theta}{\theta} + \frac{l_s}{b}\,\frac{1}{2\theta}
        \left(1 - \frac{\sin 2\theta}{2\theta}\right)\right), \quad
        \frac{dV}{d\theta} = \frac{b l_s}{\theta^2}(\theta\cos\theta - \sin\theta)
        \left(1 - \frac{l_s\cos\theta}{b\theta}\right)

    Returns
    -------
    derived, printed : sympy.Expr
        ``dV/d theta`` of (13), differentiated, and (14) as printed [m^2], in the symbols of
        :func:`sidewall_symbols`.
    """
    s = sidewall_symbols()
    t, ls, b = s["theta"], s["ls"], s["b"]
    V = b * ls * (sp.sin(t) / t + (ls / b) / (2 * t) * (1 - sp.sin(2 * t) / (2 * t)))
    printed = b * ls / t**2 * (t * sp.cos(t) - sp.sin(t)) * (1 - ls * sp.cos(t) / (b * t))
    return sp.diff(V, t), printed


def sidewall_tension_stiffness():
    """P2 (15)-(18): K_T from (11) and (3), the printed (17), and (18) from (7).

    Returns
    -------
    dict
        ``"derived"`` (15) evaluated, ``"printed_17"``, ``"small_angle"`` (17) with the
        truncations (7) substituted, ``"printed_18"``.
    """
    s = sidewall_symbols()
    t, ls, b, P = s["theta"], s["ls"], s["b"], s["P"]
    F = P * (ls * sp.cos(t) / t - b)  # (11)
    h = ls * sp.sin(t) / t  # (3)
    derived = sp.simplify(sp.diff(F, t) / 2 / sp.diff(h, t))
    printed_17 = -P / 2 * (t * sp.sin(t) + sp.cos(t)) / (t * sp.cos(t) - sp.sin(t))
    trunc = {sp.sin(t): t - t**3 / 6, sp.cos(t): 1 - t**2 / 2}
    small = sp.simplify(printed_17.subs(trunc))
    printed_18 = P * (6 + 3 * t**2 - t**4) / (4 * t**3)
    return {"derived": derived, "printed_17": printed_17, "small_angle": small, "printed_18": printed_18}


def sidewall_arc_bending():
    """P2 (22)-(26): the pinned arc's stiffness by complementary energy, and its small-angle series.

    Returns
    -------
    dict
        ``"derived"`` K_b from (22)-(24); ``"printed_25"``; ``"series"`` the leading
        term of (25) at small theta0 (30 B_s / (theta0^2 l_s^3)); ``"printed_26"``.
    """
    s = sidewall_symbols()
    t0, ls, Bs = s["theta"], s["ls"], s["Bs"]
    F, th = sp.symbols("F vartheta", real=True)
    R = ls / (2 * t0)
    M = F * R * (sp.cos(th) - sp.cos(t0))  # (22)
    C = sp.integrate(M**2 / (2 * Bs) * R, (th, -t0, t0))  # (23)
    w = sp.diff(C, F)  # (24)
    derived = sp.simplify(F / w)
    printed_25 = 16 * Bs / ls**3 * t0**3 / (4 * t0 + 2 * t0 * sp.cos(2 * t0) - 3 * sp.sin(2 * t0))
    series = sp.limit(printed_25 * t0**2, t0, 0) / t0**2
    return {"derived": derived, "printed_25": printed_25, "series": series,
            "printed_26": 32 * Bs / (t0**2 * ls**3)}


def sidewall_arc_position():
    """The material point at arc length s of one sidewall, P2 Figure 2: (x, y) as sympy expressions.

    The hub end (s = 0) is the origin and fixed; the chord is the y axis, so the
    belt edge (s = l_s) sits at y = l_s sin(theta) / theta, the height (3), and
    moves radially only. The arc, of radius R = l_s / (2 theta), bulges towards
    +x: its centre is at (-R cos theta, R sin theta), and the point at arc length
    s is at the angle psi = -theta + s / R from it. Its midpoint bulges by
    R (1 - cos theta), the bulge (4).

    Returns
    -------
    x, y, s : sympy.Expr, sympy.Expr, sympy.Symbol
    """
    p = sidewall_symbols()
    t, ls = p["theta"], p["ls"]
    s = sp.Symbol("s", positive=True)
    R = ls / (2 * t)
    psi = -t + s / R
    return R * (sp.cos(psi) - sp.cos(t)), R * (sp.sin(t) + sp.sin(psi)), s


@lru_cache(maxsize=None)
def sidewall_dynamic_mass():
    """The dynamic mass of one sidewall by Rayleigh's principle, beside the forms of P2 (10) and (27).

    The arc of :func:`sidewall_arc_position`, inextensible and circular, swings
    with its half-angle theta: a material point keeps its arc length s. Its
    velocity is ``(dr/dtheta) theta_dot``, so the kinetic energy per unit
    length of belt is ``T = (1/2) mu_s theta_dot^2 int_0^l_s |dr/dtheta|^2 ds``,
    and with the belt displacement ``w_dot = (d height / d theta) theta_dot``,
    ``T = (1/2) m_dyn w_dot^2``.

    Returns
    -------
    dict of sympy.Expr
        ``"integral"``: ``int_0^l_s |dr/dtheta|^2 ds`` [m^3];
        ``"derived"``: m_dyn [kg/m], the integral times mu_s over ``(d height/dtheta)^2``;
        ``"series"``: its small-angle series to theta^2 (with the O term);
        ``"lateral"``, ``"vertical"``: the shares of the x and y motion in m_dyn;
        ``"equilibrium"``: ``m_s (1 - (w_s/w) cot theta)`` from (1)-(2), (10) with the
        derived (6), both sidewalls; ``"printed_27"``: the mass coefficient of (27);
        with ``m_s = mu_s l_s / 2``.
    """
    p = sidewall_symbols()
    t, ls, mu = p["theta"], p["ls"], p["mus"]
    x, y, s = sidewall_arc_position()
    dh = sp.diff(ls * sp.sin(t) / t, t)  # (3)
    def share(c):
        return sp.simplify(mu * sp.integrate(sp.expand(sp.diff(c, t) ** 2), (s, 0, ls)) / dh**2)
    lateral, vertical = share(x), share(y)
    integral = sp.simplify(sp.integrate(sp.expand(sp.simplify(sp.diff(x, t) ** 2 + sp.diff(y, t) ** 2)), (s, 0, ls)))
    derived = sp.simplify(mu * integral / dh**2)
    ms = mu * ls / 2
    ratio, _ = sidewall_displacement_ratio()
    return {
        "integral": integral,
        "derived": derived,
        "series": sp.series(derived, t, 0, 3),
        "lateral": lateral,
        "vertical": vertical,
        "equilibrium": ms * (1 - ratio * sp.cos(t) / sp.sin(t)),
        "printed_27": ms * (1 + 3 * (6 - 5 * t**2 + t**4) / (t**2 * (6 - t**2))),
    }


def sidewall_forces():
    """P2 (1)-(2) to (9)-(10): the sidewall tension and the force on the belt, with the ratio (6) derived.

    Solve one arc's horizontal equilibrium (2) for N_y, with the bulge's
    acceleration ``w_s'' = (w_s/w) w''`` from (5), and substitute it in the belt's
    vertical equilibrium (1); ``a`` stands for the belt's acceleration ``w''``.

    Returns
    -------
    dict of sympy.Expr
        ``"tension"``, ``"force"``: N_y and F with the ratio (6) as derived;
        ``"ratio_8"``: (6) with the truncations (7), ``-(3/theta - theta)/4``;
        ``"tension_9"``, ``"force_10"``: (9) and (10) with ``ratio_8`` (the book's);
        ``"printed_9"``, ``"printed_10"``: as P2 prints them (the same steps with the
        printed (8), ``-3/theta + theta``); ``"force_10_printed_8"``: (1)-(2) carried
        through with the printed (8), which is ``"printed_10"``; ``"a"``, ``"ms"``: the
        symbols of w'' and m_s.
    """
    p = sidewall_symbols()
    t, ls, b, P = p["theta"], p["ls"], p["b"], p["P"]
    a, ms, N, r = sp.symbols("a m_s N_y r", real=True)
    R = ls / (2 * t)
    N_r = sp.solve(sp.Eq(2 * sp.sin(t) * (P * R - N), ms * r * a), N)[0]  # (2), w_s'' = r w''
    F_r = 2 * N_r * sp.cos(t) - P * b + ms * a  # (1)
    derived, _ = sidewall_displacement_ratio()
    ratio_8 = sp.factor(sp.simplify(derived.subs({sp.sin(t): t - t**3 / 6, sp.cos(t): 1 - t**2 / 2})))  # (7)
    return {
        "tension": N_r.subs(r, derived),
        "force": F_r.subs(r, derived),
        "ratio_8": ratio_8,
        "tension_9": N_r.subs(r, ratio_8),
        "force_10": F_r.subs(r, ratio_8),
        "printed_9": P * ls / (2 * t) + ms * a / (2 * sp.sin(t)) * (3 / t - t),
        "printed_10": sp.cos(t) / t * (P * ls + 3 * ms * a / sp.sin(t) * (1 - t**2 / 3)) - P * b + ms * a,
        "force_10_printed_8": F_r.subs(r, -3 / t + t),
        "a": a,
        "ms": ms,
    }


# --------------------------------------------------------------- P2 section 3: the straightened sidewall
def straight_sidewall_paths():
    """P2 (29)-(35): the belt displacement split along and across the straight strip.

    Returns
    -------
    dict of sympy.Expr
        ``"w_s"``, ``"u"``: (30)-(31) solved (``w sin theta``, ``w cos theta``);
        ``"input"``: F / w from (29), (33) (P2 (34));
        ``"transfer_printed"``: F_T / w from (32), (33) as printed (P2 (35));
        ``"transfer"``: the radial force delivered to the hub, ``-(Q_2 sin + N_2 cos) / w``,
        with Q_2, N_2 the forces the hub puts in (the convention of (36) and (53)).
    """
    t = sp.Symbol("theta", positive=True)
    w, ws, u = sp.symbols("w w_s u")
    KQ, KN, KQT, KNT = sp.symbols("K_Q K_N K_QT K_NT")
    sol = sp.solve([sp.Eq(w, ws * sp.sin(t) + u * sp.cos(t)), sp.Eq(0, ws * sp.cos(t) - u * sp.sin(t))],
                   [ws, u], dict=True)[0]  # (30), (31)
    Q1, N1, Q2, N2 = KQ * sol[ws], KN * sol[u], KQT * sol[ws], KNT * sol[u]  # (33)
    return {
        "w_s": sp.simplify(sol[ws]), "u": sp.simplify(sol[u]),
        "input": sp.expand(sp.simplify((Q1 * sp.sin(t) + N1 * sp.cos(t)) / w)),  # (29)
        "transfer_printed": sp.expand(sp.simplify((-Q2 * sp.sin(t) + N2 * sp.cos(t)) / w)),  # (32)
        "transfer": sp.expand(sp.simplify(-(Q2 * sp.sin(t) + N2 * sp.cos(t)) / w)),
    }


def line_strip():
    """A strip of tension T across the sidewall, held at y = l, driven at y = 0: P2 (36), (54), (57), (59)-(63).

    The field (the rod's displacement u, or the membrane's w) is
    ``A (e^{-i k' y} - alpha e^{i k' y})``, ``alpha = e^{-2 i k' l}``: the outgoing wave and
    its reflection with r = -1 from the held end. The force that holds the edge
    y = 0 is ``-T d/dy`` there; the force the hub puts in is ``+T d/dy`` at y = l.
    With ``T k^2 = omega^2 mu`` (k the free wavenumber) and k' the normal wavenumber
    (59) (k' = k at normal incidence).

    Returns
    -------
    dict of sympy.Expr
        ``"input"``, ``"transfer"``: K and K_T (the force the hub puts in) from the field;
        ``"input_formula"``, ``"transfer_formula"``: ``i T k' (1 + alpha)/(1 - alpha)``,
        ``-i T k' 2 alpha^{1/2}/(1 - alpha)``; ``"input_printed"``: the printed
        ``i omega^2 mu / k' (1 + alpha)/(1 - alpha)`` of (57), (62); ``"static"``, ``"static_transfer"``: the
        limits k' -> 0 of both; ``"evanescent"``: ``"input"`` at ``k' = -i k_e``, rewritten
        in hyperbolic functions.
    """
    T, k, l, ke = sp.symbols("T k l_s k_e", positive=True)
    kp, y, A = sp.Symbol("k'", positive=True), sp.Symbol("y", real=True), sp.Symbol("A")
    alpha = sp.exp(-2 * sp.I * kp * l)
    field = A * (sp.exp(-sp.I * kp * y) - alpha * sp.exp(sp.I * kp * y))
    w0 = field.subs(y, 0)
    K = sp.simplify(-T * sp.diff(field, y).subs(y, 0) / w0)
    KT = sp.simplify(T * sp.diff(field, y).subs(y, l) / w0)
    ratio = (1 + alpha) / (1 - alpha)
    mu_omega2 = T * k**2  # omega^2 mu = T k^2
    return {
        "field": field, "held_end": sp.simplify(field.subs(y, l)),
        "input": K, "transfer": KT,
        "input_formula": sp.I * T * kp * ratio,
        "transfer_formula": -sp.I * T * kp * 2 * sp.exp(-sp.I * kp * l) / (1 - alpha),
        "input_printed": sp.I * mu_omega2 / kp * ratio,
        "static": sp.limit(K, kp, 0), "static_transfer": sp.limit(KT, kp, 0),
        "evanescent": sp.simplify((K.subs(kp, -sp.I * ke)).rewrite(sp.exp).rewrite(sp.coth)),
        "symbols": {"T": T, "k": k, "l": l, "kp": kp, "ke": ke},
    }


def pinned_strip():
    """P2 (44)-(55): the tensioned strip across the sidewall, pinned at both ends, from P2's three waves.

    ``w = A (e^{-i k_1 y} - alpha e^{i k_1 y}) + B e^{-k_e y}`` (45), with ``h = e^{-i k_1 l_s}``,
    ``alpha = h^2``; zero moment at y = 0 (46); the force that holds the edge
    ``F = -(Q + N_y w')`` with ``Q = -B_s w'''`` (48)-(49) (P1 (27)'s sign); at the hub
    the evanescent wave from the belt edge has died (``e^{-k_e l_s} -> 0``).

    Returns
    -------
    dict of sympy.Expr
        ``"hub_44"``, ``"hub_45"``: the travelling part at the hub y = l_s of (44) as printed
        (its reflected wave written ``e^{-i k_1 y}``) and of (45): only (45) vanishes there;
        ``"B_over_A"`` (47); ``"K_Q"`` the input stiffness derived; ``"printed_50"``,
        ``"corrected_50"`` (with ``k_e^2 - chi`` in its second term); ``"K_QT"`` the force
        the hub puts in, derived; ``"printed_53"``; ``"tension_limit"``: the ratio of
        ``K_Q`` to ``i N_y k_1 (1 + alpha)/(1 - alpha)`` (54) as ``k_e -> oo`` with ``chi = k_e^2 - k_1^2``;
        ``"bending_K_Q"``: ``K_Q`` at ``k_1 = k_e = k_b``, ``chi = 0``, and ``"printed_55"``.
    """
    k1, ke, Bs, chi, kb = sp.symbols("k_1 k_e B_s chi_y k_b", positive=True)
    A, h, Bc = sp.symbols("A h B")
    alpha = h**2
    def trav(n, yv):
        return A * ((-sp.I * k1) ** n * sp.exp(-sp.I * k1 * yv)
                    - alpha * (sp.I * k1) ** n * sp.exp(sp.I * k1 * yv))
    def ev(n, yv):
        return Bc * (-ke) ** n * sp.exp(-ke * yv)
    def d(n):
        return trav(n, 0) + ev(n, 0)  # the n-th derivative of (45) at y = 0
    B_over_A = sp.solve(sp.Eq(d(2), 0), Bc)[0] / A  # (46)
    sub = {Bc: B_over_A * A}
    N = Bs * chi
    force0 = (Bs * d(3) - N * d(1)).subs(sub)  # -(Q + N w'), Q = -B_s w'''
    KQ = sp.simplify(force0 / d(0).subs(sub))
    # at the hub: the travelling part only; e^{-i k_1 l} = h
    def at_l(n):
        return A * ((-sp.I * k1) ** n * h - alpha * (sp.I * k1) ** n / h)
    F_l = sp.simplify(Bs * at_l(3) - N * at_l(1))  # (51): -(Q + N w') at y = l, the force delivered
    KQT = sp.simplify(-F_l / d(0).subs(sub))  # the force the hub puts in
    hub_44 = sp.simplify(A * (1 - alpha) * h)  # (44) as printed, r = -1, both waves e^{-i k_1 y}, at y = l
    hub_45 = sp.simplify(A * (h - alpha / h))  # (45) at y = l: 0
    a = alpha
    lead = Bs * k1 * ke
    printed_50 = lead * (sp.I * ke * (1 + a) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - a))
                         - k1 * (ke**2 + chi) / (ke**2 + k1**2))
    corrected_50 = lead * (sp.I * ke * (1 + a) * (k1**2 + chi) / ((ke**2 + k1**2) * (1 - a))
                           - k1 * (ke**2 - chi) / (ke**2 + k1**2))
    printed_53 = -2 * Bs * sp.I * k1 * ke**2 * h * (k1**2 + chi) / ((1 - a) * (ke**2 + k1**2))
    exact = {chi: ke**2 - k1**2}  # k_1^2 + k_2^2 = -chi from (40), k_2 = -i k_e
    tension = sp.limit(sp.simplify(KQ.subs(exact) / (sp.I * Bs * ke**2 * k1 * (1 + a) / (1 - a))), ke, sp.oo)
    bending = sp.simplify(KQ.subs({chi: 0}).subs({k1: kb, ke: kb}))
    printed_55 = sp.I * Bs * kb**4 / kb * ((1 + a) / (1 - a) + sp.I)  # omega^2 mu_s = B_s k_b^4
    return {
        "B_over_A": sp.simplify(B_over_A), "K_Q": KQ, "printed_50": printed_50, "corrected_50": corrected_50,
        "K_QT": KQT, "force_at_hub": F_l, "printed_53": printed_53, "exact": exact,
        "hub_44": hub_44, "hub_45": hub_45, "tension_limit": tension, "bending_K_Q": bending, "printed_55": printed_55,
        "symbols": {"k1": k1, "ke": ke, "Bs": Bs, "chi": chi, "kb": kb, "h": h},
    }


def strip_dispersion():
    """P2 (37)-(43): the tensioned strip across the sidewall, its two roots and their limits.

    Substituting ``w = W e^{-i k y}`` into (37) (d/dy -> -i k) gives (39); its roots in k^2
    are (40). With ``r = k_b^2 / chi`` (``k_b^2 = k_t^2`` at the regime change (56); r -> 0
    where tension dominates, r -> oo where bending does) the limits are ratios that tend to 1.

    Returns
    -------
    dict
        ``"equation_39"``: (37) divided by ``-W e^{-iky}``; ``"roots"``: (k_1^2, k_2^2) of (40);
        ``"sum"``, ``"product"`` of the roots (``-chi``, ``-k_b^4``); ``"limits"``: for each of
        (41a), (41b), (42a), (42b), (43a), (43b) corrected and (43b) printed, the pair of
        limits (r -> 0, r -> oo) of approximation / exact root.
    """
    k, chi, kb = sp.Symbol("k"), sp.Symbol("chi_y", positive=True), sp.Symbol("k_b", positive=True)
    y, W = sp.Symbol("y", real=True), sp.Symbol("W")
    w = W * sp.exp(-sp.I * k * y)
    eq37 = -sp.diff(w, y, 4) + chi * sp.diff(w, y, 2) + kb**4 * w
    eq39 = sp.expand(sp.simplify(eq37 / (-w)))
    K2 = sp.Symbol("K2")  # k^2
    # k_1^2 the root with + sqrt (travelling), k_2^2 the one with - sqrt (evanescent)
    k1s, k2s = sorted(sp.solve(eq39.subs(k**4, K2**2).subs(k**2, K2), K2),
                      key=lambda e: -float(e.subs({chi: 1, kb: 1})))
    r = sp.Symbol("r", positive=True)
    def on_r(e):
        return sp.simplify(e.subs(chi, kb**2 / r))
    kt2 = kb**4 / chi  # omega^2 mu_s / N_y
    approx = {
        "41a": (kt2, k1s), "41b": (-chi, k2s), "42a": (kb**2, k1s), "42b": (-kb**2, k2s),
        "43a": (kt2 * kb**2 / (kt2 + kb**2), k1s), "43b corrected": (-(chi + kb**2), k2s),
        "43b printed": (-chi * kb**2 / (chi + kb**2), k2s),
    }
    limits = {name: tuple(sp.limit(on_r(a / e), r, lim) for lim in (0, sp.oo)) for name, (a, e) in approx.items()}
    return {"equation_39": eq39, "roots": (k1s, k2s), "sum": sp.simplify(k1s + k2s),
            "product": sp.simplify(k1s * k2s), "limits": limits, "symbols": {"k": k, "chi": chi, "kb": kb}}


# ------------------------------------------------------- P1 section 4: the belt as an orthotropic Mindlin plate
@lru_cache(maxsize=None)
def plate_symbols():
    """The symbols of the orthotropic Mindlin plate strip: the x-direction ones of :func:`symbols`, and the y ones.

    Returns
    -------
    dict of str to sympy.Symbol
        ``"B"``, ``"S"``, ``"N"``, ``"rhoI"``, ``"mu"``, ``"omega"``, ``"k"``, ``"K"`` as in :func:`symbols`
        (B_x, S_x, N_x, rho I_x, mu_x, omega, the axial wavenumber k and the sidewalls' modal stiffness per
        area K); ``"By"``, ``"Sy"``, ``"Ny"``, ``"rhoIy"`` (B_y [N m], S_y [N/m], N_y [N/m], rho I_y [kg]),
        ``"ky"`` (the cross-belt wavenumber k_y = m pi / b [rad/m]), ``"Dxy"`` (the twist stiffness D_xy
        [N m], not in the papers), ``"m"`` (the mode order, an integer), ``"x"``, ``"y"``, ``"t"``
        (coordinates and time) and ``"W"``, ``"Px"``, ``"Py"`` (the amplitudes of w, psi_x, psi_y).
    """
    s = symbols()
    By, Sy, Ny, rhoIy, Dxy = sp.symbols("B_y S_y N_y rhoI_y D_xy", positive=True)
    return {
        **{n: s[n] for n in ("B", "S", "N", "rhoI", "mu", "omega", "k", "K", "b")},
        "By": By, "Sy": Sy, "Ny": Ny, "rhoIy": rhoIy, "Dxy": Dxy,
        "ky": sp.Symbol("k_y", positive=True), "m": sp.Symbol("m", integer=True, nonnegative=True),
        "x": s["x"], "y": sp.Symbol("y", real=True), "t": sp.Symbol("t", real=True),
        "W": sp.Symbol("W"), "Px": sp.Symbol("P_x"), "Py": sp.Symbol("P_y"),
    }


def _plate_fields():
    p = plate_symbols()
    return tuple(sp.Function(n)(p["x"], p["y"], p["t"]) for n in ("w", "psi_x", "psi_y"))


def plate_energy(twist=False):
    r"""Energy densities of the orthotropic Mindlin plate under tension, per unit area of belt.

    The fields are the displacement w and the bending rotations psi_x, psi_y (P1's beta_x, with
    ``dw/dx = alpha_x + beta_x``, P1 (5); the shear angles are ``w_x - psi_x`` and ``w_y - psi_y``):

    .. math::

        U = \tfrac12\left[B_x\psi_{x,x}^2 + B_y\psi_{y,y}^2 + S_x(w_{,x} - \psi_x)^2 + S_y(w_{,y} - \psi_y)^2
        + D_{xy}(\psi_{x,y} + \psi_{y,x})^2\right], \quad
        V = \tfrac12\left(N_xw_{,x}^2 + N_yw_{,y}^2\right), \quad
        T = \tfrac12\left(\mu\dot w^2 + \rho I_x\dot\psi_x^2 + \rho I_y\dot\psi_y^2\right)

    No Poisson coupling (P1 (38) neglects its cross-modulus B_xy); the twist term (``twist=True``, not in the
    papers) is the Mindlin form of that cross-modulus: in the Kirchhoff limit it gives P1 (38)'s
    ``2 B_xy d^4 w / dx^2 dy^2`` with ``B_xy = 2 D_xy``.

    Parameters
    ----------
    twist : bool, optional
        Keep the twist term ``D_xy``; False (P1's plate) by default.

    Returns
    -------
    dict of sympy.Expr
        ``"strain"`` U, ``"tension"`` V (the tension's potential) and ``"kinetic"`` T [J/m^2], and
        ``"lagrangian"`` ``T - U - V``, in the fields w, psi_x, psi_y of (x, y, t).
    """
    p = plate_symbols()
    w, px, py = _plate_fields()
    x, y, t = p["x"], p["y"], p["t"]
    D = p["Dxy"] if twist else 0
    U = (p["B"] * sp.diff(px, x) ** 2 + p["By"] * sp.diff(py, y) ** 2 + p["S"] * (sp.diff(w, x) - px) ** 2
         + p["Sy"] * (sp.diff(w, y) - py) ** 2 + D * (sp.diff(px, y) + sp.diff(py, x)) ** 2) / 2
    V = (p["N"] * sp.diff(w, x) ** 2 + p["Ny"] * sp.diff(w, y) ** 2) / 2
    T = (p["mu"] * sp.diff(w, t) ** 2 + p["rhoI"] * sp.diff(px, t) ** 2 + p["rhoIy"] * sp.diff(py, t) ** 2) / 2
    return {"strain": U, "tension": V, "kinetic": T, "lagrangian": T - U - V}


@lru_cache(maxsize=None)
def plate_equations(twist=False):
    """The plate's three equations of motion, the Euler-Lagrange equations of :func:`plate_energy`.

    Parameters
    ----------
    twist : bool, optional
        With the twist stiffness D_xy; False by default.

    Returns
    -------
    tuple of sympy.Expr
        The left-hand sides (each ``= 0``) of the equations for w (vertical balance, P1 (3) in two
        directions), psi_x and psi_y (the rotational balances, P1 (4) in x and its twin in y), in the fields
        of (x, y, t), without external load.
    """
    p = plate_symbols()
    eqs = euler_equations(plate_energy(twist)["lagrangian"], list(_plate_fields()), [p["x"], p["y"], p["t"]])
    return tuple(sp.expand(e.lhs) for e in eqs)


def _mode_shapes(p, shape_w):
    """P1 (42) for w, with psi_x of w's shape and psi_y of its y-derivative's, as exp(i(omega t - k x)) waves."""
    w, px, py = _plate_fields()
    y, ky = p["y"], p["ky"]
    wave = sp.exp(sp.I * (p["omega"] * p["t"] - p["k"] * p["x"]))
    cross = shape_w(ky * y)
    across = sp.diff(cross, y) / ky  # sin for a cosine w, -cos for a sine w
    return {w: p["W"] * cross * wave, px: p["Px"] * cross * wave, py: p["Py"] * across * wave}, (cross, across, wave)


@lru_cache(maxsize=None)
def plate_mode_system(twist=False):
    r"""The plate's equations for P1's cross-belt mode shapes: the 3x3 system in (k, omega).

    With ``w = W cos(k_y y) e^{i(omega t - k x)}`` (P1 (42), even m), ``psi_x = P_x cos(k_y y) e^{...}`` and
    ``psi_y = P_y sin(k_y y) e^{...}`` (the shape of ``w_y``), each equation of :func:`plate_equations` is its
    mode shape times a constant: the y-dependence separates exactly, with or without twist. The sidewalls
    enter as the modal stiffness per area K on the vertical balance (P1 (45)-(46), corrected: errata
    P1-eq44-sidewall-sign).

    Parameters
    ----------
    twist : bool, optional
        As for :func:`plate_equations`.

    Returns
    -------
    dict
        ``"matrix"``: the 3x3 sympy.Matrix ``A`` with ``A (W, P_x, P_y)^T = 0``; ``"residual"``: the three
        equations with the shapes substituted minus ``A`` times the amplitudes and the shapes (each 0: the
        shapes separate); ``"determinant"``: ``det A``, a polynomial in k^2.
    """
    p = plate_symbols()
    subs, (cross, across, wave) = _mode_shapes(p, sp.cos)
    amps = (p["W"], p["Px"], p["Py"])
    rows, residual = [], []
    load = (-p["K"] * subs[_plate_fields()[0]], 0, 0)  # the sidewalls' restoring pressure -K w, vertical only
    for eq, f, shape in zip(plate_equations(twist), load, (cross, cross, across), strict=True):
        e = sp.expand(eq.subs(subs).doit() + f)
        row = [sp.simplify(sp.expand(e / (shape * wave)).coeff(a)) for a in amps]
        rows.append(row)
        residual.append(sp.simplify(e - sum(r * a for r, a in zip(row, amps, strict=True)) * shape * wave))
    A = sp.Matrix(rows)
    return {"matrix": A, "residual": tuple(residual), "determinant": sp.expand(A.det())}


def plate_mode_edges():
    """Where P1's mode shapes are exact: the edge quantities of the plate at y = +-b/2.

    For k_y = m pi / b, even m (w a cosine) and odd m (a sine), the shapes of :func:`plate_mode_system`
    give at both edges: slope ``w_y = 0``, rotation ``psi_y = 0``, vertical edge force
    ``Q_y + N_y w_y = S_y (w_y - psi_y) + N_y w_y = 0`` and twisting moment
    ``M_xy = D_xy (psi_x,y + psi_y,x) = 0``, while w and the bending moment ``M_y = B_y psi_y,y`` are not 0.
    The edge conditions under which the shapes solve the plate exactly are therefore guided (sliding-clamped)
    edges: free to move, with no vertical force, and held against the rotation psi_y (the natural conditions
    of the plate: psi_y = 0 is imposed, the force and the twisting moment vanish by themselves). These are
    symmetry planes: the strip is one cell of a wider periodic plate. A sidewall spring puts the force
    K_s w on the edge, which these shapes cannot carry; P1 (46) projects it onto them (a one-term Galerkin
    approximation).

    Returns
    -------
    dict of str to dict of sympy.Expr
        ``"even"``, ``"odd"``: each ``{"w_y", "psi_y", "edge_force", "twisting_moment", "w", "moment"}`` at
        y = b/2 (and y = -b/2 under ``"... at -b/2"`` keys), per unit amplitude and wave factor, with
        ``k_y = m pi / b``, ``m = 2n`` or ``2n + 1``.
    """
    p = plate_symbols()
    n = sp.Symbol("n", integer=True, nonnegative=True)
    w_, px_, py_ = _plate_fields()
    y, b = p["y"], p["b"]
    out = {}
    for name, shape, m in (("even", sp.cos, 2 * n), ("odd", sp.sin, 2 * n + 1)):
        subs, (_, _, wave) = _mode_shapes(p, shape)
        ky_m = m * sp.pi / b
        w, px, py = (subs[f].subs(p["ky"], ky_m) / wave for f in (w_, px_, py_))
        # x-derivatives of the wave factor: d/dx -> -i k
        qty = {
            "w_y": sp.diff(w, y), "psi_y": py,
            "edge_force": p["Sy"] * (sp.diff(w, y) - py) + p["Ny"] * sp.diff(w, y),
            "twisting_moment": p["Dxy"] * (sp.diff(px, y) - sp.I * p["k"] * py),
            "w": w, "moment": p["By"] * sp.diff(py, y),
        }
        edge = {}
        for key, e in qty.items():
            edge[key] = sp.simplify(e.subs(y, b / 2))
            edge[f"{key} at -b/2"] = sp.simplify(e.subs(y, -b / 2))
        out[name] = edge
    return out


@lru_cache(maxsize=None)
def plate_reduction():
    r"""Eliminate psi_y from the 3x3 system (no twist): a Timoshenko belt in x on the foundation K_y(omega).

    The psi_y row of :func:`plate_mode_system` holds no k (without twist psi_y has no x-derivative), so
    ``P_y = -S_y k_y W / (S_y + B_y k_y^2 - rho I_y omega^2)`` and the vertical balance becomes P1 (3)-(7)
    with the foundation (9) of stiffness per area ``K + K_y``:

    .. math::

        K_y(\omega) = \frac{k_y^2 S_y (B_y k_y^2 - \rho I_y\omega^2)}{S_y + B_y k_y^2 - \rho I_y\omega^2}
        + N_y k_y^2

    Its pole lies at ``rho I_y omega^2 = S_y + B_y k_y^2``. The reduced dispersion relation is the
    one-dimensional belt's on a foundation (:func:`foundation_terms`, the package's ``form="eliminated"``)
    with ``K -> K + K_y``; the determinant of the 3x3 is it times
    ``-B_x S_x (S_y + B_y k_y^2 - rho I_y omega^2)``.

    Returns
    -------
    dict of sympy.Expr
        ``"P_y"``: P_y / W; ``"K_y"``: the foundation derived; ``"K_y_issue"``: the form of issue 13 (equal
        to it); ``"reduced"``: the 2x2 matrix in (W, P_x); ``"relation"``: its determinant normalised to the
        k^4 coefficient ``1 + N_x / S_x``; ``"belt_relation"``: ``foundation_terms()["derived"]`` with
        ``K -> K + K_y``; ``"determinant"``: det of the 3x3; ``"factor"``: the determinant over
        ``"relation"``, simplified; ``"pole"``: omega^2 at the pole of K_y.
    """
    p = plate_symbols()
    A = plate_mode_system()["matrix"]
    W, Py, k = p["W"], p["Py"], p["k"]
    Sy, By, Ny, rIy, ky, w = p["Sy"], p["By"], p["Ny"], p["rhoIy"], p["ky"], p["omega"]
    assert not A[2, :].has(k)  # psi_y is local in x without twist
    Py_W = sp.simplify(sp.solve(A[2, 0] * W + A[2, 2] * Py, Py)[0] / W)
    reduced = sp.Matrix([[A[0, 0] + A[0, 2] * Py_W, A[0, 1]], [A[1, 0], A[1, 1]]])
    # the vertical balance's foundation: minus the k-free part of (1,1) beyond the belt's own -mu omega^2 + K
    free = sp.simplify(reduced[0, 0].subs(k, 0))
    K_y = sp.simplify(-(free - p["mu"] * w**2 + p["K"]))
    K_y_issue = ky**2 * Sy * (By * ky**2 - rIy * w**2) / (Sy + By * ky**2 - rIy * w**2) + Ny * ky**2
    det2 = sp.expand(sp.simplify(reduced.det()))
    lead = sp.Poly(sp.numer(sp.together(det2)), k).coeff_monomial(k**4) / sp.denom(sp.together(det2))
    relation = sp.simplify(det2 * (1 + p["N"] / p["S"]) / lead)
    belt_relation = foundation_terms()["derived"].subs(p["K"], p["K"] + K_y)
    det3 = plate_mode_system()["determinant"]
    return {
        "P_y": Py_W, "K_y": K_y, "K_y_issue": K_y_issue, "reduced": reduced, "relation": relation,
        "belt_relation": belt_relation, "determinant": det3, "factor": sp.factor(sp.simplify(det3 / relation)),
        "pole": (Sy + By * ky**2) / rIy,
    }


def plate_cut_ons(twist=False):
    r"""The k = 0 frequencies of the plate's mode: the 3x3 determinant at k = 0, factored.

    At k = 0 the psi_x row decouples (its coupling to w and psi_y carries k), which leaves

    .. math::

        \det A(0) = (\rho I_x\omega^2 - S_x - D_{xy}k_y^2)\,\left[(\mu\omega^2 - K - (S_y + N_y)k_y^2)
        (\rho I_y\omega^2 - S_y - B_yk_y^2) - S_y^2k_y^2\right]

    the x-rotation ``omega^2 = (S_x + D_xy k_y^2) / rho I_x`` (``sqrt(S_x / rho I_x)`` without twist, P1
    (17)'s rotational cut-on for every m) and a quadratic in omega^2 for w and psi_y: the flexural cut-on
    (its smaller root) and the y-rotation (its larger, above the pole of K_y). For m = 0 (k_y = 0) psi_y
    vanishes identically (``sin 0``), so only ``mu omega^2 = K`` and the x-rotation remain.

    Parameters
    ----------
    twist : bool, optional
        Keep D_xy, which raises the x-rotation by ``D_xy k_y^2 / rho I_x``; False by default.

    Returns
    -------
    dict of sympy.Expr
        ``"determinant"``: det A at k = 0; ``"x_rotation"``: omega^2 of the x-rotation; ``"w_psi_y"``: the
        2x2 determinant of w and psi_y at k = 0; ``"quadratic"``: its roots in omega^2 (two).
    """
    p = plate_symbols()
    A = plate_mode_system(twist)["matrix"].subs(p["k"], 0)
    w = p["omega"]
    block = sp.expand(A.extract([0, 2], [0, 2]).det())
    W2 = sp.Symbol("Omega")
    roots = sp.solve(block.subs(w**2, W2).subs(w, sp.sqrt(W2)), W2)
    return {"determinant": sp.expand(A.det()), "x_rotation": sp.solve(A[1, 1], w**2)[0] if A[1, 1].has(w) else None,
            "w_psi_y": block, "quadratic": roots}


def plate_twist_dispersion():
    """The plate's dispersion relation with twist stiffness: det of the 3x3 as a cubic in q = k^2.

    With D_xy > 0 psi_y carries the terms ``-D_xy k^2 psi_y`` and ``i D_xy k k_y psi_x``, so it takes part in
    the x-waves: the determinant is a cubic in k^2 (three root pairs); at D_xy = 0 its q^3 coefficient
    vanishes and it is :func:`plate_reduction`'s determinant.

    Returns
    -------
    dict
        ``"q"``: the symbol q = k^2; ``"coefficients"``: ``(c3, c2, c1, c0)`` of ``c3 q^3 + c2 q^2 + c1 q + c0``
        (sympy.Expr); ``"determinant"``: the determinant as a polynomial in q.
    """
    p = plate_symbols()
    q = sp.Symbol("q")
    det = plate_mode_system(True)["determinant"]
    poly = sp.Poly(sp.expand(det.subs(p["k"], sp.sqrt(q))), q)  # even in k: a polynomial in q
    c = [poly.coeff_monomial(q**n) for n in (3, 2, 1, 0)]
    return {"q": q, "coefficients": tuple(c), "determinant": poly.as_expr()}


# --------------------------------------------------------------------------- beyond the papers: the curved ring
@lru_cache(maxsize=None)
def ring_symbols():
    """The symbols of the in-plane ring (:mod:`tyrewave.ring`, ``curvature=True``).

    Returns
    -------
    dict of str to sympy.Symbol
        ``"R"`` (the belt's radius [m]), ``"N"`` (the hoop prestress per width [N/m], real: negative is
        compression), ``"p"`` (the internal pressure [Pa], real), ``"Em"`` (the membrane stiffness per width E_m
        [N/m]), ``"B"``, ``"S"``, ``"rhoI"`` (bending [N m] and shear [N/m] stiffness, rotary inertia [kg] per
        width, as in :func:`symbols`), ``"K"``, ``"Kt"`` (the radial and circumferential foundations per area
        [N/m^3]), ``"KT"``, ``"Kh"`` (the radial sidewall's transfer and hub-end stiffness per area as a two-
        port [N/m^3], :func:`ring_hub_matrix`), ``"mu"`` (the mass per area [kg/m^2]), ``"omega"`` [rad/s],
        ``"M"`` (the hub's mass [kg]), ``"b"`` (the belt's width [m]), ``"n"`` (the ring order, an integer >=
        1), ``"k"`` (its wavenumber n / R [rad/m]), ``"theta"``, ``"t"`` (the angle round the ring [rad], time
        [s]), ``"epsilon"`` (the bookkeeping amplitude of the expansion) and ``"W"``, ``"V"``, ``"Psi"``,
        ``"u"`` (the amplitudes of w, v, the cross-section's rotation psi and the hub's translation).
    """
    s = symbols()
    R, Em, K, Kt, M, KT, Kh = sp.symbols("R E_m K K_t M K_T K_h", positive=True)
    return {
        "R": R, "N": sp.Symbol("N", real=True), "p": sp.Symbol("p", real=True), "Em": Em,
        "B": s["B"], "S": s["S"], "rhoI": s["rhoI"], "K": K, "Kt": Kt, "KT": KT, "Kh": Kh, "mu": s["mu"],
        "omega": s["omega"],
        "M": M, "b": s["b"], "n": sp.Symbol("n", integer=True, positive=True), "k": sp.Symbol("k", positive=True),
        "theta": sp.Symbol("theta", real=True), "t": sp.Symbol("t", real=True), "epsilon": sp.Symbol("epsilon"),
        "W": sp.Symbol("W"), "V": sp.Symbol("V"), "Psi": sp.Symbol("Psi"), "u": sp.Symbol("u"),
    }


def _ring_fields():
    """w(theta, t), v(theta, t), psi(theta, t) and the hub's u(t)."""
    r = ring_symbols()
    th, t = r["theta"], r["t"]
    return sp.Function("w")(th, t), sp.Function("v")(th, t), sp.Function("psi")(th, t), sp.Function("u")(t)


def ring_energy(hub=False, shear=False):
    r"""The in-plane ring's energy densities per radian and per unit width, expanded in the amplitude.

    Beyond P1 and P2 (the ring chapters of Love's *Treatise* and Soedel's *Vibrations of Shells and
    Plates*). The belt's midline is at ``r = (R + w) e_r + v e_theta`` (w radial outward, v
    circumferential, each carrying the bookkeeping amplitude epsilon). The hoop prestress N works on the
    Green strain ``(|r'|^2 - R^2) / (2 R^2)``; the internal pressure p is a follower load, of potential
    minus p times the change of the enclosed area ``A = (1/2) int (r x r') d theta``; the belt stores
    ``(1/2) E_m eps^2 + (1/2) B kappa^2`` (Euler-Bernoulli), with the linear strain and change of curvature

    .. math::

        \varepsilon = \frac{w + v'}{R}, \qquad \kappa = \frac{v' - w''}{R^2} = -\frac{\phi'}{R},
        \qquad \phi = \frac{w' - v}{R},

    phi the rotation of the midline's tangent. With ``shear=True`` the cross-section turns by its own psi
    (Timoshenko, P1 (4)-(7) bent round the ring): ``(1/2) B (psi' / R)^2 + (1/2) S (phi - psi)^2`` and the
    kinetic ``(1/2) rho I psidot^2``. The foundations are ``(1/2) K (w - w_rim)^2 + (1/2) K_t (v - v_rim)^2``,
    the rim held or, with ``hub=True``, translating by u along theta = 0 (``w_rim = u cos theta``,
    ``v_rim = -u sin theta``); the kinetic energy ``(1/2) mu (wdot^2 + vdot^2)``, and the hub's
    ``(1/2) M udot^2 / b`` per width of belt (not a density: ``"hub_kinetic"``). Each density is per area
    times R, so that the energy per width is its integral over theta from 0 to 2 pi.

    Parameters
    ----------
    hub : bool, optional
        Let the rim translate with the hub, u(t); False (the rim held) by default.
    shear : bool, optional
        The Timoshenko belt (rotation psi, shear stiffness S, rotary inertia rho I); False by default.

    Returns
    -------
    dict of sympy.Expr
        ``"tension"``, ``"pressure"``, ``"membrane"``, ``"bending"``, ``"foundation"`` [J/m per rad]: the
        densities with epsilon = 1 (the first two exact, of all orders); ``"first_order"``: the epsilon^1
        part of the potential (tension and pressure only); ``"potential"``: its epsilon^2 part, all terms;
        ``"kinetic"`` [J/m per rad]; ``"hub_kinetic"``: ``M udot^2 / (2 b)`` [J/m] (0 without the hub); all
        in the fields w(theta, t), v(theta, t), psi(theta, t), u(t).
    """
    r = ring_symbols()
    R, N, p, th, t, e = r["R"], r["N"], r["p"], r["theta"], r["t"], r["epsilon"]
    w_, v_, psi_, u_ = _ring_fields()
    w, v, psi = e * w_, e * v_, e * psi_
    dw, dv = sp.diff(w, th), sp.diff(v, th)
    green = ((dw - v) ** 2 + (R + w + dv) ** 2 - R**2) / (2 * R**2)
    area = ((R + w) * (R + w + dv) - v * (dw - v)) / 2 - R**2 / 2  # (r x r') / 2, less the unstrained ring's
    phi = (dw - v) / R
    if shear:
        bending = R * (r["B"] * (sp.diff(psi, th) / R) ** 2 + r["S"] * (phi - psi) ** 2) / 2
    else:
        bending = R * r["B"] * (-sp.diff(phi, th) / R) ** 2 / 2
    w_rim, v_rim = (e * u_ * sp.cos(th), -e * u_ * sp.sin(th)) if hub else (0, 0)
    dens = {
        "tension": R * N * green,
        "pressure": -p * area,
        "membrane": R * r["Em"] * ((w + dv) / R) ** 2 / 2,
        "bending": bending,
        "foundation": R * (r["K"] * (w - w_rim) ** 2 + r["Kt"] * (v - v_rim) ** 2) / 2,
    }
    kinetic = R * (r["mu"] * (sp.diff(w, t) ** 2 + sp.diff(v, t) ** 2)
                   + (r["rhoI"] * sp.diff(psi, t) ** 2 if shear else 0)) / 2
    potential = sp.expand(sum(dens.values()))
    out = {k: sp.expand(d.subs(e, 1)) for k, d in dens.items()}
    out["first_order"] = potential.coeff(e, 1)
    out["potential"] = potential.coeff(e, 2)
    out["kinetic"] = sp.expand(kinetic).coeff(e, 2)
    out["hub_kinetic"] = r["M"] * sp.diff(u_, t) ** 2 / (2 * r["b"]) if hub else sp.Integer(0)
    return out


def _order_system(shapes, hub=False, shear=False):
    """Stiffness and mass matrices per pi R of the energy with ``field -> amplitude(t) * shape``.

    ``shapes``: a tuple of (field index in :func:`_ring_fields`, amplitude name, shape in theta); with
    ``p = N / R``. Returns (stiffness, mass) as sympy matrices in the order of ``shapes``.
    """
    r = ring_symbols()
    th, t, R = r["theta"], r["t"], r["R"]
    E = ring_energy(hub, shear)
    fields = _ring_fields()
    amp_t = {name: sp.Function(f"{name}_t")(t) for _, name, _ in shapes}
    subs = {fields[i]: amp_t[name] * shape for i, name, shape in shapes}
    def integral(density):
        return sp.integrate(sp.expand(density.subs(subs).doit()), (th, 0, 2 * sp.pi))
    U = integral(E["potential"].subs(r["p"], r["N"] / R))
    T = integral(E["kinetic"]) + E["hub_kinetic"].subs(subs).doit()
    rates = {name: sp.Symbol(f"{name}_dot") for name in amp_t}
    T = sp.expand(T.subs({sp.diff(a, t): rates[name] for name, a in amp_t.items()}))
    U = sp.expand(U.subs({a: r[name] for name, a in amp_t.items()}))
    names = [name for _, name, _ in shapes]
    size = len(names)
    stiffness = sp.Matrix(size, size, lambda i, j: sp.diff(U, r[names[i]], r[names[j]])) / (sp.pi * R)
    mass = sp.Matrix(size, size, lambda i, j: sp.diff(T, rates[names[i]], rates[names[j]])) / (sp.pi * R)
    return stiffness.applyfunc(sp.simplify), mass.applyfunc(sp.simplify)


def ring_bending_term():
    r"""The Timoshenko belt's bending-and-shear term Q per ring order, at ``k = n / R`` [N/m^3].

    .. math::

        Q(k) = \frac{k^2 S (B k^2 - \omega^2\rho I)}{S + B k^2 - \omega^2\rho I}

    P1 (3)-(7)'s rotation eliminated from the flat belt's dynamic stiffness; :mod:`tyrewave.ring` puts it in
    place of the curved ring's ``B k^4``. It is ``B k^4`` for ``S -> inf``, ``rho I = 0``.

    Returns
    -------
    sympy.Expr
        Q in the symbols of :func:`ring_symbols`.
    """
    r = ring_symbols()
    k = r["n"] / r["R"]
    D = r["B"] * k**2 - r["omega"] ** 2 * r["rhoI"]
    return k**2 * r["S"] * D / (r["S"] + D)


@lru_cache(maxsize=None)
def ring_order_matrix():
    r"""The curved ring's order matrix A_n, derived from the energy of :func:`ring_energy`, with its limits.

    Beyond P1 and P2 (:mod:`tyrewave.ring`, ``curvature=True``). For ``w = W cos(n theta)``,
    ``v = V sin(n theta)`` (n >= 1) the energy per width is ``(1/2) pi R [W V] A_n [W V]^T`` (stiffness
    minus omega^2 mass), the pressure ``p = N / R`` balancing the hoop prestress (the epsilon^1 terms are
    then the total derivative ``d(N v / 2) / d theta`` and integrate to zero round the ring):

    .. math::

        \mathbf{A}_n = B k^4 \begin{bmatrix} 1 & 1/n \\ 1/n & 1/n^2\end{bmatrix}
        + \frac{E_m}{R^2}\begin{bmatrix} 1 & n \\ n & n^2\end{bmatrix}
        + \frac{N}{R^2}\begin{bmatrix} n^2 & n \\ n & n^2\end{bmatrix}
        + \begin{bmatrix} K - \omega^2\mu & 0 \\ 0 & K_t - \omega^2\mu\end{bmatrix}, \qquad k = \frac{n}{R}.

    The tension's Green strain and the pressure's area together leave ``N (w'^2 + v'^2 + 2 w v') / (2 R)``
    per radian, symmetric in w and v. With the Timoshenko belt (``shear=True`` of :func:`ring_energy`,
    psi = Psi sin(n theta) eliminated), ``B k^4`` becomes :func:`ring_bending_term`'s ``Q(k)`` and nothing
    else changes: :mod:`tyrewave.ring`'s replacement of ``B k^4`` by Q is exact for the curved Timoshenko
    ring, since bending and shear see only the tangent's rotation ``(n W + V) / R``.

    Returns
    -------
    dict
        ``"matrix"``: A_n (sympy.Matrix [N/m^3]); ``"stiffness"``, ``"mass"``: its omega-free part and the
        mass matrix; ``"bending"``: the coefficient of B in A_n; ``"energy"``: ``(1/2) pi R x^T A_n x``
        [J/m] in W, V; ``"first_order"``: the epsilon^1 density with p = N / R; ``"first_order_general"``:
        it for any p; ``"equations"``: A_n from the Euler-Lagrange equations of the same Lagrangian, each
        projected on its shape (an independent route), and ``"residual"``: those equations minus
        ``-R A_n`` times the amplitudes and the shapes (each 0: the shapes separate); ``"timoshenko"``:
        A_n of the Timoshenko belt (psi eliminated); ``"rigid_translation"``: ``A_1 (1, -1)^T`` (``W = -V``,
        the ring translated along theta = 0); ``"rigid_energy"``: ``(1, -1) A_1 (1, -1)^T``;
        ``"inextensional"``: omega^2 of the lower branch as E_m -> inf (the root of the limit of
        ``det A_n / E_m``); ``"love"``: Love's inextensional ring ``n^2 [B (n^2-1)^2 / R^4 + N (n^2-1) / R^2
        + K + K_t / n^2] / (mu (n^2+1))``; ``"levy_finite"``: the N at which ``det A_n = 0`` at omega = 0,
        K = K_t = 0 (the root that stays finite as E_m -> inf); ``"levy"``: its limit E_m -> inf, Levy's
        ``-(n^2 - 1) B / R^2``; ``"flat"``: ``A_ww - A_wv^2 / A_vv`` at ``n = k R``, R -> inf (the flat belt,
        ``B k^4 + N k^2 + K - omega^2 mu``).
    """
    r = ring_symbols()
    R, N, p, n, th, t, w = r["R"], r["N"], r["p"], r["n"], r["theta"], r["t"], r["omega"]
    B, Em, K, Kt, mu, W, V = r["B"], r["Em"], r["K"], r["Kt"], r["mu"], r["W"], r["V"]
    E = ring_energy()
    wf, vf, psif, _ = _ring_fields()
    out = {"first_order_general": sp.simplify(E["first_order"]),
           "first_order": sp.simplify(E["first_order"].subs(p, N / R))}
    shapes = ((0, "W", sp.cos(n * th)), (1, "V", sp.sin(n * th)))
    stiffness, mass = _order_system(shapes)
    A = (stiffness - w**2 * mass).applyfunc(sp.simplify)
    x = sp.Matrix([W, V])
    out.update(matrix=A, stiffness=stiffness, mass=mass, bending=sp.diff(A, B),
               energy=sp.expand(sp.pi * R * (x.T * A * x)[0, 0] / 2))
    # the Euler-Lagrange equations of the same Lagrangian, time-harmonic, projected on the shapes
    eqs = euler_equations(E["kinetic"] - E["potential"].subs(p, N / R), [wf, vf], [th, t])
    wave = sp.exp(sp.I * w * t)
    sub = {wf: W * shapes[0][2] * wave, vf: V * shapes[1][2] * wave}
    rows, residual = [], []
    for eq, (_, _, shape) in zip(eqs, shapes, strict=True):
        lhs = sp.expand(eq.lhs.subs(sub).doit() / wave)
        row = [sp.simplify(sp.integrate(sp.expand(lhs.coeff(a) * shape), (th, 0, 2 * sp.pi)) / sp.pi) for a in (W, V)]
        rows.append(row)
        residual.append(sp.simplify(lhs - (row[0] * W + row[1] * V) * shape))
    out["equations"] = (-sp.Matrix(rows) / R).applyfunc(sp.simplify)
    out["residual"] = tuple(residual)
    # the Timoshenko belt: psi = Psi sin(n theta), eliminated (static condensation of the 3 x 3)
    ks, ms = _order_system(shapes + ((2, "Psi", sp.sin(n * th)),), shear=True)
    A3 = ks - w**2 * ms
    out["timoshenko"] = (A3[:2, :2] - A3[:2, 2:] * A3[2:, :2] / A3[2, 2]).applyfunc(sp.simplify)
    A1 = A.subs(n, 1)
    out["rigid_translation"] = sp.simplify(A1 * sp.Matrix([1, -1]))
    out["rigid_energy"] = sp.simplify((sp.Matrix([[1, -1]]) * A1 * sp.Matrix([1, -1]))[0, 0])
    Om = sp.Symbol("Omega")  # omega^2
    det = sp.expand(A.det().subs(w, sp.sqrt(Om)))
    out["inextensional"] = sp.simplify(sp.solve(sp.expand(sp.limit(det / Em, Em, sp.oo)), Om)[0])
    out["love"] = n**2 * (B * (n**2 - 1) ** 2 / R**4 + N * (n**2 - 1) / R**2 + K + Kt / n**2) / (mu * (n**2 + 1))
    roots = sp.solve(sp.factor(A.det().subs({w: 0, K: 0, Kt: 0})), N)
    finite = [sp.simplify(s) for s in roots if sp.limit(s, Em, sp.oo).is_finite]
    out["levy_finite"] = finite[0] if len(finite) == 1 else finite
    out["levy"] = sp.factor(sp.limit(out["levy_finite"], Em, sp.oo))
    k = r["k"]
    out["flat"] = sp.simplify(sp.limit((A[0, 0] - A[0, 1] ** 2 / A[1, 1]).subs(n, k * R), R, sp.oo))
    return out


@lru_cache(maxsize=None)
def ring_hub_matrix():
    r"""The free hub on the curved ring: order 1's 3 x 3 system in (W, V, u), derived from :func:`ring_energy`.

    The rim translates by u along theta = 0 with a hub of mass M (per width of belt ``M / b``), so the
    foundations see ``w - u cos theta`` and ``v + u sin theta``. Round the ring the cross terms
    ``K w u cos theta`` and ``K_t v u sin theta`` vanish for every order but n = 1 (``"coupling"``), whose
    energy per width is ``(1/2) pi R [W V u] H [W V u]^T``:

    .. math::

        \mathbf{H} = \begin{bmatrix} A_{1,ww} & A_{1,wv} & -K \\ A_{1,wv} & A_{1,vv} & K_t \\
        -K & K_t & K + K_t - \omega^2 \dfrac{M}{\pi R b} \end{bmatrix}

    The sidewall with inertia is a two-port, not a spring (P2 (65)): per area its input stiffness K at the belt,
    its transfer stiffness K_T and its hub-end stiffness K_h make the energy
    ``(1/2) [K w^2 - 2 K_T w w_rim + K_h w_rim^2]``, which is the spring's ``(1/2) K (w - w_rim)^2`` when
    ``K_T = K_h = K`` (statically, or without inertia). ``"two_port"`` is H with ``-K_T`` in the coupling and
    ``K_h`` for K in the hub's entry.

    A line force F per width on the belt at theta = 0 does the work ``F w(0) = F W``, so
    ``pi R H (W, V, u)^T = (F, 0, 0)^T``: ``W = (2 / L) F [H^{-1}]_{11}``, ``u = (2 / L) F [H^{-1}]_{31}``
    with L = 2 pi R. At omega = 0 the tyre translating with the hub, ``W = -V = u``, is a null vector:
    the rigid-body mode of tyre and hub at 0 Hz.

    Returns
    -------
    dict
        ``"matrix"``: H (sympy.Matrix [N/m^3], A_1 of :func:`ring_order_matrix` in its upper block);
        ``"order_matrix"``: that A_1; ``"null_vector"``: ``H(omega = 0) (1, -1, 1)^T`` (zeros);
        ``"determinant"``: ``det H`` factored (omega^2 is a factor); ``"coupling"``: the (W, u) and (V, u)
        entries for a general order n (sympy Piecewise, 0 unless n = 1); ``"two_port"``: H with the sidewall
        as a two-port (K_T, K_h).
    """
    r = ring_symbols()
    th, n, w = r["theta"], r["n"], r["omega"]
    shapes = ((0, "W", sp.cos(th)), (1, "V", sp.sin(th)), (3, "u", sp.Integer(1)))
    stiffness, mass = _order_system(shapes, hub=True)
    H = (stiffness - w**2 * mass).applyfunc(sp.simplify)
    general = ((0, "W", sp.cos(n * th)), (1, "V", sp.sin(n * th)), (3, "u", sp.Integer(1)))
    coupling, _ = _order_system(general, hub=True)
    two_port = H.copy()
    two_port[0, 2] = two_port[2, 0] = -r["KT"]
    two_port[2, 2] = sp.simplify(H[2, 2] - r["K"] + r["Kh"])
    return {
        "matrix": H, "two_port": two_port, "order_matrix": ring_order_matrix()["matrix"].subs(r["n"], 1),
        "null_vector": sp.simplify(H.subs(w, 0) * sp.Matrix([1, -1, 1])),
        "determinant": sp.factor(H.det()), "coupling": (coupling[0, 2], coupling[1, 2]),
    }
