"""ipywidgets explorers built on the figure functions.

Each explorer holds its controls, a matplotlib figure whose lines it updates
in place, and the paper's curves in light grey behind for reference. Moving
a control recomputes the figure's spec and sets the lines' data; the figure
is shown as a PNG in an Image widget (no Output widget, no kernel-side
display: the same bytes in JupyterLab, Voila and a saved notebook).
"""

import base64
import html
import io
from dataclasses import fields, replace

import ipywidgets as W
import numpy as np

from . import coupled as _coupled
from . import crossbelt as _crossbelt
from . import measurement as _measurement
from . import sidewall as _sidewall
from . import figures as _figures
from .figures.render import LiveFigure, display
from .parameters import (BAR, BELT_WAVE_SPEED, HUB_MASS, LOSS_FACTOR, P1_EXPERIMENT, P1_TEST_TYRE, PAD_DIAMETER,
                         SIDEWALL_TABLE_1, TABLE_1, plate_bending_stiffness)

__all__ = ["Explorer", "BeltExplorer", "CrossBeltExplorer", "PlateExplorer", "ExperimentExplorer", "SidewallExplorer",
           "dispersion_explorer", "mobility_explorer", "crossbelt_explorer", "plate_explorer", "experiment_explorer",
           "sidewall_explorer", "belt_from_controls", "TyreExplorer", "HubExplorer", "tyre_explorer",
           "hub_explorer", "RingExplorer", "ring_explorer"]

_STYLE = {"description_width": "14em"}
_LAYOUT = W.Layout(width="34em")


def _slider(kind, description, **kw):
    return kind(description=description, style=_STYLE, layout=_LAYOUT, **kw)


def _log_slider(description, value, low, high, step=0.01):
    """A base-10 log slider on which ``value`` lies exactly on the step grid.

    The browser snaps a log slider's exponent to ``min + n step``; were the
    paper's value off that grid, the page would move it on first render.
    """
    e = np.log10(value)
    lo = e - np.floor((e - np.log10(low)) / step + 1e-9) * step
    hi = e + np.floor((np.log10(high) - e) / step + 1e-9) * step
    return _slider(W.FloatLogSlider, description, value=value, base=10, min=lo, max=hi, step=step)


def belt_from_controls(tension_kN, shear_stiffness, bending_loss, shear_loss, tension_loss,
                       rotary_inertia_on, base=TABLE_1):
    """The Belt that a set of control values describes.

    Parameters
    ----------
    tension_kN : float
        Tension N_x [kN/m], >= 0.
    shear_stiffness : float
        Shear stiffness S [N/m], > 0 (``inf`` for no shear flexibility).
    bending_loss, shear_loss, tension_loss : float
        Loss factors of the bending stiffness, the shear stiffness and the tension [-], >= 0.
    rotary_inertia_on : bool
        Keep the belt's rotary inertia (False sets it to 0).
    base : Belt, optional
        The belt the other properties are taken from; P1 Table 1 by default.

    Returns
    -------
    Belt
        ``base`` with these values.
    """
    return replace(
        base,
        tension=tension_kN * 1e3,
        shear_stiffness=shear_stiffness,
        bending_loss_factor=bending_loss,
        shear_loss_factor=shear_loss,
        tension_loss_factor=tension_loss,
        rotary_inertia=base.rotary_inertia if rotary_inertia_on else 0.0,
    )


