"""Element matrices of matrix structural analysis, written from the textbook formulas and
not from the virtual-joint code: the 12×12 stiffness of a straight 3-D beam element
(Euler–Bernoulli, or Timoshenko through the shear parameter Φ = 12 EI / (κ G A L²);
Przemieniecki, *Theory of Matrix Structural Analysis*, 1968, §5).

Node displacements are [θ; δ] (book order: rotation, then translation), in the local
axes x (along the beam, start → end), y, z (principal axes of the section).
"""

from __future__ import annotations

import numpy as np

__all__ = ["beam_element_mass", "beam_element_stiffness"]


def beam_element_stiffness(
    length: float,
    EA: float,
    GJ: float,
    EIy: float,
    EIz: float,
    shear_y: float = 0.0,
    shear_z: float = 0.0,
) -> np.ndarray:
    """K (12×12) of a beam element, node order start then end, each [θx θy θz δx δy δz].

    ``shear_y`` and ``shear_z`` are Φ for bending in the x-y plane (deflection along y,
    rotation about z) and the x-z plane; 0 for Euler–Bernoulli.
    """
    L = length
    K = np.zeros((12, 12))
    # local index of each degree of freedom: node n (0 start, 1 end), θ then δ
    th = {(n, a): 6 * n + a for n in (0, 1) for a in range(3)}
    de = {(n, a): 6 * n + 3 + a for n in (0, 1) for a in range(3)}

    def put(i: int, j: int, value: float) -> None:
        K[i, j] += value
        if i != j:
            K[j, i] += value

    for n, m, sign in ((0, 0, 1.0), (1, 1, 1.0), (0, 1, -1.0)):
        put(de[n, 0], de[m, 0], sign * EA / L)  # axial
        put(th[n, 0], th[m, 0], sign * GJ / L)  # torsion
    a = EIz / ((1.0 + shear_y) * L**3)  # bending in x-y: δy with θz
    put(de[0, 1], de[0, 1], 12 * a)
    put(de[1, 1], de[1, 1], 12 * a)
    put(de[0, 1], de[1, 1], -12 * a)
    put(de[0, 1], th[0, 2], 6 * a * L)
    put(de[0, 1], th[1, 2], 6 * a * L)
    put(de[1, 1], th[0, 2], -6 * a * L)
    put(de[1, 1], th[1, 2], -6 * a * L)
    put(th[0, 2], th[0, 2], (4 + shear_y) * a * L**2)
    put(th[1, 2], th[1, 2], (4 + shear_y) * a * L**2)
    put(th[0, 2], th[1, 2], (2 - shear_y) * a * L**2)
    b = EIy / ((1.0 + shear_z) * L**3)  # bending in x-z: δz with θy (opposite sense)
    put(de[0, 2], de[0, 2], 12 * b)
    put(de[1, 2], de[1, 2], 12 * b)
    put(de[0, 2], de[1, 2], -12 * b)
    put(de[0, 2], th[0, 1], -6 * b * L)
    put(de[0, 2], th[1, 1], -6 * b * L)
    put(de[1, 2], th[0, 1], 6 * b * L)
    put(de[1, 2], th[1, 1], 6 * b * L)
    put(th[0, 1], th[0, 1], (4 + shear_z) * b * L**2)
    put(th[1, 1], th[1, 1], (4 + shear_z) * b * L**2)
    put(th[0, 1], th[1, 1], (2 - shear_z) * b * L**2)
    return K


def beam_element_mass(length: float, rho_A: float, rho_Ip: float) -> np.ndarray:
    """The consistent mass matrix M (12×12) of a beam element, in the node order and
    local axes of :func:`beam_element_stiffness`: the cubic bending shapes and linear
    axial and torsional shapes (Przemieniecki, §11), without the sections' rotary
    inertia in bending.

    Args:
        length: L (m).
        rho_A: Mass per length ρA (kg/m).
        rho_Ip: Polar mass moment per length ρ(Iy + Iz) (kg·m).
    """
    L = length
    M = np.zeros((12, 12))
    th = {(n, a): 6 * n + a for n in (0, 1) for a in range(3)}
    de = {(n, a): 6 * n + 3 + a for n in (0, 1) for a in range(3)}
    for n, m, value in ((0, 0, 2.0), (1, 1, 2.0), (0, 1, 1.0), (1, 0, 1.0)):
        M[de[n, 0], de[m, 0]] = rho_A * L * value / 6  # axial
        M[th[n, 0], th[m, 0]] = rho_Ip * L * value / 6  # torsion
    c = rho_A * L / 420
    shapes = np.array(
        [
            [156, 22 * L, 54, -13 * L],
            [22 * L, 4 * L**2, 13 * L, -3 * L**2],
            [54, 13 * L, 156, -22 * L],
            [-13 * L, -3 * L**2, -22 * L, 4 * L**2],
        ]
    )
    for plane, sign in (
        ((de[0, 1], th[0, 2], de[1, 1], th[1, 2]), 1.0),
        ((de[0, 2], th[0, 1], de[1, 2], th[1, 1]), -1.0),
    ):
        flip = np.array([1.0, sign, 1.0, sign])  # x-z: θy = −dw/dx
        M[np.ix_(plane, plane)] = c * shapes * np.outer(flip, flip)
    return M
