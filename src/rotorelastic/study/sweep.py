"""Parameter sweeps that survive crashes and scale from a laptop to a cluster (Dask).

A sweep is a grid of points (the product of named axes) and one analysis function that
maps a point's parameters to a flat mapping of results. Points run as Dask tasks — on a
local cluster of processes by default, or on any Dask scheduler (a ``dask-jobqueue``
SLURM/PBS cluster, a ``distributed`` cluster started by hand) — and every finished
point is written to the store at once, atomically (a temporary file renamed into place),
so an interrupted sweep loses no finished point and rerunning it computes only what is
missing. A point that fails is recorded with its error and does not stop the sweep.

The store is a directory of one small JSON document per point (named by the point's
index and a hash of its parameters), plus ``sweep.json`` describing the grid; ``collect``
assembles it into an xarray Dataset with one dimension per axis.
"""

from __future__ import annotations

import contextlib
import hashlib
import itertools
import json
import os
import tempfile
import time
import traceback
from collections.abc import Callable, Iterator, Mapping, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
import xarray as xr

from rotorelastic.errors import InputError

Analysis = Callable[[dict[str, Any]], Mapping[str, Any]]
"""A function of a point's parameters returning flat results (numbers or short lists)."""

STORE_VERSION = 1


@dataclass(frozen=True)
class Grid:
    """The points of a sweep: the product of named axes, last axis fastest.

    Parameters
    ----------
    axes : mapping of str to sequence
        Axis name -> values (numbers or strings). Order is kept.
    fixed : mapping
        Parameters common to every point.
    """

    axes: Mapping[str, Sequence[Any]]
    fixed: Mapping[str, Any] | None = None

    def __post_init__(self) -> None:
        if not self.axes:
            raise InputError("sweep.axes", {}, "give at least one axis with values")
        for name, values in self.axes.items():
            if len(values) == 0:
                raise InputError(f"sweep.axes.{name}", list(values), "needs at least one value")
            if len(set(map(_canonical, values))) != len(values):
                raise InputError(f"sweep.axes.{name}", list(values), "values must be distinct")
        overlap = set(self.axes) & set(self.fixed or {})
        if overlap:
            raise InputError("sweep.fixed", sorted(overlap), "a parameter is an axis or fixed")

    @property
    def shape(self) -> tuple[int, ...]:
        return tuple(len(v) for v in self.axes.values())

    def points(self) -> Iterator[tuple[int, dict[str, Any]]]:
        """(flat index, parameters) of every point."""
        names = list(self.axes)
        for index, combo in enumerate(itertools.product(*self.axes.values())):
            params = dict(self.fixed or {})
            params.update(dict(zip(names, combo, strict=True)))
            yield index, params

    def probes(self) -> Iterator[dict[str, Any]]:
        """One point per value of every axis (the others at their first value): enough
        to check each value of the grid before any work starts."""
        first = {k: v[0] for k, v in self.axes.items()}
        for name, values in self.axes.items():
            for value in values:
                params = dict(self.fixed or {})
                params.update(first)
                params[name] = value
                yield params

    def describe(self) -> dict[str, Any]:
        return {
            "version": STORE_VERSION,
            "axes": {k: list(v) for k, v in self.axes.items()},
            "fixed": dict(self.fixed or {}),
        }


def _canonical(value: Any) -> str:
    return json.dumps(value, sort_keys=True, default=float)


def point_key(index: int, params: Mapping[str, Any]) -> str:
    """File stem of a point: its index and a hash of its parameters."""
    digest = hashlib.sha1(_canonical(dict(params)).encode()).hexdigest()[:12]
    return f"point-{index:06d}-{digest}"


@dataclass(frozen=True)
class Store:
    """Directory store of a sweep (one JSON document per point)."""

    path: Path

    def open(self, grid: Grid) -> Store:
        """Create the store or check that it holds the same grid."""
        self.path.mkdir(parents=True, exist_ok=True)
        meta = self.path / "sweep.json"
        description = grid.describe()
        if meta.exists():
            old = json.loads(meta.read_text())
            if old != json.loads(_canonical(description)):
                raise InputError(
                    "sweep store",
                    str(self.path),
                    "holds a different sweep; use another directory or the same grid",
                )
        else:
            _atomic_write(meta, _canonical(description))
        return self

    def file(self, index: int, params: Mapping[str, Any]) -> Path:
        return self.path / f"{point_key(index, params)}.json"

    def done(self, index: int, params: Mapping[str, Any]) -> bool:
        return self.file(index, params).exists()

    def write(self, index: int, params: Mapping[str, Any], record: Mapping[str, Any]) -> None:
        _atomic_write(self.file(index, params), json.dumps(record, default=_jsonable))

    def read_all(self) -> dict[int, dict[str, Any]]:
        out = {}
        for f in sorted(self.path.glob("point-*.json")):
            index = int(f.name.split("-")[1])
            out[index] = json.loads(f.read_text())
        return out


