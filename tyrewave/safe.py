r"""The belt's cross-section by waveguide finite elements (SAFE): an orthotropic Mindlin plate strip.

P1 (Pinnington & Briscoe 2002) section 4 gives the belt cross-belt modes (42) and reduces each to a
one-dimensional belt on a foundation, P1 (44). This module solves the plate strip itself: the width
``-b/2 <= y <= b/2`` is meshed with line elements, the fields vary as ``exp(i omega t - i k x)``
along the belt (:mod:`tyrewave.conventions`), and at each frequency the wavenumbers k are the
eigenvalues of the discretised cross-section. It checks P1's mode shapes and shows what other edges
(the sidewalls as springs, the edge rotation free) change.

The plate
---------
Fields ``w`` (displacement), ``psi_x``, ``psi_y`` (the bending rotations, P1's beta: ``w_x = alpha_x +
psi_x`` as in P1 (5)), per unit area of belt. With shear strains ``gamma_x = w_x - psi_x``,
``gamma_y = w_y - psi_y`` the strain energy U and the kinetic energy T per unit area are

.. math::

    U = \tfrac12\left[B_x\psi_{x,x}^2 + B_y\psi_{y,y}^2 + D_{xy}(\psi_{x,y} + \psi_{y,x})^2
        + S_x\gamma_x^2 + S_y\gamma_y^2 + N_x w_x^2 + N_y w_y^2\right], \quad
    T = \tfrac12\left[\mu\dot w^2 + \rho I_x\dot\psi_x^2 + \rho I_y\dot\psi_y^2\right]

and each edge ``y = +-b/2`` held by a sidewall adds ``K_s w^2 / 2`` per unit length. The symbols are
the fields of :class:`tyrewave.parameters.Belt` (B_x, B_y, S_x, S_y, N_x, N_y, mu = mu_x, rho I_x,
rho I_y) with complex moduli ``X (1 + i eta)``: eta_1 on B_x, B_y and D_xy, eta_2 on S_x, S_y, eta_3
on N_x, N_y (:func:`tyrewave.foundation.belt_moduli`, :func:`~tyrewave.foundation.cross_moduli`).
D_xy, the twist stiffness per width [N m], is not in the papers (P1 neglects its 2 B_xy of (38));
in the Kirchhoff limit its term adds ``4 D_xy w_xxyy`` to P1 (41), i.e. P1's ``B_xy = 2 D_xy``.
Lagrange's equations of ``T - U`` give, for ``D_xy = 0``, P1 (3)-(7) in x and their twins in y.

The element
-----------
Two-node line elements of length h with linear shape functions N_1, N_2 for all three fields.
Substituting ``u = N(y) U exp(-i k x)`` and testing with ``exp(+i k x)`` gives the matrices

.. math::

    M = \int N^T N\,dy, \quad K' = \int N'^T N'\,dy, \quad G = \int N'^T N\,dy, \quad
    M_r = h\,N^T(y_c)N(y_c)

(per element ``h/6 [[2, 1], [1, 2]]``, ``[[1, -1], [-1, 1]] / h``, ``[[-1, -1], [1, 1]] / 2`` and
``h/4 [[1, 1], [1, 1]]``). The shear and twist terms, ``S_y (w_y - psi_y)^2`` and
``D_xy (psi_{x,y} + psi_{y,x})^2``, are integrated at the element's midpoint y_c (one-point, reduced
integration, the ``M_r`` above): with full integration a linear ``psi_y`` cannot match the constant
``w_y`` and the element locks, its shear energy growing as ``S_y h^2 / B_y`` when the belt is thin;
with one point the constraint ``w_y = psi_y`` is met at the midpoint and the thin belt tends to the
Kirchhoff plate (tests/test_safe.py checks it). Rotations and displacement are C0, the bending terms
exact; the roots converge as h^2.

The eigenvalue problem in k^2
-----------------------------
With the scaled unknown ``psi_x = -i k v`` and the x-shear ``r = S_x (w - v)`` (so that
``v = w - s_x r``, ``s_x = 1 / S_x``, and a belt rigid in shear, ``s_x = 0``, is exact), dividing the
psi_x equation by ``-i k`` removes every odd power of k: with ``lambda = k^2`` the discretised
equations are linear in lambda,

.. math::

    \left[P_0 + \omega^2 P_2 + K_s(\omega) E + \lambda Q\right] \begin{pmatrix} W \\ R \\ \Psi_y
    \end{pmatrix} = 0,

    Q = \begin{pmatrix} N_x M & M & 0 \\ B_x M & -B_x s_x M & 0 \\ D_{xy} G^T & -D_{xy} s_x G^T &
    D_{xy} M_r \end{pmatrix}, \quad
    P_0 + \omega^2 P_2 = \begin{pmatrix} (N_y + S_y)K' - \omega^2\mu M & 0 & -S_y G \\
    D_{xy}K' - \omega^2\rho I_x M & -M - s_x(D_{xy}K' - \omega^2\rho I_x M) & D_{xy} G \\
    -S_y G^T & 0 & S_y M_r + B_y K' - \omega^2\rho I_y M \end{pmatrix}

(rows: the w, the psi_x / (-i k) and the psi_y equations); E puts K_s on the edge's w. The
generalised eigenproblem is solved with its lambda-free part (the psi_y equations when
``D_xy = 0``; the constraints of ``S_y = inf``, ``w_y = psi_y`` at each midpoint) condensed, then
``numpy.linalg.eig`` batched over frequency; where that condensation is singular (a lossless
resonance of the lambda-free part) the frequency falls back to ``scipy.linalg.eig`` on the pencil.
Each ``lambda`` gives the pair ``+-k``; the one kept is the outgoing root, ``Im k <= 0``
(``Re k > 0`` where real, :func:`tyrewave.conventions.outgoing_root`).

Without twist the x-terms are all multiples of M, so the problem separates exactly: the cross-section
eigenproblem ``K_y(omega) phi_j = kappa_j M phi_j`` (the y-bending, y-shear, y-tension and edge
springs, psi_y condensed) gives the foundations kappa_j [N/m^3], and each is a Timoshenko belt on
its foundation: the 2x2 of (w, r)

.. math::

    (1 + N_x s_x)\lambda^2 + \left[\frac{N_x}{B_x}(1 - s_x\omega^2\rho I_x) - \frac{\omega^2\rho I_x}{B_x}
    + s_x(\kappa_j - \omega^2\mu)\right]\lambda + \frac{(\kappa_j - \omega^2\mu)(1 - s_x\omega^2\rho I_x)}{B_x}
    = 0,

the one-dimensional belt of :func:`tyrewave.belt.dispersion_coefficients` (``form="eliminated"``)
with ``K = kappa_j``. For P1's mode m under the default edges ``kappa_j`` tends to the plate strip's
``K_y(omega)`` as the mesh is refined. This is how :func:`wavenumbers` solves ``D_xy = 0``; a
positive twist couples the modes and takes the full pencil.

The forced response
-------------------
A harmonic force per unit area ``f(y) delta(x)`` on w. With ``u(x) = (1 / 2 pi) int U(k) exp(-i k x) dk``
the discretised equations of the pencil above read ``[A(omega) + k^2 Q] Z(k) = F``, F the nodal forces
on the w rows (the psi_x row was divided by ``-i k`` and carries no load; ``A = P_0 + omega^2 P_2 + K_s E``).
A simple eigenvalue ``lambda_j`` with right and left eigenvectors, ``(A + lambda_j Q) z_j = 0`` and
``l_j^T (A + lambda_j Q) = 0``, contributes the pole

.. math::

    [A + \lambda Q]^{-1} = \sum_j \frac{z_j\,l_j^T}{(\lambda - \lambda_j)\,l_j^T Q z_j} + E,

E the part of the pencil's infinite eigenvalues, a constant in lambda with no W-W block (the w response
to a force vanishes as ``k -> oo``: as ``1 / ((S_x + N_x) k^2)``, or ``1 / (B_x k^4)`` rigid in shear).
The inverse transform of ``1 / (k^2 - k_j^2)`` is closed in the half plane where ``exp(-i k x)`` decays,
``Im k < 0`` for ``x > 0``: its one pole there is the outgoing root ``k_j`` (``Im k_j <= 0``; on the real
axis, ``Re k_j > 0``, the limit of a vanishing loss), with residue ``exp(-i k_j x) / (2 k_j)``, so that

.. math::

    u(x) = \frac{-i}{2}\sum_j \frac{z_j\,(l_j^T F)}{k_j\,l_j^T Q z_j}\,e^{-i k_j |x|}, \qquad
    \frac{\dot w(x, y)}{F_0} = \sum_j \frac{\omega}{2 k_j d_j}\,W_j(y)\,W_j(y_0)\,e^{-i k_j |x|}

for a point force ``F_0`` at ``(0, y_0)``, the consistent nodal load ``F = N(y_0)^T F_0`` and ``W_j(y) =
N(y) W_j`` (``|x|``: the strip is symmetric in x). The left eigenvectors follow from the right ones: the
pencil is ``A + lambda Q = diag(1, 1/lambda, 1) D(lambda) C`` with ``C`` the change ``(W, R, Psi_y) -> (W,
V, Psi_y)``, ``V = W - s_x R``, and ``D(lambda)`` the dynamic stiffness in ``(W, V, Psi_y)`` with the psi_x
row multiplied by ``+i k`` (``psi_x = -i k V``), which is symmetric (its k-odd terms, the antisymmetric
``w_x psi_x`` coupling, become ``-k^2 S_x M`` in both places). Its left null vector is its right one,
``C z_j``, so ``l_j = (W_j, lambda_j V_j, Psi_{y,j})``, and only ``W_j`` meets F. The normalisation is

.. math::

    d_j = l_j^T Q z_j = N_x W_j^T M W_j + W_j^T M R_j + \lambda_j B_x V_j^T M V_j
          + D_{xy}\,\Psi_{y,j}^T (G^T V_j + M_r \Psi_{y,j}),

which is also ``(C z_j)^T D'(lambda_j) (C z_j)`` after the psi_x equation: the sum is reciprocal, symmetric
in y and y_0. Without twist each cross-section mode ``phi_j`` is a Timoshenko belt on the foundation
kappa_j, ``d_j`` is ``phi_j^T M phi_j`` times the 1-D belt's ``2 (S_x + N_x)(k_1^2 - k_2^2) / (...)``, and
the sum is the modal sum of P1 (47) with the 1-D line-force mobility P1 (34) per mode. A line force
uniform across the width, f per unit width, loads ``F = f int N^T dy = f M 1``.

At a drive point (x = 0, y = y_0) of a Mindlin plate the sum diverges slowly with the mesh: a point
force on a plate with shear flexibility has a logarithmic displacement singularity, the terms of mode
m falling as ``1 / (m sqrt(S_x S_y))``, not as ``1 / m^2``. Away from the force (``x != 0``) every
evanescent term decays as ``exp(-|Im k_j| |x|)`` and the sum converges as the mesh is refined.

Edges
-----
Each edge, ``y = -b/2`` then ``y = +b/2``, is one of

* ``"guided"`` (the default): ``psi_y = 0``, w and psi_x free (zero shear force ``Q_y + N_y w_y``).
  P1's mode shapes (42), ``cos(m pi y / b)`` for even m and ``sin(m pi y / b)`` for odd m, have their
  maximum and zero slope at ``y = +-b/2``; in the plate their ``psi_y`` goes as the slope and
  vanishes there, their y-shear force and y-tension too. They are therefore exact under these edges
  (and not under free ones, whose bending moment ``B_y psi_{y,y}`` would have to vanish). P1's
  "maximum at the outer border" is the guided edge;
* ``"free"``: no constraint (``Q_y + N_y w_y = 0``, ``M_y = 0``);
* ``"pinned"``: ``w = 0``, rotations free (the soft simple support);
* ``"clamped"``: ``w = 0`` and ``psi_y = 0`` (psi_x free);
* a number or a callable ``K_s(omega)`` [N/m^2]: a sidewall, the spring ``K_s`` per unit length on w
  (e.g. :func:`tyrewave.coupled.sidewall_stiffness`), rotations free, finite with ``Im K_s >= 0``.
"""

