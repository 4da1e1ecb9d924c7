"""Speed of the coupled tyre, run by hand: ``.venv/bin/python benchmarks/bench_coupled.py``.

The self-consistent sidewall stiffness (a fixed point in k_x per frequency above
the ring frequency) against P2's fixed belt wave speed, the coupled input mobility,
the exact Fourier-integral solution, the m = 0 cut-on search, and the two P2 explorers'
updates (recompute, redraw, PNG).
"""

import timeit

import numpy as np

from tyrewave import TABLE_1, coupled, widgets
from tyrewave.parameters import SIDEWALL_TABLE_1

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 2000)


def best(stmt, number):
    return min(timeit.repeat(stmt, number=number, repeat=5)) / number


def main():
    b, s = TABLE_1, SIDEWALL_TABLE_1
    t_fix = best(lambda: coupled.sidewall_stiffness(OMEGA, b, s), 5)
    t_100 = best(lambda: coupled.sidewall_stiffness(OMEGA, b, s, belt_wave_speed=100.0), 5)
    t_y = best(lambda: coupled.input_mobility(OMEGA, b, s), 5)
    t_cut = best(lambda: coupled.belt_sidewall_resonance(b, s), 5)
    w_above = 2 * np.pi * np.geomspace(400.0, 4000.0, 20)
    t_int = best(lambda: coupled.input_mobility(w_above, b, s, method="integral"), 2) / w_above.size
    t_att = best(lambda: coupled.attenuation(w_above, b, s), 2) / w_above.size
    print(f"2000 frequencies: K_s self-consistent {t_fix * 1e3:7.1f} ms, with c_x = 100 m/s {t_100 * 1e3:7.1f} ms")
    print(f"                  coupled input mobility {t_y * 1e3:7.1f} ms")
    print(f"belt/sidewall resonance (first m = 0 cut-on): {t_cut * 1e3:.1f} ms")
    print(f"exact Fourier-integral solution above the ring frequency: {t_int * 1e3:.1f} ms per frequency "
          f"(a3 / a2, both distances from one integrand: {t_att * 1e3:.1f} ms)")
    for name, key, values in (("tyre", "pressure_bar", np.linspace(0.5, 3.0, 10_000)),
                              ("hub", "hub_mass", np.linspace(10.0, 100.0, 10_000))):
        ex = widgets.EXPLORERS[name][2]()
        it = iter(values)
        t_re = best(ex.recompute, 10)

        def move():
            ex.controls[key].value = float(next(it))

        t_up = best(move, 10)
        print(f"{name} explorer: recompute {t_re * 1e3:.1f} ms, recompute + redraw + PNG {t_up * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
