"""The exception hierarchy of pkmkit.

Every error that pkmkit raises on purpose derives from :class:`PkmError`, so that a
caller (and the CLI) can tell a user error from a bug. Each subclass keeps the
offending values as attributes, and its message names them.
"""

from __future__ import annotations

from typing import Any

__all__ = [
    "FreeMotion",
    "InvalidDesign",
    "InvalidParameter",
    "InvalidStudy",
    "JointOutOfRange",
    "ModelFileError",
    "NumericalFailure",
    "OutputError",
    "PathError",
    "PkmError",
    "SingularConfiguration",
    "UnknownMechanism",
    "UnreachablePose",
]


def shown(value: Any) -> str:
    """``value`` as a message shows it: NumPy scalars and arrays as plain numbers and
    lists (``0.15``, never ``np.float64(0.15)``)."""
    return repr(_plain(value))


def _plain(value: Any) -> Any:
    if hasattr(value, "tolist") and not isinstance(value, (str, bytes)):
        return value.tolist()  # a NumPy array or scalar
    if isinstance(value, (list, tuple)):
        return type(value)(_plain(v) for v in value)
    return value


class PkmError(Exception):
    """Base class of every error raised by pkmkit on bad input."""


class _InvalidKey(PkmError):
    """A key of an input file or object is malformed (its subclasses name the kind).

    Attributes:
        key: Dotted path of the offending key (``"legs.branch"``).
        value: The offending value (``None`` when the key is missing).
        reason: What is wrong with it.
        source: File it came from, when known.
    """

    kind = "input"

    def __init__(self, key: str, value: Any, reason: str, source: str | None = None) -> None:
        self.key = key
        self.value = value
        self.reason = reason
        self.source = source
        where = f"{source}: " if source else ""
        super().__init__(f"{where}invalid {self.kind} key '{key}' = {shown(value)}: {reason}")


class InvalidDesign(_InvalidKey):
    """A design file or design object is malformed (``key``, ``value``, ``source``)."""

    kind = "design"


class InvalidStudy(_InvalidKey):
    """A design-study file (:mod:`pkmkit.study`) is malformed (``key``, ``value``,
    ``source``)."""

    kind = "study"


class UnknownMechanism(PkmError):
    """A mechanism name matches neither a bundled design nor a file."""

    def __init__(self, name: str, available: list[str], reason: str | None = None) -> None:
        self.name = name
        self.available = available
        self.reason = reason
        super().__init__(
            reason
            or f"unknown mechanism '{name}': not a design file, and not one of "
            f"{', '.join(available) or '(none)'}"
        )


class InvalidParameter(PkmError, ValueError):
    """A numerical argument (stiffness, pose, tolerance) is out of its domain."""

    def __init__(self, name: str, value: Any, reason: str) -> None:
        self.name = name
        self.value = value
        self.reason = reason
        super().__init__(f"invalid {name} = {shown(value)}: {reason}")


class UnreachablePose(PkmError):
    """A platform pose cannot be reached by some leg.

    Attributes:
        leg: 1-based index (or name) of the leg that fails (``None`` for the passive
            leg).
        quantity: Name of the quantity that shows it (for example ``"H"`` of (6.35)).
        value: Its value.
    """

    def __init__(
        self, leg: int | str | None, quantity: str, value: float, detail: str = ""
    ) -> None:
        self.leg = leg
        self.quantity = quantity
        self.value = value
        if leg is None:
            who = "the passive leg"
        else:
            who = str(leg) if str(leg).startswith("the ") else f"leg {leg}"
        extra = f" ({detail})" if detail else ""
        super().__init__(f"pose unreachable by {who}: {quantity} = {value:.6g}{extra}")


class JointOutOfRange(UnreachablePose):
    """A pose that the legs reach only with a joint outside its range.

    Attributes:
        leg: Name of the leg.
        joint: Name of the joint.
        value: The joint's value there (m, or degrees for a revolute).
        bound: The limit it passes (same unit).
        unit: ``"m"`` or ``"deg"``.
    """

    def __init__(self, leg: str, joint: str, value: float, bound: float, unit: str) -> None:
        sign = ">" if value > bound else "<"
        PkmError.__init__(
            self, f"out of range: {leg} {joint} = {value:.4g} {unit} {sign} {bound:.4g}"
        )
        self.leg, self.joint, self.value, self.bound, self.unit = leg, joint, value, bound, unit
        self.quantity = f"{joint} ({unit})"


class SingularConfiguration(PkmError):
    """A Jacobian is singular, or closer to singular than the threshold allows.

    Attributes:
        matrix: Name of the matrix (``"A"``, ``"B"``, ``"passive columns"``).
        condition_number: Its condition number (``inf`` when exactly singular).
        threshold: The threshold it exceeded.
        leg: 1-based leg index, when the singularity belongs to one leg.
    """

    def __init__(
        self,
        matrix: str,
        condition_number: float,
        threshold: float,
        leg: int | str | None = None,
    ) -> None:
        self.matrix = matrix
        self.condition_number = condition_number
        self.threshold = threshold
        self.leg = leg
        who = f" of leg {leg}" if leg is not None else ""
        super().__init__(
            f"singular configuration: {matrix}{who} has condition number "
            f"{condition_number:.3g} (threshold {threshold:.3g})"
        )


class FreeMotion(SingularConfiguration):
    """The actuated and constraint wrenches do not span the platform's task space at
    this pose: the platform moves with every actuator held (a parallel, or direct,
    singularity; a mechanism where the pose is the design's reference).

    Attributes:
        twist: The free twist [ω; v] (rad, m per unit), v of the world origin, unit
            norm; ``None`` where a compiled route could not name it.
        description: That motion in words (an axis through a point, or a direction).
    """

    def __init__(
        self,
        matrix: str,
        condition_number: float,
        threshold: float,
        twist: Any = None,
        description: str | None = None,
    ) -> None:
        super().__init__(matrix, condition_number, threshold)
        self.twist, self.description = twist, description
        where = f": {description}" if description else ""
        Exception.__init__(
            self,
            f"free motion at this pose{where} ({matrix} has condition number "
            f"{condition_number:.3g}, threshold {threshold:.3g})",
        )


class PathError(PkmError):
    """A problem with a file or folder.

    Attributes:
        path: The file or folder (or ``"<string>"`` for in-memory text).
        reason: What is wrong with it.
    """

    def __init__(self, path: str, reason: str) -> None:
        self.path = path
        self.reason = reason
        super().__init__(f"{path}: {reason}")


class ModelFileError(PathError):
    """A URDF or sidecar file given to pkmkit is malformed, or is not the design's."""


class NumericalFailure(PkmError):
    """A computed result is not finite (it would overflow, or lose all its digits).

    Attributes:
        quantity: What was computed (``"stiffness"``, ``"compliance"``).
        reason: Why it is refused.
    """

    def __init__(self, quantity: str, reason: str) -> None:
        self.quantity = quantity
        self.reason = reason
        super().__init__(f"no trustworthy {quantity}: {reason}")


class OutputError(PathError):
    """An output file or folder cannot be written, or would overwrite a user's file."""
