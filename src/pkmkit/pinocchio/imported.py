"""Imported Extended-URDF machines on Pinocchio: closing the loops, closed-loop FK and
Jacobian, and the stiffness by the virtual-joint method on the closed tree.

The closures of the sidecar are residuals of the tree's configuration: for a 3-D
closure the gap between the two frames' origins, for a 6-D one also the rotation vector
between them (world axes). Newton's method on the passive joints (actuated joints held,
virtual joints at 0) closes them, from the neutral configuration. With the loops
closed, the joint velocities that keep them closed form the null space of the closure
Jacobian; in the coordinates of the spring joints (actuated, and virtual with flexible
links) the platform twist is t = J_s θ̇_s, and the virtual-joint method gives
C = J_s diag(1/k) J_sᵀ: the springs carry the wrench through the closed mechanism, the
passive joints carry none. K = C⁻¹ where C has full rank.
"""

from __future__ import annotations

import numpy as np
import pinocchio as pin
import yaml

from ..core.validate import check_stiffness
from ..design.imported import ImportedDesign
from ..errors import (
    FreeMotion,
    InvalidDesign,
    InvalidParameter,
    ModelFileError,
    SingularConfiguration,
    UnreachablePose,
)
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_condition,
    closure_null_space,
    condition_2norm,
    symmetric,
)
from ..spatial.pose import BOOK_FROM_PINOCCHIO, Pose, rotation_log
from ..spatial.twists import describe_twist
from ..statics.result import StiffnessResult
from .models import PRISMATIC_JOINTS, REVOLUTE_JOINTS, build_model, read_model_file
from .sidecar import parse_sidecar, plain_yaml

__all__ = ["CLOSURE_RESIDUAL", "ImportedMachine"]

CLOSURE_RESIDUAL = 1e-12
"""Largest accepted closure error (m and rad)."""


def _closure_pairs(model: pin.Model, text: str, source: str):
    """(frame A, frame B, kind) of every closure: the sidecar's ``closed_loop``, or the
    URDF's ``closedloop<N>_A`` / ``closedloop<N>_B`` frames."""
    data = plain_yaml(text, source)
    if data is None:  # an empty sidecar
        data = {}
    if not isinstance(data, dict):
        raise ModelFileError(
            source, f"the loop-closure sidecar must be a YAML mapping, not a {type(data).__name__}"
        )
    if "closed_loop" in data:
        sidecar = parse_sidecar(text, source)
        return list(zip(*zip(*sidecar.closed_loop), sidecar.types)), sidecar
    names = [f.name for f in model.frames]
    pairs = []
    for name in sorted(n for n in names if n.startswith("closedloop") and n.endswith("_A")):
        other = name[:-2] + "_B"
        if other not in names:
            raise ModelFileError(source, f"frame '{name}' has no '{other}'")
        pairs.append((name, other))
    given = data.get("type", [])
    if not isinstance(given, list):
        raise ModelFileError(source, f"'type' must be a list (3d or 6d per closure), not {given!r}")
    kinds = [str(t).lower() for t in given]
    if len(kinds) != len(pairs) or set(kinds) - {"3d", "6d"}:
        raise ModelFileError(source, f"'type' must give 3d or 6d for each of {len(pairs)} closures")
    filled = dict(data, closed_loop=[list(p) for p in pairs], type=kinds)
    sidecar = parse_sidecar(yaml.safe_dump(filled), source)
    return [(a, b, k) for (a, b), k in zip(pairs, kinds)], sidecar