import numbers
from collections import namedtuple

import numpy as np
import scipy.linalg
from scipy.optimize import brentq

from . import _validate
from .belt import _quadratic_roots
from .conventions import complex_modulus, outgoing_root
from .coupled import sidewall_stiffness as _sidewall_stiffness
from .crossbelt import modal_force as _modal_force
from .crossbelt import mode_shape as _mode_shape
from .foundation import belt_moduli, cross_moduli
from .parameters import SIDEWALL_TABLE_1, TABLE_1, _check

__all__ = ["EDGES", "SafeWaves", "CutOns", "mesh", "wavenumbers", "waves", "point_mobility", "line_mobility",
           "modal_mobility", "node_weights", "mode_overlap", "mode_index", "mode_wavenumbers", "cut_on_orders",
           "static_sidewall_spring", "cut_on_frequencies"]

#: The named edge conditions; a number or a callable is a sidewall spring on w.
EDGES = ("guided", "free", "pinned", "clamped")

#: The default edges, those under which P1's mode shapes (42) are exact.
DEFAULT_EDGES = ("guided", "guided")

SafeWaves = namedtuple("SafeWaves", ["k", "y", "w", "psi_x", "psi_y"])
SafeWaves.__doc__ = """The waves of the strip at each frequency: k [rad/m], shape ``omega.shape + (n,)``; the node
positions y [m], shape ``(elements + 1,)``; and each wave's shape across the width, w [m] and the
rotations psi_x, psi_y [rad], each of shape ``omega.shape + (n, elements + 1)``."""

CutOns = namedtuple("CutOns", ["frequency", "kind", "y", "w", "psi_x", "psi_y"])
CutOns.__doc__ = """The k = 0 frequencies [Hz], ascending, shape ``(n,)``; the kind of each (``"flexural"``,
``"x-rotation"``, ``"y-rotation"``: the field with the largest kinetic energy); the node positions y [m]; the
shapes w, psi_x, psi_y, each of shape ``(n, elements + 1)``."""

#: Singular values of the lambda-coefficient below this fraction of the largest count as zero.
_RANK_TOL = 1e-12