class Explorer:
    """Controls driving one reproduced figure; subclasses say which controls and how they map.

    Parameters
    ----------
    figure_fn : callable
        A figure function of :mod:`tyrewave.figures`, ``figure_fn(belt, f, **kwargs)``.
    f : array_like, optional
        Frequency axis [Hz]; coarser than the book's for speed.
    """

    def __init__(self, figure_fn, f=None):
        self.figure_fn = figure_fn
        self.f = _figures.frequency_axis(n=200) if f is None else np.asarray(f, dtype=float)
        self.controls = self.make_controls()
        self.reset_button = W.Button(description="Reset to the paper's values",
                                     layout=W.Layout(width="16em"))
        self.reset_button.on_click(lambda _: self.reset())
        self.paper_values = {name: c.value for name, c in self.controls.items()}
        self.status = W.HTML()
        self.message = W.HTML()
        self.download = W.HTML()
        self.image = W.Image(format="png", layout=W.Layout(width="640px"))
        belt, kwargs = self.figure_args()
        self.reference = figure_fn(belt, self.f, **kwargs)
        self.spec = self.reference
        self.live = LiveFigure(self.spec, reference=self.reference)
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.update()

    @property
    def lines(self):
        """The figure's curves as matplotlib lines, in the spec's order panel by panel."""
        return self.live.lines

    def make_controls(self):
        """The controls, by name; their initial values are the paper's."""
        raise NotImplementedError

    def figure_args(self):
        """``(belt, kwargs)`` for the figure function from the controls' values."""
        raise NotImplementedError

    def status_text(self, belt, kwargs):
        """One line of HTML that states the parameters drawn."""
        raise NotImplementedError

    def values(self):
        return {n: c.value for n, c in self.controls.items()}

    def belt(self):
        """The Belt the controls describe."""
        return self.figure_args()[0]

    def recompute(self):
        """Recompute the spec and set the lines' data (no drawing)."""
        belt, kwargs = self.figure_args()
        self.spec = self.figure_fn(belt, self.f, **kwargs)
        self.live.set_curves(self.spec)
        self.status.value = self.status_text(belt, kwargs) + " (grey: the paper's values)"

    def parameter_lines(self):
        """The parameter set drawn, one ``name = value`` line per field and keyword."""
        belt, kwargs = self.figure_args()
        lines = [f"{type(belt).__name__}.{f.name} = {getattr(belt, f.name)!r}" for f in fields(belt)]
        return lines + [f"{k} = {v!r}" for k, v in kwargs.items()]

    def csv_text(self):
        """The curves drawn, as CSV, with the parameter set as comment lines."""
        buf = io.StringIO()
        _figures.write_csv(self.spec, buf, comments=[f"{self.spec.id}: {self.spec.title}", *self.parameter_lines()])
        return buf.getvalue()

    def update(self):
        """Recompute, redraw and show the figure; a bad value is reported, not raised."""
        try:
            self.recompute()
        except ValueError as err:
            self.message.value = f'<span style="color:#b00020">Not drawn: {html.escape(str(err))}</span>'
            return
        self.message.value = ""
        data = base64.b64encode(self.csv_text().encode()).decode()
        self.download.value = (f'<a download="{self.spec.id}.csv" href="data:text/csv;base64,{data}">'
                               "Download the curves and the parameters (CSV)</a>")
        self.image.value = self.live.png()

    def _on_change(self, _change):
        self.update()

    def reset(self):
        """Set every control back to the paper's value."""
        for name, value in self.paper_values.items():
            self.controls[name].value = value

    @property
    def widget(self):
        """The explorer as one ipywidgets box."""
        return W.VBox([*self.controls.values(), self.reset_button, self.status, self.message, self.image,
                       self.download])

    def _ipython_display_(self):
        display(self.widget)


class BeltExplorer(Explorer):
    """The belt's tension, shear stiffness, loss factors, rotary inertia and a sidewall foundation."""

    def make_controls(self):
        return {
            # the tension, on a grid that holds Table 1's value exactly; the status line gives the
            # inflation pressure P = N_x / R of P1 (21)
            "tension_kN": _slider(W.FloatSlider, "Tension N_x [kN/m]", value=TABLE_1.tension / 1e3,
                                  min=0.0, max=105.0, step=0.5, readout_format=".1f"),
            "shear_stiffness": _slider(W.SelectionSlider, "Shear stiffness S_x [N/m]",
                                       options=[(f"{v:.1e}", v) for v in (1e5, 2e5, 3e5, 4e5, 6e5, 8e5, 1e6, 2e6)],
                                       value=TABLE_1.shear_stiffness),
            "bending_loss": _slider(W.FloatSlider, "Bending loss factor", value=TABLE_1.bending_loss_factor,
                                    min=0.0, max=0.5, step=0.01),
            "shear_loss": _slider(W.FloatSlider, "Shear loss factor", value=TABLE_1.shear_loss_factor,
                                  min=0.0, max=0.5, step=0.01),
            "tension_loss": _slider(W.FloatSlider, "Tension loss factor", value=TABLE_1.tension_loss_factor,
                                    min=0.0, max=0.5, step=0.01),
            "rotary_inertia_on": W.Checkbox(value=True, description="Rotary inertia", style=_STYLE, layout=_LAYOUT),
            "sidewall_stiffness": _slider(W.FloatLogSlider, "Sidewall K_s [N/m^2]", value=1e3, base=10,
                                          min=3, max=7, step=0.1),
            "sidewall_on": W.Checkbox(value=False, description="Sidewall foundation", style=_STYLE, layout=_LAYOUT),
        }

    def figure_args(self):
        v = self.values()
        belt = belt_from_controls(v["tension_kN"], v["shear_stiffness"], v["bending_loss"], v["shear_loss"],
                                  v["tension_loss"], v["rotary_inertia_on"])
        return belt, {"sidewall_stiffness": self.sidewall_stiffness()}

    def sidewall_stiffness(self):
        """K_s [N/m^2] of the controls, 0 when the sidewall is off."""
        return self.controls["sidewall_stiffness"].value if self.controls["sidewall_on"].value else 0.0

    def status_text(self, b, kwargs):
        return (
            f"N<sub>x</sub> = {b.tension:.3g} N/m (inflation pressure P = N<sub>x</sub>/R = "
            f"{b.tension / b.radius / BAR:.2f} bar), S<sub>x</sub> = {b.shear_stiffness:.3g} N/m, "
            f"&rho;I = {b.rotary_inertia:.3g} kg, K<sub>s</sub> = {kwargs['sidewall_stiffness']:.3g} N/m<sup>2</sup>"
        )


