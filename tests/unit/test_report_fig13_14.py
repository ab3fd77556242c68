"""The report's Figs. 13-14 section: full-scale rotor, quasi-steady, unsteady and
quasi-steady with Pitt-Peters inflow, from the sweeps of ``study.reproduce.aero_grids``."""

from __future__ import annotations

import numpy as np
import pytest
import xarray as xr

from rotorelastic.study import reproduce
from rotorelastic.study.report import FigureKind, study_report
from rotorelastic.study.reproduce import AERO_SERIES, aero_grids, aero_point, fig14_dataset
from rotorelastic.study.sweep import Store, collect, run_sweep

NEG = "fullscale_negative_pitch_lag"


def test_quick_grids_are_small_and_full_covers_both_figures():
    quick = aero_grids(full=False)
    assert sum(len(list(g.points())) for g in quick.values()) <= 6
    assert not any("unsteady" in name for name in quick)
    full = aero_grids(full=True)
    assert {g.fixed["aero"] for g in full.values()} == {"quasi-steady", "unsteady"}
    assert {g.fixed["dynamic_inflow"] for g in full.values()} == {"none", "pitt-peters"}
    assert {g.fixed["trim"] for g in full.values()} == {"propulsive"}
    f13 = full["fig13_unsteady"].axes
    assert min(f13["mu"]) == 0.0 and max(f13["mu"]) == 0.4 and 0.35 in f13["mu"]
    assert list(f13["ct_sigma"]) == [0.08, 0.10]
    assert set(f13["layup"]) == {"fullscale_baseline", NEG}
    assert list(full["fig14_unsteady"].axes["ct_sigma"]) == [0.06, 0.07, 0.09]
    assert not set(quick) & set(full)  # a store holds one grid


class _Point:
    def __init__(self, mu, aero, dynamic):
        self.labels = ("flap 1", "lag 1 regressive" if dynamic != "none" else "lag 1")
        self.damping = (0.2, 0.01 + mu + (0.001 if aero == "unsteady" else 0.0))
        self.frequency = (1.1, 0.7)
        self.lag_damping, self.lag_frequency = self.damping[1], 0.7
        self.least_damped = 1
        self.shaft_tilt, self.collective = 0.01, 0.1
        self.cyclic_cosine, self.cyclic_sine = 0.0, -0.02


def test_each_point_is_one_advance_ratio_sweep_and_a_failure_is_recorded(tmp_path,
                                                                         monkeypatch):
    calls = []

    def sweep(case, mu, cts, *, aero, trim, method, dynamic_inflow):
        calls.append((case.section.layup, mu, cts, aero, trim, dynamic_inflow))
        if aero == "unsteady" and mu[0] > 0.3:
            raise RuntimeError("unsteady trim did not settle")
        return [_Point(mu[0], aero, dynamic_inflow)]

    monkeypatch.setattr(reproduce, "advance_ratio_sweep", sweep)
    grids = aero_grids(full=True, reading={"rotor.precone": "5 deg"})
    grid = grids["fig13_unsteady"]
    store = Store(tmp_path / "s")
    report = run_sweep(aero_point, grid, store)
    assert report.total == 24 and report.failed == 8  # mu = 0.35 and 0.4 of each line
    ds = collect(grid, store)
    assert (ds["status"].sel(mu=0.35) == "failed").all()
    assert "did not settle" in str(ds["error"].sel(mu=0.4).values.ravel()[0])
    np.testing.assert_allclose(ds["lag_damping_per_rev"].sel(mu=0.2).values, 0.211)
    assert {c[3:] for c in calls} == {("unsteady", "propulsive", "none")}
    assert {c[0] for c in calls} == {"fullscale_baseline", NEG}
    with pytest.raises(Exception, match="sweep parameter"):
        aero_point({"layup": NEG, "mu": 0.0, "ct_sigma": 0.08, "aero": "unsteady",
                    "speed": 3})


