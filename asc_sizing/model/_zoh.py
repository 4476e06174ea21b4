"""Zero-order-hold step coefficients of the rotor-frame model, written out entry by entry.

On a gear branch the state ``x = (i, omega, q)`` of a turning rotor obeys ``x' = A x + B w`` with
the inputs ``w = (u, c)`` held over the step (:mod:`asc_sizing.model._integrator`):

    A = [[-R/L, -K_e/L, 0], [K_t/J, -D/J, -g/J], [0, kappa, 0]],   B = [[1/L, 0], [0, -g/J], [0, 0]]

The step of length ``h`` is ``x(h) = expm(A*h) x(0) + G w`` with ``G = integral_0^h expm(A*t) dt B``,
the two blocks of the exponential of ``[[A*h, B*h], [0, 0]]``. This module computes them for a
batch of scenarios without forming stacked matrices: the entries are ``(B,)`` arrays and every
matrix is a tuple of its entries (row-major), so a 3 x 3 product is 45 array operations whatever
the batch size. The same functions run on plain floats, which is how the compiled kernel
(:mod:`asc_sizing.model._kernel`) evaluates them one scenario at a time; the operations and their
order are the same either way, so both give the same bits.

Method
------
Scaling and squaring with the diagonal (6, 6) Pade approximant, as in
:func:`asc_sizing.model._integrator.expm`, on the 3 x 3 block:

1. balancing: ``q`` is scaled by a power of two ``sigma`` (:func:`balance`) so that the two
   couplings of speed and bar torque, ``-g*h/J`` and ``kappa*h``, have about the same size (a
   diagonal similarity by a power of two is exact); the 1-norm, and with it the number of
   squarings, is that of the motor's electrical and mechanical coupling;
2. ``s`` halvings (:func:`squarings`, per scenario) bring the 1-norm of ``A*h`` to at most 1/2,
   where the approximant's relative error is below ``4e-16``; the input columns enter linearly
   and do not count;
3. with ``X = A*h/2**s`` and ``Y = B*h/2**s``: ``U_x = X (c1 + c3 X^2 + c5 X^4)``,
   ``V_x = c0 + c2 X^2 + c4 X^4 + c6 X^6``, ``U_y = (c1 + c3 X^2 + c5 X^4) Y``;
   ``E = (V_x - U_x)^-1 (V_x + U_x)`` and ``G = (V_x - U_x)^-1 2 U_y`` (the block form of the
   augmented Pade quotient), solved by elimination without pivoting (``V_x - U_x`` is within 0.3
   of the identity for ``||X|| <= 1/2``);
4. ``s`` squarings of the augmented block, ``(E, G) -> (E E, E G + G)``.

Each scenario's coefficients depend on its own parameters only, never on the rest of the batch.
"""

from __future__ import annotations

import numpy as np

_Q = 6  # Pade degree
_C = [1.0]
for _k in range(1, _Q + 1):
    _C.append(_C[-1] * (_Q - _k + 1) / (_k * (2 * _Q - _k + 1)))
C0, C1, C2, C3, C4, C5, C6 = _C
THETA = 0.5  # 1-norm of the scaled block at most this
ROWS_ONE_BY_ONE = 16  # batches up to this size are evaluated one scenario at a time in floats (fewer calls)


# ---------------------------------------------------------------- 3 x 3 algebra on entry tuples
def mm3(a, b):
    """Product of two 3 x 3 matrices given as row-major 9-tuples; each entry summed in index order."""
    return (
        (a[0] * b[0] + a[1] * b[3]) + a[2] * b[6],
        (a[0] * b[1] + a[1] * b[4]) + a[2] * b[7],
        (a[0] * b[2] + a[1] * b[5]) + a[2] * b[8],
        (a[3] * b[0] + a[4] * b[3]) + a[5] * b[6],
        (a[3] * b[1] + a[4] * b[4]) + a[5] * b[7],
        (a[3] * b[2] + a[4] * b[5]) + a[5] * b[8],
        (a[6] * b[0] + a[7] * b[3]) + a[8] * b[6],
        (a[6] * b[1] + a[7] * b[4]) + a[8] * b[7],
        (a[6] * b[2] + a[7] * b[5]) + a[8] * b[8],
    )


def mv3(a, v):
    """Product of a 3 x 3 matrix (9-tuple) and a 3-vector (3-tuple)."""
    return (
        (a[0] * v[0] + a[1] * v[1]) + a[2] * v[2],
        (a[3] * v[0] + a[4] * v[1]) + a[5] * v[2],
        (a[6] * v[0] + a[7] * v[1]) + a[8] * v[2],
    )


