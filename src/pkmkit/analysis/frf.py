"""The tool-point frequency response (receptance) of a machine from its modes.

With the modes y_k (unit modal mass) of frequency ω_k and modal damping ratio ζ, the
platform's receptance at its centre (book order [θ; δ] per [m; f]) is

    H(ω) = Σ_k φ_k φ_kᵀ / (ω_k² − ω² + 2 i ζ ω_k ω) + R,   R = C − Σ_k φ_k φ_kᵀ / ω_k²,

φ_k the platform's part of mode k and C the machine's static compliance there. The
residual R holds the static flexibility of what the modes leave out (massless
directions), so that H(0) = C exactly. At a tool point r (world axes, from the centre), a
force f moves the point by δ + θ × r under the wrench [r × f; f]: the translational
receptance is S H Sᵀ with S = [−[r]×, 1] (3×6). Its smallest dynamic stiffness in a
direction is min over ω of 1/|H_ii(ω)|.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..spatial.pose import skew

__all__ = ["FrequencyResponse", "platform_receptance", "tool_participation", "tool_receptance"]

AXES = ("x", "y", "z")


def platform_receptance(
    frequencies_hz: np.ndarray,
    shapes: np.ndarray,
    compliance: np.ndarray,
    at_hz: np.ndarray,
    damping: float | np.ndarray,
) -> np.ndarray:
    """H (N, 6, 6), complex, of the platform at its centre at the frequencies ``at_hz``
    (module docstring): ``shapes`` (6 × n) the platform's part of each mode,
    ``compliance`` C (6×6), ``damping`` ζ for every mode or one per mode."""
    omega_k = 2 * np.pi * np.asarray(frequencies_hz, dtype=float)
    zeta = np.broadcast_to(np.asarray(damping, dtype=float), omega_k.shape)
    outer = np.einsum("ik,jk->kij", shapes, shapes)  # φ_k φ_kᵀ
    residual = compliance - np.einsum("kij,k->ij", outer, 1 / omega_k**2)
    omega = 2 * np.pi * np.asarray(at_hz, dtype=float)[:, None]
    factor = 1.0 / (omega_k**2 - omega**2 + 2j * zeta * omega_k * omega)  # (N, n)
    return np.einsum("nk,kij->nij", factor, outer) + residual


def tool_receptance(H: np.ndarray, r_world: np.ndarray) -> np.ndarray:
    """The tool's translational receptance (N, 3, 3; m/N) from the platform's H at its
    centre, for the tool point ``r_world`` (m, world axes, from the centre)."""
    S = np.hstack([-skew(np.asarray(r_world, dtype=float)), np.eye(3)])
    return S @ H @ S.T


def tool_participation(
    frequencies_hz: np.ndarray, shapes: np.ndarray, compliance: np.ndarray, r_world: np.ndarray
) -> np.ndarray:
    """Each mode's share of the tool's static compliance in x, y and z (n, 3): with
    u_k = S φ_k the tool's translation in mode k (S of :func:`tool_receptance`), mode k
    contributes u_k,i² / ω_k² to the static receptance H_ii(0) = (S C Sᵀ)_ii; its
    resonant peak is that times 1/(2ζ). A share above a few percent makes the mode
    one that dominates direction i."""
    S = np.hstack([-skew(np.asarray(r_world, dtype=float)), np.eye(3)])
    u = S @ np.asarray(shapes, dtype=float)  # (3, n)
    omega = 2 * np.pi * np.asarray(frequencies_hz, dtype=float)
    static = np.diag(S @ np.asarray(compliance, dtype=float) @ S.T)
    scale = np.where(static > 0, static, np.inf)
    return (u**2 / omega**2).T / scale


@dataclass(frozen=True, eq=False)
class FrequencyResponse:
    """The tool's receptance over a band.

    Attributes:
        mechanism: Design name.
        frequencies_hz: The band's frequencies (N,).
        H: Receptance (N, 3, 3), complex, m/N: row the displacement, column the force
            (x y z, world axes), both at the tool point.
        mode_frequencies_hz: The modes used, for marking them.
        damping: The modal damping ratio of each mode.
        model: The modes' model (``structure`` or ``platform``).
    """

    mechanism: str
    frequencies_hz: np.ndarray
    H: np.ndarray
    mode_frequencies_hz: np.ndarray
    damping: np.ndarray
    model: str

    @property
    def damping_text(self) -> str:
        """The damping in words: one ratio, or the range over the modes."""
        low, high = float(np.min(self.damping)), float(np.max(self.damping))
        return f"ζ = {low:g}" if low == high else f"ζ = {low:g} … {high:g} (per mode)"

    def minimum_dynamic_stiffness(self) -> dict[str, tuple[float, float]]:
        """For each direction, min over the band of 1/|H_ii| (N/m) and where (Hz)."""
        out = {}
        for i, axis in enumerate(AXES):
            stiffness = 1.0 / np.abs(self.H[:, i, i])
            k = int(np.argmin(stiffness))
            out[axis] = (float(stiffness[k]), float(self.frequencies_hz[k]))
        return out

    def at_edge(self, frequency_hz: float) -> bool:
        """True when ``frequency_hz`` is the band's lowest or highest frequency: a
        minimum found there may lie outside the band."""
        return frequency_hz in (float(self.frequencies_hz[0]), float(self.frequencies_hz[-1]))

    def lowest_dynamic_stiffness(self) -> float:
        """The smallest of :meth:`minimum_dynamic_stiffness` over x, y and z (N/m)."""
        return min(value for value, _ in self.minimum_dynamic_stiffness().values())

    def csv_text(self) -> str:
        """One row per frequency: ``frequency_hz`` then ``H_<i><j>_re`` and ``_im``."""
        names = [f"H_{a}{b}_{part}" for a in AXES for b in AXES for part in ("re", "im")]
        lines = [",".join(["frequency_hz", *names])]
        for f, block in zip(self.frequencies_hz, self.H):
            values = [v for z in block.ravel() for v in (z.real, z.imag)]
            lines.append(",".join(repr(float(x)) for x in (f, *values)))
        return "\n".join(lines) + "\n"
