"""Linear algebra shared by every route: condition numbers, singularity checks, null
vectors and safe inverses.

Every function accepts a single matrix or a stack (..., k, k), so that the single-pose
routes (a stack of one) and the batched routes measure and refuse exactly the same
poses. The condition number that decides is the Frobenius one, ‖M‖_F ‖M⁻¹‖_F, of a
dimensionless, equilibrated matrix: an upper bound of the 2-norm condition number, at
most k times it, and cheap enough for the compiled kernel, which repeats it
(:mod:`pkmkit.batch.kernel`).

The checks:

* A of (6.4): angular columns divided by the platform radius R_p, rows of unit length;
* B of (6.5): each leg's κ_B = (l_i1 l_i2 / |b_i1|)², the squared inverse cosine of the
  transmission angle, refused leg by leg. b_i1 → 0 where H_i of (6.35) → 0 (full
  stretch), and there the closed-form IK amplifies rounding errors as 1/H_i, i.e. as
  κ_B: the relative error of K and C is about 10⁻¹⁵ κ_B (tests/test_precision.py), so
  the refusal limit 10⁶ keeps it below 10⁻⁸;
* A·J_{n+1}: rows and columns of unit length;
* a leg's passive (Hooke and spherical) columns: the inverse of the 5-volume they span,
  made dimensionless;
* a closure null space: the rank of the constraint Jacobian.
"""

from __future__ import annotations

import numpy as np

from ..errors import FreeMotion, SingularConfiguration
from ..spatial.twists import describe_twist, free_twist

__all__ = [
    "DEFAULT_CONDITION_LIMIT",
    "check_condition",
    "check_free_motion",
    "check_transmission",
    "closure_null_space",
    "condition_2norm",
    "condition_A",
    "condition_AJ",
    "equilibrate",
    "frobenius_condition",
    "left_null_vector",
    "passive_condition",
    "safe_inverse",
    "symmetric",
    "transmission_condition",
]

DEFAULT_CONDITION_LIMIT = 1e6
"""Largest accepted (dimensionless) condition number: above it a pose is refused."""

_MINOR_ROWS = np.array([[r for r in range(6) if r != j] for j in range(6)])
_SIGNS = np.array([1.0, -1.0, 1.0, -1.0, 1.0, -1.0])


def symmetric(M: np.ndarray) -> np.ndarray:
    """(M + Mᵀ)/2 over the last two axes: removes the rounding asymmetry of a product."""
    return 0.5 * (M + np.swapaxes(M, -1, -2))


def safe_inverse(M: np.ndarray, ok: np.ndarray | None = None) -> tuple[np.ndarray, np.ndarray]:
    """Inverses of the stack M (..., k, k) where ``ok`` and M is invertible (NaN
    elsewhere), and the mask of those."""
    M = np.asarray(M, dtype=float)
    shape = M.shape[:-2]
    flat = M.reshape(-1, *M.shape[-2:])
    ok = np.ones(len(flat), bool) if ok is None else np.asarray(ok, bool).reshape(-1)
    inverse = np.full_like(flat, np.nan)
    rows = np.flatnonzero(ok)
    good = np.zeros(len(flat), bool)
    if rows.size:
        with np.errstate(invalid="ignore", over="ignore"):
            det = np.linalg.det(flat[rows])
        keep = rows[np.isfinite(det) & (np.abs(det) > 1e-300)]
        inverse[keep] = np.linalg.inv(flat[keep])
        good[keep] = True
    return inverse.reshape(M.shape), good.reshape(shape)


def frobenius_condition(M: np.ndarray, M_inv: np.ndarray) -> np.ndarray:
    """‖M‖_F ‖M⁻¹‖_F, an upper bound of the 2-norm condition number (at most k times it)."""
    return np.linalg.norm(M, axis=(-2, -1)) * np.linalg.norm(M_inv, axis=(-2, -1))


def equilibrate(M: np.ndarray, columns: bool) -> np.ndarray:
    """Rows (then, if ``columns``, columns) of M scaled to unit norm; zero rows stay."""
    norms = np.linalg.norm(M, axis=-1, keepdims=True)
    M = M / np.where(norms > 0, norms, 1.0)
    if columns:
        norms = np.linalg.norm(M, axis=-2, keepdims=True)
        M = M / np.where(norms > 0, norms, 1.0)
    return M


