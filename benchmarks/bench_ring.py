"""Speed of the closed belt (tyrewave.ring), run by hand: ``.venv/bin/python benchmarks/bench_ring.py``.

Issue 14 asks for the ring's mobility by images over 2000 frequencies in under 20 ms, the modal sum with 200
modes in under 50 ms and an explorer update in under 50 ms. Times :func:`tyrewave.ring.point_mobility` at the
force and half way round (x = 0 and pi R) over the 2000-point axis of bench_belt.py: by images on the bare belt,
on the sidewall with the curved model carried up (``model="below"``, no k_x to solve for) and with the default
switch at the ring frequency (the straightened sidewall's self-consistent k_x above it: most of the time); the
modal sum over 200 orders; the natural frequencies to n = 40 (flat and curved, bare and on the sidewall); then the
ring explorer (:class:`tyrewave.widgets.RingExplorer`): recompute, redraw and PNG, control by control. A pressure
move searches the ring orders' natural frequencies again (:func:`tyrewave.ring.natural_frequencies`, cached per
pressure); a move back to a pressure already drawn does not. BLAS threads fight on a loaded machine: there, run it
as ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_ring.py``.
"""

import os
import timeit

import numpy as np

from tyrewave import TABLE_1, ring, widgets
from tyrewave.parameters import SIDEWALL_TABLE_1

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 2000)
X = np.array([0.0, np.pi * TABLE_1.radius])


def best(stmt, number):
    return min(timeit.repeat(stmt, number=number, repeat=5)) / number


def mobility():
    b, s = TABLE_1, SIDEWALL_TABLE_1
    for name, kw in (("bare belt", {}), ('sidewall, model="below"', dict(sidewall=s, model="below")),
                     ("sidewall, switch (default)", dict(sidewall=s))):
        t_i = best(lambda: ring.point_mobility(OMEGA, b, X, method="images", **kw), 5)  # noqa: B023
        t_c = best(lambda: ring.point_mobility(OMEGA, b, X, method="images", curvature=True, **kw), 5)  # noqa: B023
        t_m = best(lambda: ring.point_mobility(OMEGA, b, X, method="modes", n_modes=200, **kw), 5)  # noqa: B023
        print(f"2000 frequencies, {name:27s}: images {t_i * 1e3:6.1f} ms (curved {t_c * 1e3:6.1f} ms), "
              f"modes (200) {t_m * 1e3:6.1f} ms")


def orders():
    b, s = TABLE_1, SIDEWALL_TABLE_1
    for name, kw in (("bare, flat", {}), ("bare, curved", dict(curvature=True)), ("sidewall, flat", dict(sidewall=s)),
                     ("sidewall, curved", dict(sidewall=s, curvature=True))):
        t = best(lambda: ring.natural_frequencies(b, 40, **kw), 2)  # noqa: B023
        print(f"natural frequencies n = 0 ... 40, {name:16s}: {t * 1e3:6.1f} ms")


def explorer():
    ex = widgets.ring_explorer()
    t_re = best(ex.recompute, 10)
    print(f"ring explorer: recompute (nothing moved) {t_re * 1e3:.1f} ms, PNG {best(ex.live.png, 10) * 1e3:.1f} ms")
    for key, values in (("loss_factor", np.linspace(0.05, 0.4, 10_000)),
                        ("hub_mass", np.geomspace(10.0, 100.0, 10_000)),
                        ("pressure_bar", np.linspace(0.5, 3.0, 10_000))):
        it = iter(values)
        control = ex.controls[key]

        def move(it=it, control=control):
            control.value = float(next(it))

        t_up = best(move, 10)
        print(f"ring explorer, moving {key:12s}: recompute + redraw + PNG {t_up * 1e3:6.1f} ms")
    p = ex.controls["pressure_bar"]
    seen = iter(np.tile([1.0, 1.5, 2.5], 100))
    p.value = 2.5
    p.value = 1.5
    p.value = 1.0

    def back(seen=seen):
        p.value = float(next(seen))

    print(f"ring explorer, moving pressure_bar back to a pressure drawn before: {best(back, 9) * 1e3:6.1f} ms")


if __name__ == "__main__":
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    mobility()
    orders()
    explorer()
