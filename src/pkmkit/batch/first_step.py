"""The first Newton step of a chain from its reference configuration q = 0, to second
order, for the compiled kernels (passive leg and chain designs).

A chain whose coordinates ψ(q) (task or pose coordinates of its end, ψ(0) the
reference's) must reach ψ* starts from q = M⁻¹δ − ½ M⁻¹ H(M⁻¹δ, M⁻¹δ), δ = ψ* − ψ(0),
M = ∂ψ/∂q and H = ∂²ψ/∂q² at q = 0; its miss is then of order three in δ, where the
linear step's is of order two, which saves one of Newton's iterations near the
reference. ½ M⁻¹ H is kept packed over the pairs a ≤ b of joints (a pair a ≠ b standing
for (a, b) and (b, a)): :func:`packed_curvature` builds it once per design, and
:func:`second_order_step` applies it pose by pose.
"""

from __future__ import annotations

import numpy as np

from .compiled import inlined

__all__ = ["packed_curvature", "second_order_step"]


def packed_curvature(inverse: np.ndarray, H: np.ndarray) -> np.ndarray:
    """½ M⁻¹ H (M⁻¹ n×n, H (n, n, n) with H[k, a, b] = ∂²ψ_k/∂q_a∂q_b, symmetric in
    a, b) over the pairs a ≤ b: shape (n(n+1)/2, n)."""
    n = len(inverse)
    half = 0.5 * np.einsum("kj,jab->abk", inverse, H)
    return np.array(
        [half[a, b] + (half[b, a] if a != b else 0.0) for a in range(n) for b in range(a, n)]
    )


@inlined
def second_order_step(inverse, curvature, delta, n, linear, out):  # pragma: no cover
    """out[:n] = the first step to ``delta`` (module docstring), from M⁻¹ ``inverse``
    and the :func:`packed_curvature`; ``linear`` (n) is scratch space. The second-order
    term is kept only where it is under half the linear step: far from the reference
    the expansion does not hold, and Newton starts from the linear step."""
    size, bend = 0.0, 0.0
    for k in range(n):
        value = 0.0
        for c in range(n):
            value += inverse[k, c] * delta[c]
        linear[k] = value
        size += value * value
        out[k] = 0.0
    pair = 0
    for a in range(n):
        for b in range(a, n):
            product = linear[a] * linear[b]
            for k in range(n):
                out[k] += curvature[pair, k] * product
            pair += 1
    for k in range(n):
        bend += out[k] * out[k]
    keep = 1.0 if bend <= 0.25 * size else 0.0
    for k in range(n):
        out[k] = linear[k] - keep * out[k]