def mesh(belt, *, elements=40):
    r"""Node positions and global element matrices of the cross-section, ``y`` from ``-b/2`` to ``b/2``.

    Uniform two-node linear elements of length ``h = b / elements``:

    .. math::

        M = \int N^T N\,dy, \quad K' = \int N'^T N'\,dy, \quad G = \int N'^T N\,dy, \quad
        M_r = \sum_e h\,N^T(y_e)N(y_e)

    (y_e the element's midpoint: the reduced integration of the shear and twist terms).

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); uses its width b [m].
    elements : int, optional
        Number of elements across the width, an integer ``>= 2``; 40 by default.

    Returns
    -------
    y : ndarray of float, shape ``(elements + 1,)``
        Node positions [m].
    M, K1, G, Mr : ndarray of float, shape ``(elements + 1, elements + 1)``
        M [m], K' [1/m], G [-], M_r [m].
    """
    E = _elements(elements)
    b = belt.width
    h = b / E
    y = np.linspace(-b / 2, b / 2, E + 1)
    n = E + 1
    M, K1, G, Mr = (np.zeros((n, n)) for _ in range(4))
    me = h / 6 * np.array([[2.0, 1.0], [1.0, 2.0]])
    ke = np.array([[1.0, -1.0], [-1.0, 1.0]]) / h
    ge = np.array([[-1.0, -1.0], [1.0, 1.0]]) / 2
    mre = h / 4 * np.ones((2, 2))
    for e in range(E):
        s = slice(e, e + 2)
        M[s, s] += me
        K1[s, s] += ke
        G[s, s] += ge
        Mr[s, s] += mre
    return y, M, K1, G, Mr


def _elements(elements):
    if isinstance(elements, bool) or not isinstance(elements, numbers.Integral) or elements < 2:
        raise ValueError(f"elements must be an integer >= 2 (valid range [2, inf)), got {elements!r}")
    return int(elements)


def _twist(twist_stiffness):
    _check("twist_stiffness", twist_stiffness, low_open=False)  # D_xy [N m], finite and >= 0
    return float(twist_stiffness)


def _edges(edges):
    """The two edges as a tuple; a single condition applies to both."""
    if isinstance(edges, str) or callable(edges) or isinstance(edges, numbers.Number):
        edges = (edges, edges)
    try:
        edges = tuple(edges)
    except TypeError:
        edges = ()
    if len(edges) != 2:
        raise ValueError(f"edges must be a pair (y = -b/2, y = +b/2) of {EDGES}, a spring stiffness K_s [N/m^2] "
                         f"or a callable K_s(omega); got {edges!r}")
    for e in edges:
        if isinstance(e, str):
            if e not in EDGES:
                raise ValueError(f"edges: unknown edge {e!r}; valid: {EDGES}, a number K_s [N/m^2] or a callable "
                                 "K_s(omega)")
        elif isinstance(e, numbers.Number):
            _validate.sidewall_stiffness(e)
        elif not callable(e):
            raise ValueError(f"edges: {e!r} is neither one of {EDGES}, a number K_s [N/m^2] nor a callable K_s(omega)")
    return edges


def _springs(edges, w):
    """K_s(omega) of each edge [N/m^2], shape ``w.shape + (2,)`` (0 for a named edge)."""
    out = []
    for e in edges:
        if isinstance(e, str):
            out.append(np.zeros(w.shape, dtype=complex))
        else:
            k = e(w) if callable(e) else e
            out.append(np.broadcast_to(_validate.sidewall_stiffness(k), w.shape).astype(complex))
    return np.stack(out, axis=-1)


def _constraint_basis(edges, n, rigid_y, h):
    """Basis T of the (W, Psi_y) coordinates, length 2n, that the edges and (for S_y = inf) the midpoint
    constraints ``w_y = psi_y`` allow: ``[W; Psi_y] = T z``."""
    fixed = []
    for node, e in ((0, edges[0]), (n - 1, edges[1])):
        if e in ("pinned", "clamped"):
            fixed.append(node)
        if e in ("guided", "clamped"):
            fixed.append(n + node)
    T = np.delete(np.eye(2 * n), fixed, axis=1)
    if rigid_y:
        # (W_{e+1} - W_e) / h - (Psi_e + Psi_{e+1}) / 2 = 0 on each element
        C = np.zeros((n - 1, 2 * n))
        for e in range(n - 1):
            C[e, [e, e + 1]] = [-1.0 / h, 1.0 / h]
            C[e, [n + e, n + e + 1]] = [-0.5, -0.5]
        T = T @ scipy.linalg.null_space(C @ T)
    return T


def _finite_eigs(terms, coef, Q, vectors=True, qz=False):
    """The finite eigenvalues of the pencil ``(P + lambda Q) x = 0``, ``P = sum_t coef[:, t] terms[t]``, Q constant.

    The pencil is equilibrated (rows, then columns, to a unit largest entry of Q, so that the rank does
    not depend on the units), the range of Q kept and its null space (the lambda-free equations)
    condensed; then numpy's batched eig. The constant matrices are transformed once, only their
    combination per frequency. With ``qz`` (for a Q with a wide spread of singular values, as the
    rigid-shear constraints make: a standard eig of ``Q^-1 P`` would lose the small eigenvalues)
    scipy.linalg.eig on the pencil itself, frequency by frequency. Returns lambda ``(F, r)`` and, if
    asked, x ``(F, n, r)``, r the rank of Q.
    """
    rows = np.max(np.abs(Q), axis=1)
    rows = np.where(rows > 0, rows, 1.0)
    cols = np.max(np.abs(Q / rows[:, None]), axis=0)
    cols = np.where(cols > 0, cols, 1.0)
    Q = Q / rows[:, None] / cols
    terms = np.asarray(terms) / rows[:, None] / cols
    U, s, Vh = np.linalg.svd(Q)
    r = int(np.sum(s > _RANK_TOL * s[0]))
    if qz:
        lam, x = _finite_eigs_qz(np.einsum("ft,tij->fij", coef, terms), Q, r)
    else:
        Pt = np.einsum("ft,tij->fij", coef, U.conj().T @ terms @ Vh.conj().T)
        lam, x = _condensed_eigs(Pt, s, r, vectors)
        if lam is None:  # a lossless resonance of the lambda-free part: QZ at every frequency
            lam, x = _finite_eigs_qz(np.einsum("ft,tij->fij", coef, terms), Q, r)
        elif vectors:
            x = Vh.conj().T @ x
    return lam, (None if x is None else x / cols[:, None])


def _condensed_eigs(Pt, s, r, vectors):
    """Eigenvalues (and vectors, in the transformed coordinates) of ``(Pt + lambda diag(s, 0)) y = 0``."""
    P11, P12, P21, P22 = Pt[:, :r, :r], Pt[:, :r, r:], Pt[:, r:, :r], Pt[:, r:, r:]
    try:
        X = np.linalg.solve(P22, P21) if r < Pt.shape[-1] else np.zeros(P21.shape, dtype=complex)
    except np.linalg.LinAlgError:
        return None, None
    A = -(P11 - P12 @ X) / s[:r, None]
    if not np.all(np.isfinite(A)):
        return None, None
    if not vectors:
        return np.linalg.eigvals(A), None
    lam, y1 = np.linalg.eig(A)
    return lam, np.concatenate([y1, -X @ y1], axis=-2)


