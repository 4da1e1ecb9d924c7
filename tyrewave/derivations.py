"""Symbolic derivations of P1's equations, each set beside the printed form.

The book shows these steps; the tests assert that what is derived equals what
is implemented and where it differs from what is printed. Time convention
``exp(+i omega t)``, waves ``exp(-i k x)`` (:mod:`tyrewave.conventions`).
"""

from functools import lru_cache

import sympy as sp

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
    "sidewall_symbols",
    "sidewall_displacement_ratio",
    "sidewall_volume_slope",
    "sidewall_tension_stiffness",
    "sidewall_arc_bending",
    "sidewall_arc_position",
    "sidewall_dynamic_mass",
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
    k, K, B, S, N = s["k"], s["K"], s["B"], s["S"], s["N"]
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
    beta = lambda kp, Wp: -sp.I * kp * S * Wp / (S + B * kp**2 - w**2 * rhoI)  # from (4)-(7)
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
    beta = lambda kp, Wp: -sp.I * kp * S * Wp / (S + B * kp**2 - w**2 * rhoI)
    sol = sp.solve(
        [beta(k1, W1) + beta(k2, W2), (S + N) * (-sp.I * k1 * W1 - sp.I * k2 * W2) + F / 2], [W1, W2], dict=True
    )[0]
    alpha = lambda kp, Wp: -sp.I * kp * Wp - beta(kp, Wp)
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
    """P1 (34) as printed, with k_cx^2 = omega^2 rho I / B."""
    s = symbols()
    B, S, N, rhoI, w, x, F, k1, k2 = (s[n] for n in ("B", "S", "N", "rhoI", "omega", "x", "F", "k1", "k2"))
    kc2 = w**2 * rhoI / B
    return (w * F / (2 * (S + N) * (k1**2 - k2**2))) * (
        (1 / k1) * ((k1**2 - kc2) + S / B) * sp.exp(-sp.I * k1 * x)
        - (1 / k2) * ((k2**2 - kc2) + S / B) * sp.exp(-sp.I * k2 * x)
    )


# --------------------------------------------------------------------------- P2 section 2: the sidewall
def sidewall_symbols():
    """theta, l_s, b, P, B_s, mu_s (positive)."""
    return dict(zip(("theta", "ls", "b", "P", "Bs", "mus"), sp.symbols("theta l_s b P B_s mu_s", positive=True)))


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
    """P2 (14) against the derivative of (13): returns (d(13)/d theta, printed (14))."""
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
    share = lambda c: sp.simplify(mu * sp.integrate(sp.expand(sp.diff(c, t) ** 2), (s, 0, ls)) / dh**2)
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