class CrossBeltExplorer(Explorer):
    """Mode order, belt width and the cross-belt tension and bending stiffness (P1 section 4)."""

    def make_controls(self):
        return {
            "m": _slider(W.IntSlider, "Cross-belt mode order m", value=2, min=1, max=8),
            "width_mm": _slider(W.FloatSlider, "Belt width b [mm]", value=TABLE_1.width * 1e3, min=80.0,
                                max=300.0, step=5.0, readout_format=".0f"),
            "tension_y_kN": _slider(W.FloatSlider, "Cross-belt tension N_y [kN/m]", value=TABLE_1.tension_y / 1e3,
                                    min=0.0, max=80.0, step=0.5, readout_format=".1f"),
            "bending_y": _slider(W.FloatSlider, "Cross-belt bending B_y [N m]", value=TABLE_1.bending_stiffness_y,
                                 min=0.2, max=40.0, step=0.2, readout_format=".1f"),
        }

    def figure_args(self):
        v = self.values()
        belt = replace(TABLE_1, width=v["width_mm"] / 1e3, tension_y=v["tension_y_kN"] * 1e3,
                       bending_stiffness_y=v["bending_y"])
        return belt, {"modes": (0, v["m"])}

    def status_text(self, b, kwargs):
        m = kwargs["modes"][1]
        return (f"mode m = {m}: cut-on {_crossbelt.cut_on_frequency(b, m=m):.0f} Hz; b = {b.width * 1e3:.0f} mm, "
                f"N<sub>y</sub> = {b.tension_y:.3g} N/m, B<sub>y</sub> = {b.bending_stiffness_y:.3g} N m")


def dispersion_explorer():
    """Explorer of the wavenumbers of P1 Figure 4.

    Returns
    -------
    BeltExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return BeltExplorer(_figures.p1_fig4)


def mobility_explorer():
    """Explorer of the input and transfer mobility of P1 Figure 8, the m = 0 curves.

    Returns
    -------
    BeltExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return BeltExplorer(lambda belt, f, **kw: _figures.p1_fig8(belt, f, modes=(), **kw))