def _finite_eigs_qz(P, Q, r):
    """``_finite_eigs`` by scipy.linalg.eig on the pencil, frequency by frequency: the r smallest |lambda|."""
    lam = np.empty(P.shape[:1] + (r,), dtype=complex)
    x = np.empty(P.shape[:2] + (r,), dtype=complex)
    for i in range(P.shape[0]):
        (alpha, beta), v = scipy.linalg.eig(P[i], -Q, homogeneous_eigvals=True)
        with np.errstate(divide="ignore", invalid="ignore"):
            li = np.where(beta != 0, alpha / np.where(beta != 0, beta, 1.0), np.inf)
        keep = np.argsort(np.abs(li), kind="stable")[:r]
        lam[i], x[i] = li[keep], v[:, keep]
    return lam, x


def _cross_terms(belt, mats, rigid_y):
    """The y-operator of the (W, Psi_y) coordinates as constant matrices ``(4, 2n, 2n)``, the terms of
    ``A_0 + omega^2 A_2 + K_s(-b/2) E_0 + K_s(+b/2) E_1``: y-tension, y-shear, y-bending; the psi_y inertia; the
    edge springs on w. Its W block, Psi_y condensed, is the cross-section's foundation."""
    _, M, K1, G, Mr = mats
    n = M.shape[0]
    By, sy, Ny = cross_moduli(belt)
    A = np.zeros((4, 2 * n, 2 * n), dtype=complex)
    A[0, :n, :n] = Ny * K1
    A[0, n:, n:] = By * K1
    A[1, n:, n:] = -belt.rotary_inertia_y * M
    if not rigid_y:
        Sy = 1.0 / sy
        A[0, :n, :n] += Sy * K1
        A[0, :n, n:] = -Sy * G
        A[0, n:, :n] = -Sy * G.T
        A[0, n:, n:] += Sy * Mr
    A[2, 0, 0] = A[3, n - 1, n - 1] = 1.0
    return A


def _coefficients(w, springs):
    """The coefficients ``(F, 4)`` of the terms of :func:`_cross_terms`: 1, omega^2, K_s of each edge."""
    wf = w.ravel()
    return np.stack([np.ones_like(wf), wf**2, *np.moveaxis(springs.reshape(-1, 2), -1, 0)], axis=-1).astype(complex)


def _setup(omega, belt, elements, edges, twist_stiffness):
    w = _validate.frequency(omega)
    D = _twist(twist_stiffness)
    edges = _edges(edges)
    mats = mesh(belt, elements=elements)
    rigid_y = np.isinf(belt.shear_stiffness_y)
    T = _constraint_basis(edges, mats[1].shape[0], rigid_y, belt.width / (mats[1].shape[0] - 1))
    return w, D, edges, mats, rigid_y, T


def _separated(w, belt, mats, springs, rigid_y, T, vectors):
    """D_xy = 0: the cross-section foundations kappa_j and, per foundation, the Timoshenko belt's two k^2."""
    _, M, *_ = mats
    n = M.shape[0]
    mass = np.zeros((2 * n, 2 * n))
    mass[:n, :n] = M
    terms = T.T @ _cross_terms(belt, mats, rigid_y) @ T
    kappa, phi = _finite_eigs(terms, _coefficients(w, springs), -T.T @ mass @ T, vectors, qz=rigid_y)
    B, s, N = belt_moduli(belt)
    mu, rhoI = belt.mass_per_area, belt.rotary_inertia
    w2 = (w.ravel() ** 2)[:, None]
    dyn = kappa - w2 * mu
    a = np.broadcast_to(1.0 + N * s + 0j, dyn.shape)
    b = N / B * (1.0 - s * w2 * rhoI) - w2 * rhoI / B + s * dyn
    c = dyn * (1.0 - s * w2 * rhoI) / B
    lam = np.concatenate(_quadratic_roots(a, b, c), axis=-1)
    if not vectors:
        return lam, None, None, None, None
    uv = T @ phi  # (F, 2n, r): W and Psi_y of each cross-section mode
    uv = np.concatenate([uv, uv], axis=-1)
    g = B * lam - w2 * rhoI  # the psi_x equation: v = w / (1 + s_x g)
    W, Psy = uv[:, :n, :], uv[:, n:, :]
    with np.errstate(divide="ignore", invalid="ignore"):
        V = W / (1.0 + s * g)[:, None, :]
    return lam, W, V, g[:, None, :] * V, Psy  # R = S_x (W - V) = g V


def _embed(T, n):
    """The basis of (W, R, Psi_y) from the basis T of (W, Psi_y); R free."""
    Tf = np.zeros((3 * n, T.shape[1] + n))
    Tf[np.r_[0:n, 2 * n:3 * n], :T.shape[1]] = T
    Tf[n:2 * n, T.shape[1]:] = np.eye(n)
    return Tf


def _coupled(w, belt, mats, springs, rigid_y, T, D, vectors):
    """D_xy > 0: the full pencil in (W, R, Psi_y), R scaled by B_x / h^2."""
    _, M, K1, G, Mr = mats
    n = M.shape[0]
    B, s, N = belt_moduli(belt)
    Dc = complex_modulus(D, belt.bending_loss_factor)
    h = belt.width / (n - 1)
    c = belt.bending_stiffness / h**2  # R = c R_hat: keeps the blocks of one order
    Ay = _cross_terms(belt, mats, rigid_y)
    P = np.zeros((4, 3 * n, 3 * n), dtype=complex)  # the terms 1, omega^2, K_s(-b/2), K_s(+b/2)
    W_, R_, S_ = slice(0, n), slice(n, 2 * n), slice(2 * n, 3 * n)
    P[:, W_, W_], P[:, W_, S_], P[:, S_, W_], P[:, S_, S_] = Ay[:, :n, :n], Ay[:, :n, n:], Ay[:, n:, :n], Ay[:, n:, n:]
    P[1, W_, W_] -= belt.mass_per_area * M
    for t, Xv in ((0, Dc * K1), (1, -belt.rotary_inertia * M)):  # the psi_x equation acts on v = w - s_x r
        P[t, R_, W_] = Xv
        P[t, R_, R_] = -s * c * Xv
    P[0, R_, R_] -= c * M
    P[0, R_, S_] = Dc * G
    Q = np.zeros((3 * n, 3 * n), dtype=complex)
    Q[W_, W_], Q[W_, R_] = N * M, c * M
    Q[R_, W_], Q[R_, R_] = B * M, -B * s * c * M
    Q[S_, W_], Q[S_, R_], Q[S_, S_] = Dc * G.T, -Dc * s * c * G.T, Dc * Mr
    Tf = _embed(T, n)
    lam, x = _finite_eigs(Tf.T @ P @ Tf, _coefficients(w, springs), Tf.T @ Q @ Tf, vectors, qz=rigid_y)
    if not vectors:
        return lam, None, None, None, None
    u = Tf @ x
    W, R, Psy = u[:, W_, :], u[:, R_, :] * c, u[:, S_, :]
    return lam, W, W - s * R, R, Psy


