"""Figures of the chapter "Equations of motion" (P1 section 2.1): the belt element and its waves."""

from dataclasses import replace

import numpy as np

from .. import belt as _belt
from ..parameters import TABLE_1
from ._spec import (DASHED, DOTTED, SOLID, ArcLine, Arrow, Curve, Drawing, FigureSpec, Label, Line, Panel, Shape,
                    register, style)

__all__ = ["element_forces", "p1_fig3", "FIG3_WAVES"]


@register("element-forces", kind="drawing")
def element_forces():
    """A drawing in the spirit of P1 Figure 2: forces and angles on a belt element.

    Shear force Q and moment M per width on both faces, the tension N_x along the deformed axis,
    and the total slope dw/dx = alpha + beta split into the shear angle alpha and the bending
    rotation beta (P1 (5)).

    Returns
    -------
    Drawing
        One panel, 6.4 x 3.2 inch.
    """
    slope, beta, h, L = 0.35, 0.22, 0.5, 2.0

    def centre(x):
        return slope * x

    corners = []  # faces rotated by beta (normal to a line of slope beta), axis at slope dw/dx
    for x0 in (-L / 2, L / 2):
        for z in (-h / 2, h / 2) if x0 < 0 else (h / 2, -h / 2):
            corners.append((x0 - z * np.sin(beta), centre(x0) + z * np.cos(beta)))
    right, left = (L / 2, centre(L / 2)), (-L / 2, centre(-L / 2))
    items = (
        Shape(tuple(corners), face="0.92", edge="black", lw=1.2),
        Line((-1.6, 1.6), (centre(-1.6), centre(1.6)), {"color": "0.4", "linewidth": 0.8, "linestyle": "--"}),
        Line((-1.6, 1.6), (-1.6 * beta, 1.6 * beta), {"color": "0.6", "linewidth": 0.8, "linestyle": ":"}),
        Arrow(right, (L / 2 + 0.7, centre(L / 2) + 0.7 * slope)),
        Arrow(left, (-L / 2 - 0.7, centre(-L / 2) - 0.7 * slope)),
        Label(L / 2 + 0.75, centre(L / 2) + 0.05, "$N_x$", 10.0),
        Label(-L / 2 - 1.0, centre(-L / 2) - 0.45, "$N_x$", 10.0),
        Arrow((L / 2 + 0.05, centre(L / 2) - 0.55), (L / 2 + 0.05, centre(L / 2) + 0.05)),
        Label(L / 2 - 0.95, centre(L / 2) - 0.7, r"$Q + \frac{\partial Q}{\partial x}dx$"),
        Arrow((-L / 2 - 0.05, centre(-L / 2) + 0.55), (-L / 2 - 0.05, centre(-L / 2) - 0.05)),
        Label(-L / 2 - 0.45, centre(-L / 2) + 0.55, "$Q$", 10.0),
        ArcLine(right, (0.9, 0.9), -60.0, 60.0),
        Label(L / 2 + 0.5, centre(L / 2) - 0.55, r"$M + \frac{\partial M}{\partial x}dx$"),
        ArcLine(left, (0.9, 0.9), 120.0, 240.0),
        Label(-L / 2 - 0.8, centre(-L / 2) - 0.1, "$M$", 10.0),
        Label(-2.5, 1.1, r"dashed: axis, slope $\partial w/\partial x = \alpha_x + \beta_x$", 8.0, color="0.3"),
        Label(-2.5, 0.92, r"dotted: face normal, rotation $\beta_x$", 8.0, color="0.4"),
        Label(-0.55, -0.75, r"$\mu_x \ddot w$, $\rho I \ddot\beta_x$"),
    )
    return Drawing("element-forces", "Forces and angles on a belt element", (Panel(items, (-2.6, 3.0), (-1.0, 1.3)),),
                   (6.4, 3.2), alt="A belt element with shear forces Q, moments M and tension N_x on both faces; "
                   "its axis has slope alpha + beta, its faces are rotated by beta.")


#: The three waves of P1 Figure 3: (panel title, tension, frequency [Hz], root index).
FIG3_WAVES = (
    ("(a) bending wave: root 1 at 50 Hz, no tension", 0.0, 50.0, 0),
    ("(b) shear wave: root 1 at 8 kHz", None, 8000.0, 0),
    ("(c) rotational wave: root 2 at 8 kHz", None, 8000.0, 1),
)


@register("P1-3")
def p1_fig3(belt=TABLE_1, n=241):
    """P1 Figure 3: bending, shear and rotational deformation, from the model's own waves.

    For each wave of :data:`FIG3_WAVES`, the lossless root at the listed frequency, its
    displacement ``w = Re exp(-i k x)`` over two wavelengths and its bending rotation
    ``beta = Re((beta/w) exp(-i k x))`` from :func:`tyrewave.belt.rotation_ratio` (P1 (16)).
    x is in wavelengths; w is normalised to 1, beta to the slope scale ``k |w|`` so that
    beta = dw/dx (no shear) reads as equal curves.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default. Its losses are dropped.
    n : int, optional
        Points along the two wavelengths.

    Returns
    -------
    FigureSpec
        Three panels of kind ``"beam"``: displacement, rotation beta / k and slope (dw/dx) / k [-].
    """
    lossless = belt.lossless()
    x = np.linspace(0.0, 2.0, n)
    curves = []
    for i, (title, tension, fq, root) in enumerate(FIG3_WAVES):
        b = lossless if tension is None else replace(lossless, tension=tension)
        w = 2 * np.pi * fq
        k = _belt.wavenumbers(w, b)[root].real
        ratio = _belt.rotation_ratio(w, b, k)
        phase = np.exp(-2j * np.pi * x)
        scale = max(1.0, abs(ratio) / k)
        curves.append(Curve(f"{title}: displacement w", "-", (phase / scale).real, style(SOLID), i))
        curves.append(Curve(f"{title}: rotation beta/k", "-", (ratio / k * phase / scale).real, style(DASHED), i))
        curves.append(Curve(f"{title}: slope (dw/dx)/k", "-", (-1j * phase / scale).real, style(DOTTED, "0.5"), i))
    return FigureSpec(
        "P1-3", "Deformation patterns of the waves", "x_per_wavelength", x, tuple(curves),
        "x / wavelength [-]", "normalised amplitude [-]", xscale="linear", yscale="linear",
        panels=3, kind="beam", panel_titles=tuple(t for t, *_ in FIG3_WAVES),
    )