def crossbelt_explorer():
    """Explorer of the roots of one cross-belt mode against m = 0 (P1 Figure 10).

    Returns
    -------
    CrossBeltExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return CrossBeltExplorer(_figures.p1_fig10)


class PlateExplorer(Explorer):
    """The exact plate strip (issue 13): mode order, cross-belt tension N_y and shear S_y, twist stiffness D_xy."""

    def make_controls(self):
        return {
            "m": _slider(W.IntSlider, "Cross-belt mode order m", value=2, min=0, max=8),
            "tension_y_kN": _slider(W.FloatSlider, "Cross-belt tension N_y [kN/m]", value=TABLE_1.tension_y / 1e3,
                                    min=0.0, max=80.0, step=0.5, readout_format=".1f"),
            "shear_y": _log_slider("Cross-belt shear S_y [N/m]", TABLE_1.shear_stiffness_y, 3e4, 3e7, step=0.05),
            # not in the papers: P1 (38) neglects it, so the paper's value is 0
            "twist": _slider(W.FloatSlider, "Twist stiffness D_xy [N m]", value=0.0, min=0.0, max=20.0, step=0.5,
                             readout_format=".1f"),
        }

    def figure_args(self):
        v = self.values()
        belt = replace(TABLE_1, tension_y=v["tension_y_kN"] * 1e3, shear_stiffness_y=v["shear_y"])
        return belt, {"m": v["m"], "twist_stiffness": v["twist"]}

    def status_text(self, b, kwargs):
        m = kwargs["m"]
        cut_ons = _crossbelt.cut_on_frequencies(b, m=m, form="plate", twist_stiffness=kwargs["twist_stiffness"],
                                                f_max=float(self.f[-1]))
        listed = ", ".join(f"{c.frequency:.0f} Hz ({c.kind})" for c in cut_ons)
        return (f"mode m = {m} cuts on at {listed}; N<sub>y</sub> = {b.tension_y:.3g} N/m, "
                f"S<sub>y</sub> = {b.shear_stiffness_y:.3g} N/m, D<sub>xy</sub> = {kwargs['twist_stiffness']:.3g} N m")


class ExperimentExplorer(Explorer):
    """The virtual wave-speed experiment of P1 section 5 on its uninflated test tyre: spacing, distance, noise,
    averaging."""

    def fit_band(self):
        """The phase-slope fit band typed into the text field, ``"low-high"`` in Hz."""
        text = self.controls["band"].value
        try:
            lo, hi = (float(v) for v in text.replace(" ", "").split("-"))
        except ValueError:
            raise ValueError(f"the fit band must read low-high in Hz, e.g. 400-700; got {text!r}") from None
        if not 0 < lo < hi:
            raise ValueError(f"the fit band needs 0 < low < high [Hz]; got {text!r}")
        return lo, hi

    def make_controls(self):
        return {
            "spacing_mm": _slider(W.FloatSlider, "Spacing dx [mm]", value=P1_EXPERIMENT.spacing * 1e3, min=20.0,
                                  max=400.0, step=5.0, readout_format=".0f"),
            "first_mm": _slider(W.FloatSlider, "First transducer from pad [mm]", value=P1_EXPERIMENT.first * 1e3,
                                min=0.0, max=800.0, step=10.0, readout_format=".0f"),
            "noise": _slider(W.FloatLogSlider, "Noise floor (relative)", value=P1_EXPERIMENT.noise, base=10, min=-4,
                             max=0, step=0.25),
            "averages": _slider(W.IntSlider, "Averages", value=P1_EXPERIMENT.averages, min=1, max=200),
            "ring": W.Checkbox(value=True, description="Belt closed into a ring", style=_STYLE, layout=_LAYOUT),
            "point": W.Checkbox(value=False, description="Pad as a point force (cross-belt modes)", style=_STYLE,
                                layout=_LAYOUT),
            "band": W.Text(value="400-700", description="Fit band [Hz], low-high", style=_STYLE, layout=_LAYOUT,
                           continuous_update=False),
        }

    def figure_args(self):
        v = self.values()
        return P1_TEST_TYRE, {"spacing": v["spacing_mm"] / 1e3, "first": v["first_mm"] / 1e3, "noise": v["noise"],
                         "averages": v["averages"], "ring": v["ring"],
                         "excitation": "point" if v["point"] else "line"}

    def status_text(self, belt, kwargs):
        phase = self.spec.curve("virtual measurement, phase delay").y  # the spec just recomputed
        band = self.fit_band()
        c, sigma = _measurement.fit_phase_slope(self.spec.x, phase, kwargs["spacing"], band)
        return (f"group speed from the (unweighted) phase slope over {band[0]:.0f}-{band[1]:.0f} Hz: "
                f"{c:.0f} &plusmn; {sigma:.0f} m/s (the paper: 148 m/s)")


def plate_explorer():
    """Explorer of the roots of a cross-belt mode of the exact plate strip (the chapter "The belt as a plate").

    Returns
    -------
    PlateExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return PlateExplorer(_figures.plate_roots)


