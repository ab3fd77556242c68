"""Figures of the analyses, as matplotlib :class:`~matplotlib.figure.Figure` objects.

Each function takes results and returns a Figure built without pyplot, so that no
backend or global figure state is touched: a notebook displays it, a script or the
command line saves it (:func:`save_figure`). Nothing in the physics imports this package.
"""

from __future__ import annotations

from pathlib import Path

from matplotlib.figure import Figure

__all__ = ["damping_plot", "fan_plot_figure", "save_figure"]


def __getattr__(name: str):
    # the figures load their stage on first use (``import rotorelastic.plots`` stays light)
    if name == "damping_plot":
        from rotorelastic.plots.stability import damping_plot

        return damping_plot
    if name == "fan_plot_figure":
        from rotorelastic.plots.modes import fan_plot_figure

        return fan_plot_figure
    raise AttributeError(f"module 'rotorelastic.plots' has no attribute {name!r}")


def save_figure(figure: Figure, path: str | Path) -> Path:
    """Write ``figure`` to ``path`` (format from the suffix, resolution from the figure)."""
    out = Path(path)
    figure.savefig(out)
    return out
