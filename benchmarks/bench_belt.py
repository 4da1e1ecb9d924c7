"""Speed of the belt model, run by hand: ``.venv/bin/python benchmarks/bench_belt.py``.

Compares the vectorised closed-form roots and mobility over a 2000-point
frequency axis with a per-frequency ``numpy.roots`` loop (what a first
implementation would do), and times an explorer update (recompute and redraw).
"""

import timeit

import numpy as np

from tyrewave import TABLE_1, belt, widgets

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 2000)


def roots_loop(omega, b, ks=0.0):
    """Per frequency: numpy.roots of the quartic, keep Im k < 0, then P1 (34) at x = 0."""
    out = np.empty(omega.shape, dtype=complex)
    for i, w in enumerate(omega):
        a, bb, c = (x[()] for x in belt.dispersion_coefficients(w, b, sidewall_stiffness=ks))
        r = np.roots([a, 0, bb, 0, c])
        k = r[r.imag < 0]
        k = k[np.argsort(-(k**2).real)]
        B = b.bending_stiffness * (1 + 1j * b.bending_loss_factor)
        S = b.shear_stiffness * (1 + 1j * b.shear_loss_factor)
        N = b.tension * (1 + 1j * b.tension_loss_factor)
        kc2 = w**2 * b.rotary_inertia / B
        t = [((kp**2 - kc2) + S / B) / kp for kp in k]
        out[i] = w / (2 * (S + N) * (k[0] ** 2 - k[1] ** 2)) * (t[0] - t[1])
    return out


def best(stmt, number):
    return min(timeit.repeat(stmt, number=number, repeat=5)) / number


def main():
    assert np.allclose(roots_loop(OMEGA, TABLE_1), belt.input_mobility(OMEGA, TABLE_1), rtol=1e-8)
    t_loop = best(lambda: roots_loop(OMEGA, TABLE_1), 1)
    t_k = best(lambda: belt.wavenumbers(OMEGA, TABLE_1), 50)
    t_y = best(lambda: belt.input_mobility(OMEGA, TABLE_1), 50)
    print(f"2000 frequencies: numpy.roots loop (roots + mobility) {t_loop * 1e3:8.2f} ms")
    print(f"                  vectorised wavenumbers              {t_k * 1e3:8.3f} ms")
    print(f"                  vectorised input mobility (roots+34) {t_y * 1e3:8.3f} ms  "
          f"-> {t_loop / t_y:.0f}x faster")
    for name, make in (("dispersion", widgets.dispersion_explorer), ("mobility", widgets.mobility_explorer)):
        ex = make()
        values = iter(np.linspace(20.0, 100.0, 10_000))
        t_re = best(ex.recompute, 20)

        def move():
            ex.controls["tension_kN"].value = float(next(values))

        t_up = best(move, 20)
        print(f"{name} explorer: recompute {t_re * 1e3:.2f} ms, recompute + redraw + PNG {t_up * 1e3:.1f} ms")


if __name__ == "__main__":
    main()