def lu3(p):
    """LU factors of a 3 x 3 matrix without pivoting: ``(l10, l20, l21, u00, u01, u02, u11, u12, u22)``."""
    l10 = p[3] / p[0]
    l20 = p[6] / p[0]
    u11 = p[4] - l10 * p[1]
    u12 = p[5] - l10 * p[2]
    l21 = (p[7] - l20 * p[1]) / u11
    u22 = (p[8] - l20 * p[2]) - l21 * u12
    return (l10, l20, l21, p[0], p[1], p[2], u11, u12, u22)


def solve3(f, r):
    """Solution of ``P x = r`` from the factors ``f = lu3(P)``; ``r`` a 3-tuple."""
    y1 = r[1] - f[0] * r[0]
    y2 = (r[2] - f[1] * r[0]) - f[2] * y1
    x2 = y2 / f[8]
    x1 = (y1 - f[7] * x2) / f[6]
    x0 = ((r[0] - f[4] * x1) - f[5] * x2) / f[3]
    return (x0, x1, x2)


def comb3(ca, a, cb, b, cc, c, d):
    """``ca*a + cb*b + cc*c`` of three 9-tuples, plus ``d`` on the diagonal."""
    return (
        ((ca * a[0] + cb * b[0]) + cc * c[0]) + d,
        (ca * a[1] + cb * b[1]) + cc * c[1],
        (ca * a[2] + cb * b[2]) + cc * c[2],
        (ca * a[3] + cb * b[3]) + cc * c[3],
        ((ca * a[4] + cb * b[4]) + cc * c[4]) + d,
        (ca * a[5] + cb * b[5]) + cc * c[5],
        (ca * a[6] + cb * b[6]) + cc * c[6],
        (ca * a[7] + cb * b[7]) + cc * c[7],
        ((ca * a[8] + cb * b[8]) + cc * c[8]) + d,
    )


def pade(x, yu, yc):
    """Step blocks of the scaled augmented matrix from the (6, 6) Pade approximant.

    Parameters
    ----------
    x : tuple of 9
        ``A*h/2**s`` row-major (entries floats or ``(B,)`` arrays).
    yu : tuple of 3
        Input column of ``u``, scaled alike.
    yc : tuple of 3
        Input column of ``c``, scaled alike.

    Returns
    -------
    e : tuple of 9
        The state block of the exponential.
    gu : tuple of 3
        Its ``u`` column.
    gc : tuple of 3
        Its ``c`` column.
    """
    x2 = mm3(x, x)
    x4 = mm3(x2, x2)
    x6 = mm3(x4, x2)
    w = comb3(C3, x2, C5, x4, 0.0, x4, C1)  # c1 + c3 X^2 + c5 X^4
    ux = mm3(x, w)
    vx = comb3(C2, x2, C4, x4, C6, x6, C0)  # c0 + c2 X^2 + c4 X^4 + c6 X^6
    f = lu3(
        (
            vx[0] - ux[0],
            vx[1] - ux[1],
            vx[2] - ux[2],
            vx[3] - ux[3],
            vx[4] - ux[4],
            vx[5] - ux[5],
            vx[6] - ux[6],
            vx[7] - ux[7],
            vx[8] - ux[8],
        )
    )
    col0 = solve3(f, (vx[0] + ux[0], vx[3] + ux[3], vx[6] + ux[6]))
    col1 = solve3(f, (vx[1] + ux[1], vx[4] + ux[4], vx[7] + ux[7]))
    col2 = solve3(f, (vx[2] + ux[2], vx[5] + ux[5], vx[8] + ux[8]))
    e = (col0[0], col1[0], col2[0], col0[1], col1[1], col2[1], col0[2], col1[2], col2[2])
    wu = mv3(w, yu)
    wc = mv3(w, yc)
    gu = solve3(f, (2.0 * wu[0], 2.0 * wu[1], 2.0 * wu[2]))
    gc = solve3(f, (2.0 * wc[0], 2.0 * wc[1], 2.0 * wc[2]))
    return e, gu, gc


def square(e, gu, gc):
    """One doubling of the step: ``(E, G) -> (E E, E G + G)``.

    Parameters
    ----------
    e : tuple of 9
        State block.
    gu : tuple of 3
        ``u`` column.
    gc : tuple of 3
        ``c`` column.

    Returns
    -------
    tuple
        ``(e, gu, gc)`` of the doubled step.
    """
    eu = mv3(e, gu)
    ec = mv3(e, gc)
    return mm3(e, e), (eu[0] + gu[0], eu[1] + gu[1], eu[2] + gu[2]), (ec[0] + gc[0], ec[1] + gc[1], ec[2] + gc[2])


