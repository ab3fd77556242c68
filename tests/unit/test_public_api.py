"""The public API: every top-level verb resolves, every stage exports what it lists, and
no export shadows a submodule of the same name."""

from __future__ import annotations

import importlib
import pkgutil
import types

import pytest

import rotorelastic

STAGES = ["config", "section", "beam", "modes", "aero", "inflow", "rotor", "response",
          "trim", "stability", "study"]


@pytest.mark.parametrize("name", rotorelastic.__all__)
def test_top_level_names_resolve(name):
    assert getattr(rotorelastic, name) is not None


@pytest.mark.parametrize("stage", STAGES)
def test_stage_exports_exist_and_do_not_shadow_submodules(stage):
    package = importlib.import_module(f"rotorelastic.{stage}")
    for name in getattr(package, "__all__", []):
        assert hasattr(package, name), f"{stage}.{name}"
    for info in pkgutil.iter_modules(package.__path__):
        importlib.import_module(f"rotorelastic.{stage}.{info.name}")
        assert isinstance(getattr(package, info.name), types.ModuleType), (
            f"rotorelastic.{stage}.{info.name} is shadowed by an export of the same name")


def test_one_point_entry_is_the_sweep_point():
    """``stability_point`` from a case equals the same point of a sweep, and its Dataset
    carries CF units on every variable."""
    import rotorelastic as rel

    case = rel.load_case_data({"preset": "model_rotor"})
    one = rel.stability_point(case, 0.1, trim="wind-tunnel")
    sweep = rel.advance_ratio_sweep(case, [0.1], [case.flight.ct_sigma], trim="wind-tunnel")
    assert one == sweep[0]
    ds = one.to_xarray()
    assert all("units" in ds[v].attrs and "long_name" in ds[v].attrs for v in ds.data_vars)
    assert float(ds["lag_damping"][0]) == one.lag_damping


def test_the_report_is_built_in_study_without_files():
    """``study.report.study_report`` returns the Markdown and the figures' data (no file
    written; study may not import plots, an import-linter contract): the CLI only draws
    and saves them."""
    import numpy as np
    import xarray as xr

    from rotorelastic.study.report import FigureKind, study_report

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
    report = study_report(sections, freqs, object(), {"quick_kim": stab}, {"sweeps": 1.0},
                          {"rotor.precone": "5 deg"})
    assert "`rotor.precone = 5 deg`" in report.markdown
    assert "| 0.2 | 0.0200 | 0.0300 |" in report.markdown
    assert report.figures["fig5_pitch_lag.png"].kind is FigureKind.DAMPING
    np.testing.assert_array_equal(
        report.figures["fig5_pitch_lag.png"].data["symmetric b"][1], [0.04, 0.03])


def test_the_package_page_documents_every_public_name():
    """docs/api/package.md has a section and a reference for every top-level name (the
    names load lazily, so ``::: rotorelastic`` alone documented none of them)."""
    from pathlib import Path

    page = (Path(__file__).parents[2] / "docs" / "api" / "package.md").read_text()
    for name, where in rotorelastic._PUBLIC.items():
        module, _, attr = where.partition(":")
        assert f"## `{name}`" in page and f"::: {module}.{attr or name}" in page, name


REMOVED = {
    "rotorelastic": ["trimmed_stability", "dynamic_inflow_stability"],
    "rotorelastic.stability": ["trimmed_stability", "dynamic_inflow_stability",
                               "floquet_stability", "constant_coefficient_stability"],
    "rotorelastic.stability.multiblade": ["dynamic_inflow_stability"],
    "rotorelastic.stability.unsteady": ["unsteady_trim", "dynamic_stall_trim",
                                        "analyse_unsteady", "unsteady_equilibrium"],
    "rotorelastic.trim.finite_state": ["trim_with_inflow", "FiniteStateTrim"],
}


@pytest.mark.parametrize("module", sorted(REMOVED))
def test_the_old_trim_and_stability_entry_points_are_gone(module):
    """One trim (``trim.trim``) and one stability verb (``stability.analyse``): the
    entry points they replaced are removed, not aliased."""
    package = importlib.import_module(module)
    for name in REMOVED[module]:
        assert name not in getattr(package, "__all__", []), f"{module}.{name}"
        if module != "rotorelastic":
            assert not hasattr(package, name), f"{module}.{name}"
    for gone in ("rotorelastic.stability.trimmed", "rotorelastic.stability.equilibrium"):
        with pytest.raises(ModuleNotFoundError):
            importlib.import_module(gone)
