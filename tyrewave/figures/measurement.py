"""Figures of the chapter "Measurement" (P1 section 5): the virtual phase-delay experiments."""

import numpy as np

from .. import measurement as _measurement
from ..parameters import P1_EXPERIMENT as _SET_UP
from ..parameters import P1_TEST_TYRE
from ._spec import DASHED, SOLID, Curve, FigureSpec, register, style

__all__ = ["p1_fig13", "p1_fig15"]


def _virtual_phase(fig_id, title, method, belt, spacing, first, noise, averages, seed, ring, excitation):
    r = _measurement.virtual_experiment(belt, method=method, first=first, spacing=spacing, noise=noise,
                                        averages=averages, seed=seed, ring=ring, excitation=excitation)
    curves = (
        Curve("virtual measurement, phase delay", "rad", r.phase, style(SOLID)),
        Curve("infinite belt, root 1: Re(k1) dx", "rad", r.model_phase, style(DASHED, "0.45")),
    )
    top = 5.0 * np.ceil(max(np.nanmax(r.phase), np.nanmax(r.model_phase)) / 5.0)  # the whole span in view
    return FigureSpec(fig_id, title, "frequency_Hz", r.f, curves, "Frequency [Hz]", "Phase delay [rad]",
                      xscale="linear", yscale="linear", ylim=(min(0.0, float(np.nanmin(r.phase))), float(top)))


_PARAMETERS = """
    Parameters
    ----------
    belt : Belt, optional
        The tyre's belt (:class:`tyrewave.parameters.Belt`); the uninflated test tyre of P1 section 5
        (:data:`tyrewave.parameters.P1_TEST_TYRE`) by default.
    f : None
        Ignored: the analyser's lines, 0-6.4 kHz, set the frequencies.
    spacing, first, noise, averages, seed, ring, excitation
        The experiment's set-up, as :func:`tyrewave.measurement.virtual_experiment` takes them:
        transducer spacing [m], distance of the first from the pad [m], noise floor as a fraction of
        the signal, number of averages, random seed (P1 section 5's, by default:
        :data:`tyrewave.parameters.P1_EXPERIMENT`), the tyre closed into a ring (True), and the pad
        as a "line" or "point" force.

    Returns
    -------
    FigureSpec
        The measured phase delay [rad] and Re(k_1) dx of the infinite belt, against frequency [Hz].
    """


@register("P1-13")
def p1_fig13(belt=P1_TEST_TYRE, f=None, *, spacing=_SET_UP.spacing, first=_SET_UP.first, noise=_SET_UP.noise,
             averages=_SET_UP.averages, seed=_SET_UP.seed, ring=True, excitation="line"):
    return _virtual_phase("P1-13", "Phase slope from two radial accelerometers (virtual)", "radial", belt,
                          spacing, first, noise, averages, seed, ring, excitation)


@register("P1-15")
def p1_fig15(belt=P1_TEST_TYRE, f=None, *, spacing=_SET_UP.spacing, first=_SET_UP.first, noise=_SET_UP.noise,
             averages=_SET_UP.averages, seed=_SET_UP.seed, ring=True, excitation="line"):
    return _virtual_phase("P1-15", "Phase slope from four longitudinal accelerometers (virtual)", "longitudinal",
                          belt, spacing, first, noise, averages, seed, ring, excitation)


p1_fig13.__doc__ = """Virtual P1 Figure 13: phase delay between two radial accelerometers, P1 (50)-(53).

    From :func:`tyrewave.measurement.virtual_experiment`, with root 1 of the infinite belt for
    comparison.
""" + _PARAMETERS
p1_fig15.__doc__ = """Virtual P1 Figure 15: phase of (a3 - a4) / (a1 - a2) from two pairs of longitudinal
    accelerometers, P1 (54).

    From :func:`tyrewave.measurement.virtual_experiment`, with root 1 of the infinite belt for
    comparison.
""" + _PARAMETERS
