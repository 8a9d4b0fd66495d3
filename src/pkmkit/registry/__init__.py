"""The registry of routes: for a design and a method, the route that evaluates it.

Every command, map, study, deflection and modal analysis asks :func:`route` for a
:class:`Route` and calls it; no other module asks which kind a design is. A route has a
single-pose entry point (:meth:`Route.stiffness`), a batched one (:meth:`Route.batches`),
the platform pose of task coordinates, and the design's reference pose.

The routes of each kind of design (``method``):

========== ====================================== =====================================
kind       routes                                 ``"auto"``
========== ====================================== =====================================
rus        analytic, pinocchio                    analytic (the book's closed forms)
chain      screw, msa, pinocchio                  screw (product of exponentials)
arm        pinocchio                              pinocchio
imported   pinocchio                              pinocchio
========== ====================================== =====================================
"""

from .lookup import (
    batch_stiffness,
    iter_batches,
    platform_pose,
    reference_task,
    route,
    routes_of,
    stiffness,
)
from .route import METHODS, Method, Route, RouteName

__all__ = [
    "METHODS",
    "Method",
    "Route",
    "RouteName",
    "batch_stiffness",
    "iter_batches",
    "platform_pose",
    "reference_task",
    "route",
    "routes_of",
    "stiffness",
]
