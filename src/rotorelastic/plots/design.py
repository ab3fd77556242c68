"""The convergence history of a tailoring (``rotorelastic tailor --plot``)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from matplotlib.figure import Figure


def convergence_figure(
    least_damping: Sequence[float],
    violation: Sequence[float],
    variables: Sequence[Sequence[float]],
    names: Sequence[str],
    units: Sequence[str],
    lower: Sequence[float],
    upper: Sequence[float],
    title: str | None = None,
) -> Figure:
    """Three panels against the iteration: the least lag damping, the largest constraint
    violation (drawn at 1e-12 where feasible) and every variable as the fraction of its
    range [lower, upper] (named in the legend, in its unit)."""
    it = np.arange(len(least_damping))
    fig = Figure(figsize=(6.5, 7.0), layout="constrained", dpi=150)
    ax_d, ax_v, ax_x = fig.subplots(3, 1, sharex=True)
    ax_d.plot(it, least_damping, "o-", color="tab:blue", ms=4)
    ax_d.set_ylabel("least lag damping (per rev)")
    ax_v.semilogy(it, np.maximum(np.asarray(violation, float), 1e-12), "s-", color="tab:red",
                  ms=3)
    ax_v.set_ylabel("largest violation")
    values = np.asarray(variables, float)
    lo, hi = np.asarray(lower, float), np.asarray(upper, float)
    for k, (name, unit) in enumerate(zip(names, units, strict=True)):
        ax_x.plot(it, (values[:, k] - lo[k]) / (hi[k] - lo[k]), "o-", ms=3,
                  label=f"{name}: {lo[k]:.4g} to {hi[k]:.4g} {unit}")
    ax_x.set_ylim(-0.05, 1.05)
    ax_x.set_xlabel("iteration")
    ax_x.set_ylabel("variables (fraction of range)")
    ax_x.legend(fontsize=7)
    for ax in (ax_d, ax_v, ax_x):
        ax.grid(alpha=0.3)
    if title:
        fig.suptitle(title, fontsize=9)
    return fig


__all__ = ["convergence_figure"]
