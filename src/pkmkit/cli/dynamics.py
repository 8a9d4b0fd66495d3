"""The ``modes`` command: natural frequencies of the whole structure, or of the platform
on the machine's stiffness (``--model``)."""

from __future__ import annotations

import argparse
import json

import numpy as np

from ..analysis.modes import default_mode_model
from ..design.inertia import declared_masses
from ..errors import InvalidParameter
from ..spatial.pose import BOOK_AXES, CARTESIAN_AXES
from .commands import (
    _stiffness_from_args,
    design_from_args,
    link_stiffness_from_args,
    task_from_args,
)

__all__ = ["MODELS", "cmd_frf", "cmd_modes"]

MODELS = ("structure", "platform", "rigid-legs")
_TITLES = {
    "structure": "the whole structure (beams with their consistent mass, the platform "
    "rigid; only declared mass)",
    "platform": "the rigid platform on the machine's stiffness, legs massless",
    "rigid-legs": "the platform and rigid legs with their declared masses (beams, joints' "
    "masses), on the machine's stiffness",
}


def _found(args: argparse.Namespace, design, model: str):
    """Frequencies, platform shapes (book order), platform shares, dominant parts,
    masses (part, kg) and the pose's task of the chosen model."""
    if model == "structure":
        from ..msa.structure import structure_modes

        if design.kind != "chain":
            raise InvalidParameter("--model", model, "is for chain designs (their beams)")
        if args.joints is not None:
            raise InvalidParameter("--joints", args.joints, "give the pose with --pose")
        task = None if args.pose is None else task_from_args(design, args.pose)
        k_link = link_stiffness_from_args(args, design)
        whole = structure_modes(design, task, k_link, count=args.count, below=args.below)
        return (
            whole.frequencies,
            whole.shapes,
            whole.platform_share,
            whole.dominant,
            whole.masses,
            whole.task,
        )
    from ..analysis.modes import natural_modes

    found = natural_modes(
        design, result=_stiffness_from_args(args, design), legs=model == "rigid-legs"
    )
    keep = np.arange(len(found.frequencies))[: args.count]
    if args.below is not None:
        keep = keep[found.frequencies[keep] < args.below]
    shapes = found.shapes[:, keep]
    M = found.mass_matrix
    share = np.einsum("im,ij,jm->m", shapes, M, shapes) if model == "platform" else None
    masses = declared_masses(design, legs=model == "rigid-legs")
    if model == "rigid-legs":
        share = np.full(len(keep), np.nan)  # the legs' energy is not split by part
    dominant = ("platform",) * len(keep) if model == "platform" else ("",) * len(keep)
    return found.frequencies[keep], shapes, share, dominant, masses, found.task


def cmd_modes(args: argparse.Namespace) -> None:
    """``pkmkit modes``: natural frequencies and mode shapes at one pose."""
    design = design_from_args(args)
    model = args.model or ("rigid-legs" if args.with_legs else default_mode_model(design))
    if args.with_legs and model != "rigid-legs":
        raise InvalidParameter("--with-legs", True, f"is --model rigid-legs, not {model}")
    if args.below is not None and not args.below > 0:
        raise InvalidParameter("--below", args.below, "must be a positive frequency (Hz)")
    frequencies, shapes, share, dominant, masses, task = _found(args, design, model)
    rows = shapes[[BOOK_AXES.index(axis) for axis in CARTESIAN_AXES]]
    total = float(sum(kg for _, kg in masses))
    if args.json:
        document = {
            "mechanism": design.name,
            "pose": [float(v) + 0.0 for v in task],
            "model": model,
            "axes": list(CARTESIAN_AXES),
            "modes": [
                {
                    "frequency_hz": float(f),
                    "platform_energy_share": None if np.isnan(s) else float(s),
                    "dominant": d or None,
                    "shape": [float(v) + 0.0 for v in shape],
                }
                for f, s, d, shape in zip(frequencies, share, dominant, rows.T)
            ],
            "frequencies_hz": [float(f) for f in frequencies],
            "shapes": [[float(v) + 0.0 for v in shape] for shape in rows.T],
            "masses": [{"part": part, "kg": None if np.isnan(kg) else kg} for part, kg in masses],
            "total_mass_kg": None if np.isnan(total) else total,
        }
        print(json.dumps(document, allow_nan=False))
        return
    print(f"{design.name}: natural modes of {_TITLES[model]}")
    known = "" if np.isnan(total) else f"{total:.4g} kg in all: "
    print(f"masses: {known}" + ", ".join(f"{p} {kg:.4g} kg" for p, kg in masses if kg == kg))
    print(
        "  mode  frequency (Hz)  platform energy  most energy in   "
        "platform shape x y z (m/√kg), rx ry rz (rad/√kg)"
    )
    for number, (f, s, d, shape) in enumerate(zip(frequencies, share, dominant, rows.T), 1):
        scale = float(np.abs(shape).max(initial=0.0))
        values = " ".join(
            f"{v:9.3g}" for v in np.where(abs(shape) < 1e-9 * scale, 0.0, shape) + 0.0
        )
        energy = "—" if np.isnan(s) else f"{100 * s:.1f} %"
        print(f"  {number:4d}  {f:14.4g}  {energy:>15}  {d or '—':<15}  {values}")


def cmd_frf(args: argparse.Namespace) -> None:
    """``pkmkit frf``: the tool-point receptance at one pose, as frf.csv and frf.png."""
    from pathlib import Path

    from ..analysis.response import frequency_response
    from ..core.files import output_folder
    from ..outputs.response_figure import frf_figure

    design = design_from_args(args)
    task = None if args.pose is None else task_from_args(design, args.pose)
    band: tuple[float, float] | None = None
    if args.band is not None:
        parts = args.band.split(":")
        try:
            low, high = (float(v) for v in parts)
        except ValueError as err:
            raise InvalidParameter("--band", args.band, "give LOW:HIGH in Hz") from err
        band = (low, high)
    k_link = link_stiffness_from_args(args, design)
    response = frequency_response(design, task, k_link, args.damping, band)
    folder = Path(args.out or f"frf-{design.name}")
    with output_folder(folder, args.force) as staging:
        (staging / "frf.csv").write_text(response.csv_text(), encoding="utf-8")
        figure = frf_figure(response)
        figure.savefig(staging / "frf.png", dpi=120)
    minimum = response.minimum_dynamic_stiffness()
    if args.json:
        document = {
            "mechanism": design.name,
            "model": response.model,
            "damping": [float(v) for v in response.damping[:50]],
            "band_hz": [float(response.frequencies_hz[0]), float(response.frequencies_hz[-1])],
            "mode_frequencies_hz": [float(f) for f in response.mode_frequencies_hz[:50]],
            "minimum_dynamic_stiffness_N_per_m": {a: v for a, (v, _) in minimum.items()},
            "at_hz": {a: f for a, (_, f) in minimum.items()},
            "files": [str(folder / "frf.csv"), str(folder / "frf.png")],
        }
        print(json.dumps(document, allow_nan=False))
        return
    print(
        f"{design.name}: tool-point receptance, {response.model} model, modal damping "
        f"{response.damping_text}, {response.frequencies_hz[0]:.4g} … "
        f"{response.frequencies_hz[-1]:.4g} Hz"
    )
    for axis, (value, at) in minimum.items():
        print(f"  minimum dynamic stiffness {axis}: {value:.4g} N/m at {at:.4g} Hz")
    print(f"wrote {folder / 'frf.csv'} (frequency_hz, H_<i><j>_re/_im in m/N) and frf.png")
