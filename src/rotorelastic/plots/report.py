"""The figures of the study report (``study.report.FigureSpec``) drawn as Figures."""

from __future__ import annotations

from matplotlib.figure import Figure

from rotorelastic.plots.modes import fan_plot_figure
from rotorelastic.plots.section import shear_factor_bars
from rotorelastic.plots.stability import damping_plot, error_bars
from rotorelastic.study.report import FigureKind, FigureSpec


def report_figure(spec: FigureSpec) -> Figure:
    """The Figure a report entry describes."""
    if spec.kind is FigureKind.DAMPING:
        return damping_plot(spec.data, title=spec.title)
    if spec.kind is FigureKind.THRUST_DAMPING:
        return damping_plot(spec.data, xlabel="thrust ratio C_T/sigma", title=spec.title)
    if spec.kind is FigureKind.ERROR_BARS:
        return error_bars(spec.data, title=spec.title)
    if spec.kind is FigureKind.SHEAR_FACTORS:
        return shear_factor_bars(spec.data)
    return fan_plot_figure(spec.data)
