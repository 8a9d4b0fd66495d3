"""Numerical helpers shared by every route: condition numbers, singularity checks, safe
inverses (linalg) and compiled eigenvalues of stacked 3×3 blocks (eigen3)."""
