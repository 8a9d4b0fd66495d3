"""Shared fixtures: the reference machines and a set of test poses."""

from __future__ import annotations

import os

import pytest
from hypothesis import HealthCheck, settings

from helpers.machines import (
    MACHINES,
    PASSIVE_MACHINES,
    POSES_XYZ_RPY_DEG,
    SIX_DOF_MACHINES,
    TASK_OFFSETS,
    make_pose,
)
from pkmkit import Pose, load_design

# Property tests: deterministic draws in CI, random ones on a developer's machine.
settings.register_profile(
    "ci", derandomize=True, deadline=None, suppress_health_check=[HealthCheck.too_slow]
)
settings.register_profile("dev", deadline=None, suppress_health_check=[HealthCheck.too_slow])
settings.load_profile("ci" if os.environ.get("CI") else "dev")


@pytest.fixture(params=SIX_DOF_MACHINES)
def design6(request):
    return load_design(request.param)


@pytest.fixture(params=list(POSES_XYZ_RPY_DEG), ids=list(POSES_XYZ_RPY_DEG))
def pose(request) -> Pose:
    return make_pose(POSES_XYZ_RPY_DEG[request.param])


@pytest.fixture(params=MACHINES)
def design(request):
    return load_design(request.param)


@pytest.fixture(params=PASSIVE_MACHINES)
def design_n(request):
    return load_design(request.param)


@pytest.fixture(params=list(TASK_OFFSETS), ids=list(TASK_OFFSETS))
def task_offsets(request) -> dict[str, float]:
    return TASK_OFFSETS[request.param]