def _frobenius_of(M: np.ndarray, ok: np.ndarray | None) -> np.ndarray:
    inverse, invertible = safe_inverse(M, ok)
    with np.errstate(invalid="ignore", over="ignore"):
        return np.where(invertible, frobenius_condition(M, inverse), np.inf)


def condition_A(A: np.ndarray, platform_radius: float, ok: np.ndarray | None = None):
    """Condition number of the dimensionless A (rows m_i of (6.6), book order, 6×6).

    The angular columns (m²) are divided by R_p (m) and every row is made of unit
    length, so that the number measures the geometry, not the units. ``inf`` where A
    is singular (or not ``ok``); a float for one matrix, an array for a stack.
    """
    scaled = np.array(A, dtype=float)
    scaled[..., :3] /= platform_radius
    return _as_scalar(_frobenius_of(equilibrate(scaled, columns=False), ok))


def condition_AJ(A: np.ndarray, J_real: np.ndarray, ok: np.ndarray | None = None):
    """Condition number of A·J_{n+1} (n×n) with rows and columns of unit length."""
    return _as_scalar(_frobenius_of(equilibrate(A @ J_real, columns=True), ok))


def condition_2norm(M: np.ndarray) -> float:
    """2-norm condition number σ_max/σ_min of one matrix (``inf`` if singular or not
    finite); for the solvers' own block systems, whose scale is theirs."""
    M = np.asarray(M, dtype=float)
    if not np.all(np.isfinite(M)):
        return float("inf")
    singular = np.linalg.svd(M, compute_uv=False)
    return float(np.inf if singular[-1] == 0 else singular[0] / singular[-1])


def _as_scalar(values: np.ndarray):
    return float(values) if np.ndim(values) == 0 else values


def check_condition(matrix: str, condition: float, limit: float, leg: int | None = None) -> float:
    """Return ``condition``, or raise :class:`SingularConfiguration` if it exceeds
    ``limit`` (or is NaN)."""
    if not condition <= limit:
        raise SingularConfiguration(matrix, float(condition), limit, leg=leg)
    return float(condition)


def check_free_motion(
    matrix: str,
    condition: float,
    limit: float,
    wrenches: np.ndarray | None = None,
    point: np.ndarray | None = None,
    length: float = 1.0,
    basis: np.ndarray | None = None,
) -> float:
    """Return ``condition`` of a wrench system (A, A·J_{n+1}, the legs' wrenches), or
    raise :class:`~pkmkit.errors.FreeMotion` if it exceeds ``limit`` (or is NaN),
    naming the free twist when the wrenches and their reference point are given.

    Args:
        matrix: The matrix's name, for the message.
        condition: Its (dimensionless) condition number.
        limit: The refusal limit, the same as every singularity check's.
        wrenches: Rows [m; f] (N·m, N) about ``point``, paired with twists [ω; v].
        point: The reference point of the wrenches (m, world).
        length: A length of the machine (m), to make the twist's parts comparable.
        basis: The platform motions allowed by a constraining leg (6 × n, [ω; v]
            about ``point``), where the wrench system is A·J_{n+1}.
    """
    if condition <= limit:
        return float(condition)
    twist, text = None, None
    if wrenches is not None and point is not None and np.all(np.isfinite(wrenches)):
        twist = free_twist(wrenches, point, length, basis)
        text = describe_twist(twist, point)
    raise FreeMotion(matrix, float(condition), limit, twist, text)


def transmission_condition(b1: np.ndarray, l1: np.ndarray, l2: np.ndarray) -> np.ndarray:
    """κ_B = (l_i1 l_i2 / b_i1)² per leg (..., n): 1 for a perpendicular transmission,
    ``inf`` when link 2 is normal to the actuator's motion (B of (6.5) singular)."""
    with np.errstate(divide="ignore", invalid="ignore", over="ignore"):
        values = ((l1 * l2) / np.asarray(b1)) ** 2
    return np.where(np.isnan(values), np.inf, values)


def check_transmission(
    b1: np.ndarray, l1: np.ndarray, l2: np.ndarray, legs: list[int], limit: float
) -> float:
    """Refuse the first leg whose transmission condition exceeds ``limit``; return the
    worst one (the condition number reported for B)."""
    values = transmission_condition(np.asarray(b1, dtype=float), l1, l2)
    for number, value in zip(legs, values):
        check_condition("B (b_i1 of (6.5))", value, limit, leg=number)
    return float(values.max())