def _solve(omega, belt, elements, edges, twist_stiffness, vectors=True):
    w, D, edges, mats, rigid_y, T = _setup(omega, belt, elements, edges, twist_stiffness)
    springs = _springs(edges, w)
    if D == 0:
        lam, W, V, R, Psy = _separated(w, belt, mats, springs, rigid_y, T, vectors)
    else:
        lam, W, V, R, Psy = _coupled(w, belt, mats, springs, rigid_y, T, D, vectors)
    order = np.argsort(-lam.real, axis=-1, kind="stable")
    k = outgoing_root(np.sqrt(np.take_along_axis(lam, order, axis=-1)))
    if not vectors:
        return w, mats[0], k, None, None, None, None
    W, V, R, Psy = (np.take_along_axis(f, order[:, None, :], axis=-1) for f in (W, V, R, Psy))
    return w, mats[0], k, W, V, R, Psy


def wavenumbers(omega, belt, *, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0):
    r"""Every wavenumber of the belt strip (SAFE) at each frequency, outgoing, ``Im k <= 0``.

    The roots ``k = sqrt(lambda)`` of the discretised strip, ``[P_0 + omega^2 P_2 + K_s E + lambda Q] u = 0``
    (module docstring), each the outgoing one of its pair ``+-k``.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], finite and ``>= 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), e.g. ``TABLE_1``: B_x, S_x, N_x, mu_x, rho I_x
        along it, B_y, S_y, N_y, rho I_y across it, the width b, complex moduli from its loss factors.
        ``S_x = inf`` or ``S_y = inf`` is a belt rigid in that shear.
    elements : int, optional
        Number of linear elements across the width, an integer ``>= 2``; 40 by default.
    edges : pair, optional
        The edges at ``y = -b/2`` and ``y = +b/2``, each ``"guided"``, ``"free"``, ``"pinned"``,
        ``"clamped"``, a sidewall spring K_s [N/m^2] (finite, ``Im K_s >= 0``) or a callable
        ``K_s(omega)`` of omega [rad/s] returning K_s broadcastable to omega (module docstring); a
        single value is used for both. ``("guided", "guided")`` by default: the edges under which P1's
        mode shapes (42) are exact.
    twist_stiffness : float, optional
        D_xy, twist stiffness per width [N m], finite and ``>= 0`` (with the bending loss factor);
        0 by default, as P1 (38) assumes.

    Returns
    -------
    ndarray of complex, shape ``omega.shape + (n,)``
        The n roots [rad/m] under ``exp(+i omega t)``, waves ``exp(-i k x)``, ordered by ``Re k^2``
        descending (the slowest travelling wave first; for one cross-belt mode, P1's root 1 before
        root 2 as in :func:`tyrewave.belt.wavenumbers`); the order is by each frequency alone, so
        branches may swap where curves cross. n is the number of lambda-eigenvalues: for
        ``twist_stiffness = 0`` twice the number of independent w patterns the mesh and edges allow,
        ``2 (elements + 1)`` less 2 per pinned or clamped edge (less 2 more for ``S_y = inf`` under
        two guided or clamped edges); with twist, add the free psi_y DOFs. 82 for ``TABLE_1`` and
        the defaults.
    """
    w, _, k, *_ = _solve(omega, belt, elements, edges, twist_stiffness, vectors=False)
    return k.reshape(w.shape + k.shape[-1:])


def _normalise(W, Px, Py, b):
    """Scale each wave so that its largest of |w|, |b psi_x / 2|, |b psi_y / 2| is 1 (real, positive)."""
    z = np.concatenate([W, b / 2 * Px, b / 2 * Py], axis=-2)
    i = np.argmax(np.abs(z), axis=-2)[..., None, :]
    scale = np.take_along_axis(z, i, axis=-2)
    scale = np.where(scale == 0, 1.0, scale)
    return W / scale, Px / scale, Py / scale


def waves(omega, belt, *, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0):
    r"""The wavenumbers of :func:`wavenumbers` and each wave's shape across the width.

    A wave is ``(w, psi_x, psi_y)(y) exp(i omega t - i k x)``, with ``psi_x = -i k v`` from the
    eigenvector (module docstring): for a belt rigid in x-shear ``psi_x = -i k w``.

    Parameters
    ----------
    omega, belt, elements, edges, twist_stiffness
        As for :func:`wavenumbers` (omega [rad/s] ``>= 0``, elements an integer ``>= 2``,
        twist_stiffness [N m] ``>= 0``).

    Returns
    -------
    SafeWaves
        ``k`` [rad/m], shape ``omega.shape + (n,)`` as :func:`wavenumbers`; ``y`` [m], the
        ``elements + 1`` nodes; ``w`` [m], ``psi_x`` and ``psi_y`` [rad], each of shape
        ``omega.shape + (n, elements + 1)``, wave j along axis -2, scaled so that the largest of
        ``|w|``, ``|b psi_x / 2|``, ``|b psi_y / 2|`` over the nodes is 1 and real.
    """
    w, y, k, W, V, _, Psy = _solve(omega, belt, elements, edges, twist_stiffness)
    Px = -1j * k[:, None, :] * V
    W, Px, Psy = _normalise(W, Px, Psy, belt.width)
    shape = w.shape + k.shape[-1:]
    return SafeWaves(k.reshape(shape), y, *(np.swapaxes(f, -1, -2).reshape(shape + y.shape) for f in (W, Px, Psy)))


def _across(y, belt, name):
    """Positions across the width [m] as a float array; ``ValueError`` outside ``[-b/2, b/2]``."""
    try:
        y = np.asarray(y, dtype=float)
    except (TypeError, ValueError):
        raise ValueError(f"{name} must be positions across the belt [m], got {y!r}") from None
    if np.any(~np.isfinite(y)) or np.any(np.abs(y) > belt.width / 2 * (1 + 1e-12)):
        raise ValueError(f"{name} must lie across the belt, in [-b/2, b/2] = [{-belt.width / 2}, {belt.width / 2}] m,"
                         f" got {y!r}")
    return np.clip(y, -belt.width / 2, belt.width / 2)


def _interpolation(y, belt, elements):
    """The linear shape functions at y: the element's first node i and the weights of nodes i and i + 1."""
    t = (y + belt.width / 2) / (belt.width / elements)
    i = np.clip(np.floor(t).astype(int), 0, elements - 1)
    return i, t - i


def _forced(omega, belt, x, load, elements, edges, twist_stiffness, *, y=0.0, project=None):
    """The residue sum of the module docstring for the nodal loads ``load(y_nodes, M)`` [N] of a unit force, shape
    ``(n,)``: ``w_dot(x, y)`` at positions y across the width, or, with ``project`` (shape ``(n,)``), the
    projection ``project @ w_dot(x)`` of the nodal velocities (y then unused)."""
    w = _validate.frequency(omega, allow_zero=False)
    xx = np.abs(_validate.position(x))
    y = _across(y, belt, "y") if project is None else None
    _, _, k, W, V, R, Psy = _solve(w, belt, elements, edges, twist_stiffness)
    nodes, M, _, G, Mr = mesh(belt, elements=elements)
    B, _, N = belt_moduli(belt)
    Dc = complex_modulus(_twist(twist_stiffness), belt.bending_loss_factor)
    lam = k**2
    MW, MV = M @ W, M @ V
    d = (N * np.einsum("fir,fir->fr", W, MW) + np.einsum("fir,fir->fr", R, MW)
         + lam * B * np.einsum("fir,fir->fr", V, MV))
    if Dc != 0:
        d = d + Dc * np.einsum("fir,fir->fr", Psy, np.swapaxes(G, 0, 1) @ V + Mr @ Psy)
    wf = w.reshape(-1, 1)
    amplitude = wf * np.einsum("fir,i->fr", W, load(nodes, M)) / (2 * k * d)  # (F, r)
    if project is None:
        shape = np.broadcast(w, xx, y).shape
        f = np.broadcast_to(np.arange(w.size).reshape(w.shape), shape)
        i, t = _interpolation(np.broadcast_to(y, shape), belt, M.shape[0] - 1)
        Wy = (1 - t)[..., None] * W[f, i, :] + t[..., None] * W[f, i + 1, :]  # N(y) W_j, shape + (r,)
    else:
        shape = np.broadcast(w, xx).shape
        f = np.broadcast_to(np.arange(w.size).reshape(w.shape), shape)
        Wy = np.einsum("i,fir->fr", project, W)[f]  # project @ W_j, shape + (r,)
    phase = np.exp(-1j * k[f] * np.broadcast_to(xx, shape)[..., None])
    return np.sum(amplitude[f] * Wy * phase, axis=-1)


