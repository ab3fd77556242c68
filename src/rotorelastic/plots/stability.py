"""Lag damping against advance ratio (the seed paper's Figs. 5-10, 13-14)."""

from __future__ import annotations

from collections.abc import Mapping, Sequence

import numpy as np
from matplotlib.figure import Figure

from rotorelastic.study.advance import StabilityPoint

Series = Mapping[str, tuple[Sequence[float], Sequence[float]]]


def sweep_series(points: Sequence[StabilityPoint]) -> dict[str, tuple[list[float], list[float]]]:
    """The lag damping of a sweep's points against mu, one series per C_T/sigma (in the
    points' order)."""
    series: dict[str, tuple[list[float], list[float]]] = {}
    for p in points:
        mu, lag = series.setdefault(f"C_T/sigma = {p.ct_sigma:g}", ([], []))
        mu.append(p.mu)
        lag.append(p.lag_damping)
    return series


def damping_plot(
    results: Sequence[StabilityPoint] | Series,
    xlabel: str = "advance ratio mu",
    ylabel: str = "lag damping (per rev, positive = stable)",
    title: str | None = None,
) -> Figure:
    """Lag damping against a sweep variable: a sweep's points
    (``study.advance_ratio_sweep``: one line per C_T/sigma against mu), or named series
    of (x, damping)."""
    series = results if isinstance(results, Mapping) else sweep_series(results)
    fig = Figure(figsize=(6.5, 4.5), layout="constrained", dpi=150)
    ax = fig.subplots()
    for name, (x, y) in series.items():
        ax.plot(np.asarray(x), np.asarray(y), marker="o", ms=3.5, lw=1.4, label=name)
    ax.axhline(0.0, color="0.3", lw=0.8)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3)
    ax.legend(frameon=False, fontsize=8)
    return fig


def error_bars(
    errors: Mapping[str, Mapping[str, float]],
    ylabel: str = "error in lag damping (%)",
    title: str | None = None,
) -> Figure:
    """Grouped bars: one group per category (layup), one bar per named series.

    ``errors`` maps a series name (e.g. "no shear") to {category: value}.
    """
    names = list(errors)
    cats = list(dict.fromkeys(c for s in errors.values() for c in s))
    width = 0.8 / max(len(names), 1)
    fig = Figure(figsize=(7.0, 4.2), layout="constrained", dpi=150)
    ax = fig.subplots()
    x = np.arange(len(cats))
    for k, name in enumerate(names):
        vals = [errors[name].get(c, np.nan) for c in cats]
        ax.bar(x + (k - (len(names) - 1) / 2) * width, vals, width, label=name)
    ax.set_xticks(x, [c.replace("_", " ") for c in cats], rotation=25, ha="right")
    ax.set_ylabel(ylabel)
    if title:
        ax.set_title(title)
    ax.grid(alpha=0.3, axis="y")
    ax.legend(frameon=False, fontsize=8)
    return fig
