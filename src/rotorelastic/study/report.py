"""The report of the seed paper's study: Markdown and the figures it shows, from the
Datasets of ``study.reproduce`` (no file is written here: ``rotorelastic reproduce`` saves
the text and draws each :class:`FigureSpec` with ``rotorelastic.plots.report``)."""

from __future__ import annotations

import enum
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

import numpy as np
import xarray as xr

from rotorelastic.config import from_unit, load_case_data, to_unit
from rotorelastic.study.reproduce import (
    AERO_SERIES,
    FIG13_PAPER,
    FIG14_MU,
    FIG14_PAPER,
    FULLSCALE_LAYUPS,
    AeroSeries,
    aero_findings,
    fig12_errors,
    fig14_dataset,
    series_sweep,
    stability_findings,
)


class FigureKind(enum.Enum):
    """The figures of the report."""

    DAMPING = "damping"  # lines of lag damping against mu: {name: (mu, damping)}
    THRUST_DAMPING = "thrust_damping"  # against C_T/sigma: {name: (ct_sigma, damping)}
    ERROR_BARS = "error_bars"  # grouped bars: {series: {layup: percent}}
    SHEAR_FACTORS = "shear_factors"  # {layup: (k_h, k_v)}
    FAN = "fan"  # a modes.FanPlot


@dataclass(frozen=True)
class FigureSpec:
    """What one figure of the report shows: its kind, title and data."""

    kind: FigureKind
    title: str
    data: Any


@dataclass(frozen=True)
class StudyReport:
    """The report's Markdown and its figures by file name (under ``figures/``)."""

    markdown: str
    figures: dict[str, FigureSpec] = field(default_factory=dict)


def markdown_table(headers: list[str], rows: list[list[str]]) -> str:
    line = "| " + " | ".join(headers) + " |"
    rule = "|" + "|".join("---" for _ in headers) + "|"
    body = ["| " + " | ".join(r) + " |" for r in rows]
    return "\n".join([line, rule, *body])



def _table1() -> str:
    case = load_case_data({"preset": "model_rotor"})
    r, v, flight = case.rotor, case.vehicle, case.flight
    assert r is not None and v is not None and flight is not None  # the preset has them
    assert r.mass_per_length is not None
    inch = from_unit(1.0, "in", "m")
    rows = [
        ["Number of blades", f"{r.blades}"],
        ["Rotor radius R, in.", f"{r.radius / inch:.1f}"],
        ["Chord c, in.", f"{r.aerodynamic_chord / inch:.2f}"],
        ["Rotor speed, rpm", f"{to_unit(r.rotor_speed, 'rad/s', 'rpm'):.0f}"],
        ["Lock number", f"{r.lock_number}"],
        ["Solidity N c / (pi R)", f"{r.derived_solidity:.4f}"],
        ["Thrust ratio C_T/sigma", f"{flight.ct_sigma}"],
        ["Hub length x_hub/R", f"{r.hub_length / r.radius:.3f}"],
        ["Precone, deg", f"{to_unit(r.precone, 'rad', 'deg'):.0f}"],
        ["Pretwist, deg", f"{to_unit(r.pretwist, 'rad', 'deg'):.0f}"],
        ["Mass per length, slug/ft", f"{to_unit(r.mass_per_length, 'kg/m', 'slug/ft'):.5f}"],
        ["Hub vertical offset h/R", f"{v.hub_height}"],
        ["Flat plate area f/(pi R^2)", f"{v.flat_plate_area}"],
        [
            "Tail rotor radius, solidity, x/R, h/R",
            f"{v.tail_rotor_radius}, {v.tail_rotor_solidity}, {v.tail_rotor_position}, "
            f"{v.tail_rotor_height}",
        ],
        [
            "Horizontal tail x/R, S/(pi R^2)",
            f"{v.horizontal_tail_position}, {v.horizontal_tail_area}",
        ],
    ]
    return markdown_table(["Parameter (Table 1)", "Value used"], rows)