def experiment_explorer():
    """Explorer of the virtual radial experiment (P1 Figure 13).

    Returns
    -------
    ExperimentExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return ExperimentExplorer(_figures.p1_fig13)


class SidewallExplorer(Explorer):
    """The sidewall (P2 sections 2-3): pressure, aspect ratio, static load, E_s, t_s and the belt wave speed."""

    def make_controls(self):
        s = SIDEWALL_TABLE_1
        return {
            "pressure_bar": _slider(W.FloatSlider, "Inflation pressure [bar]", value=s.pressure / BAR, min=0.1,
                                    max=3.5, step=0.05, readout_format=".2f"),
            "aspect": _slider(W.FloatSlider, "Aspect ratio l_s / b", value=s.length / s.width, min=0.2, max=1.2,
                              step=0.005, readout_format=".3f"),
            "load": _slider(W.FloatSlider, "Static load F / (P b)", value=0.0, min=-0.95, max=1.0, step=0.05,
                            readout_format=".2f"),
            "modulus": _log_slider("Modulus E_s [N/m^2]", s.modulus, 1e7, 1e9),
            "thickness_mm": _slider(W.FloatSlider, "Sidewall thickness t_s [mm]", value=s.thickness * 1e3, min=2.0,
                                    max=15.0, step=0.5, readout_format=".1f"),
            # the oblique case of P2 (59)-(62): the belt carries a wave k_x = omega / c_x
            "belt_wave_speed": _slider(W.FloatSlider, "Belt wave speed c_x [m/s]", value=BELT_WAVE_SPEED, min=30.0,
                                       max=400.0, step=5.0, readout_format=".0f"),
        }

    def figure_args(self):
        v = self.values()
        s = replace(SIDEWALL_TABLE_1, pressure=v["pressure_bar"] * BAR, length=v["aspect"] * SIDEWALL_TABLE_1.width,
                    modulus=v["modulus"], thickness=v["thickness_mm"] / 1e3,
                    bending_stiffness=plate_bending_stiffness(v["modulus"], v["thickness_mm"] / 1e3))
        return s, {"load": v["load"], "belt_wave_speed": v["belt_wave_speed"]}

    def status_text(self, s, kwargs):
        t = _sidewall.angle_under_load(kwargs["load"] * s.pressure * s.width, s)
        return (f"&theta; = {np.degrees(t):.1f}&deg;, K<sub>T</sub> = {_sidewall.tension_stiffness(t, s).real:.3g}, "
                f"K<sub>b</sub> = {_sidewall.arc_bending_stiffness(t, s).real:.3g} N/m<sup>2</sup>, "
                f"ring frequency {_sidewall.ring_frequency(s, theta=t):.0f} Hz")


def sidewall_explorer():
    """Explorer of the sidewall's input and transfer dynamic stiffness (P2 Figures 5, 7, 8, 14).

    Returns
    -------
    SidewallExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return SidewallExplorer(_figures.sidewall_stiffness_spectrum)


def _tyre_sidewall(pressure_bar, aspect, bending_stiffness=None, base=SIDEWALL_TABLE_1):
    """The sidewall a tyre explorer's controls describe (pressure, l_s / b and optionally B_s)."""
    s = replace(base, pressure=pressure_bar * BAR, length=aspect * base.width)
    return s if bending_stiffness is None else replace(s, bending_stiffness=bending_stiffness)


def _pressure_slider(value=SIDEWALL_TABLE_1.pressure / BAR):
    return _slider(W.FloatSlider, "Inflation pressure [bar]", value=value, min=0.0, max=3.5, step=0.05,
                   readout_format=".2f")


def _aspect_slider():
    s = SIDEWALL_TABLE_1
    return _slider(W.FloatSlider, "Aspect ratio l_s / b", value=s.length / s.width, min=0.3, max=1.0, step=0.005,
                   readout_format=".3f")


class TyreExplorer(Explorer):
    """The belt on its sidewalls (P2 section 4): pressure, aspect ratio, sidewall bending, mode order."""

    def make_controls(self):
        return {
            "pressure_bar": _pressure_slider(),
            "aspect": _aspect_slider(),
            "sidewall_bending": _log_slider("Sidewall bending B_s [N m]", SIDEWALL_TABLE_1.bending_stiffness,
                                            0.3, 50.0),
            "m": _slider(W.IntSlider, "Cross-belt mode m", value=0, min=0, max=8, step=2),
        }

    def figure_args(self):
        v = self.values()
        s = _tyre_sidewall(v["pressure_bar"], v["aspect"], v["sidewall_bending"])
        b, s = _coupled.at_pressure(TABLE_1, s, s.pressure)
        return b, {"sidewall": s, "m": v["m"]}

    def status_text(self, b, kwargs):
        s, m = kwargs["sidewall"], kwargs["m"]
        lo, hi = _coupled.gap_frequencies(s)
        K0 = float(np.real(_sidewall.dynamic_stiffness(0.0, s)))
        cut = _coupled.cut_on_frequency(b, s, m=m)
        return (f"K<sub>s</sub>(0) = {K0:.3g} N/m<sup>2</sup>, (64): {_coupled.winkler_resonance(b, s):.0f} Hz, "
                f"m = {m} cuts on at {cut:.0f} Hz; sidewall models fail {lo:.0f}-{hi:.0f} Hz")