def point_mobility(omega, belt, x=0.0, *, y=0.0, y0=0.0, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0):
    r"""Velocity at (x, y) per harmonic point force at (0, y0) on the strip (SAFE), by the residue sum.

    .. math::

        \frac{\dot w(x, y)}{F_0} = \sum_j \frac{\omega}{2 k_j d_j}\,W_j(y)\,W_j(y_0)\,e^{-i k_j |x|}

    over every outgoing root k_j of :func:`wavenumbers` (``Im k_j <= 0``), W_j the w part of its
    eigenvector, d_j its normalisation with the left eigenvector (module docstring, "The forced
    response"). Under the default guided edges it is P1's modal sum (47)-(49) for the plate strip,
    :func:`tyrewave.crossbelt.point_mobility` with ``form="plate"``, with every mode the mesh holds.

    Parameters
    ----------
    omega : array_like
        Angular frequency [rad/s], finite and ``> 0``.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), as for :func:`wavenumbers`.
    x : array_like, optional
        Distance along the belt from the force [m], finite, broadcastable with omega; 0 by default.
    y : array_like, optional
        Position of the response across the width [m], in ``[-b/2, b/2]``, broadcastable with omega and
        x; 0 (the midline) by default.
    y0 : float, optional
        Position of the force across the width [m], in ``[-b/2, b/2]``; 0 by default.
    elements, edges, twist_stiffness
        As for :func:`wavenumbers` (elements an integer ``>= 2``, twist_stiffness [N m] ``>= 0``).

    Returns
    -------
    ndarray of complex, the broadcast shape of omega, x and y
        ``w_dot(x, y) / F_0`` [m/(N s)] under ``exp(+i omega t)``; reciprocal (y and y0 exchange);
        ``Re >= 0`` at the drive point of a damped strip. At the drive point of a Mindlin plate it
        grows slowly (logarithmically) with the mesh (module docstring).
    """
    y0 = _across(y0, belt, "y0")
    if y0.ndim:
        raise ValueError(f"y0 must be one position across the belt [m], got an array of shape {y0.shape}")
    i0, t0 = _interpolation(y0, belt, _elements(elements))

    def load(nodes, M):
        F = np.zeros(nodes.size)
        F[i0], F[i0 + 1] = 1 - t0, t0
        return F
    return _forced(omega, belt, x, load, elements, edges, twist_stiffness, y=y)


def line_mobility(omega, belt, x=0.0, *, y=0.0, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0):
    r"""Velocity at (x, y) per line force per width, uniform across the width at x = 0 (SAFE).

    The residue sum of :func:`point_mobility` with the load ``F = f int N^T dy = f M 1`` of a line force f
    per unit width:

    .. math::

        \frac{\dot w(x, y)}{f} = \sum_j \frac{\omega}{2 k_j d_j}\,W_j(y)\,\Big(\int W_j\,dy\Big)\,e^{-i k_j |x|}

    Under the default guided edges only the uniform mode (m = 0) is loaded, and this is the one-dimensional
    belt's P1 (34), :func:`tyrewave.belt.transfer_mobility`, to round-off (the linear elements hold a uniform
    w exactly).

    Parameters
    ----------
    omega, belt, x, y, elements, edges, twist_stiffness
        As for :func:`point_mobility`: omega [rad/s] ``> 0``; x [m] from the line force; y [m] in
        ``[-b/2, b/2]``, broadcastable with omega and x; elements an integer ``>= 2``.

    Returns
    -------
    ndarray of complex, the broadcast shape of omega, x and y
        ``w_dot(x, y) / f`` [m s^-1 / (N m^-1)] under ``exp(+i omega t)``, as
        :func:`tyrewave.belt.input_mobility` (x = 0) and :func:`tyrewave.belt.transfer_mobility`.
    """
    def load(nodes, M):
        return M.sum(axis=1)
    return _forced(omega, belt, x, load, elements, edges, twist_stiffness, y=y)


def modal_mobility(omega, belt, x=0.0, *, m, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0):
    r"""Modal mobility per width of cross-belt mode m (SAFE): P1 (47)-(49) with the strip's own edges.

    The line load ``P_m psi_m(y) delta(x)`` of P1's mode shape (42), :func:`tyrewave.crossbelt.mode_shape`, with the
    modal force of a point force ``F_0`` on the midline, ``b P_m / F_0`` of P1 (49)
    (:func:`tyrewave.crossbelt.modal_force`), and the response projected back on the same shape,
    ``w_m(x) = int w psi_m dy / int psi_m^2 dy``: the residue sum of :func:`point_mobility` with the load and the
    projection ``a = int N^T psi_m dy`` (the trapezoidal rule on the nodes, :func:`node_weights`),

    .. math::

        \frac{b\,\dot w_m(x)}{F_0} = \frac{b P_m}{F_0}\,\sum_j \frac{\omega}{2 k_j d_j}
        \frac{(a^T W_j)^2}{\int \psi_m^2\,dy}\,e^{-i k_j |x|}

    Under the default guided edges the shapes (42) are the strip's own and this is
    :func:`tyrewave.crossbelt.modal_mobility` with ``form="plate"`` to mesh accuracy (the error falls as h^2);
    for m = 0 it is the one-dimensional belt's P1 (34), :func:`tyrewave.belt.input_mobility` (x = 0), to
    round-off. Under other edges the load of shape psi_m drives every pattern that is not orthogonal to it.

    Parameters
    ----------
    omega, belt
        As for :func:`point_mobility`: angular frequency [rad/s], finite and ``> 0``; the belt.
    x : array_like, optional
        Distance along the belt from the load [m], finite, broadcastable with omega; 0 (the input
        mobility) by default.
    m : int
        Cross-belt mode order, an integer ``>= 0`` (keyword).
    elements, edges, twist_stiffness
        As for :func:`wavenumbers` (elements an integer ``>= 2``, twist_stiffness [N m] ``>= 0``).

    Returns
    -------
    ndarray of complex, the broadcast shape of omega and x
        ``b w_dot_m(x) / F_0`` [m s^-1 / (N m^-1)] under ``exp(+i omega t)``, as
        :func:`tyrewave.crossbelt.modal_mobility`; ``Re >= 0`` at x = 0 for a damped strip; 0 for odd m
        (their modal force is 0).
    """
    m = _validate.mode_order(m)
    nodes = mesh(belt, elements=elements)[0]
    psi = _mode_shape(nodes, belt, m=m)
    a = node_weights(nodes) * psi
    return _modal_force(m=m) * _forced(omega, belt, x, lambda *_: a, elements, edges, twist_stiffness,
                                       project=a / (a @ psi))


