"""Every figure the package builds, by chapter: the papers' figures reproduced, and the book's own.

The layers:

* :mod:`~tyrewave.figures._spec`: what a figure is, as data (:class:`FigureSpec`: curves on one x axis;
  :class:`Drawing`: a schematic of lines, shapes, arrows and labels), and the registry;
* one module per book chapter (``dispersion``, ``mobility``, ``crossbelt``, ``plate``, ..., ``tyre_test``,
  ``ring``): the
  figure functions, each registered under its id by :func:`register` and calling the physics modules for every
  number;
* :mod:`~tyrewave.figures.render`: matplotlib drawing, CSV export and notebook display, the only module
  of the package that imports matplotlib or IPython.

:data:`REGISTRY` maps each id ("P1-4", "coupled-K", "element-forces") to its :class:`Entry`: the
function, the chapter and whether it returns a spec (exportable as CSV) or a drawing.
:data:`FIGURES` and :data:`DRAWINGS` are its two halves, id -> function.
"""

from ..parameters import BELT_WAVE_SPEED, MEASURED_PAD_STIFFNESS
from . import (coupled, crossbelt, dispersion, equations_of_motion, measurement, mobility, plate, regimes,
               ring, sidewall_dynamic, sidewall_static, tyre_test)
from ._spec import (DASH_DOT, DASHED, DOTTED, MODE_GREYS, MODE_STYLES, PRESSURE_STYLES, REGISTRY, SHORT_DASH,
                    SOLID, ArcLine, Arrow, Curve, Drawing, Entry, FigureSpec, Label, Line, Panel, Shape, figure,
                    frequency_axis, register, spectrum_axis)
from .coupled import coupled_methods, coupled_mobility, coupled_sidewall_stiffness, p2_fig17, p2_fig18
from .crossbelt import p1_fig9, p1_fig10, p1_fig11, plate_roots
from .dispersion import p1_fig4, p1_fig6
from .equations_of_motion import FIG3_WAVES, element_forces, p1_fig3
from .measurement import p1_fig13, p1_fig15
from .mobility import p1_fig8
from .plate import plate_dispersion, plate_fig10, plate_fig10_edges, plate_fig11_edges, plate_mode_shapes
from .regimes import model_schematic
from .render import render, save, show, write_csv
from .sidewall_dynamic import p2_fig11, p2_fig12, p2_fig14, p2_fig15, paper_stiffness, sidewall_stiffness_spectrum
from .sidewall_static import p2_fig4, p2_fig5, p2_fig7, p2_fig8, sidewall_arcs
from .tyre_test import (p2_attenuation, p2_fig20, p2_fig21, p2_fig22, p2_fig23, p2_fig24, p2_fig25, p2_hub,
                        tyre_transmission)
from .ring import (ring_attenuation, ring_modes_images, ring_orders, ring_overlap, ring_p2_fig20, ring_p2_fig21,
                   ring_p2_fig22, ring_p2_fig23, ring_p2_fig24, ring_rig)

#: The chapter modules in the book's order (book/_toc.yml): the registry is kept in this order.
CHAPTER_MODULES = (regimes, equations_of_motion, dispersion, mobility, crossbelt, plate, measurement, sidewall_static,
                   sidewall_dynamic, coupled, tyre_test, ring)

_order = {m.__name__.rsplit(".", 1)[-1]: i for i, m in enumerate(CHAPTER_MODULES)}
_entries = sorted(REGISTRY.values(), key=lambda e: _order[e.chapter])  # stable: a chapter's own order kept
REGISTRY.clear()
REGISTRY.update((e.id, e) for e in _entries)

#: Figure id -> function, for the figures with curves (exportable as CSV).
FIGURES = {i: e.function for i, e in REGISTRY.items() if e.exportable}
#: Figure id -> function, for the drawings (schematics, no curves).
DRAWINGS = {i: e.function for i, e in REGISTRY.items() if not e.exportable}

__all__ = [
    "REGISTRY", "FIGURES", "DRAWINGS", "CHAPTER_MODULES", "Entry", "register", "figure", "render", "save", "show",
    "write_csv", "Curve", "FigureSpec", "Drawing", "Panel", "Line", "Shape", "Arrow", "ArcLine", "Label",
    "frequency_axis", "spectrum_axis", "paper_stiffness", "BELT_WAVE_SPEED", "MEASURED_PAD_STIFFNESS",
    "SOLID", "DASHED", "SHORT_DASH", "DASH_DOT", "DOTTED", "MODE_STYLES", "MODE_GREYS", "PRESSURE_STYLES", "FIG3_WAVES",
    "model_schematic", "element_forces", "sidewall_arcs",
    "p1_fig3", "p1_fig4", "p1_fig6", "p1_fig8", "p1_fig9", "p1_fig10", "p1_fig11", "plate_roots", "p1_fig13",
    "p1_fig15",
    "p2_fig4", "p2_fig5", "p2_fig7", "p2_fig8", "p2_fig11", "p2_fig12", "p2_fig14", "p2_fig15",
    "sidewall_stiffness_spectrum", "coupled_sidewall_stiffness", "p2_fig17", "p2_fig18", "coupled_mobility",
    "coupled_methods", "p2_fig20", "p2_fig21", "p2_fig22", "p2_fig23", "p2_fig24", "p2_fig25", "p2_attenuation",
    "p2_hub", "tyre_transmission", "plate_dispersion", "plate_mode_shapes", "plate_fig10", "plate_fig10_edges",
    "plate_fig11_edges", "ring_modes_images", "ring_orders", "ring_overlap", "ring_p2_fig20", "ring_p2_fig21",
    "ring_p2_fig22", "ring_p2_fig23", "ring_p2_fig24", "ring_attenuation", "ring_rig",
]
