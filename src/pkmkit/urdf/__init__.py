"""Model files of a design: URDF chains of every leg, the assembled tree and its
loop-closure sidecar, under one naming scheme (:mod:`pkmkit.urdf.names`)."""

from .assembly import (
    assembled_model,
    assembled_urdf,
    loop_closure_sidecar,
    model_files,
    write_models,
)
from .legs import leg_urdf, passive_leg_urdf
from .names import leg_joint_names, passive_joint_name, passive_joint_names

__all__ = [
    "assembled_model",
    "assembled_urdf",
    "leg_joint_names",
    "leg_urdf",
    "loop_closure_sidecar",
    "model_files",
    "passive_joint_name",
    "passive_joint_names",
    "passive_leg_urdf",
    "write_models",
]