def coefficients_row(x, s):
    """Step coefficients of one scenario from its row of :func:`branch_inputs` (floats).

    Parameters
    ----------
    x : sequence of 15 float
        Scaled block and input columns.
    s : int
        Squarings.

    Returns
    -------
    tuple of 15 float
        ``C`` (row-major), ``Gu``, ``Gc`` with ``q`` still balanced.
    """
    e, gu, gc = pade(
        (x[0], x[1], x[2], x[3], x[4], x[5], x[6], x[7], x[8]), (x[9], x[10], x[11]), (x[12], x[13], x[14])
    )
    for _ in range(s):
        e, gu, gc = square(e, gu, gc)
    return (e[0], e[1], e[2], e[3], e[4], e[5], e[6], e[7], e[8], gu[0], gu[1], gu[2], gc[0], gc[1], gc[2])


# ---------------------------------------------------------------- the batch
def balance(e, kq):
    """Scale ``sigma`` of the bar torque for the exponential: the power of two nearest
    ``sqrt(|kq/e|)``, so that the couplings ``e*sigma`` and ``kq/sigma`` have about the same size.

    Parameters
    ----------
    e : ndarray
        ``-g*h/J`` [1/(N*m) * rad/s ... per step]: load coupling of the speed.
    kq : ndarray
        ``kappa*h``: spring coupling of the bar torque.

    Returns
    -------
    ndarray
        ``sigma`` [-], a power of two.
    """
    ratio = np.abs(kq) / np.maximum(np.abs(e), 1e-300)
    return 2.0 ** np.round(0.5 * np.log2(np.maximum(ratio, 1e-300)))


def squarings(x) -> np.ndarray:
    """Halvings ``s`` per scenario that bring the 1-norm of the 3 x 3 block ``x`` to at most 1/2.

    Parameters
    ----------
    x : tuple of 9 ndarray
        ``A*h`` (balanced), row-major.

    Returns
    -------
    ndarray of int
    """
    norm = None
    for j in range(3):
        col = (np.abs(x[j]) + np.abs(x[3 + j])) + np.abs(x[6 + j])
        norm = col if norm is None else np.maximum(norm, col)
    return np.maximum(0, np.ceil(np.log2(np.maximum(norm, 1e-300) / THETA))).astype(np.int64)


def _full(x, nb: int) -> np.ndarray:
    return np.ascontiguousarray(np.broadcast_to(np.asarray(x, dtype=float), (nb,)))


def branch_inputs(R, L, K_t, K_e, J, D, g, kappa, h):
    """The balanced, scaled block of every scenario: what :func:`pade` and :func:`square` take.

    Parameters
    ----------
    R : array_like, shape (B,)
        Resistance [ohm].
    L : array_like, shape (B,)
        Inductance [H].
    K_t : array_like, shape (B,)
        Torque constant [N*m/A].
    K_e : array_like, shape (B,)
        Back-EMF constant [V*s/rad].
    J : array_like, shape (B,)
        Rotor inertia [kg*m^2].
    D : array_like, shape (B,)
        Viscous coefficient [N*m*s/rad].
    g : array_like, shape (B,)
        Load slope of the branch, :func:`asc_sizing.gear.branch_slopes` [-].
    kappa : array_like, shape (B,)
        ``k_out/n**2`` [N*m/rad].
    h : array_like, shape (B,)
        Step [s].

    Returns
    -------
    X : ndarray, shape (15, B)
        Rows 0-8 the scaled block ``A*h/2**s`` (``q`` balanced), rows 9-11 and 12-14 the scaled
        input columns of ``u`` and ``c``.
    s : ndarray of int, shape (B,)
        Squarings.
    sigma : ndarray, shape (B,)
        Balancing scale of ``q``.
    """
    h = np.asarray(h, dtype=float)
    nb = h.shape[0]
    R, L, K_t, K_e, J, D, g, kappa = (_full(v, nb) for v in (R, L, K_t, K_e, J, D, g, kappa))
    e = -g / J * h
    kq = kappa * h
    sigma = balance(e, kq)
    zero = np.zeros(nb)
    x = (-R / L * h, -K_e / L * h, zero, K_t / J * h, -D / J * h, e * sigma, zero, kq / sigma, zero)
    s = squarings(x)
    scale = 2.0**s
    out = np.empty((15, nb))
    for j in range(9):
        out[j] = x[j] / scale
    out[9] = 1.0 / L * h / scale
    out[10] = out[11] = out[12] = out[14] = 0.0
    out[13] = e / scale
    return out, s, sigma


