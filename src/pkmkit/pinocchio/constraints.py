"""The constraint route: the closed-loop platform Jacobian from Pinocchio's constraints.

The assembled machine is one kinematic tree (the platform hangs on the first leg) plus
the loop closures of its sidecar, each a Pinocchio ``RigidConstraintModel``. With the
virtual joints locked, the joint velocities that respect every closure form the null
space of the stacked constraint Jacobian; expressing it in the actuated coordinates
gives the platform twist per actuated rate, t = J_c θ̇: J_c = (B⁻¹A)⁻¹ for a 6-leg
machine and J_{n+1} (A J_{n+1})⁻¹ B with a passive leg. No formula of the book is used.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pinocchio as pin

from ..core.validate import check_path
from ..design.rus import RusDesign
from ..errors import ModelFileError
from ..numerics.linalg import (
    DEFAULT_CONDITION_LIMIT,
    check_condition,
    closure_null_space,
    condition_2norm,
)
from ..spatial.pose import BOOK_FROM_PINOCCHIO, PoseInput
from ..urdf.assembly import assembled_model
from ..urdf.chains import chain_link_name, declared_bodies
from ..urdf.names import PLATFORM_FRAME, assembled_files, chain_joint_name
from .chains import PinocchioChains
from .legs import CLOSURE_TOLERANCE, LegSolution, PinocchioMachine
from .models import build_model, read_model_file
from .second_parser import compare_parsers
from .sidecar import Sidecar, check_sidecar, joint_velocity_indices, load_sidecar, parse_sidecar

__all__ = ["ConstraintMachine", "declared_mass_model"]

_KINDS = {"3d": pin.ContactType.CONTACT_3D, "6d": pin.ContactType.CONTACT_6D}


class ConstraintMachine:
    """The assembled model of a design with its loop-closure constraints."""

    def __init__(
        self,
        design: RusDesign,
        urdf: str | None = None,
        sidecar: Sidecar | None = None,
        source: str | None = None,
        limit: float = DEFAULT_CONDITION_LIMIT,
    ) -> None:
        urdf_name, sidecar_name = assembled_files(design)
        source = source or urdf_name
        self.design = design
        self.limit = limit
        self.source = source
        written_urdf, written_sidecar = assembled_model(design)
        self.model = build_model(urdf or written_urdf, source)
        self.data = self.model.createData()
        self.sidecar = sidecar or parse_sidecar(written_sidecar, sidecar_name)
        check_sidecar(self.model, self.sidecar, source)
        self.constraints = []
        for (first, second), kind in zip(self.sidecar.closed_loop, self.sidecar.types):
            frame_a = self.model.frames[self.model.getFrameId(first)]
            frame_b = self.model.frames[self.model.getFrameId(second)]
            self.constraints.append(
                pin.RigidConstraintModel(
                    _KINDS[kind],
                    self.model,
                    frame_a.parentJoint,
                    frame_a.placement,
                    frame_b.parentJoint,
                    frame_b.placement,
                    pin.LOCAL,
                )
            )
        self.constraint_data = [c.createData() for c in self.constraints]
        self.platform_frame = self.model.getFrameId(PLATFORM_FRAME)
        self.actuated = joint_velocity_indices(self.model, list(self.sidecar.motors))
        locked = set(joint_velocity_indices(self.model, list(self.sidecar.virtual)).tolist())
        self.free = np.array(
            [i for i in range(self.model.nv) if i not in locked and i not in set(self.actuated)]
        )

    @classmethod
    def from_folder(cls, design: RusDesign, folder: str | Path) -> ConstraintMachine:
        """Load ``folder/<name>.urdf`` and its sidecar ``folder/<name>.yaml``; the URDF is
        read by Pinocchio and by yourdfpy, which must agree."""
        folder = check_path("folder", folder)
        urdf_name, sidecar_name = assembled_files(design)
        urdf_path = Path(folder) / urdf_name
        sidecar = load_sidecar(Path(folder) / sidecar_name)
        text = read_model_file(urdf_path)
        machine = cls(design, text, sidecar, source=str(urdf_path))
        compare_parsers(machine.model, text, str(urdf_path))
        return machine

    def configuration(
        self,
        solutions: dict[int, LegSolution],
        legs: PinocchioMachine,
        passive_q: np.ndarray | None = None,
    ) -> np.ndarray:
        """Assembled joint values from chains closed one by one (matched by joint name)."""
        q = np.zeros(self.model.nq)
        chains = [(leg.model, solutions[leg.number].q) for leg in legs.legs]
        if passive_q is not None:
            passive = legs.passive.model
            q_model = np.zeros(passive.model.nq)
            q_model[passive.joints] = passive_q
            chains.append((passive.model, q_model))
        for model, values in chains:
            for joint_id in range(1, model.njoints):
                name = model.names[joint_id]
                if self.model.existJointName(name):
                    index = self.model.joints[self.model.getJointId(name)].idx_q
                    q[index] = values[model.joints[joint_id].idx_q]
        return q

    def residual(self, q: np.ndarray) -> float:
        """Largest closure error at ``q`` (m for 3-D closures, m and rad for 6-D)."""
        pin.forwardKinematics(self.model, self.data, q)
        pin.updateFramePlacements(self.model, self.data)
        worst = 0.0
        for (first, second), kind in zip(self.sidecar.closed_loop, self.sidecar.types):
            a = self.data.oMf[self.model.getFrameId(first)]
            b = self.data.oMf[self.model.getFrameId(second)]
            error = pin.log6(a.actInv(b)).vector if kind == "6d" else a.translation - b.translation
            worst = max(worst, float(np.linalg.norm(error)))
        return worst

    def _closed_motions(self, q: np.ndarray):
        """The tree's velocity columns (actuated, then free: virtual joints held), a
        basis of their closed-loop motions (columns), and the platform twists of those
        motions (book order, world axes, at the platform centre)."""
        model, data = self.model, self.data
        pin.forwardKinematics(model, data, q)
        pin.computeJointJacobians(model, data, q)
        pin.updateFramePlacements(model, data)
        rows = []
        for cm, cd in zip(self.constraints, self.constraint_data):
            cm.calc(model, data, cd)  # pin 4.1: required before getConstraintJacobian
            rows.append(pin.getConstraintJacobian(model, data, cm, cd))
        columns = np.concatenate([self.actuated, self.free])
        null = closure_null_space(np.vstack(rows)[:, columns], len(self.actuated), self.limit)
        frame_J = pin.getFrameJacobian(model, data, self.platform_frame, pin.LOCAL_WORLD_ALIGNED)
        return columns, null, frame_J[BOOK_FROM_PINOCCHIO][:, columns] @ null

    def platform_jacobian(self, q: np.ndarray) -> np.ndarray:
        """J_c with t = J_c θ̇ (book order [ω; v], world axes at the platform centre)."""
        _, null, twists = self._closed_motions(q)
        actuated_part = null[: len(self.actuated)]
        check_condition(
            "actuated part of the closure null space", condition_2norm(actuated_part), self.limit
        )
        return np.linalg.solve(actuated_part.T, twists.T).T

    @property
    def mass_model(self) -> pin.Model:
        """The assembled tree with only the declared masses (:func:`declared_mass_model`):
        the written URDF's links also weigh their drawing shapes, which never count."""
        if getattr(self, "_mass_model", None) is None:
            self._mass_model = declared_mass_model(self.model, self.design)
            self._mass_data = self._mass_model.createData()
        return self._mass_model

    def closed_mass_matrix(self, q: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
        """The machine's mass matrix on its closed-loop motions, and those motions'
        platform twists: M_y = Nᵀ M N with M Pinocchio's CRBA of the assembled tree
        with the declared masses (:attr:`mass_model`) and N a basis of the joint
        velocities that keep the loops closed with the virtual joints held; T (6 × dof)
        with t = T y."""
        columns, null, twists = self._closed_motions(q)
        M = pin.crba(self.mass_model, self._mass_data, q)
        M = np.triu(M) + np.triu(M, 1).T  # CRBA fills the upper triangle
        block = M[np.ix_(columns, columns)]
        return null.T @ block @ null, twists

    def named_configuration(self, values: dict[str, float]) -> np.ndarray:
        """Assembled joint values from values by joint name (the others 0)."""
        q = np.zeros(self.model.nq)
        for name, value in values.items():
            if self.model.existJointName(name):
                q[self.model.joints[self.model.getJointId(name)].idx_q] = value
        return q

    def closed_configuration(
        self, pose: PoseInput = None, legs: PinocchioMachine | PinocchioChains | None = None
    ) -> np.ndarray:
        """The assembled tree's joint values with every loop closed on ``pose``: each
        chain closed on its own by the Pinocchio route, then the assembled closures
        checked (``pose`` as in :func:`pkmkit.registry.platform_pose`).

        Raises:
            ModelFileError: if the assembled tree does not close where its legs do.
        """
        if self.design.kind == "chain":
            chains = legs or PinocchioChains(self.design, limit=self.limit)
            platform, _, constraining_q = chains.platform(pose)
            values = {
                chain_joint_name(model.leg.name, joint): value
                for model, (q, _) in zip(chains.legs, chains.close(platform, constraining_q))
                for joint, value in zip(model.leg.joints, q)
            }
            q = self.named_configuration(values)
        else:
            legs = legs or PinocchioMachine(self.design, limit=self.limit)
            platform, _, passive_q = legs.platform(pose)
            solutions = dict(zip((g.number for g in legs.legs), legs.solve(platform)))
            q = self.configuration(solutions, legs, passive_q)
        residual = self.residual(q)
        if residual > CLOSURE_TOLERANCE:
            raise ModelFileError(
                self.source,
                f"the assembled tree does not close where its legs do (residual "
                f"{residual:.3g} > {CLOSURE_TOLERANCE:g}): its closures are not the legs' ones",
            )
        return q

    def closed_loop_jacobian(
        self, pose: PoseInput = None, legs: PinocchioMachine | PinocchioChains | None = None
    ) -> np.ndarray:
        """Close the machine on ``pose`` and return J_c of :meth:`platform_jacobian`."""
        return self.platform_jacobian(self.closed_configuration(pose, legs))


def declared_mass_model(model: pin.Model, design) -> pin.Model:
    """A copy of the assembled ``model`` of ``design`` whose bodies carry only the
    declared masses: the ``[platform_mass]`` on the platform frame, and on a chain
    design's links each beam and each joint's own ``mass`` (see
    :func:`pkmkit.urdf.chains.declared_bodies`); every other body is massless."""
    out = pin.Model(model)
    for j in range(out.njoints):
        out.inertias[j] = pin.Inertia.Zero()

    def add(link: str, mass: float, centre, inertia) -> None:
        frame = out.frames[out.getFrameId(link)]
        body = pin.Inertia(float(mass), np.asarray(centre, float), np.asarray(inertia, float))
        out.inertias[frame.parentJoint] += frame.placement.act(body)

    payload = design.platform_mass
    if payload is not None:
        add(PLATFORM_FRAME, payload.mass, payload.centre, payload.inertia_matrix)
    for leg in design.legs if design.kind == "chain" else ():
        for index, bodies in declared_bodies(leg).items():
            location = np.array(leg.joints[index].location)
            for mass, centre, inertia in bodies:  # link frames: world axes at the joint
                add(chain_link_name(leg, index), mass, np.asarray(centre) - location, inertia)
    return out
