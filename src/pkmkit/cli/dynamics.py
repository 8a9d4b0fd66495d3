"""The ``modes`` command: natural frequencies of the whole structure, or of the platform
on the machine's stiffness (``--model``)."""

from __future__ import annotations

import argparse
import json
from dataclasses import replace

import numpy as np

from ..analysis.modes import MODE_MODELS, MODE_TITLES, Modes, default_mode_model, natural_modes
from ..core.validate import check_band, check_count, check_ratio
from ..errors import InvalidParameter
from ..spatial.pose import BOOK_AXES, CARTESIAN_AXES
from .commands import (
    _stiffness_from_args,
    design_from_args,
    link_stiffness_from_args,
    task_from_args,
)

__all__ = ["MODELS", "cmd_frf", "cmd_modes"]

MODELS = MODE_MODELS


def _found(args: argparse.Namespace, design, model: str) -> Modes:
    """The modes of the chosen model at the pose the options give, the lowest
    ``--count`` of them (those below ``--below`` Hz)."""
    count = check_count("--count", args.count, 1000)
    if model == "structure":
        if args.joints is not None:
            raise InvalidParameter("--joints", args.joints, "give the pose with --pose")
        task = None if args.pose is None else task_from_args(design, args.pose)
        found = natural_modes(
            design, task, link_stiffness_from_args(args, design), model="structure", count=count
        )
    else:
        result = _stiffness_from_args(args, design)
        found = natural_modes(design, result=result, model=model, count=count)  # type: ignore[arg-type]
    if args.below is None:
        return found
    keep = found.frequencies < args.below
    return replace(
        found,
        frequencies=found.frequencies[keep],
        shapes=found.shapes[:, keep],
        platform_share=found.platform_share[keep],
        dominant=tuple(d for d, k in zip(found.dominant, keep) if k),
    )


def cmd_modes(args: argparse.Namespace) -> None:
    """``pkmkit modes``: natural frequencies and mode shapes at one pose."""
    design = design_from_args(args)
    model = args.model or ("rigid-legs" if args.with_legs else default_mode_model(design))
    if args.with_legs and model != "rigid-legs":
        raise InvalidParameter("--with-legs", True, f"is --model rigid-legs, not {model}")
    if args.below is not None and not args.below > 0:
        raise InvalidParameter("--below", args.below, "must be a positive frequency (Hz)")
    found = _found(args, design, model)
    frequencies, task, masses = found.frequencies, found.task, found.masses
    share, dominant = found.platform_share, found.dominant
    rows = found.shapes[[BOOK_AXES.index(axis) for axis in CARTESIAN_AXES]]
    total = float(sum(kg for _, kg in masses))
    left_out = float(sum(kg for _, kg in found.left_out))
    if args.json:
        document = {
            "mechanism": design.name,
            "pose": [float(v) + 0.0 for v in task],
            "model": model,
            "axes": list(CARTESIAN_AXES),
            "modes": [
                {
                    "frequency_hz": float(f),
                    "platform_energy_share": float(s),
                    "dominant": d,
                    "shape": [float(v) + 0.0 for v in shape],
                }
                for f, s, d, shape in zip(frequencies, share, dominant, rows.T)
            ],
            "frequencies_hz": [float(f) for f in frequencies],
            "shapes": [[float(v) + 0.0 for v in shape] for shape in rows.T],
            "masses": [{"part": part, "kg": None if np.isnan(kg) else kg} for part, kg in masses],
            "total_mass_kg": total,
            "left_out": [{"part": part, "kg": kg} for part, kg in found.left_out],
        }
        print(json.dumps(document, allow_nan=False))
        return
    print(f"{design.name}: natural modes of {MODE_TITLES[model]}")
    print(f"masses: {total:.4g} kg in all: " + ", ".join(f"{p} {kg:.4g} kg" for p, kg in masses))
    if found.left_out:
        print(
            f"left out by this model: {left_out:.4g} kg ("
            + ", ".join(f"{p} {kg:.4g} kg" for p, kg in found.left_out)
            + "); --model rigid-legs counts them"
        )
    print(
        "  mode  frequency (Hz)  platform energy  most energy in   "
        "platform shape x y z (m/√kg), rx ry rz (rad/√kg)"
    )
    for number, (f, s, d, shape) in enumerate(zip(frequencies, share, dominant, rows.T), 1):
        scale = float(np.abs(shape).max(initial=0.0))
        values = " ".join(
            f"{v:9.3g}" for v in np.where(abs(shape) < 1e-9 * scale, 0.0, shape) + 0.0
        )
        energy = f"{100 * s:.1f} %"
        print(f"  {number:4d}  {f:14.4g}  {energy:>15}  {d:<15}  {values}")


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
            pair = [float(v) for v in parts]
        except ValueError as err:
            raise InvalidParameter("--band", args.band, "give LOW:HIGH in Hz") from err
        if len(pair) != 2:
            raise InvalidParameter("--band", args.band, "give LOW:HIGH in Hz")
        try:
            band = check_band("--band", pair)
        except InvalidParameter as err:
            raise InvalidParameter("--band", args.band, err.reason) from err
    damping = None if args.damping is None else check_ratio("--damping", args.damping)
    k_link = link_stiffness_from_args(args, design)
    response = frequency_response(design, task, k_link, damping, band)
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
            "at_band_edge": {a: response.at_edge(f) for a, (_, f) in minimum.items()},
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
        edge = (
            " — at the band's edge: the minimum may lie outside the band (widen --band)"
            if response.at_edge(at)
            else ""
        )
        print(f"  minimum dynamic stiffness {axis}: {value:.4g} N/m at {at:.4g} Hz{edge}")
    print(f"wrote {folder / 'frf.csv'} (frequency_hz, H_<i><j>_re/_im in m/N) and frf.png")