def _k0_problem(belt, mats, rigid_y, T, D):
    """The lossless k = 0 problem ``(K_0 - omega^2 M) u = 0`` in (W, Psi_x, Psi_y): the terms of K_0 (those of
    :func:`_cross_terms`, the omega^2 one zero: the psi_y inertia is in M), M and the basis."""
    _, M, K1, G, Mr = mats
    n = M.shape[0]
    Ay = _cross_terms(belt, mats, rigid_y).real
    K = np.zeros((4, 3 * n, 3 * n))
    W_, X_, S_ = slice(0, n), slice(n, 2 * n), slice(2 * n, 3 * n)
    K[:, W_, W_], K[:, W_, S_], K[:, S_, W_], K[:, S_, S_] = Ay[:, :n, :n], Ay[:, :n, n:], Ay[:, n:, :n], Ay[:, n:, n:]
    K[1] = 0.0
    K[0, X_, X_] = D * K1 + (0.0 if np.isinf(belt.shear_stiffness) else belt.shear_stiffness * M)
    mass = np.zeros((3 * n, 3 * n))
    mass[W_, W_], mass[X_, X_], mass[S_, S_] = (belt.mass_per_area * M, belt.rotary_inertia * M,
                                               belt.rotary_inertia_y * M)
    Tf = _embed(T, n)
    if np.isinf(belt.shear_stiffness):  # psi_x = -i k w = 0 at k = 0: no x-rotation
        Tf = Tf[:, :T.shape[1]]
    return Tf.T @ K @ Tf, mass, Tf


def cut_on_frequencies(belt, *, elements=40, edges=DEFAULT_EDGES, twist_stiffness=0.0, f_max=2.0e4):
    r"""The k = 0 frequencies of the strip (lossless) below f_max, each with its shape.

    At ``k = 0`` the strip's equations are linear in omega^2: ``(K_0 - omega^2 M) u = 0`` in
    ``u = (W, Psi_x, Psi_y)``, with ``K_0`` the y-tension, y-shear, y-bending, twist ``D_xy K'`` and
    ``S_x M`` on psi_x, and ``M = diag(mu M, rho I_x M, rho I_y M)`` (module docstring). Without
    twist psi_x decouples and every psi_x pattern cuts on at ``sqrt(S_x / rho I_x) / (2 pi)``, the
    x-rotation of every mode (elements + 1 equal frequencies). With a callable edge spring the
    problem is nonlinear in omega: its roots are found where an eigenfrequency at ``K_s`` frozen at
    the frequency equals the frequency, on a 400-point logarithmic grid from 1 Hz, refined by bisection.

    Parameters
    ----------
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`); its loss factors are set to 0 and the real
        part of each edge spring is used.
    elements, edges, twist_stiffness
        As for :func:`wavenumbers`.
    f_max : float, optional
        Upper end [Hz], finite and ``> 0``; 20 kHz by default.

    Returns
    -------
    CutOns
        ``frequency`` [Hz], ascending, shape ``(n,)``; ``kind``, the field with the largest kinetic
        energy at that frequency (``"flexural"``: w, ``"x-rotation"``: psi_x, ``"y-rotation"``:
        psi_y); ``y`` [m], the nodes; ``w`` [m], ``psi_x``, ``psi_y`` [rad], shape
        ``(n, elements + 1)``, normalised as in :func:`waves`. A mode whose w is uniform under guided
        edges (m = 0) cuts on at 0 Hz.
    """
    if not (isinstance(f_max, numbers.Real) and np.isfinite(f_max) and f_max > 0):
        raise ValueError(f"f_max must be a finite frequency > 0 Hz (valid range (0, inf)), got {f_max!r}")
    _, D, edges, mats, rigid_y, T = _setup(0.0, belt, elements, edges, twist_stiffness)
    lossless = belt.lossless()
    n = mats[1].shape[0]
    K, mass, Tf = _k0_problem(lossless, mats, rigid_y, T, D)
    if any(callable(e) for e in edges):
        f = _self_consistent(K, mass, Tf, edges, rigid_y, f_max)
        coef = _coefficients(2 * np.pi * f, _springs(edges, 2 * np.pi * f).real)
    else:
        f = None
        coef = _coefficients(np.zeros(1), _springs(edges, np.zeros(1)).real)
    w2, x = _finite_eigs(K, coef, -(Tf.T @ mass @ Tf), qz=rigid_y)
    w2, u = w2.real, Tf @ x
    if f is None:  # one eigenproblem: keep the frequencies below f_max
        fr = np.sqrt(np.clip(w2[0], 0, None)) / (2 * np.pi)
        keep = np.nonzero(fr <= f_max)[0]
        idx = [(0, j) for j in keep[np.argsort(fr[keep], kind="stable")]]
        fr = fr[[j for _, j in idx]]
    else:  # one eigenproblem per root: the eigenvector whose frequency matches it
        fe = np.sqrt(np.clip(w2, 0, None)) / (2 * np.pi)
        idx = [(i, int(np.argmin(np.abs(fe[i] - fi)))) for i, fi in enumerate(f)]
        fr = f
    U = np.stack([u[i, :, j] for i, j in idx]) if idx else np.zeros((0, 3 * n), dtype=complex)
    Wn, Px, Py = (a.T for a in _normalise(U[:, :n].T, U[:, n:2 * n].T, U[:, 2 * n:].T, belt.width))
    Wn, Px, Py = Wn.real, Px.real, Py.real
    kinds = np.array([_kind(*f_, mats, mass) for f_ in zip(Wn, Px, Py, strict=True)], dtype=str)
    return CutOns(np.asarray(fr, dtype=float), kinds, mats[0], Wn, Px, Py)


def _kind(w, px, py, mats, mass):
    """What a k = 0 shape is: ``"x-rotation"`` if psi_x carries most kinetic energy, else ``"y-rotation"`` where
    psi_y turns against the slope w_y (above the pole of the y-shear, ``int psi_y w_y dy < 0``, or without w),
    else ``"flexural"`` (psi_y with the slope, as in bending)."""
    n = w.size
    ke = [f @ mass[i * n:(i + 1) * n, i * n:(i + 1) * n] @ f for i, f in enumerate((w, px, py))]
    if ke[1] >= ke[0] + ke[2]:
        return "x-rotation"
    _, _, K1, G, _ = mats
    with_slope = py @ G.T @ w  # int psi_y w_y dy
    if with_slope < 0 or ke[0] < 1e-9 * ke[2]:
        return "y-rotation"
    return "flexural"


