"""The matrix-structural-analysis route for chain designs (:mod:`pkmkit.msa.route`)."""

from .route import msa_stiffness

__all__ = ["msa_stiffness"]
