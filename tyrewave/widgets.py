"""ipywidgets explorers built on the figure functions.

Each explorer holds its controls, a matplotlib figure whose lines it updates
in place, and the paper's curves in light grey behind for reference. Moving
a control recomputes the figure's spec and sets the lines' data; the figure
is shown as a PNG in an Image widget (no Output widget, no kernel-side
display: the same bytes in JupyterLab, Voila and a saved notebook).
"""

from dataclasses import replace

import io

import ipywidgets as W
import numpy as np
from IPython.display import display
from matplotlib.backends.backend_agg import FigureCanvasAgg
from PIL import Image

from . import figures as _figures
from .parameters import BAR, TABLE_1

__all__ = ["BeltExplorer", "dispersion_explorer", "mobility_explorer", "belt_from_controls"]

def belt_from_controls(tension_kN, shear_stiffness, bending_loss, shear_loss, tension_loss,
                       rotary_inertia_on, base=TABLE_1):
    """The Belt that a set of control values describes."""
    return replace(
        base,
        tension=tension_kN * 1e3,
        shear_stiffness=shear_stiffness,
        bending_loss_factor=bending_loss,
        shear_loss_factor=shear_loss,
        tension_loss_factor=tension_loss,
        rotary_inertia=base.rotary_inertia if rotary_inertia_on else 0.0,
    )


class BeltExplorer:
    """Controls for the belt parameters, driving one reproduced figure.

    Parameters
    ----------
    figure_fn : callable
        A figure function of :mod:`tyrewave.figures` taking ``belt`` and
        ``sidewall_stiffness``.
    f : array_like, optional
        Frequency axis [Hz]; coarser than the book's for speed.
    """

    def __init__(self, figure_fn, f=None):
        self.figure_fn = figure_fn
        self.f = _figures.frequency_axis(n=200) if f is None else np.asarray(f, dtype=float)
        style = {"description_width": "14em"}
        layout = W.Layout(width="34em")
        self.controls = {
            # the tension, on a grid that holds Table 1's value exactly; the status line gives the
            # inflation pressure P = N_x / R of P1 (21)
            "tension_kN": W.FloatSlider(
                value=TABLE_1.tension / 1e3, min=0.0, max=105.0, step=0.5, readout_format=".1f",
                description="Tension N_x [kN/m]", style=style, layout=layout),
            "shear_stiffness": W.SelectionSlider(
                options=[(f"{v:.1e}", v) for v in (1e5, 2e5, 3e5, 4e5, 6e5, 8e5, 1e6, 2e6)],
                value=TABLE_1.shear_stiffness,
                description="Shear stiffness S_x [N/m]", style=style, layout=layout),
            "bending_loss": W.FloatSlider(value=TABLE_1.bending_loss_factor, min=0.0, max=0.5, step=0.01,
                                          description="Bending loss factor", style=style, layout=layout),
            "shear_loss": W.FloatSlider(value=TABLE_1.shear_loss_factor, min=0.0, max=0.5, step=0.01,
                                        description="Shear loss factor", style=style, layout=layout),
            "tension_loss": W.FloatSlider(value=TABLE_1.tension_loss_factor, min=0.0, max=0.5, step=0.01,
                                          description="Tension loss factor", style=style, layout=layout),
            "rotary_inertia_on": W.Checkbox(value=True, description="Rotary inertia", style=style),
            "sidewall_stiffness": W.FloatLogSlider(
                value=1e3, base=10, min=3, max=7, step=0.1,
                description="Sidewall K_s [N/m^2]", style=style, layout=layout),
            "sidewall_on": W.Checkbox(value=False, description="Sidewall foundation", style=style),
        }
        self.reset_button = W.Button(description="Reset to the paper's values")
        self.reset_button.on_click(lambda _: self.reset())
        self.paper_values = {name: c.value for name, c in self.controls.items()}
        self.status = W.HTML()
        self.image = W.Image(format="png", layout=W.Layout(width="640px"))
        self.reference = figure_fn(TABLE_1, self.f)
        self.spec = self.reference
        self.fig = _figures.render(self.spec, reference=self.reference)
        self.canvas = FigureCanvasAgg(self.fig)
        self.lines = [ln for ln in self.fig.axes[0].get_lines() if not ln.get_label().startswith("_")]
        for line in self.lines:  # blitting: axes, ticks, legend and reference drawn once
            line.set_animated(True)
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        for c in self.controls.values():
            c.observe(self._on_change, names="value")
        self.update()

    def belt(self):
        """The Belt the controls describe."""
        v = {n: c.value for n, c in self.controls.items()}
        return belt_from_controls(v["tension_kN"], v["shear_stiffness"], v["bending_loss"],
                                  v["shear_loss"], v["tension_loss"], v["rotary_inertia_on"])

    def sidewall_stiffness(self):
        """K_s [N/m^2] of the controls, 0 when the sidewall is off."""
        return self.controls["sidewall_stiffness"].value if self.controls["sidewall_on"].value else 0.0

    def recompute(self):
        """Recompute the spec and set the lines' data (no drawing)."""
        self.spec = self.figure_fn(self.belt(), self.f, sidewall_stiffness=self.sidewall_stiffness())
        for line, curve in zip(self.lines, self.spec.curves):
            line.set_ydata(curve.y)
        b = self.belt()
        self.status.value = (
            f"N<sub>x</sub> = {b.tension:.3g} N/m (inflation pressure P = N<sub>x</sub>/R = "
            f"{b.tension / b.radius / BAR:.2f} bar), S<sub>x</sub> = {b.shear_stiffness:.3g} N/m, "
            f"&rho;I = {b.rotary_inertia:.3g} kg, K<sub>s</sub> = {self.sidewall_stiffness():.3g} N/m<sup>2</sup>"
            " (grey: the paper's values)"
        )

    def update(self):
        """Recompute, redraw and show the figure."""
        self.recompute()
        self.canvas.restore_region(self.background)
        for line in self.lines:
            line.axes.draw_artist(line)
        buf = io.BytesIO()
        Image.frombuffer("RGBA", self.canvas.get_width_height(), self.canvas.buffer_rgba()).save(
            buf, format="png", compress_level=1
        )
        self.image.value = buf.getvalue()

    def _on_change(self, _change):
        self.update()

    def reset(self):
        """Set every control back to the paper's value."""
        for name, value in self.paper_values.items():
            self.controls[name].value = value

    @property
    def widget(self):
        """The explorer as one ipywidgets box."""
        return W.VBox([*self.controls.values(), self.reset_button, self.status, self.image])

    def _ipython_display_(self):
        display(self.widget)


def dispersion_explorer():
    """Explorer of the wavenumbers of P1 Figure 4."""
    return BeltExplorer(_figures.p1_fig4)


def mobility_explorer():
    """Explorer of the input and transfer mobility of P1 Figure 8 (m = 0), with asymptotes off."""
    return BeltExplorer(_figures.p1_fig8)
