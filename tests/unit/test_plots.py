"""Plot functions return Figures holding the data they were given, and leave pyplot alone."""

from __future__ import annotations

import matplotlib.pyplot as plt
import numpy as np
from matplotlib.figure import Figure

from rotorelastic.plots import save_figure
from rotorelastic.plots.section import shear_factor_bars
from rotorelastic.plots.stability import damping_plot, error_bars


def test_damping_plot_holds_each_series(tmp_path):
    mu = np.array([0.0, 0.1, 0.2])
    fig = damping_plot({"a": (mu, [0.03, 0.02, 0.01]), "b": (mu, [0.01, -0.01, -0.02])},
                       title="t")
    assert isinstance(fig, Figure) and plt.get_fignums() == []
    lines = {ln.get_label(): ln for ln in fig.axes[0].lines}
    np.testing.assert_array_equal(lines["b"].get_ydata(), [0.01, -0.01, -0.02])
    out = save_figure(fig, tmp_path / "d.png")
    assert out.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_bar_charts_hold_the_values():
    fig = shear_factor_bars({"x": (0.9, 0.5), "y": (0.8, 0.4)})
    heights = sorted(round(p.get_height(), 6) for p in fig.axes[0].patches)
    assert heights == [0.4, 0.5, 0.8, 0.9]
    fig = error_bars({"none": {"x": 12.0, "y": 3.0}})
    assert sorted(p.get_height() for p in fig.axes[0].patches) == [3.0, 12.0]
    assert plt.get_fignums() == []


def test_damping_plot_takes_a_sweep():
    """``damping_plot(points)``: one line per C_T/sigma, the lag damping against mu, from
    the records of ``study.advance_ratio_sweep`` (here built by hand, two modes each)."""
    from rotorelastic.models import Aerodynamics, TrimKind
    from rotorelastic.stability.analysis import StabilityMethod
    from rotorelastic.study.advance import StabilityPoint

    def point(mu, cts, lag):
        return StabilityPoint(mu, cts, StabilityMethod.FLOQUET, Aerodynamics.QUASI_STEADY,
                              TrimKind.PROPULSIVE, ("flap 1", "lag 1"), (0.3, lag),
                              (1.1, 0.7), 0.0, 0.1, 0.0, 0.0)

    points = [point(0.0, 0.06, 0.02), point(0.2, 0.06, 0.01), point(0.0, 0.08, 0.03)]
    fig = damping_plot(points)
    lines = {ln.get_label(): ln for ln in fig.axes[0].lines
             if not ln.get_label().startswith("_")}  # not the zero line
    assert set(lines) == {"C_T/sigma = 0.06", "C_T/sigma = 0.08"}
    np.testing.assert_array_equal(lines["C_T/sigma = 0.06"].get_xdata(), [0.0, 0.2])
    np.testing.assert_array_equal(lines["C_T/sigma = 0.06"].get_ydata(), [0.02, 0.01])
    assert plt.get_fignums() == []
