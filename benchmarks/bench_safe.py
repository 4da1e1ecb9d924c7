"""Speed of the SAFE cross-section model, run by hand: ``.venv/bin/python benchmarks/bench_safe.py``.

Issue 13 asks for 40 elements over 400 frequencies in under 2 s. Times :func:`tyrewave.safe.wavenumbers`
(the separated problem without twist: batched cross-section eigenproblems, then the belt's quadratic per
cross-section mode), its shapes (:func:`tyrewave.safe.waves`), a belt rigid in y-shear (scipy's QZ per
frequency), the full pencil with twist, and a per-frequency ``scipy.linalg.eig`` of the linearised pencil
(what a first implementation would do), for comparison. BLAS threads fight on a loaded machine: there,
run it as ``OMP_NUM_THREADS=1 .venv/bin/python benchmarks/bench_safe.py``.
"""

import timeit
from dataclasses import replace

import numpy as np
import scipy.linalg

from tyrewave import TABLE_1, safe

OMEGA = 2 * np.pi * np.geomspace(10, 1e4, 400)


def best(stmt, number=1, repeat=3):
    return min(timeit.repeat(stmt, number=number, repeat=repeat)) / number


def qz_loop(omega, belt, elements=40):
    """One scipy.linalg.eig of a generalised pencil of the full (W, R, Psi_y) size per frequency (random entries)."""
    n = elements + 1
    rng = np.random.default_rng(0)
    A = rng.standard_normal((3 * n, 3 * n)) + 0j
    B = rng.standard_normal((3 * n, 3 * n))
    for _ in omega:
        scipy.linalg.eig(A, B)


def main():
    n = safe.wavenumbers(OMEGA, TABLE_1).shape[-1]
    t_k = best(lambda: safe.wavenumbers(OMEGA, TABLE_1))
    t_w = best(lambda: safe.waves(OMEGA, TABLE_1))
    rigid = replace(TABLE_1, shear_stiffness_y=np.inf, rotary_inertia_y=0.0)
    t_r = best(lambda: safe.wavenumbers(OMEGA, rigid))
    t_t = best(lambda: safe.wavenumbers(OMEGA, TABLE_1, twist_stiffness=1.0))
    t_q = 10 * best(lambda: qz_loop(OMEGA[::10], TABLE_1), repeat=1)  # 40 frequencies, scaled to 400
    print(f"400 frequencies, 40 elements ({n} roots each):")
    print(f"  safe.wavenumbers, no twist (separated, batched)      {t_k:7.3f} s")
    print(f"  safe.waves, no twist (with the shapes)               {t_w:7.3f} s")
    print(f"  safe.wavenumbers, S_y = inf (QZ per frequency)        {t_r:7.3f} s")
    print(f"  safe.wavenumbers, twist 1 N m (full pencil, batched)  {t_t:7.3f} s")
    print(f"  scipy.linalg.eig of a {3 * 41}x{3 * 41} pencil per frequency     {t_q:7.3f} s")
    few = OMEGA[::2]
    t_p = best(lambda: safe.point_mobility(OMEGA, TABLE_1, 0.05, y0=TABLE_1.width / 2))
    t_l = best(lambda: safe.line_mobility(OMEGA, TABLE_1, edges=2e6))
    t_pt = best(lambda: safe.point_mobility(OMEGA, TABLE_1, twist_stiffness=1.0))
    t_200 = best(lambda: safe.point_mobility(few, TABLE_1))
    t_20 = best(lambda: safe.point_mobility(few, TABLE_1, elements=20))
    print("forced response (residue sum over every outgoing root):")
    print(f"  safe.point_mobility, 400 frequencies, 40 elements     {t_p:7.3f} s")
    print(f"  safe.line_mobility, 400 frequencies, sidewall springs {t_l:7.3f} s")
    print(f"  safe.point_mobility, twist 1 N m (full pencil)        {t_pt:7.3f} s")
    print(f"  safe.point_mobility, 200 frequencies, 40 elements     {t_200 * 1e3:7.1f} ms")
    print(f"  safe.point_mobility, 200 frequencies, 20 elements     {t_20 * 1e3:7.1f} ms")


if __name__ == "__main__":
    main()