class HubExplorer(Explorer):
    """Around the belt and to the hub (P2 section 5): pressure, aspect ratio, hub mass, pad size."""

    def make_controls(self):
        return {
            "pressure_bar": _pressure_slider(),
            "aspect": _aspect_slider(),
            "hub_mass": _log_slider("Hub mass M [kg]", HUB_MASS, 1.0, 300.0),
            "pad_mm": _slider(W.FloatSlider, "Pad diameter b_p [mm]", value=PAD_DIAMETER * 1e3, min=20.0,
                              max=300.0, step=5.0, readout_format=".0f"),
        }

    def figure_args(self):
        v = self.values()
        s = _tyre_sidewall(v["pressure_bar"], v["aspect"])
        return TABLE_1, {"sidewall": s, "pressure_bar": v["pressure_bar"], "hub_mass": v["hub_mass"],
                         "pad_diameter": v["pad_mm"] / 1e3, "method": "roots"}

    def status_text(self, b, kwargs):
        s = kwargs["sidewall"]
        b, s = _coupled.at_pressure(b, s, s.pressure)
        hop = _coupled.wheel_hop_frequency(s, hub_mass=kwargs["hub_mass"], pad_diameter=kwargs["pad_diameter"])
        K = _coupled.local_stiffness(b, s, pad_diameter=kwargs["pad_diameter"])["sidewalls"]
        return (f"wheel hop {hop:.1f} Hz, stiffness under the pad 2 b<sub>p</sub> K<sub>s</sub> = {K:.3g} N/m, "
                f"belt/sidewall resonance {_coupled.belt_sidewall_resonance(b, s):.0f} Hz; "
                "a<sub>3</sub>/a<sub>2</sub> by the fast roots method")


#: Orders of the ring explorer's curvature corrections (:func:`tyrewave.figures.ring.ring_rig`).
EXPLORER_ORDERS = 40


class RingExplorer(Explorer):
    """P2's rig on the closed belt with the free hub (the chapter "Closing the belt"): pressure, hub mass, loss factor.

    The ring orders that stand apart as resonances are marked at their natural frequencies and listed in the
    status line, with the wheel hop read where the drawn a4/a1 peaks.
    """

    def make_controls(self):
        return {
            "pressure_bar": _pressure_slider(),
            "hub_mass": _log_slider("Hub mass M [kg]", HUB_MASS, 1.0, 300.0),
            # P1's 0.15 on the belt's bending and shear and the sidewall's bending, as the presets put it
            "loss_factor": _slider(W.FloatSlider, "Loss factor (B, S; sidewall B_s)", value=LOSS_FACTOR, min=0.01,
                                   max=0.5, step=0.01),
        }

    def figure_args(self):
        v = self.values()
        # 40 orders of curvature corrections to the image sum: within 3e-4 of the chapter's 200, in half the time
        return TABLE_1, {"pressure_bar": v["pressure_bar"], "hub_mass": v["hub_mass"], "loss_factor": v["loss_factor"],
                         "n_modes": EXPLORER_ORDERS}

    def status_text(self, b, kwargs):
        spec = self.spec  # the spec just recomputed
        hop = spec.x[np.argmax(spec.curve("a4 / a1 hub per pad").y)]
        apart = [(x, label) for x, label in spec.marks if np.isfinite(x)]
        if not apart:
            return (f"no ring order stands apart (modal overlap M &ge; 1 at each); wheel hop (the peak of "
                    f"a<sub>4</sub>/a<sub>1</sub>) at {hop:.0f} Hz")
        low = min(apart)
        orders = ", ".join(f"n = {label}: {x:.0f}" for x, label in apart)
        return (f"lowest ring order n = {low[1]} at {low[0]:.1f} Hz, wheel hop (the peak of "
                f"a<sub>4</sub>/a<sub>1</sub>) at {hop:.0f} Hz; the ring orders that stand apart (modal overlap "
                f"M &lt; 1), f<sub>n</sub> [Hz]: {orders}")

    def parameter_lines(self):
        """The rig drawn: its belt and sidewall at the pressure and loss factor, then the controls' values."""
        _, kwargs = self.figure_args()
        rig = _figures.ring.rig_at(kwargs["pressure_bar"], loss_factor=kwargs["loss_factor"])
        return ([f"{type(p).__name__}.{f.name} = {getattr(p, f.name)!r}" for p in rig for f in fields(p)]
                + [f"{k} = {v!r}" for k, v in kwargs.items()])