def _jsonable(value: Any) -> Any:
    if isinstance(value, np.ndarray):
        return value.tolist()
    if isinstance(value, np.generic):
        return value.item()
    raise TypeError(f"cannot store {type(value).__name__}")


def _atomic_write(path: Path, text: str) -> None:
    fd, tmp = tempfile.mkstemp(dir=path.parent, prefix=".tmp-", suffix=path.suffix)
    try:
        with os.fdopen(fd, "w") as fh:
            fh.write(text)
            fh.flush()
            os.fsync(fh.fileno())
        os.replace(tmp, path)
    except BaseException:
        with contextlib.suppress(FileNotFoundError):
            os.unlink(tmp)
        raise


def run_point(analysis: Analysis, index: int, params: dict[str, Any]) -> dict[str, Any]:
    """Run one point, catching its failure into the record."""
    start = time.perf_counter()
    try:
        results = dict(analysis(params))
        status, error = "ok", None
    except Exception as exc:  # a failed point is recorded, the sweep goes on
        results, status = {}, "failed"
        error = f"{type(exc).__name__}: {exc}\n{traceback.format_exc(limit=3)}"
    return {
        "index": index,
        "params": params,
        "status": status,
        "error": error,
        "results": results,
        "seconds": time.perf_counter() - start,
    }


@dataclass(frozen=True)
class SweepReport:
    """What a call to :func:`run_sweep` did."""

    total: int
    skipped: int
    computed: int
    failed: int
    seconds: float


def run_sweep(
    analysis: Analysis,
    grid: Grid,
    store: Store,
    client: Any = None,
    progress: Callable[[int, int], None] | None = None,
) -> SweepReport:
    """Compute every point of ``grid`` not yet in ``store``.

    Parameters
    ----------
    analysis : callable
        Point function (must be importable by the workers: a module-level function).
    grid : Grid
    store : Store
    client : dask.distributed.Client, optional
        Where to run. None runs the points one by one in this process.
    progress : callable, optional
        Called as ``progress(done, total)`` after each finished point.
    """
    store.open(grid)
    start = time.perf_counter()
    points = list(grid.points())
    todo = [(i, p) for i, p in points if not store.done(i, p)]
    skipped = len(points) - len(todo)
    failed = 0
    done = skipped
    if progress:
        progress(done, len(points))
    if client is None:
        for i, p in todo:
            record = run_point(analysis, i, p)
            store.write(i, p, record)
            failed += record["status"] != "ok"
            done += 1
            if progress:
                progress(done, len(points))
    else:
        from dask.distributed import as_completed

        futures = {client.submit(run_point, analysis, i, p, pure=False): (i, p) for i, p in todo}
        for future in as_completed(futures):
            i, p = futures[future]
            try:
                record = future.result()
            except Exception as exc:  # the worker died with the task: record it
                record = {
                    "index": i,
                    "params": p,
                    "status": "failed",
                    "results": {},
                    "error": f"{type(exc).__name__}: {exc}",
                    "seconds": None,
                }
            store.write(i, p, record)
            failed += record["status"] != "ok"
            done += 1
            if progress:
                progress(done, len(points))
    return SweepReport(len(points), skipped, len(todo), failed, time.perf_counter() - start)


def collect(grid: Grid, store: Store) -> xr.Dataset:
    """The store as a Dataset: one dimension per axis, one variable per scalar result.

    Missing or failed points are NaN; ``status`` holds "ok", "failed" or "missing" and
    ``error`` the message of failed points.
    """
    records = store.read_all()
    shape = grid.shape
    names: list[str] = []
    for rec in records.values():
        for k, v in rec.get("results", {}).items():
            if k not in names and np.ndim(v) == 0 and isinstance(v, (int, float)):
                names.append(k)
    data = {k: np.full(shape, np.nan) for k in names}
    status = np.full(shape, "missing", dtype=object)
    error = np.full(shape, "", dtype=object)
    for index, rec in records.items():
        at = np.unravel_index(index, shape)
        status[at] = rec["status"]
        error[at] = rec.get("error") or ""
        for k in names:
            v = rec.get("results", {}).get(k)
            if v is not None:
                data[k][at] = float(v)
    coords = {k: list(v) for k, v in grid.axes.items()}
    dims = list(grid.axes)
    ds = xr.Dataset({k: (dims, v) for k, v in data.items()}, coords=coords)
    ds["status"] = (dims, status.astype(str))
    ds["error"] = (dims, error.astype(str))
    ds.attrs["fixed"] = json.dumps(dict(grid.fixed or {}))
    return ds