def _stability_report(data: Mapping[str, xr.Dataset], figures: dict[str, FigureSpec]) -> list[str]:
    """Markdown blocks of the stability sweeps and the findings table; the figures they
    show are added to ``figures``."""

    kim = data["fig5_7_kim"] if "fig5_7_kim" in data else data["quick_kim"]
    none = data.get("fig8_10_none")
    errs = data.get("fig12_mu035")
    lag = kim["lag_damping_per_rev"]
    mus = kim.mu.values

    def series(ds, layups, suffix=""):
        lags = ds["lag_damping_per_rev"]
        return {f"{x.replace('_', ' ')}{suffix}": (mus, lags.sel(layup=x).values)
                for x in layups if x in ds.layup.values}

    blocks = ["## Aeroelastic stability at the propulsive trim (Figs. 5-10, 12)",
              "Each point: the Table 1 helicopter trimmed in level flight (six equilibrium "
              "equations with the blade response, `trim.trim`; hover: thrust trim at zero tilt), "
              "then Floquet on the linearized equations about the trimmed response "
              "(`trim.trim` and `stability.analyse`), model rotor, 8 modes, quasi-steady "
              "aerodynamics, C_T/sigma = 0.08; run by the sweep engine "
              "(`analysis: stability`). Lag damping per rev, positive = stable."]
    figs: list[tuple[str, tuple[str, ...], str]] = [
            ("fig5_pitch_lag", ("baseline", "symmetric_a", "symmetric_b"), "Fig. 5: pitch-lag"),
            ("fig6_pitch_flap", ("baseline", "symmetric_c", "symmetric_d"), "Fig. 6: pitch-flap"),
            ("fig7_tension_pitch", ("baseline", "antisymmetric_a", "antisymmetric_b"),
             "Fig. 7: tension-pitch")]
    for name, layups, title in figs:
        if any(x in kim.layup.values for x in layups if x != "baseline"):
            figures[f"{name}.png"] = FigureSpec(FigureKind.DAMPING, f"{title} (kim)",
                                                series(kim, layups))
            blocks.append(f"![{title}](figures/{name}.png)")
    if none is not None:
        shear_figs: tuple[tuple[str, tuple[str, ...], str], ...] = (
                ("fig8_shear_sym_ab", ("symmetric_a", "symmetric_b"), "Fig. 8"),
                ("fig9_shear_base_c", ("baseline", "symmetric_c"), "Fig. 9"),
                ("fig10_shear_anti_ab", ("antisymmetric_a", "antisymmetric_b"), "Fig. 10"))
        for name, layups, title in shear_figs:
            s = {**series(kim, layups, ", kim"), **series(none, layups, ", no shear")}
            figures[f"{name}.png"] = FigureSpec(FigureKind.DAMPING,
                                                f"{title}: shear kim vs none", s)
            blocks.append(f"![{title}](figures/{name}.png)")
    rows = [[f"{m:g}", *[f"{float(lag.sel(layup=x, mu=m)):.4f}" for x in kim.layup.values]]
            for m in mus]
    blocks.append(markdown_table(["mu", *[str(x) for x in kim.layup.values]], rows))
    failed = int((kim["status"] != "ok").sum())
    if failed:
        blocks.append(f"{failed} point(s) failed (NaN above); errors in the store.")
    if errs is not None and 0.35 in [float(m) for m in mus]:
        e = fig12_errors(kim, errs)
        bars = {lab: {str(x): float(e["error_percent"].sel(layup=x, shear=sh))
                      for x in e.layup.values}
                for sh, lab in (("none", "no shear"), ("unity", "SCF = 1"))}
        figures["fig12_shear_errors.png"] = FigureSpec(
            FigureKind.ERROR_BARS, "Fig. 12: |a_s - a| / a_s at mu = 0.35", bars)
        blocks.append("![Fig. 12](figures/fig12_shear_errors.png)")
        blocks.append(markdown_table(
            ["layup", "kim", "no shear", "SCF = 1", "error none %", "error SCF=1 %"],
            [[str(x), f"{float(e['kim'].sel(layup=x)):.4f}",
              f"{float(e['other'].sel(layup=x, shear='none')):.4f}",
              f"{float(e['other'].sel(layup=x, shear='unity')):.4f}",
              f"{float(e['error_percent'].sel(layup=x, shear='none')):.1f}",
              f"{float(e['error_percent'].sel(layup=x, shear='unity')):.1f}"]
             for x in e.layup.values]))
    findings = stability_findings(kim, none, errs)
    yes: dict[object, str] = {True: "yes", False: "no", None: "-"}
    blocks.append("### The paper's findings beside ours")
    blocks.append(markdown_table(["the paper states", "we compute", "agree?"],
                         [[str(f["paper"]), str(f["ours"]), yes[f["agree"]]] for f in findings]))
    blocks.append("Agreement: the sign of the effect and, where the paper gives a number, within "
                  "25 % of it. The model rotor's box is designed to the paper's Table 3 "
                  "frequencies (its dimensions are not published), so magnitudes may differ. "
                  "Under other readings of the paper's ambiguous inputs (`--set`, e.g. the "
                  "other sign of the printed precone) and with the mechanism of each result "
                  "(the damping contributions): docs/findings.md.")
    return blocks



