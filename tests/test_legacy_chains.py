"""The joint-by-joint files of the designs that became architectures (and the other
chain designs) still give the numbers they gave before legs that drive and constrain,
joint ranges and the new pose solver: K and C recorded by the screw route at commit
``regression.json["commit"]`` (the file says which), at three poses each, rigid and with
k_link = 1e6. Tolerance 1e-9 relative to the largest entry: the pose solvers converge to
1e-12, and the records are of a different Newton."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

import pkmkit

FIXTURES = Path(__file__).resolve().parent / "fixtures" / "chains"
RECORDS = json.loads((FIXTURES / "regression.json").read_text())["designs"]


def _design(name: str):
    path = FIXTURES / f"{name}.toml"
    return pkmkit.load_design(path if path.exists() else name)


@pytest.mark.parametrize("name", sorted(RECORDS))
def test_chain_files_give_their_recorded_numbers(name):
    design = _design(name)
    for record in RECORDS[name]:
        result = pkmkit.stiffness(
            design,
            np.array(record["task"]),
            k_link=record["k_link"] if design.lumped_links else None,
            method="screw",
        )
        C = np.array(record["C"])
        assert np.abs(result.compliance - C).max() <= 1e-9 * np.abs(C).max()
        if record["K"] is None:
            assert result.stiffness is None
        else:
            K = np.array(record["K"])
            assert np.abs(result.stiffness - K).max() <= 1e-9 * np.abs(K).max()


def test_the_old_stewart_file_is_the_unpaired_layout_and_the_bundled_one_is_paired():
    """The fixture keeps the old layout (two leg lengths); the bundled architecture pairs
    every base joint with its nearest platform joint, so that all six legs are equally
    long at home."""
    old, new = _design("stewart"), pkmkit.load_design("stewart")

    def lengths(design):
        return sorted(
            round(
                float(np.linalg.norm(np.subtract(leg.joints[-1].location, leg.joints[0].location))),
                6,
            )
            for leg in design.legs
        )

    assert len(set(lengths(old))) == 2 and len(set(lengths(new))) == 1
