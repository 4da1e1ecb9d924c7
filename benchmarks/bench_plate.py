"""Speed and reach of the exact plate strip (form="plate"), run by hand: ``.venv/bin/python benchmarks/bench_plate.py``.

Times the plate's vectorised closed form (a quadratic in k^2 at each omega, P1 section 4 with the
foundation K_y(omega)) against the one-dimensional forms over the 2000-point frequency axis of
bench_belt.py, and the three-root-pair form with twist (companion eigenvalues). Then prints how far
the one-dimensional forms ("eliminated", the default before tyrewave 0.2, and "paper", P1 (44)) are from the
plate (the default since) over
10 Hz - 10 kHz for m = 2, 4, 6: the largest relative difference of the wavenumbers (the two roots
matched to the plate's, so that a label swap is not counted) and of the modal input mobility, as
an RMS and a maximum over the band and over four sub-bands. Last, the plate explorer's update
(:class:`tyrewave.widgets.PlateExplorer`: recompute the spec and the status line, redraw, encode the PNG),
which must stay well under 100 ms.
"""

import timeit

import numpy as np

from tyrewave import TABLE_1, belt, crossbelt, widgets
from tyrewave.analysis import matched_difference

F = np.geomspace(10, 1e4, 2000)
OMEGA = 2 * np.pi * F
BANDS = ((10, 1e3), (1e3, 2e3), (2e3, 3e3), (3e3, 1e4), (10, 1e4))


def best(stmt, number):
    return min(timeit.repeat(stmt, number=number, repeat=5)) / number


def speed():
    for m in (0, 2):
        for form in ("eliminated", "paper", "plate"):
            t_k = best(lambda: belt.wavenumbers(OMEGA, TABLE_1, m=m, form=form), 50)  # noqa: B023
            t_y = best(lambda: belt.input_mobility(OMEGA, TABLE_1, m=m, form=form), 50)  # noqa: B023
            print(f"2000 frequencies, m = {m}, {form:10s}: wavenumbers {t_k * 1e3:7.3f} ms, "
                  f"input mobility {t_y * 1e3:7.3f} ms")
    t3 = best(lambda: crossbelt.plate_wavenumbers(OMEGA, TABLE_1, m=2, twist_stiffness=1.0), 10)
    print(f"2000 frequencies, m = 2, plate with twist (3 root pairs): {t3 * 1e3:7.2f} ms")
    t_c = best(lambda: crossbelt.cut_on_frequencies(TABLE_1, m=2, form="plate"), 200)
    t_e = best(lambda: crossbelt.cut_on_frequencies(TABLE_1, m=2, form="eliminated"), 5)
    print(f"cut-ons m = 2: plate (closed form) {t_c * 1e6:7.1f} us, eliminated (search) {t_e * 1e3:7.2f} ms")


def reach():
    print("\nDistance from the plate, RMS / max [%] of the matched wavenumbers (k) and of the input mobility (Y):")
    for m in (2, 4, 6):
        kp = belt.wavenumbers(OMEGA, TABLE_1, m=m, form="plate")
        yp = belt.input_mobility(OMEGA, TABLE_1, m=m, form="plate")
        for form in ("eliminated", "paper"):
            rk = matched_difference(belt.wavenumbers(OMEGA, TABLE_1, m=m, form=form), kp)
            ry = np.abs(belt.input_mobility(OMEGA, TABLE_1, m=m, form=form) - yp) / np.abs(yp)
            cells = []
            for lo, hi in BANDS:
                sel = (F >= lo) & (F <= hi)
                cells.append(f"{lo:5.0f}-{hi:5.0f} Hz k {np.sqrt(np.mean(rk[sel] ** 2)) * 100:5.1f}/"
                             f"{rk[sel].max() * 100:4.0f} Y {np.sqrt(np.mean(ry[sel] ** 2)) * 100:5.1f}/"
                             f"{ry[sel].max() * 100:4.0f}")
            print(f"m = {m} {form:10s} " + " | ".join(cells))


def explorer():
    ex = widgets.plate_explorer()
    t_re = best(ex.recompute, 20)
    for name, values in (("m", np.arange(10_000) % 9), ("twist", np.arange(10_000) % 41 * 0.5),
                         ("shear_y", np.geomspace(3e4, 3e7, 10_000))):
        it = iter(values)
        control = ex.controls[name]

        def move(it=it, control=control):
            control.value = type(control.value)(next(it))

        t_up = best(move, 20)
        print(f"plate explorer, moving {name}: recompute + redraw + PNG {t_up * 1e3:.1f} ms")
    print(f"plate explorer: recompute {t_re * 1e3:.2f} ms")


if __name__ == "__main__":
    speed()
    reach()
    explorer()