def branch_coefficients(X: np.ndarray, s: np.ndarray, sigma: np.ndarray, exp=None) -> np.ndarray:
    """Step coefficients from :func:`branch_inputs`: every scenario at once on arrays, or one at a
    time in floats for a small batch (:data:`ROWS_ONE_BY_ONE`); the same operations either way.

    Parameters
    ----------
    X : ndarray, shape (15, B)
    s : ndarray of int, shape (B,)
    sigma : ndarray, shape (B,)
        As :func:`branch_inputs` returns them.
    exp : callable, optional
        ``exp(X, s)``, the exponentials of the batch (default :func:`exponentials`; the compiled
        kernel's gives the same bits).

    Returns
    -------
    ndarray, shape (15, B)
        Rows 0-8 ``C`` (end ``(i, omega, q)`` from the start, row-major), rows 9-11 ``Gu`` (per
        volt of ``u``), rows 12-14 ``Gc`` (per N*m of ``c = s*tau_b``).
    """
    return unbalance((exp or exponentials)(X, s), sigma)


def exponentials(X: np.ndarray, s: np.ndarray) -> np.ndarray:
    """:func:`coefficients_row` of every column of ``X`` (``(15, B)``), vectorised over the batch."""
    nb = X.shape[1]
    out = np.empty(X.shape)
    if nb <= ROWS_ONE_BY_ONE:
        rows, counts = X.T.tolist(), s.tolist()
        for b in range(nb):
            out[:, b] = coefficients_row(rows[b], counts[b])
        return out
    e, gu, gc = pade(tuple(X[0:9]), tuple(X[9:12]), tuple(X[12:15]))
    s_min, s_max = int(s.min(initial=0)), int(s.max(initial=0))
    for k in range(s_max):
        e2, gu2, gc2 = square(e, gu, gc)
        if k < s_min:
            e, gu, gc = e2, gu2, gc2
        else:
            more = s > k
            e = tuple(np.where(more, a, b) for a, b in zip(e2, e))
            gu = tuple(np.where(more, a, b) for a, b in zip(gu2, gu))
            gc = tuple(np.where(more, a, b) for a, b in zip(gc2, gc))
    for j in range(9):
        out[j] = e[j]
    for j in range(3):
        out[9 + j] = gu[j]
        out[12 + j] = gc[j]
    return out


def unbalance(out: np.ndarray, sigma: np.ndarray) -> np.ndarray:
    """Undo the balancing of ``q`` in place: row ``q`` times ``sigma``, column ``q`` over it."""
    out[6:9] *= sigma
    out[[2, 5, 8]] /= sigma
    out[11] *= sigma
    out[14] *= sigma
    return out


def stuck_inputs(R, L, h):
    """The scaled block of a stuck rotor, laid out as :func:`branch_inputs` lays out a branch:
    the states ``(i, Q)`` (current and charge ``Q = integral(i dt)``) and the input ``u``.

    Parameters
    ----------
    R : array_like, shape (B,)
        Resistance [ohm].
    L : array_like, shape (B,)
        Inductance [H].
    h : array_like, shape (B,)
        Step [s].

    Returns
    -------
    X : ndarray, shape (15, B)
    s : ndarray of int, shape (B,)
    """
    h = np.asarray(h, dtype=float)
    nb = h.shape[0]
    R, L = _full(R, nb), _full(L, nb)
    zero = np.zeros(nb)
    x = (-R / L * h, zero, zero, 1.0 * h, zero, zero, zero, zero, zero)
    s = squarings(x)
    scale = 2.0**s
    out = np.zeros((15, nb))
    out[0] = x[0] / scale
    out[3] = x[3] / scale
    out[9] = 1.0 / L * h / scale
    return out, s


def stuck_coefficients(R, L, h) -> np.ndarray:
    """Step coefficients of a stuck rotor (only the current moves, ``L*di/dt = u - R*i``).

    Parameters
    ----------
    R : array_like, shape (B,)
        Resistance [ohm].
    L : array_like, shape (B,)
        Inductance [H].
    h : array_like, shape (B,)
        Step [s].

    Returns
    -------
    ndarray, shape (B, 2, 2)
        ``S``: end current and charge from ``(i, u)``.
    """
    return stuck_matrix(exponentials(*stuck_inputs(R, L, h)))


def stuck_matrix(E: np.ndarray) -> np.ndarray:
    """``S`` (B, 2, 2) from the exponentials of :func:`stuck_inputs`."""
    S = np.empty((E.shape[1], 2, 2))
    S[:, 0, 0], S[:, 0, 1] = E[0], E[9]
    S[:, 1, 0], S[:, 1, 1] = E[3], E[10]
    return S