def _aero_report(data: Mapping[str, xr.Dataset], figures: dict[str, FigureSpec]) -> list[str]:
    """Markdown blocks of Figs. 13-14 (the :func:`study.reproduce.aero_grids` sweeps by
    name); the figures they show are added to ``figures``."""
    yes: dict[object, str] = {True: "yes", False: "no", None: "-"}
    sweeps = {s: ds for s in AERO_SERIES if (ds := series_sweep(data, s)) is not None}
    run = list(sweeps)
    blocks = [
        "## Unsteady aerodynamics on the full-scale rotor (Figs. 13-14)",
        "Each point: the full-scale BO-105-like rotor (preset `fullscale_rotor`: R = 193.7 in, "
        "Lock number 7, solidity 0.089, hover tip Mach number 0.7) with the Table 1 "
        "helicopter, trimmed propulsively (the seed's coupled vehicle trim; hover: thrust "
        "trim at zero tilt), then Floquet about the trimmed response, 8 modes, kim shear, "
        "one cold-started point of `study.advance.advance_ratio_sweep` per condition, run "
        "by the sweep engine (`study.reproduce.aero_point`). The seed states no thrust for "
        "Fig. 13: C_T/sigma = 0.08 (Table 1) and 0.10 (where its Fig. 14 turns unstable). "
        "docs/findings.md finding 9 took the wind-tunnel trim at the drag-balance tilt; "
        "these are the propulsive trim. Lag damping per rev, positive = stable.",
        markdown_table(["series", "method", "points ok"], [
            [s.label, s.method,
             _ok_count(data, s) if s in run else "not run in quick mode"]
            for s in AERO_SERIES]),
    ]
    if len(run) < len(AERO_SERIES):
        blocks.append("Quick mode: the negative pitch-lag layup at mu = 0, 0.2, 0.35 with the "
                      "quasi-steady series only; the unsteady series (20-60 s a point, its "
                      "trim carrying the LB loads) and the Baseline layup are in `--full`.")
    layups = [str(x) for x in FULLSCALE_LAYUPS
              if any(x in ds.layup.values for ds in sweeps.values())]
    for layup in layups:
        lines = {}
        for s in run:
            ds = sweeps[s]
            if layup not in ds.layup.values:
                continue
            for c in ds.ct_sigma.values:
                lag = ds["lag_damping_per_rev"].sel(layup=layup, ct_sigma=c)
                lines[f"{s.label}, C_T/sigma {float(c):g}"] = (ds.mu.values, lag.values)
        name = f"fig13_{layup}.png"
        figures[name] = FigureSpec(FigureKind.DAMPING,
                                   f"Fig. 13: {layup.replace('_', ' ')}", lines)
        blocks.append(f"![Fig. 13, {layup}](figures/{name})")
        blocks.append(f"*{layup}: the three series at each C_T/sigma. Paper: {FIG13_PAPER}*")
        mus = sorted({float(m) for x in lines.values() for m in x[0]})
        rows = [[f"{m:g}", *[_cell(x, m) for x in lines.values()]] for m in mus]
        blocks.append(markdown_table(["mu", *lines], rows))
    f14 = fig14_dataset(data)
    if f14.ct_sigma.size < 2:
        blocks.append(f"Fig. 14 (C_T/sigma = 0.06 ... 0.10 at mu = {FIG14_MU:g}): `--full`.")
    else:
        lag = f14["lag_damping_per_rev"]
        lines14 = {s.label: (f14.ct_sigma.values, lag.sel(series=s.name).values) for s in run}
        figures["fig14_thrust.png"] = FigureSpec(
            FigureKind.THRUST_DAMPING,
            f"Fig. 14: {FULLSCALE_LAYUPS[1].replace('_', ' ')}, mu = {FIG14_MU:g}", lines14)
        blocks.append("![Fig. 14](figures/fig14_thrust.png)")
        blocks.append(f"*{FULLSCALE_LAYUPS[1]} at mu = {FIG14_MU:g}. Paper: {FIG14_PAPER}*")
        blocks.append(markdown_table(
            ["C_T/sigma", *lines14],
            [[f"{float(c):g}", *[_status_cell(f14, s.name, c) for s in run]]
             for c in f14.ct_sigma.values]))
    failed = _failures(data)
    if failed:
        blocks.append("Failed points (recorded in the stores, blank above; `--retry-failed` "
                      "computes them again):")
        blocks.append(markdown_table(["sweep", "point", "error"], failed))
    blocks.append("### The paper's statements beside ours")
    blocks.append(markdown_table(["the paper states", "we compute", "agree?"],
                                 [[str(f["paper"]), str(f["ours"]), yes[f["agree"]]]
                                  for f in aero_findings(data)]))
    return blocks


