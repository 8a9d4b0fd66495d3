"""``pkmkit sweep``: every design of a study, in chunks, as Dask tasks.

Each finished chunk is written at once as a Parquet part (``parts/part-NNNNNN.parquet``,
atomically), so that a stopped study keeps what it finished and ``resume`` computes only
the rest. At the end the parts become one tidy table, ``results.parquet`` and
``results.csv``: one row per design, its parameters, its indices, whether it meets the
constraints, its status and the reason. ``study.json`` records the study's fingerprint:
a folder is resumed only by the same study.
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import os
import time
from dataclasses import dataclass
from pathlib import Path

import numpy as np

from ..errors import OutputError
from .cluster import dask_client, on_worker
from .evaluate import columns, evaluate_chunk
from .sampling import sample_parameters
from .spec import Study

__all__ = ["SweepResult", "fingerprint", "read_results", "run_sweep", "table_schema"]

PARTS = "parts"


@dataclass(frozen=True)
class SweepResult:
    """What a sweep wrote and how long it took.

    Attributes:
        table: ``results.parquet``; csv: ``results.csv``.
        designs: Designs in the study; computed: designs evaluated by this run.
        seconds: Wall time of the evaluation (s).
    """

    table: Path
    csv: Path
    designs: int
    computed: int
    seconds: float


def fingerprint(study: Study) -> str:
    """A hash of everything that decides the study's rows."""
    fields = dataclasses.asdict(study)
    fields.pop("source")
    fields.pop("description")
    return hashlib.sha256(json.dumps(fields, sort_keys=True, default=str).encode()).hexdigest()


def table_schema(study: Study):
    """The Arrow schema of the study table."""
    import pyarrow as pa

    types = {
        "design": pa.int64(),
        "feasible": pa.bool_(),
        "status": pa.string(),
        "reason": pa.string(),
    }
    return pa.schema([(name, types.get(name, pa.float64())) for name in columns(study)])


def _write_atomic(table, path: Path, kind: str) -> None:
    import pyarrow.csv
    import pyarrow.parquet

    temporary = path.with_name(f".{path.name}.tmp")
    if kind == "parquet":
        pyarrow.parquet.write_table(table, temporary)
    else:
        pyarrow.csv.write_csv(table, temporary)
    os.replace(temporary, path)


def _prepare(out: Path, study: Study, mark: str, resume: bool, force: bool) -> set[int]:
    """Check the folder (``mark``: the study's fingerprint) and return the chunks
    already done."""
    try:
        return _prepared(out, study, mark, resume, force)
    except OSError as err:  # a folder that cannot be made or written: one line
        raise OutputError(str(out), f"cannot write the study there: {err.strerror or err}") from err


def _prepared(out: Path, study: Study, mark: str, resume: bool, force: bool) -> set[int]:
    record = out / "study.json"
    mine = {"study": study.name, "fingerprint": mark}
    if out.exists() and not out.is_dir():
        raise OutputError(str(out), "exists and is not a folder")
    if out.exists() and any(out.iterdir()):
        if not record.is_file():
            raise OutputError(str(out), "holds files that are not a pkmkit study")
        theirs = json.loads(record.read_text(encoding="utf-8"))
        if resume and theirs.get("fingerprint") != mine["fingerprint"]:
            raise OutputError(str(out), "holds another study (or this one changed): no --resume")
        if not resume and not force:
            raise OutputError(str(out), "holds a study: --resume continues it, --force restarts")
        if force and not resume:
            for part in (out / PARTS).glob("part-*.parquet"):
                part.unlink()
    (out / PARTS).mkdir(parents=True, exist_ok=True)
    record.write_text(json.dumps(mine, indent=1) + "\n", encoding="utf-8")
    return {int(p.stem.split("-")[1]) for p in (out / PARTS).glob("part-*.parquet")}


def run_sweep(
    study: Study,
    out: str | Path,
    scheduler: str | None = None,
    workers: int = 2,
    resume: bool = False,
    force: bool = False,
    show_progress: bool = True,
) -> SweepResult:
    """Evaluate every design of ``study`` on Dask and write its table into ``out``.

    ``scheduler`` is the address of a running ``dask.distributed`` scheduler; without
    it a local cluster of ``workers`` processes is started for the run and stopped
    after it. With ``resume``, the chunks already in ``out`` are kept and not computed.

    Args:
        study: The study.
        out: Its output folder.
        scheduler: The address of a running Dask scheduler, or None for a local cluster.
        workers: Worker processes of a local cluster.
        resume: Keep the chunks already in ``out``.
        force: Restart a study already in ``out``.
        show_progress: Show a progress bar on stderr.

    Raises:
        OutputError: for a folder that holds something else, or another study.
    """
    import pyarrow as pa
    from dask.distributed import as_completed
    from tqdm import tqdm

    out = Path(out)
    samples = sample_parameters(study)
    starts = range(0, len(samples), study.chunk)
    chunks = [samples[start : start + study.chunk] for start in starts]
    mark = fingerprint(study)
    done = _prepare(out, study, mark, resume, force)
    schema = table_schema(study)
    todo = [k for k in range(len(chunks)) if k not in done]
    started = time.perf_counter()
    computed = 0
    with dask_client(scheduler, workers) as client:
        futures = {
            client.submit(
                on_worker,
                evaluate_chunk,
                study,
                starts[k],
                chunks[k],
                key=f"pkmkit-{study.name}-{mark[:12]}-{k}",
                pure=False,
            ): k
            for k in todo
        }
        finished = sum(len(chunks[k]) for k in done if k < len(chunks))
        with tqdm(
            total=len(samples),
            initial=finished,
            unit="design",
            disable=not show_progress,
            desc=study.name,
        ) as bar:
            for future in as_completed(futures):
                rows = future.result()
                table = pa.Table.from_pylist(rows, schema=schema)
                _write_atomic(table, out / PARTS / f"part-{futures[future]:06d}.parquet", "parquet")
                computed += len(rows)
                bar.update(len(rows))
    seconds = time.perf_counter() - started
    table = read_parts(out, schema)
    _write_atomic(table, out / "results.parquet", "parquet")
    _write_atomic(table, out / "results.csv", "csv")
    return SweepResult(
        out / "results.parquet", out / "results.csv", len(samples), computed, seconds
    )


def read_parts(out: Path, schema):
    """The parts of a study folder as one table, in design order."""
    import pyarrow as pa
    import pyarrow.parquet

    parts = sorted((Path(out) / PARTS).glob("part-*.parquet"))
    tables = [pyarrow.parquet.read_table(p, schema=schema) for p in parts]
    table = pa.concat_tables(tables) if tables else schema.empty_table()
    order = np.argsort(table.column("design").to_numpy(), kind="stable")
    return table.take(order)


def read_results(path: str | Path) -> dict[str, np.ndarray]:
    """A study table (Parquet) as columns of NumPy arrays.

    Args:
        path: A results table (Parquet or CSV) or a study's folder.
    """
    import pyarrow.parquet

    table = pyarrow.parquet.read_table(path)
    return {name: table.column(name).to_numpy(zero_copy_only=False) for name in table.column_names}
