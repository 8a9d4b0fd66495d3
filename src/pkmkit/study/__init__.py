"""Design studies: parameter sweeps and optimisation of a base design, on Dask.

A study (TOML, :func:`load_study`) varies keys of a base design, samples them
(:func:`sample_parameters`), evaluates every design over its workspace
(:func:`evaluate_design`) and tabulates engineering indices (:func:`run_sweep`), or
searches for the best design under constraints with CMA-ES (:func:`run_optimise`). The
evaluations run as Dask tasks, on a local cluster or an existing one.
"""

from .evaluate import evaluate_chunk, evaluate_design
from .optimise import OptimiseResult, run_optimise
from .sampling import sample_parameters
from .spec import Study, load_study
from .sweep import SweepResult, read_results, run_sweep

__all__ = [
    "OptimiseResult",
    "Study",
    "SweepResult",
    "evaluate_chunk",
    "evaluate_design",
    "load_study",
    "read_results",
    "run_optimise",
    "run_sweep",
    "sample_parameters",
]
