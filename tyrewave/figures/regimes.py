"""Figures of the chapter "Regimes" (P1 section 1): the model, drawn."""

import numpy as np

from ._spec import Arrow, Drawing, Label, Line, Panel, Shape, register

__all__ = ["model_schematic"]


@register("belt-on-sidewalls", kind="drawing")
def model_schematic():
    """A drawing in the spirit of P1 Figures 1 and 7: the flattened belt on its sidewalls.

    The belt is an infinite strip along x, of width b, carrying the tension N_x, loaded by a
    line force F at x = 0 and held at both edges by the sidewalls, drawn as distributed
    springs K_s per unit length. The belt's deflection is illustrative (a decaying wave), not
    computed.

    Returns
    -------
    Drawing
        One panel, 7.0 x 3.2 inch.
    """
    xs = np.linspace(-3, 3, 400)
    w = 0.35 * np.exp(-np.abs(xs) * 1.2) * np.cos(2.2 * xs)  # an illustrative decaying response
    depth = 0.8  # oblique view of the width b
    front = np.column_stack([xs, -w])
    back = np.column_stack([xs + depth, -w + depth * 0.6])[::-1]
    items = [Shape(tuple(map(tuple, np.vstack([front, back]))), face="0.93")]
    items += [Line(tuple(xs + off), tuple(-w + off * 0.6), {"color": "black", "linewidth": 1.6})
              for off in (0.0, depth)]
    for xi in np.linspace(-2.8, 2.8, 15):  # the sidewall springs under both edges
        for off in (0.0, depth):
            wi = -np.interp(xi, xs, w) + off * 0.6
            zz = np.linspace(wi, wi - 0.9, 30)
            items.append(Line(tuple(xi + off + 0.06 * np.sin(np.linspace(0, 8 * np.pi, 30))), tuple(zz),
                              {"color": "0.45", "linewidth": 0.7}))
    items += [
        Shape(((-3.3, -1.45), (3.3 + depth, -1.45), (3.3 + depth, -1.25), (-3.3, -1.25)), face="0.8",
              hatch="////"),
        Arrow((0.4, 1.3), (0.4, 0.45), size=14.0),
        Label(0.5, 1.05, r"line force $F\,e^{i\omega t}$ per width at $x = 0$"),
        Arrow((2.8, 0.62), (3.8, 0.62)),
        Arrow((-2.0, 0.62), (-3.0, 0.62)),
        Label(2.9, 0.75, r"$N_x$", 10.0),
        Label(-3.3, 0.75, r"$N_x$", 10.0),
        Label(-3.55, -0.75, "sidewall\n$K_s$ per length", 8.0, ha="right"),
        Arrow((3.0, 0.0), (3.0 + depth, 0.6 * depth), head="<->", color="0.3"),
        Label(3.65, 0.15, "$b$", 10.0),
        Label(-2.9, -0.15, r"$w(x)$, belt: $B_x, S_x, \mu_x, \rho I$", 8.0),
        Arrow((2.6, -1.1), (3.6, -1.1), head="->"),
        Label(3.65, -1.15, "$x$", 10.0),
    ]
    return Drawing("belt-on-sidewalls", "The belt on its sidewalls", (Panel(tuple(items), (-4.8, 4.6), (-1.5, 1.5)),),
                   (7.0, 3.2), alt="An infinite belt strip of width b along x, under tension N_x, loaded by a "
                   "line force F at x = 0 and held at both edges by sidewall springs K_s per unit length.")