class ImportedMachine:
    """An Extended-URDF model with its closures, closed from the neutral configuration."""

    def __init__(self, design: ImportedDesign, limit: float = DEFAULT_CONDITION_LIMIT) -> None:
        self.design, self.limit = design, limit
        self.model = build_model(read_model_file(design.urdf), design.urdf)
        self.data = self.model.createData()
        model = self.model
        for j in range(1, model.njoints):
            kind = model.joints[j].shortname()
            if kind not in REVOLUTE_JOINTS | PRISMATIC_JOINTS:
                raise ModelFileError(
                    design.urdf, f"joint '{model.names[j]}' is {kind}: 1-dof joints only"
                )
        pairs, sidecar = _closure_pairs(
            model, read_model_file(design.sidecar, 1_000_000), design.sidecar
        )
        for a, b, _ in pairs:
            for frame in (a, b):
                if not model.existFrame(frame):
                    raise ModelFileError(
                        design.sidecar, f"closure frame '{frame}' is not in the model"
                    )
        self.closures = [(model.getFrameId(a), model.getFrameId(b), kind) for a, b, kind in pairs]
        index = {model.names[j]: model.joints[j].idx_v for j in range(1, model.njoints)}
        for name in (*sidecar.motors, *sidecar.virtual):
            if name not in index:
                raise ModelFileError(design.sidecar, f"joint '{name}' is not in the model")
        self.actuated = [index[n] for n in sidecar.motors]
        self.virtual = [index[n] for n in sidecar.virtual]
        self.motor_names, self.virtual_names = list(sidecar.motors), list(sidecar.virtual)
        self.own_stiffness = dict(design.joint_stiffness)
        for name in self.own_stiffness:
            if name not in (*sidecar.motors, *sidecar.virtual):
                raise ModelFileError(
                    design.urdf,
                    f"[stiffness.joints] names '{name}', not an actuated or virtual joint",
                )
        self.passive = [i for i in range(model.nv) if i not in self.actuated + self.virtual]
        if not design.platform_frame or not model.existFrame(design.platform_frame):
            raise InvalidDesign(
                "platform_frame",
                design.platform_frame,
                "not a frame of the model (give --platform or <model>.pkmkit.toml)",
                design.urdf,
            )
        self.platform = model.getFrameId(design.platform_frame)
        if model.frames[self.platform].parentJoint == 0:
            raise InvalidDesign(
                "platform_frame",
                design.platform_frame,
                "is fixed to the base (no joint moves it): name the moving platform's frame",
                design.urdf,
            )
        self.neutral = pin.neutral(model)

    def residual(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The stacked closure errors and their Jacobian (rows × nv) at ``q``."""
        model, data = self.model, self.data
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        errors, rows = [], []
        for a, b, kind in self.closures:
            Ja = pin.getFrameJacobian(model, data, a, pin.LOCAL_WORLD_ALIGNED)
            Jb = pin.getFrameJacobian(model, data, b, pin.LOCAL_WORLD_ALIGNED)
            errors.append(data.oMf[b].translation - data.oMf[a].translation)
            rows.append(Jb[:3] - Ja[:3])
            if kind == "6d":
                errors.append(rotation_log(data.oMf[b].rotation @ data.oMf[a].rotation.T))
                rows.append(Jb[3:] - Ja[3:])
        return np.concatenate(errors), np.vstack(rows)

    def close(self, q: np.ndarray) -> np.ndarray:
        """Close the loops from ``q`` by Newton on the passive joints.

        Raises:
            UnreachablePose: if the closure error does not fall to 1e-12.
        """
        q = np.array(q, dtype=float)
        residual = np.inf
        for _ in range(50):
            error, G = self.residual(q)
            residual = float(np.abs(error).max()) if error.size else 0.0
            if residual <= CLOSURE_RESIDUAL:
                return q
            step, *_ = np.linalg.lstsq(G[:, self.passive], -error, rcond=None)
            q[self.passive] += step
        raise UnreachablePose(
            self.design.name, "closure residual", residual, "the loops do not close"
        )

    def configuration(self, actuated: np.ndarray) -> np.ndarray:
        """The closed configuration with the actuated joints at ``actuated`` (the model's
        units), the passive joints found by Newton from the neutral configuration."""
        actuated = np.asarray(actuated, dtype=float).ravel()
        if actuated.size != len(self.actuated) or not np.all(np.isfinite(actuated)):
            raise InvalidParameter(
                "joints", actuated.tolist(), f"need {len(self.actuated)} finite values"
            )
        q = self.neutral.copy()
        q[self.actuated] = actuated
        return self.close(q)

    def actuated_in_model_units(self, values) -> np.ndarray:
        """Actuated joint values as users give them (m for slides, degrees for revolutes)
        in the model's units (m, rad).

        Raises:
            InvalidParameter: for a wrong count or a value that is not finite.
        """
        try:
            values = np.asarray(values, dtype=float).ravel()
        except (TypeError, ValueError) as err:
            raise InvalidParameter("joints", values, "must be numbers") from err
        if values.size != len(self.actuated) or not np.all(np.isfinite(values)):
            raise InvalidParameter(
                "joints", values.tolist(), f"need {len(self.actuated)} finite values"
            )
        kinds = {j.idx_v: j.shortname() for j in self.model.joints[1:]}
        return np.array(
            [
                v if kinds[i] in PRISMATIC_JOINTS else np.radians(v)
                for i, v in zip(self.actuated, values)
            ]
        )

    def forward(self, actuated: np.ndarray) -> tuple[Pose, float]:
        """Closed-loop FK: the platform pose for actuated joint values (the model's units),
        and the closure residual."""
        q = self.configuration(actuated)
        error, _ = self.residual(q)
        placement = self.data.oMf[self.platform]
        return Pose(placement.translation.copy(), placement.rotation.copy()), float(
            np.abs(error).max()
        )

    def input_jacobian(self, inputs: list[int], q: np.ndarray | None = None) -> np.ndarray:
        """The platform twist (book order, world axes) per rate of the joints ``inputs``,
        the loops kept closed and the joints that are neither inputs nor passive locked."""
        q = self.close(self.neutral) if q is None else q
        _, G = self.residual(q)  # also leaves the joint Jacobians and placements at q
        columns = np.array(inputs + self.passive)
        null = closure_null_space(G[:, columns], len(inputs), self.limit)
        part = null[: len(inputs)]
        frame = pin.getFrameJacobian(self.model, self.data, self.platform, pin.LOCAL_WORLD_ALIGNED)
        twists = frame[BOOK_FROM_PINOCCHIO][:, columns] @ null
        condition = condition_2norm(part)
        if not condition <= self.limit:  # the loops move with every input held
            free = twists @ np.linalg.svd(part)[2][-1]
            centre = self.data.oMf[self.platform].translation.copy()
            free[3:] -= np.cross(free[:3], centre)
            if not np.linalg.norm(free) > 1e-9 * max(float(np.abs(twists).max()), 1e-300):
                # joints of the loops move and the platform does not: a leg's singularity
                raise SingularConfiguration("inputs of the closed loops", condition, self.limit)
            raise FreeMotion(
                "inputs of the closed loops",
                condition,
                self.limit,
                free,
                describe_twist(free, centre),
            )
        return np.linalg.solve(part.T, twists.T).T

    def _spring_network(self, springs: list[int], k: np.ndarray, q: np.ndarray):
        """K (None where C has not full rank), C and the condition of the springs' map,
        by the springs' energy on the closed loops' motions: with N a basis of the joint
        rates that keep every loop closed (spring and passive joints; the others held),
        S its spring rows and T the platform twists, K_y = Sᵀ diag(k) S and
        C = T K_y⁻¹ Tᵀ. Without redundant closures S is square and this is
        C = J_s diag(1/k) J_sᵀ; with them (an overconstrained machine) the springs are
        not independent coordinates, and only this form holds."""
        _, G = self.residual(q)
        columns = np.array(springs + self.passive)
        _, singular, vt = np.linalg.svd(G[:, columns])
        rank = int(np.sum(singular > singular[0] * 1e-12)) if singular.size else 0
        N = vt[rank:].T
        S = N[: len(springs)]
        frame = pin.getFrameJacobian(self.model, self.data, self.platform, pin.LOCAL_WORLD_ALIGNED)
        T = frame[BOOK_FROM_PINOCCHIO][:, columns] @ N
        K_y = (S.T * k) @ S
        scale = 1.0 / np.sqrt(np.abs(np.diag(K_y)))
        check_condition(
            "springs on the closed loops' motions",
            condition_2norm(scale[:, None] * K_y * scale[None, :]),
            self.limit**2,
        )
        C = symmetric(T @ np.linalg.solve(K_y, T.T))
        values = np.linalg.svd(C, compute_uv=False)
        K = symmetric(np.linalg.inv(C)) if values[-1] > values[0] * 1e-12 else None
        square = S.shape[0] == S.shape[1] == 6
        condition = condition_2norm(T @ np.linalg.inv(S)) if square else float("nan")
        return K, C, condition

    def stiffness(
        self, pose=None, k_link: float | None = None, joints: np.ndarray | None = None
    ) -> StiffnessResult:
        """Stiffness where the loops close from the neutral configuration, or with the
        actuated joints at ``joints`` (the model's units). ``pose`` must be None: an
        imported model is driven by its joints."""
        if pose is not None:
            raise InvalidParameter(
                "pose",
                pose,
                "an imported model is evaluated at its closed neutral configuration or at "
                "given actuated joint values (--joints)",
            )
        k_link = check_stiffness("k_link", k_link, allow_none=True)
        q = self.close(self.neutral) if joints is None else self.configuration(joints)
        springs, stiffnesses = [], []
        for index, name in zip(self.actuated, self.motor_names):
            value = self.own_stiffness.get(name, self.design.k_act)
            if value is None:
                raise InvalidParameter(
                    "k_act",
                    None,
                    f"{self.design.urdf}: the model gives no stiffness for its actuated joint "
                    f"'{name}': pass --k-act, or give [stiffness] k_act in its .pkmkit.toml",
                )
            springs.append(index)
            stiffnesses.append(value)
        for index, name in zip(self.virtual, self.virtual_names):
            value = self.own_stiffness.get(name, k_link)
            if value is not None:  # else rigid
                springs.append(index)
                stiffnesses.append(value)
        K, C, condition = self._spring_network(springs, np.array(stiffnesses, dtype=float), q)
        placement = self.data.oMf[self.platform]
        pose = Pose(placement.translation.copy(), placement.rotation.copy())
        name, task = self.design.name, pose.xyz_rpy()
        return StiffnessResult(name, "pinocchio", pose, task, k_link, K, C, condition, 1.0)