def tyre_explorer():
    """Explorer of the belt on its sidewalls: the input mobility of a mode (P2 Figures 17, 18).

    Returns
    -------
    TyreExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return TyreExplorer(_figures.coupled_mobility)


def hub_explorer():
    """Explorer of the attenuation around the belt and the hub's acceleration (P2 Figures 23, 25).

    Returns
    -------
    HubExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return HubExplorer(_figures.tyre_transmission, f=_figures.frequency_axis(10.0, 1000.0, 200))


def ring_explorer():
    """Explorer of P2's rig on the closed belt with the free hub, the ring orders marked ("Closing the belt").

    Returns
    -------
    RingExplorer
        The explorer; display it in a notebook, or take its ``widget``.
    """
    return RingExplorer(_figures.ring_rig, f=_figures.frequency_axis(10.0, 1000.0, 200))


#: The explorers of the app and the book, by name: (title, what it shows, factory).
EXPLORERS = {
    "dispersion": ("Dispersion", "Wavenumbers of the belt, P1 Figure 4", dispersion_explorer),
    "mobility": ("Mobility", "Input and transfer mobility, P1 Figure 8", mobility_explorer),
    "crossbelt": ("Cross-belt modes", "Roots of a cross-belt mode against m = 0, P1 Figure 10", crossbelt_explorer),
    "plate": ("The belt as a plate", "Roots of a cross-belt mode of the exact plate strip: m, N_y, S_y, twist",
              plate_explorer),
    "experiment": ("Wave-speed experiment", "The virtual phase-slope measurement, P1 Figure 13", experiment_explorer),
    "sidewall": ("Sidewall", "Input and transfer stiffness of the sidewall, P2 Figures 5, 7, 8, 14", sidewall_explorer),
    "tyre": ("Belt on its sidewalls", "Input mobility of a mode of the belt on its sidewalls, P2 Figures 17, 18",
             tyre_explorer),
    "hub": ("Around the belt and to the hub", "Attenuation a3/a2 and hub acceleration a4/a1, P2 Figures 23, 25",
            hub_explorer),
    "ring": ("Closing the belt", "P2's rig on the closed belt with the free hub: a3/a2, a4/a1 and F_hub/F against "
             "pressure, hub mass and loss factor, the ring orders marked", ring_explorer),
}


def app_page(name):
    """One page of the explorer app: a heading, what it shows, and the explorer.

    Parameters
    ----------
    name : str
        A key of :data:`EXPLORERS` (``"dispersion"``, ``"hub"``, ...).

    Returns
    -------
    ipywidgets.VBox
        The page.
    """
    try:
        title, what, factory = EXPLORERS[name]
    except KeyError:
        raise ValueError(f"unknown explorer {name!r}; known: {', '.join(EXPLORERS)}") from None
    head = W.HTML(f"<h2>{html.escape(title)}</h2><p>{html.escape(what)}. Start: the papers' values; "
                  '"Reset" returns to them. <a href="index.ipynb">All explorers</a></p>')
    return W.VBox([head, factory().widget])


def app_index():
    """The landing page of the explorer app: a link to each explorer.

    Returns
    -------
    ipywidgets.HTML
        The page.
    """
    items = "".join(f'<li><a href="{name}.ipynb">{html.escape(t)}</a>: {html.escape(w)}</li>'
                    for name, (t, w, _) in EXPLORERS.items())
    return W.HTML("<h1>tyrewave explorers</h1><p>Waves in a tyre belt, after Pinnington and Briscoe (2002) and "
                  f"Pinnington (2002). Each explorer starts at the papers' values.</p><ul>{items}</ul>")