def _cell(line: tuple[Any, Any], mu: float) -> str:
    x, y = (np.asarray(v, float) for v in line)
    at = np.flatnonzero(np.isclose(x, mu))
    if not at.size:
        return ""
    v = y[at[0]]
    return f"{v:.4f}" if np.isfinite(v) else "failed"


def _status_cell(ds: xr.Dataset, series: str, ct_sigma: Any) -> str:
    v = float(ds["lag_damping_per_rev"].sel(series=series, ct_sigma=ct_sigma))
    return f"{v:.4f}" if np.isfinite(v) else str(
        ds["status"].sel(series=series, ct_sigma=ct_sigma).values)


def _ok_count(data: Mapping[str, xr.Dataset], series: AeroSeries) -> str:
    parts = [d for f in (13, 14) if (d := series_sweep(data, series, f)) is not None]
    ok = sum(int((d["status"] == "ok").sum()) for d in parts)
    return f"{ok} of {sum(int(d['status'].size) for d in parts)}"


def _failures(data: Mapping[str, xr.Dataset]) -> list[list[str]]:
    rows = []
    for name, ds in data.items():
        stacked = ds[["status", "error"]].stack(point=list(ds["status"].dims))
        for i in range(stacked.sizes["point"]):
            one = stacked.isel(point=i)
            if str(one["status"].values) != "ok":
                at = ", ".join(f"{k} = {one[k].values}" for k in ds["status"].dims)
                error = str(one["error"].values).strip().splitlines()
                text = error[0] if error else str(one["status"].values)
                rows.append([name, at, text if len(text) <= 120 else text[:119] + "…"])
    return rows


def _coupling(ds, layup, name: str, diagonal: str) -> str:
    """A coupling term, shown as 0 when it is round-off against sqrt(GJ x diagonal)."""
    value = float(ds[name].sel(layup=layup))
    scale = (float(ds["GJ"].sel(layup=layup)) * float(ds[diagonal].sel(layup=layup))) ** 0.5
    return "0" if abs(value) < 1e-9 * scale else f"{value:+.3g}"



