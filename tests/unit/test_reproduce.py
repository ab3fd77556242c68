"""``rotorelastic reproduce`` (quick mode): the report builds and its figures are real."""

from __future__ import annotations

import json

import xarray as xr

from rotorelastic.cli import main

READING_MARK = "rotor.precone"


def test_quick_reproduce_writes_report_data_and_figures(tmp_path, capsys):
    out = tmp_path / "out"
    assert main(["reproduce", "--out", str(out), "--json"]) == 0
    summary = json.loads(capsys.readouterr().out)
    report = (out / "report.md").read_text()
    assert "## Table 3" in report and "antisymmetric_a" in report
    for png in ("fig11_shear_correction.png", "fan_plot.png"):
        data = (out / "figures" / png).read_bytes()
        assert data[:4] == b"\x89PNG" and len(data) > 20_000
    freqs = xr.open_dataset(out / "frequencies.nc", engine="h5netcdf")
    assert freqs["frequency"].shape == (7, 3, 3)
    assert abs(float(freqs["difference_percent"].sel(layup="baseline", mode="torsion"))) < 1.0
    assert summary["seconds"] > 0
    # quick stability: Baseline and Symmetric B about the propulsive trim, 3 advance ratios
    assert "+170 %" in report and "## Aeroelastic stability" in report
    png = (out / "figures" / "fig5_pitch_lag.png").read_bytes()
    assert png[:4] == b"\x89PNG" and len(png) > 20_000
    stab = xr.open_dataset(out / "stability_quick_kim.nc", engine="h5netcdf")
    assert (stab["status"] == "ok").all() and stab["lag_damping_per_rev"].shape == (2, 3)
    # Symmetric B (negative pitch-lag) more stable than Baseline at every mu (paper, Fig. 5)
    lag = stab["lag_damping_per_rev"]
    assert (lag.sel(layup="symmetric_b") > lag.sel(layup="baseline")).all()
    # Figs. 13-14, quick: full-scale negative pitch-lag, the two quasi-steady series
    section = report.split("## Unsteady aerodynamics on the full-scale rotor")[1]
    assert "fullscale_rotor" in section and "propulsive" in section
    assert "not run in quick mode" in section and "Paper: Fig. 13" in section
    png = (out / "figures" / "fig13_fullscale_negative_pitch_lag.png").read_bytes()
    assert png[:4] == b"\x89PNG" and len(png) > 20_000
    qs = xr.open_dataset(out / "stability_quick_fig13_qs.nc", engine="h5netcdf")
    pp = xr.open_dataset(out / "stability_quick_fig13_qs_pitt_peters.nc", engine="h5netcdf")
    assert (qs["status"] == "ok").all() and (pp["status"] == "ok").all()
    assert qs["lag_damping_per_rev"].shape == (1, 1, 3)
    a, b = (d["lag_damping_per_rev"].sel(mu=0.0).item() for d in (qs, pp))
    assert f"| 0 | {a:.4f} | {b:.4f} |" in section
    assert b < a  # hover: Pitt-Peters takes damping off the regressive lag form
    assert summary["timings"]["full-scale sweeps (Figs. 13-14)"] > 0


def test_a_reading_of_the_paper_reaches_every_part(tmp_path, capsys):
    """``--set`` case entries (here the other sign of the printed precone) reach the
    sections, the frequencies and every stability point, and the report names them; the
    frequencies move as the precone does (the steady flap bending couples with the
    pitch-lag coupling: Symmetric A and B split only with precone)."""
    out = tmp_path / "plus"
    assert main(["reproduce", "--out", str(out), "--workers", "0", "--json",
                 "--set", "rotor.precone=5 deg"]) == 0
    assert json.loads(capsys.readouterr().out)["reading"] == {"rotor.precone": "5 deg"}
    assert "`rotor.precone = 5 deg`" in (out / "report.md").read_text()
    plus = xr.open_dataset(out / "frequencies.nc", engine="h5netcdf")["frequency"]
    from rotorelastic.study.reproduce import frequency_table

    minus = frequency_table(("symmetric_a",))["frequency"]
    lag = {"plus": float(plus.sel(layup="symmetric_a", shear_model="kim", mode="lag")),
           "minus": float(minus.sel(layup="symmetric_a", shear_model="kim", mode="lag"))}
    assert abs(lag["plus"] - lag["minus"]) > 1e-3, lag
    stab = xr.open_dataset(out / "stability_quick_kim.nc", engine="h5netcdf")
    assert (stab["status"] == "ok").all()
    assert READING_MARK in str(stab.attrs)


def test_bad_readings_exit_2_naming_the_entry(tmp_path, capsys):
    assert main(["reproduce", "--out", str(tmp_path), "--set", "rotor.precone"]) == 2
    assert "--set" in capsys.readouterr().err
    assert main(["reproduce", "--out", str(tmp_path), "--set", "rotor.precone=5 parsecs"]) == 2
    assert "rotor.precone" in capsys.readouterr().err