def _fake(full=True):
    """Collected-looking sweeps: lag = series offset + 0.1 mu + ct_sigma (distinct per
    series, so the figure data can be traced to their sweep); unsteady fails at mu = 0.4."""
    data = {}
    offsets = {"qs": 0.02, "unsteady": 0.01, "qs_pitt_peters": 0.015}
    for name, grid in aero_grids(full).items():
        s = name.rsplit("fig13_", 1)[-1].rsplit("fig14_", 1)[-1]
        axes = {k: list(v) for k, v in grid.axes.items()}
        shape = tuple(len(v) for v in axes.values())
        mu = np.broadcast_to(np.asarray(axes["mu"]) if "mu" in axes else grid.fixed["mu"],
                             shape)
        cts = np.asarray(axes["ct_sigma"]).reshape(
            [-1 if k == "ct_sigma" else 1 for k in axes])
        lag = offsets[s] + 0.1 * mu + cts + np.zeros(shape)
        status = np.full(shape, "ok", dtype=object)
        error = np.full(shape, "", dtype=object)
        if s == "unsteady" and "mu" in axes:
            bad = np.asarray(axes["mu"]) == 0.4
            lag[..., bad] = np.nan
            status[..., bad] = "failed"
            error[..., bad] = "SolutionError: unsteady trim did not settle"
        dims = list(axes)
        data[name] = xr.Dataset({"lag_damping_per_rev": (dims, lag),
                                 "status": (dims, status.astype(str)),
                                 "error": (dims, error.astype(str))}, coords=axes)
    return data


def _report(aero):
    layups = ["baseline", "symmetric_b"]
    one = ("layup", [1.0, 2.0])
    sections = xr.Dataset({k: one for k in ("k_h", "k_v", "GJ", "EA", "EI_flap", "EI_lag",
                                            "K_extension_twist", "K_twist_flap",
                                            "K_twist_lag")} |
                          {"named_coupling": ("layup", ["none", "negative pitch-lag"])},
                          coords={"layup": layups})
    freqs = xr.Dataset({"frequency": (("layup", "shear_model", "mode"), np.ones((2, 3, 3))),
                        "paper": (("layup", "mode"), np.ones((2, 3)))},
                       coords={"layup": layups, "shear_model": ["kim", "unity", "none"],
                               "mode": ["lag", "flap", "torsion"]})
    stab = xr.Dataset({"lag_damping_per_rev": (("layup", "mu"), [[0.03, 0.02], [0.04, 0.03]]),
                       "status": (("layup", "mu"), [["ok", "ok"], ["ok", "ok"]])},
                      coords={"layup": layups, "mu": [0.0, 0.2]})
    return study_report(sections, freqs, object(), {"quick_kim": stab}, {"sweeps": 1.0},
                        None, aero)


def test_the_section_names_its_sources_and_plots_the_three_computed_series():
    data = _fake()
    report = _report(data)
    md = report.markdown
    assert "## Unsteady aerodynamics on the full-scale rotor (Figs. 13-14)" in md
    for source in ("fullscale_rotor", "advance_ratio_sweep", "propulsive", "Leishman-Beddoes",
                   "Pitt-Peters", "finding 9", "wind-tunnel"):
        assert source in md, source
    assert reproduce.FIG13_PAPER in md and reproduce.FIG14_PAPER in md
    for layup in ("fullscale_baseline", NEG):
        spec = report.figures[f"fig13_{layup}.png"]
        assert spec.kind is FigureKind.DAMPING and len(spec.data) == 3 * 2  # series x thrust
        for s in AERO_SERIES:
            for c in (0.08, 0.1):
                mu, lag = spec.data[f"{s.label}, C_T/sigma {c:g}"]
                want = data[f"fig13_{s.name}"]["lag_damping_per_rev"].sel(layup=layup,
                                                                          ct_sigma=c)
                np.testing.assert_array_equal(lag, want.values)
                np.testing.assert_array_equal(mu, want.mu.values)
    fig14 = report.figures["fig14_thrust.png"]
    assert fig14.kind is FigureKind.THRUST_DAMPING and len(fig14.data) == 3
    cts, lag = fig14.data["unsteady (LB)"]
    np.testing.assert_allclose(cts, [0.06, 0.07, 0.08, 0.09, 0.10])
    np.testing.assert_allclose(lag, 0.01 + 0.035 + np.asarray(cts))  # fig13 and fig14 joined
    # the failed points are listed, not fatal, and blank in the figure
    assert "fig13_unsteady" in md and "did not settle" in md
    assert np.isnan(report.figures[f"fig13_{NEG}.png"].data[
        "unsteady (LB), C_T/sigma 0.08"][1][-1])
    assert "| the paper states | we compute | agree? |" in md.split("Figs. 13-14")[-1]


def test_quick_section_says_what_it_leaves_out():
    md = _report(_fake(full=False)).markdown
    assert "not run in quick mode" in md and "`--full`" in md
    assert "fig14_thrust.png" not in md


def test_fig14_marks_series_not_run():
    ds = fig14_dataset({k: v for k, v in _fake().items() if "unsteady" not in k})
    assert (ds["status"].sel(series="unsteady") == "not run").all()
    assert np.isnan(ds["lag_damping_per_rev"].sel(series="unsteady")).all()
    assert (ds["status"].sel(series="qs") == "ok").all()