def study_report(
    sections: xr.Dataset,
    freqs: xr.Dataset,
    fan: Any,
    stab: Mapping[str, xr.Dataset],
    timings: Mapping[str, float],
    reading: Mapping[str, Any] | None = None,
    aero: Mapping[str, xr.Dataset] | None = None,
) -> StudyReport:
    """The report from ``section_table``, ``frequency_table``, ``fan_dataset``'s FanPlot,
    the collected stability sweeps, the run times (s) and, where given, the collected
    sweeps of ``study.reproduce.aero_grids`` by name (Figs. 13-14)."""
    reading = dict(reading or {})
    figures: dict[str, FigureSpec] = {}
    factors = {k: (float(sections["k_h"].sel(layup=k)), float(sections["k_v"].sel(layup=k)))
               for k in sections.layup.values}
    figures["fig11_shear_correction.png"] = FigureSpec(
        FigureKind.SHEAR_FACTORS, "Shear correction factors of the box section", factors)
    figures["fan_plot.png"] = FigureSpec(FigureKind.FAN, "Fan plot of the rotating blade", fan)
    stability_blocks = _stability_report(stab, figures)
    aero_blocks = _aero_report(aero, figures) if aero else []
    rows3 = []
    for layup in freqs.layup.values:
        cells = [str(layup)]
        for mode in ("lag", "flap", "torsion"):
            ours = float(freqs["frequency"].sel(layup=layup, shear_model="kim", mode=mode))
            ref = float(freqs["paper"].sel(layup=layup, mode=mode))
            cells.append(f"{ours:.3f} / {ref:.3f} ({100 * (ours / ref - 1):+.1f} %)")
        for shear in ("unity", "none"):
            tor = freqs["frequency"].sel(layup=layup, shear_model=shear, mode="torsion")
            cells.append(f"{float(tor):.3f}")
        rows3.append(cells)
    rows2 = [
        [
            str(k),
            str(sections["named_coupling"].sel(layup=k).values),
            f"{float(sections['k_h'].sel(layup=k)):.3f}",
            f"{float(sections['k_v'].sel(layup=k)):.3f}",
            f"{float(sections['GJ'].sel(layup=k)):.3f}",
            _coupling(sections, k, "K_extension_twist", "EA"),
            _coupling(sections, k, "K_twist_flap", "EI_flap"),
            _coupling(sections, k, "K_twist_lag", "EI_lag"),
        ]
        for k in sections.layup.values
    ]
    report = "\n\n".join(
        [
            "# The seed paper's study, reproduced by rotorelastic",
            "Every number below was computed by this run; the paper's values are beside ours "
            "where it prints them. Data: `sections.nc`, `frequencies.nc`, `fan.nc`, "
            "`stability_*.nc` (the sweep stores under `sweeps/` resume on a rerun).",
            ("Reading of the paper (case entries every layup takes): "
             + ", ".join(f"`{k} = {v}`" for k, v in sorted(reading.items()))
             if reading else "The presets as they are (no `--set` reading)."),
            "## Table 1: model rotor and vehicle",
            _table1(),
            "The box dimensions and nonstructural mass are not in the paper; they were designed "
            "so that the Baseline layup gives the paper's Table 3 row (see `rotorelastic "
            "design-section`).",
            "## Table 2: layups, their couplings and section properties (kim shear)",
            markdown_table(
                [
                    "layup",
                    "coupling named by the paper",
                    "k_h",
                    "k_v",
                    "GJ (N m^2)",
                    "K ext-twist (N m)",
                    "K twist-flap",
                    "K twist-lag",
                ],
                rows2,
            ),
            "Every named coupling sign is checked by a static cantilever test "
            "(tests/validation/test_table2_couplings.py).",
            "![Fig. 11 analogue: shear correction factors](figures/fig11_shear_correction.png)",
            "## Table 3: rotating fundamental frequencies at 660 rpm (per rev)",
            markdown_table(
                [
                    "layup",
                    "lag: ours / paper",
                    "flap: ours / paper",
                    "torsion: ours / paper",
                    "torsion, SCF = 1",
                    "torsion, no shear",
                ],
                rows3,
            ),
            "## Fan plot (Baseline)",
            "![Fan plot](figures/fan_plot.png)",
            *stability_blocks,
            *aero_blocks,
            "## Run times (s)",
            markdown_table(["part", "seconds"], [[k, f"{v:.2f}"] for k, v in timings.items()]),
        ]
    )
    return StudyReport(report + "\n", figures)