def _self_consistent(K, mass, Tf, edges, rigid_y, f_max):
    """Frequencies [Hz] where an eigenfrequency of the k = 0 problem with K_s(2 pi f) frozen equals f."""

    def eigen_f(f):
        wf = 2 * np.pi * np.atleast_1d(np.asarray(f, dtype=float))
        w2, _ = _finite_eigs(K, _coefficients(wf, _springs(edges, wf).real), -(Tf.T @ mass @ Tf), vectors=False,
                             qz=rigid_y)
        return np.sort(np.sqrt(np.clip(w2.real, 0, None)) / (2 * np.pi), axis=-1)

    grid = np.geomspace(1.0, f_max, 400)
    g = eigen_f(grid) - grid[:, None]
    found = []
    for j in range(g.shape[1]):
        for i in np.nonzero(np.sign(g[1:, j]) != np.sign(g[:-1, j]))[0]:
            found.append(brentq(lambda f, j=j: eigen_f(f)[0, j] - f, grid[i], grid[i + 1], xtol=1e-9, rtol=1e-12))
    return np.sort(np.array(found))


# -- picking a cross-belt order among the strip's waves, and the tyre's edge spring ----------------------------

def static_sidewall_spring(belt=TABLE_1, sidewall=SIDEWALL_TABLE_1):
    """The static stiffness of one sidewall, the spring that holds each edge of the belt in the chapter [N/m^2].

    P2's sidewall (:func:`tyrewave.coupled.sidewall_stiffness`) at omega = 0 with the belt moving in phase
    along it (``kx = 0``): the pressure and bending stiffness of the arc, with its loss.

    Parameters
    ----------
    belt : Belt, optional
        The belt (:class:`tyrewave.parameters.Belt`); P1 Table 1 by default.
    sidewall : Sidewall, optional
        The sidewall (:class:`tyrewave.parameters.Sidewall`); ``SIDEWALL_TABLE_1`` by default.

    Returns
    -------
    complex
        K_s(0) per unit length of belt for one sidewall [N/m^2], ``Im K_s >= 0``.
    """
    return complex(_sidewall_stiffness(0.0, belt, sidewall, kx=0.0))


def node_weights(y):
    """The trapezoidal rule's weights on the nodes across the width: the end nodes carry half an element.

    Parameters
    ----------
    y : array_like of float, shape ``(N,)``
        The nodes [m], ascending (:attr:`SafeWaves.y`).

    Returns
    -------
    ndarray of float, shape ``(N,)``
        The weights [m]: ``shape @ (node_weights(y) * other)`` integrates a product over the width.
    """
    y = np.asarray(y, dtype=float)
    weights = np.gradient(y)
    weights[[0, -1]] /= 2
    return weights


def mode_overlap(y, shapes, belt, *, m):
    r"""How much a shape across the width is like P1's mode shape (42) of order m: the normalised projection.

    .. math::

        o = \frac{\left|\int s\,\psi_m\,dy\right|}{\sqrt{\int |s|^2 dy\,\int \psi_m^2 dy}}

    (trapezoidal rule on the nodes), 1 for ``s`` proportional to ``psi_m`` and 0 for a shape orthogonal to it.

    Parameters
    ----------
    y : array_like of float, shape ``(N,)``
        Positions across the belt [m], in [-b/2, b/2], ascending (the SAFE nodes).
    shapes : array_like, shape ``(..., N)``
        Shapes at those positions (real or complex; any unit); an all-zero shape has overlap 0.
    belt : Belt
        The belt (:class:`tyrewave.parameters.Belt`), of width b.
    m : int
        Cross-belt mode order, an integer ``>= 0`` (:func:`tyrewave.crossbelt.mode_shape`).

    Returns
    -------
    ndarray of float, shape ``shapes.shape[:-1]``
        The overlap [-], in [0, 1].
    """
    y = np.asarray(y, dtype=float)
    s = np.asarray(shapes)
    weights = node_weights(y)
    psi = _mode_shape(y, belt, m=m)
    num = np.abs(s @ (weights * psi))
    den = np.sqrt(np.sum(weights * np.abs(s) ** 2, axis=-1) * np.sum(weights * psi**2))
    with np.errstate(divide="ignore", invalid="ignore"):
        return np.where(den > 0, num / np.where(den > 0, den, 1.0), 0.0)


def mode_index(waves, belt, *, m):
    """Which two of SAFE's waves are root 1 and root 2 of cross-belt mode m: their w most like P1's shape (42).

    Without twist the strip separates into cross-section patterns, each with one pair of roots and one shape w
    across the width (this module); under guided edges the patterns are P1's shapes. The two waves
    with the largest :func:`mode_overlap` with order m are that pattern's pair, root 1 the larger ``Re k^2`` as
    in :func:`tyrewave.belt.wavenumbers`.

    Parameters
    ----------
    waves : SafeWaves
        The strip's waves, :func:`waves` (without twist).
    belt : Belt
        The belt they were computed for (its width).
    m : int
        Cross-belt mode order, an integer ``>= 0``.

    Returns
    -------
    index : ndarray of int, shape ``waves.k.shape[:-1] + (2,)``
        Positions of root 1 and root 2 along the last axis of ``waves.k``.
    overlap : ndarray of float, the same shape
        Their :func:`mode_overlap` with order m [-].
    """
    o = mode_overlap(waves.y, waves.w, belt, m=m)
    pair = np.argsort(-o, axis=-1, kind="stable")[..., :2]
    lam = np.take_along_axis(waves.k, pair, axis=-1) ** 2
    swap = lam[..., 1].real > lam[..., 0].real
    pair = np.where(swap[..., None], pair[..., ::-1], pair)
    return pair, np.take_along_axis(o, pair, axis=-1)


def mode_wavenumbers(waves, belt, *, m):
    """Root 1 and root 2 of cross-belt mode m among SAFE's waves (:func:`mode_index`) [rad/m].

    Parameters
    ----------
    waves : SafeWaves
        :func:`waves` (without twist).
    belt : Belt
        The belt they were computed for.
    m : int
        Cross-belt mode order, an integer ``>= 0``.

    Returns
    -------
    ndarray of complex, shape ``waves.k.shape[:-1] + (2,)``
        Root 1 and root 2 [rad/m], ``Im k <= 0``, as :func:`tyrewave.belt.wavenumbers` orders them.
    """
    index, _ = mode_index(waves, belt, m=m)
    return np.take_along_axis(waves.k, index, axis=-1)


def cut_on_orders(cut_ons, belt, *, orders=None):
    """The cross-belt order of each of SAFE's k = 0 shapes: the order of P1 (42) its shape is most like.

    The shape compared is psi_x for an ``"x-rotation"`` and w otherwise (:func:`mode_overlap`). Without twist
    the x-rotations of all patterns share one frequency, so their shapes are any mixture of the patterns and
    their order means nothing.

    Parameters
    ----------
    cut_ons : CutOns
        :func:`cut_on_frequencies`.
    belt : Belt
        The belt they were computed for.
    orders : iterable of int, optional
        The orders to compare with (``>= 0``); by default every order the nodes resolve, 0 to ``len(y) - 1``.

    Returns
    -------
    ndarray of int, shape ``cut_ons.frequency.shape``
        The order of each k = 0 frequency.
    """
    orders = np.arange(cut_ons.y.size) if orders is None else np.asarray(list(orders), dtype=int)
    shapes = np.where((cut_ons.kind == "x-rotation")[:, None], cut_ons.psi_x, cut_ons.w)
    o = np.stack([mode_overlap(cut_ons.y, shapes, belt, m=int(m)) for m in orders], axis=-1)
    return orders[np.argmax(o, axis=-1)] if o.size else np.zeros(0, dtype=int)