def left_null_vector(P: np.ndarray) -> np.ndarray:
    """w with wᵀ P = 0 for a 6×5 matrix P (or a stack (..., 6, 5)): the generalised cross
    product of its columns.

    w_j = (−1)^j det(P without row j). Exact, without an SVD; |w| is the 5-volume
    spanned by the columns, 0 when they lose rank.
    """
    P = np.asarray(P, dtype=float)
    kernel = _null3() if P.ndim >= 3 else None
    if kernel is None:
        return _SIGNS * np.linalg.det(P[..., _MINOR_ROWS, :])
    flat = np.ascontiguousarray(P.reshape(-1, 6, 5))
    out = np.empty((len(flat), 6))
    kernel(flat, out)
    return out.reshape(*P.shape[:-2], 6)


def _left_null_vectors(P, out):  # pragma: no cover - compiled by numba
    """:func:`left_null_vector` of each 6×5 matrix of a stack: the six signed 5×5 minors,
    each by elimination with partial pivoting."""
    for k in _prange(P.shape[0]):
        M = np.empty((5, 5))
        for j in range(6):
            r = 0
            for row in range(6):
                if row != j:
                    for c in range(5):
                        M[r, c] = P[k, row, c]
                    r += 1
            det = 1.0
            for c in range(5):
                pivot, best = c, abs(M[c, c])
                for row in range(c + 1, 5):
                    if abs(M[row, c]) > best:
                        pivot, best = row, abs(M[row, c])
                if best == 0.0:
                    det = 0.0
                    break
                if pivot != c:
                    for cc in range(5):
                        M[c, cc], M[pivot, cc] = M[pivot, cc], M[c, cc]
                    det = -det
                det *= M[c, c]
                for row in range(c + 1, 5):
                    factor = M[row, c] / M[c, c]
                    for cc in range(c + 1, 5):
                        M[row, cc] -= factor * M[c, cc]
            out[k, j] = det if j % 2 == 0 else -det


def passive_condition(
    passive: np.ndarray, wrench: np.ndarray, link_length: np.ndarray
) -> np.ndarray:
    """Inverse of the 5-volume of a leg's passive columns (..., 6, 5), made dimensionless.

    The linear rows are divided by the length of link 2 and every column is made of
    unit length; the volume is then 1 when the columns are orthogonal and 0 at a Hooke
    or spherical singularity. ``wrench`` is :func:`left_null_vector` of the unscaled
    columns: the minors scale with the row and column factors, so no second set of
    determinants is needed.
    """
    with np.errstate(divide="ignore", invalid="ignore"):
        rows = np.ones(passive.shape[:-1])
        rows[..., 3:] = 1.0 / np.asarray(link_length)[..., None]
        columns = 1.0 / np.linalg.norm(passive * rows[..., None], axis=-2)
        scaled = wrench * (np.prod(columns, axis=-1) * np.prod(rows, axis=-1))[..., None] / rows
        volume = np.linalg.norm(scaled, axis=-1)
        condition = 1.0 / volume
    return np.where(np.isnan(condition), np.inf, condition)


def closure_null_space(G: np.ndarray, n_free: int, limit: float) -> np.ndarray:
    """An orthonormal basis (columns) of the null space of the constraint Jacobian G,
    which must have exactly ``n_free`` dimensions.

    Raises:
        SingularConfiguration: if G has another rank (a closure is redundant or lost).
    """
    if not np.all(np.isfinite(G)):
        raise SingularConfiguration("constraint Jacobian (not finite)", np.inf, limit)
    _, singular, vt = np.linalg.svd(G)
    rank = int(np.sum(singular > singular[0] * 1e-12)) if singular.size else 0
    if rank != G.shape[1] - n_free:
        lost = singular[-1] if singular.size else 0.0
        condition = np.inf if lost == 0 else float(singular[0] / lost)
        raise SingularConfiguration(
            f"constraint Jacobian (rank {rank}, needs {G.shape[1] - n_free}: a closure is "
            "redundant, as in an overconstrained machine, or lost at this pose)",
            condition,
            limit,
        )
    return vt[rank:].T


_prange = range
_COMPILED: list = []


def _null3():
    """The compiled :func:`_left_null_vectors` (numba, imported at the first stack, so
    that ``import pkmkit`` does not load it), or None without numba."""
    global _prange
    if not _COMPILED:
        try:
            import numba
        except ImportError:  # pragma: no cover - numba is a dependency
            _COMPILED.append(None)
        else:
            _prange = numba.prange
            _COMPILED.append(
                numba.njit(parallel=True, cache=True, error_model="numpy")(_left_null_vectors)
            )
    return _COMPILED[0]
