"""The matrix-structural-analysis route against the virtual-joint method (screw route) on
every bundled chain design, and its beam element against the cantilever."""

from __future__ import annotations

import numpy as np
import pytest

import pkmkit
from helpers.machines import random_reachable_tasks
from pkmkit.design.beam import cantilever_compliance
from pkmkit.errors import SingularConfiguration
from pkmkit.msa import msa_stiffness
from pkmkit.msa.elements import beam_element_stiffness
from pkmkit.registry import stiffness
from pkmkit.screw import screw_stiffness

CHAIN_DESIGNS = [
    "stewart",
    "stewart_beams",
    "rus6_beams",
    "hexaglide",
    "tricept",
    "rus6_chain",
    "rus5p_chain",
    "rus4p_chain",
    "rus3p_chain",
]


def _rel(a, b):
    return np.linalg.norm(a - b) / np.linalg.norm(b)


@pytest.mark.parametrize("k_link", [None, 1e5], ids=["rigid", "flexible"])
@pytest.mark.parametrize("name", CHAIN_DESIGNS)
def test_msa_equals_the_virtual_joint_method(name, k_link):
    """One global assembly with joint constraints (MSA) and the per-leg VJM with exact
    passive elimination give the same C (and K where finite) to 1e-9, at the reference
    and at random reachable poses."""
    design = pkmkit.load_design(name)
    tasks = [pkmkit.platform_pose(design)[1], *random_reachable_tasks(design, 2, seed=5)]
    for task in tasks:
        vjm = screw_stiffness(design, task, k_link)
        msa = msa_stiffness(design, task, k_link)
        assert msa.method == "msa"
        assert _rel(msa.compliance, vjm.compliance) < 1e-9
        assert (msa.stiffness is None) == (vjm.stiffness is None)
        if vjm.stiffness is not None:
            assert _rel(msa.stiffness, vjm.stiffness) < 1e-9


@pytest.mark.parametrize("shear", [0.0, 0.3])
def test_beam_element_fixed_at_one_end_is_the_cantilever(shear):
    """The element's end block inverted (start fixed) is the cantilever compliance, with
    Timoshenko's Φ giving the shear term Φ L³ / 12 EI = L / κGA."""
    L, EA, GJ, EIy, EIz = 0.8, 3e7, 2e4, 5e4, 9e4
    K = beam_element_stiffness(L, EA, GJ, EIy, EIz, shear, 0.5 * shear)
    np.testing.assert_allclose(K, K.T)
    assert np.linalg.matrix_rank(K) == 6  # six rigid-body motions
    C = np.linalg.inv(K[6:, 6:])
    expected = cantilever_compliance(L, EA, GJ, EIy, EIz)
    expected[4, 4] += shear * L**3 / (12 * EIz)
    expected[5, 5] += 0.5 * shear * L**3 / (12 * EIy)
    np.testing.assert_allclose(C, expected, rtol=1e-12, atol=1e-15 * np.abs(expected).max())
    # A rigid-body motion of the element stores no energy.
    rigid = np.concatenate([[0.1, -0.2, 0.3], [1.0, 2.0, 3.0]])
    end = rigid.copy()
    end[3:] += np.cross(rigid[:3], [L, 0.0, 0.0])
    motion = np.concatenate([rigid, end])
    assert np.abs(K @ motion).max() <= 1e-9 * np.abs(K).max()


def test_msa_is_a_route(capsys):
    design = pkmkit.load_design("stewart_beams")
    assert stiffness(design, None, k_link=None, method="msa").method == "msa"
    from pkmkit.cli import main

    assert main(["stiffness", "stewart", "--pose", "0", "0", "0.7", "0", "0", "0",
                 "--method", "msa", "--json"]) == 0  # fmt: skip
    assert '"method": "msa"' in capsys.readouterr().out
    with pytest.raises(pkmkit.InvalidParameter, match="msa"):
        stiffness(pkmkit.load_design("rus6"), None, k_link=None, method="msa")


def test_msa_refuses_a_mechanism():
    """At rus6's yaw singularity of A the rigid structure has a mechanism: refused."""
    from helpers.singular_poses import rus6_singular_yaw

    design = pkmkit.load_design("rus6_chain")
    task = [0.0, 0.0, 0.68, 0.0, 0.0, np.radians(rus6_singular_yaw())]
    with pytest.raises(SingularConfiguration, match="reduced structural stiffness"):
        msa_stiffness(design, task)
