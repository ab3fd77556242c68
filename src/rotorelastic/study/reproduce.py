"""The seed paper's study, computed: its tables and figures as labelled datasets.

Each function computes one part of the paper's study with the package's presets and
returns an xarray Dataset (units in attributes) with the paper's published values beside
ours where the paper prints numbers. Nothing here writes files; the command line
(``rotorelastic reproduce``) saves the datasets, draws the figures and writes the report.
"""

from __future__ import annotations

from collections.abc import Mapping
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from rotorelastic.config import build_blade, build_box, from_unit, load_case_data, preset_layups
from rotorelastic.config.loader import override
from rotorelastic.errors import InputError
from rotorelastic.inflow import PerturbationInflow
from rotorelastic.modes import FanPlot, fan_plot, rotating_modes
from rotorelastic.section import HoopReduction, ShearModel, box_section_properties
from rotorelastic.stability.analysis import lag_mode_index
from rotorelastic.study.advance import Aerodynamics, TrimKind, advance_ratio_sweep
from rotorelastic.study.design import fundamental_frequencies
from rotorelastic.study.sweep import Grid

TABLE2_LAYUPS = (
    "baseline",
    "symmetric_a",
    "symmetric_b",
    "symmetric_c",
    "symmetric_d",
    "antisymmetric_a",
    "antisymmetric_b",
)

TABLE3 = {  # the seed paper, Table 3 (per rev at 660 rpm): lag, flap, torsion
    "baseline": (0.721, 1.12, 5.02),
    "symmetric_a": (0.701, 1.13, 5.32),
    "symmetric_b": (0.701, 1.13, 5.32),
    "symmetric_c": (0.720, 1.12, 5.67),
    "symmetric_d": (0.720, 1.12, 5.67),
    "antisymmetric_a": (0.701, 1.12, 6.28),
    "antisymmetric_b": (0.701, 1.12, 6.28),
}

NAMED_COUPLING = {
    "baseline": "none",
    "symmetric_a": "positive pitch-lag (lag back / pitch down)",
    "symmetric_b": "negative pitch-lag (lag back / pitch up)",
    "symmetric_c": "positive pitch-flap (flap up / pitch down)",
    "symmetric_d": "negative pitch-flap (flap up / pitch up)",
    "antisymmetric_a": "positive tension-pitch (tension / pitch down)",
    "antisymmetric_b": "negative tension-pitch (tension / pitch up)",
}


Reading = Mapping[str, Any]
"""Case entries by dotted path (``{"rotor.precone": "5 deg"}``) that set a reading of the
paper where it is silent or ambiguous; applied on top of the preset with each layup."""


def layup_case(layup: str, reading: Reading | None = None):
    """The model-rotor case with one Table 2 layup, under a reading of the paper."""
    data: dict[str, Any] = {"preset": "model_rotor", "section": {"layup": layup}}
    for path, value in sorted((reading or {}).items()):
        data = override(data, path, value)
    return load_case_data(data)


def section_table(layups: tuple[str, ...] = TABLE2_LAYUPS,
                  reading: Reading | None = None) -> xr.Dataset:
    """Section stiffness terms and shear correction factors of the layups (Table 2, Fig. 11)."""
    terms = {
        "EA": (0, 0, "N", "axial stiffness"),
        "GJ": (3, 3, "N m^2", "torsion stiffness"),
        "EI_flap": (4, 4, "N m^2", "flapwise bending stiffness"),
        "EI_lag": (5, 5, "N m^2", "chordwise (lag) bending stiffness"),
        "K_extension_twist": (0, 3, "N m", "extension-twist coupling stiffness"),
        "K_twist_flap": (3, 4, "N m^2", "twist-flap bending coupling stiffness"),
        "K_twist_lag": (3, 5, "N m^2", "twist-lag bending coupling stiffness"),
        "kGA_chordwise": (1, 1, "N", "chordwise shear stiffness with its correction"),
        "kGA_flapwise": (2, 2, "N", "flapwise shear stiffness with its correction"),
    }
    data: dict[str, list[float]] = {k: [] for k in terms}
    kh, kv, walls = [], [], []
    for layup in layups:
        case = layup_case(layup, reading)
        # the presets' reduction: per ply, the seed's Eq. 3a
        props = box_section_properties(build_box(case, case.section), ShearModel.KIM,
                                       HoopReduction(case.section.hoop_reduction))
        for name, (i, j, _, _) in terms.items():
            data[name].append(float(props.stiffness[i, j]))
        kh.append(props.shear_correction[0])
        kv.append(props.shear_correction[1])
        w = preset_layups()[layup]
        walls.append(f"top {w.top}, bottom {w.bottom}, left {w.left}, right {w.right}")
    ds = xr.Dataset(
        {name: ("layup", vals, {"units": terms[name][2], "long_name": terms[name][3]})
         for name, vals in data.items()},
        coords={"layup": list(layups)},
        attrs={"Conventions": "CF-1.10", "source": "kim shear, the presets' hoop reduction"},
    )
    ds["layup"].attrs["long_name"] = "layup of the box walls (Table 2)"
    ds["k_h"] = ("layup", kh, {"units": "1", "long_name": "chordwise shear correction"})
    ds["k_v"] = ("layup", kv, {"units": "1", "long_name": "flapwise shear correction"})
    ds["walls"] = ("layup", walls, {"long_name": "wall layups in stacking notation"})
    ds["named_coupling"] = ("layup", [NAMED_COUPLING.get(x, "") for x in layups],
                            {"long_name": "the coupling the seed names for the layup"})
    return ds


def frequency_table(
    layups: tuple[str, ...] = TABLE2_LAYUPS,
    shear_models: tuple[ShearModel, ...] = (ShearModel.KIM, ShearModel.UNITY, ShearModel.NONE),
    reading: Reading | None = None,
) -> xr.Dataset:
    """Rotating fundamental frequencies (Table 3) for each layup and shear model."""
    kinds = ("lag", "flap", "torsion")
    ours = np.zeros((len(layups), len(shear_models), len(kinds)))
    for a, layup in enumerate(layups):
        case = layup_case(layup, reading)
        for b, shear in enumerate(shear_models):
            modes = rotating_modes(build_blade(case, shear), n_modes=10)
            f = fundamental_frequencies(modes)
            ours[a, b] = [f[k] for k in kinds]
    paper = np.array([TABLE3.get(x, (np.nan,) * 3) for x in layups])
    ds = xr.Dataset(
        {
            "frequency": (("layup", "shear_model", "mode"), ours,
                          {"units": "1/rev", "long_name": "rotating fundamental frequency"}),
            "paper": (("layup", "mode"), paper,
                      {"units": "1/rev", "long_name": "rotating fundamental frequency, the "
                       "seed's Table 3", "source": "seed, Table 3"}),
        },
        coords={
            "layup": ("layup", list(layups), {"long_name": "layup of the box walls (Table 2)"}),
            "shear_model": ("shear_model", [s.value for s in shear_models],
                            {"long_name": "transverse shear model"}),
            "mode": ("mode", list(kinds), {"long_name": "kind of the fundamental mode"}),
        },
        attrs={"Conventions": "CF-1.10"},
    )
    ds["difference_percent"] = 100 * (ds["frequency"].sel(shear_model="kim") / ds["paper"] - 1)
    ds["difference_percent"].attrs.update(
        {"units": "percent", "long_name": "kim frequency against Table 3"})
    return ds


def fan_dataset(
    layup: str = "baseline", rpm: np.ndarray | None = None, reading: Reading | None = None
) -> tuple[xr.Dataset, FanPlot]:
    """Fan plot of the model rotor (frequencies in Hz over rpm)."""
    rpm = np.arange(0.0, 801.0, 25.0) if rpm is None else np.asarray(rpm, float)
    fan = fan_plot(build_blade(layup_case(layup, reading)), rpm * from_unit(1.0, "rpm", "rad/s"),
                   n_modes=8)
    ds = xr.Dataset(
        {
            "frequency_hz": (("rpm", "mode_index"), np.asarray(fan.frequency_hz),
                             {"units": "Hz", "long_name": "rotating natural frequency"}),
            "label": (("rpm", "mode_index"), [[k.value for k in row] for row in fan.kinds],
                      {"long_name": "mode kind (largest kinetic-energy share)"}),
        },
        coords={"rpm": ("rpm", rpm, {"units": "1/min",
                                     "long_name": "rotor speed (revolutions per minute)"}),
                "mode_index": ("mode_index", np.arange(1, fan.frequency_hz.shape[1] + 1),
                               {"units": "1", "long_name": "mode number by frequency"})},
        attrs={"Conventions": "CF-1.10"},
    )
    return ds, fan


# --- Aeroelastic stability at the propulsively trimmed equilibrium (Figs. 5-10, 12) -----

STABILITY_MU = (0.0, 0.05, 0.1, 0.15, 0.2, 0.25, 0.3, 0.35, 0.4)
SHEAR_PAIRS = ("symmetric_a", "symmetric_b", "baseline", "symmetric_c", "antisymmetric_a",
               "antisymmetric_b")  # Figs. 8, 9 and 10: with (kim) and without shear
FIG12_MU = 0.35

PAPER_FINDINGS = {  # the seed paper's stated stability results (model rotor, quasi-steady)
    "symmetric_b_increase": "Symmetric B (negative pitch-lag) stabilizes: lag damping up to "
                            "+170 % vs baseline (Fig. 5)",
    "symmetric_a_margin": "Symmetric A (positive pitch-lag) destabilizes; its margin improves "
                          "with mu (Fig. 5)",
    "symmetric_cd": "Symmetric D (negative pitch-flap) stabilizes, C destabilizes (Fig. 6)",
    "antisymmetric_a_increase": "Antisymmetric A (positive tension-pitch): up to +890 % vs "
                                "baseline (Fig. 7)",
    "antisymmetric_b": "Antisymmetric B less stable than baseline (Fig. 7)",
    "symmetric_a_shear": "Symmetric A unstable without shear, stable with it (Fig. 8)",
    "error_none": "error of no shear at mu = 0.35: 3.7-21 % (Fig. 12)",
    "error_unity": "error of SCF = 1 at mu = 0.35: 0.2-13.4 % (Fig. 12)",
}


def _stability_grid(layups, shear, mu, reading: Reading) -> Grid:
    return Grid(axes={"layup": list(layups), "mu": list(mu)},
                fixed={"preset": "model_rotor", "shear": shear, "method": "floquet",
                       **reading})


def stability_grids(full: bool, reading: Reading | None = None) -> dict[str, Grid]:
    """The sweeps of the stability figures (``analysis: stability`` points).

    ``full``: the seven Table 2 layups with kim shear over mu = 0 ... 0.4 (Figs. 5-7),
    the six layups of Figs. 8-10 without shear, and the seven layups at mu = 0.35 with no
    shear and SCF = 1 (Fig. 12). Quick: Baseline and Symmetric B at three advance ratios.
    ``reading``: case entries every point takes (dotted paths), e.g. the other sign of
    the precone.
    """
    reading = dict(reading or {})
    if not full:
        return {"quick_kim": _stability_grid(("baseline", "symmetric_b"), "kim",
                                             (0.0, 0.2, 0.35), reading)}
    return {
        "fig5_7_kim": _stability_grid(
            ("baseline", "symmetric_b", "antisymmetric_a", "symmetric_a", "symmetric_c",
             "symmetric_d", "antisymmetric_b"), "kim", STABILITY_MU, reading),
        "fig12_mu035": Grid(axes={"layup": list(TABLE2_LAYUPS), "shear": ["none", "unity"]},
                            fixed={"preset": "model_rotor", "mu": FIG12_MU,
                                   "method": "floquet", **reading}),
        "fig8_10_none": _stability_grid(SHEAR_PAIRS, "none", STABILITY_MU, reading),
    }


def _increase(ds: xr.Dataset, layup: str, mu: float | None = None) -> float:
    """Lag damping of ``layup`` relative to the baseline (%), at ``mu`` or the largest over mu."""
    lag = ds["lag_damping_per_rev"]
    rel = 100 * (lag.sel(layup=layup) / lag.sel(layup="baseline") - 1)
    return float(rel.sel(mu=mu)) if mu is not None else float(rel.max())


def _has(ds: xr.Dataset | None, *layups: str) -> bool:
    return ds is not None and all(x in ds.layup.values for x in layups)


def stability_findings(
    kim: xr.Dataset, none: xr.Dataset | None = None, errors: xr.Dataset | None = None
) -> list[dict[str, object]]:
    """The paper's stated stability findings beside ours, from collected sweeps.

    Parameters
    ----------
    kim : Dataset
        ``collect`` of a (layup, mu) sweep with kim shear.
    none : Dataset, optional
        The same without shear.
    errors : Dataset, optional
        (layup, shear) at mu = 0.35 with shear none and unity.

    Returns
    -------
    list of dict
        ``key``, ``paper`` (the statement), ``ours`` (text), ``agree`` (True, False or
        None where not decided by a sign or a range).
    """
    rows: list[dict[str, object]] = []
    lag = kim["lag_damping_per_rev"]
    mus = [float(m) for m in kim.mu.values]

    def add(key, ours, agree):
        rows.append({"key": key, "paper": PAPER_FINDINGS[key], "ours": ours, "agree": agree})

    if _has(kim, "baseline", "symmetric_b"):
        top = _increase(kim, "symmetric_b")
        at = ", ".join(f"mu = {m:g}: {_increase(kim, 'symmetric_b', m):+.0f} %" for m in mus)
        add("symmetric_b_increase", f"up to {top:+.0f} % ({at})",
            bool(top > 0 and abs(top - 170) <= 0.25 * 170))
    if _has(kim, "symmetric_a", "baseline") and len(mus) > 2:
        a = lag.sel(layup="symmetric_a").values
        pos = np.array(mus) > 0
        slope = float(np.polyfit(np.array(mus)[pos], a[pos], 1)[0])
        below = bool(np.all(a < lag.sel(layup="baseline").values))
        add("symmetric_a_margin",
            f"below baseline at {'every' if below else 'not every'} mu; {a.min():.4f} .. "
            f"{a.max():.4f} /rev, least-squares slope over mu > 0: {slope:+.4f} /rev per unit mu",
            bool(below and slope > 0))
    if _has(kim, "symmetric_c", "symmetric_d", "baseline"):
        d = [_increase(kim, "symmetric_d", m) for m in mus]
        c = [_increase(kim, "symmetric_c", m) for m in mus]
        add("symmetric_cd", f"D {min(d):+.0f} .. {max(d):+.0f} %, C {min(c):+.0f} .. "
            f"{max(c):+.0f} % over mu = {mus[0]:g} .. {mus[-1]:g}",
            bool(min(d) > 0 and max(c) < 0))
    if _has(kim, "antisymmetric_a", "baseline"):
        top = _increase(kim, "antisymmetric_a")
        add("antisymmetric_a_increase", f"at most {top:+.0f} % "
            f"({_increase(kim, 'antisymmetric_a', mus[-1]):+.0f} % at mu = {mus[-1]:g})",
            bool(top > 0 and abs(top - 890) <= 0.25 * 890))
    if _has(kim, "antisymmetric_b", "baseline"):
        b = [_increase(kim, "antisymmetric_b", m) for m in mus]
        add("antisymmetric_b", f"{min(b):+.0f} .. {max(b):+.0f} % vs baseline over mu",
            bool(max(b) < 0))
    if none is not None and _has(none, "symmetric_a") and _has(kim, "symmetric_a"):
        n = none["lag_damping_per_rev"].sel(layup="symmetric_a").values
        k = lag.sel(layup="symmetric_a").values
        add("symmetric_a_shear", f"no shear: min {np.nanmin(n):+.4f} /rev; kim: min "
            f"{np.nanmin(k):+.4f} /rev", bool(np.nanmin(n) < 0 <= np.nanmin(k)))
    if errors is not None and FIG12_MU in mus:
        e = fig12_errors(kim, errors)
        for shear, key, (lo, hi) in (("none", "error_none", (3.7, 21.0)),
                                     ("unity", "error_unity", (0.2, 13.4))):
            v = e["error_percent"].sel(shear=shear).values
            v = v[np.isfinite(v)]
            if v.size:
                add(key, f"{v.min():.1f}-{v.max():.1f} % ({v.size} layups)",
                    bool(abs(v.min() - lo) <= max(1.0, 0.25 * lo)
                         and abs(v.max() - hi) <= 0.25 * hi))
    return rows


def fig12_errors(kim: xr.Dataset, errors: xr.Dataset) -> xr.Dataset:
    """|a_s - a| / a_s x 100 at mu = 0.35: a_s with kim shear, a without shear or SCF = 1."""
    layups = [x for x in errors.layup.values if x in kim.layup.values]
    a_s = kim["lag_damping_per_rev"].sel(mu=FIG12_MU, layup=layups)
    a = errors["lag_damping_per_rev"].sel(layup=layups)
    err = 100 * abs(a_s - a) / abs(a_s)
    return xr.Dataset({"error_percent": err.drop_vars("mu", errors="ignore"),
                       "kim": a_s.drop_vars("mu", errors="ignore"), "other": a})


# --- Unsteady aerodynamics on the full-scale rotor (Figs. 13-14) -------------------------

FULLSCALE_LAYUPS = ("fullscale_baseline", "fullscale_negative_pitch_lag")
"""The two layups of Figs. 13-14: the uncoupled baseline and negative pitch-lag."""
FIG13_MU = (0.0, 0.1, 0.2, 0.3, 0.35, 0.4)  # the seed's range, 0 ... 0.4, with Fig. 14's mu
FIG13_CT_SIGMA = (0.08, 0.10)  # Table 1's thrust and the one where Fig. 14 turns unstable
QUICK_AERO_CT_SIGMA = (0.08,)
FIG14_MU = 0.35
FIG14_CT_SIGMA = (0.06, 0.07, 0.08, 0.09, 0.10)
QUICK_AERO_MU = (0.0, 0.2, 0.35)
FIG13_14_TRIM = TrimKind.PROPULSIVE  # the seed's coupled propulsive trim (its Eqs. 8-10)

FIG13_PAPER = ("Fig. 13 (full-scale rotor, Baseline and negative pitch-lag): with the "
               "negative pitch-lag coupling the lag damping rises gradually with forward "
               "speed (except near hover); for both layups the unsteady loads make the lag "
               "mode less stable than the quasi-steady ones, most at mu > 0.3.")
FIG14_PAPER = ("Fig. 14 (negative pitch-lag, mu = 0.35, C_T/sigma 0.06 to 0.10): the "
               "unsteady effect grows with thrust; at C_T/sigma = 0.1 the unsteady lag "
               "damping is negative while the quasi-steady one is still stable.")


@dataclass(frozen=True)
class AeroSeries:
    """One line of Figs. 13-14: the section loads and the inflow of the stability equations.

    ``name`` names its sweeps (``fig13_NAME``, ``fig14_NAME``), ``label`` its line.
    """

    name: str
    label: str
    aero: Aerodynamics
    dynamic_inflow: PerturbationInflow

    @property
    def method(self) -> str:
        """The series' method in words: trim, section loads, inflow of the stability."""
        loads = ("Leishman-Beddoes attached-flow loads, in the trim (`trim.trim` with "
                 "unsteady models) and "
                 "with their circulatory states in the Floquet system"
                 if self.aero is Aerodynamics.UNSTEADY else "quasi-steady loads")
        inflow = ("the four blades and the Pitt-Peters inflow states as one multiblade "
                  "system; the least damped lag 1 form"
                  if self.dynamic_inflow is PerturbationInflow.PITT_PETERS
                  else "single blade, the trim's steady Drees inflow held fixed")
        return f"propulsive trim, {loads}; stability: {inflow}"


AERO_SERIES = (
    AeroSeries("qs", "quasi-steady", Aerodynamics.QUASI_STEADY, PerturbationInflow.NONE),
    AeroSeries("unsteady", "unsteady (LB)", Aerodynamics.UNSTEADY, PerturbationInflow.NONE),
    AeroSeries("qs_pitt_peters", "quasi-steady + Pitt-Peters", Aerodynamics.QUASI_STEADY,
               PerturbationInflow.PITT_PETERS),
)


def fullscale_case(layup: str, reading: Reading | None = None):
    """The full-scale rotor case (Figs. 13-14) with one of its layups, under a reading."""
    data: dict[str, Any] = {"preset": "fullscale_rotor", "section": {"layup": layup}}
    for path, value in sorted((reading or {}).items()):
        data = override(data, path, value)
    return load_case_data(data)


_AERO_POINT_KEYS = {"layup", "mu", "ct_sigma", "aero", "dynamic_inflow", "trim", "method"}


def aero_point(params: Mapping[str, Any]) -> dict[str, Any]:
    """One point of Figs. 13-14: the full-scale rotor trimmed, then its modes.

    Parameters: ``layup`` (a full-scale layup), ``mu`` (V / Omega R), ``ct_sigma``,
    ``aero`` (quasi-steady, unsteady), ``dynamic_inflow`` (none, pitt-peters), ``trim``
    (propulsive, wind-tunnel), ``method`` (floquet, constant), and dotted case entries
    (the reading). The point is ``study.advance.advance_ratio_sweep`` at one condition
    (started cold, so that the point does not depend on its neighbours). Results:
    ``lag_damping_per_rev`` and ``lag_frequency_per_rev`` of the fundamental lag mode (per
    rev; with dynamic inflow its least damped multiblade form), ``lag_form`` (its label),
    the least damped mode's damping, and the trim (``shaft_tilt_deg``, ``collective_deg``,
    ``cyclic_cosine_deg``, ``cyclic_sine_deg``). A trim that fails raises, which the sweep
    records as a failed point.
    """
    unknown = sorted(k for k in params if k not in _AERO_POINT_KEYS and "." not in k)
    if unknown:
        raise InputError("sweep parameter", unknown,
                         f"known: {', '.join(sorted(_AERO_POINT_KEYS))}, or a dotted case path")
    reading = {k: v for k, v in params.items() if "." in k}
    case = fullscale_case(str(params["layup"]), reading)
    point = advance_ratio_sweep(
        case, [float(params["mu"])], [float(params["ct_sigma"])], aero=params["aero"],
        trim=params.get("trim", FIG13_14_TRIM.value), method=params.get("method", "floquet"),
        dynamic_inflow=params.get("dynamic_inflow", "none"))[0]
    low = point.least_damped
    return {
        "lag_damping_per_rev": point.lag_damping,
        "lag_frequency_per_rev": point.lag_frequency,
        "lag_form": point.labels[lag_mode_index(point.labels, point.damping)],
        "least_damped_damping_per_rev": point.damping[low],
        "least_damped": point.labels[low],
        "shaft_tilt_deg": float(np.rad2deg(point.shaft_tilt)),
        "collective_deg": float(np.rad2deg(point.collective)),
        "cyclic_cosine_deg": float(np.rad2deg(point.cyclic_cosine)),
        "cyclic_sine_deg": float(np.rad2deg(point.cyclic_sine)),
    }


def aero_grids(full: bool, reading: Reading | None = None) -> dict[str, Grid]:
    """The sweeps of Figs. 13-14 (:func:`aero_point` points), one per series and figure.

    ``full``: the three series of :data:`AERO_SERIES` for both full-scale layups at
    C_T/sigma = 0.08 and 0.10 over mu = 0 ... 0.4 (``fig13_NAME``), and the negative
    pitch-lag layup at mu = 0.35 at the thrusts of Fig. 14 that the first sweeps lack
    (``fig14_NAME``). Quick (``quick_fig13_NAME``): the negative pitch-lag layup at
    C_T/sigma = 0.08 and mu = 0, 0.2, 0.35, the two quasi-steady series only (6 points of
    about 1 s; an unsteady point takes 20-60 s).
    """
    reading = dict(reading or {})
    grids: dict[str, Grid] = {}
    prefix = "" if full else "quick_"  # a store holds one grid: quick and full apart
    for s in AERO_SERIES:
        if not full and s.aero is Aerodynamics.UNSTEADY:
            continue
        fixed = {"aero": s.aero.value, "dynamic_inflow": s.dynamic_inflow.value,
                 "trim": FIG13_14_TRIM.value, "method": "floquet", **reading}
        layups = list(FULLSCALE_LAYUPS) if full else [FULLSCALE_LAYUPS[1]]
        grids[f"{prefix}fig13_{s.name}"] = Grid(
            axes={"layup": layups,
                  "ct_sigma": list(FIG13_CT_SIGMA if full else QUICK_AERO_CT_SIGMA),
                  "mu": list(FIG13_MU if full else QUICK_AERO_MU)}, fixed=fixed)
        extra = [c for c in FIG14_CT_SIGMA if c not in FIG13_CT_SIGMA]
        if full and extra:
            grids[f"fig14_{s.name}"] = Grid(
                axes={"ct_sigma": extra},
                fixed={"layup": FULLSCALE_LAYUPS[1], "mu": FIG14_MU, **fixed})
    return grids


def series_sweep(data: Mapping[str, xr.Dataset], series: AeroSeries,
                 figure: int = 13) -> xr.Dataset | None:
    """The collected sweep of one series for Fig. 13 or 14 (full or quick), if run."""
    return data.get(f"fig{figure}_{series.name}", data.get(f"quick_fig{figure}_{series.name}"))


def fig14_dataset(data: Mapping[str, xr.Dataset]) -> xr.Dataset:
    """Lag damping of the negative pitch-lag layup at mu = 0.35 over C_T/sigma, per series.

    ``data``: the collected :func:`aero_grids` sweeps by name; the points at mu = 0.35 of
    ``fig13_NAME`` and the thrusts of ``fig14_NAME`` together. Returns a Dataset over
    (series, ct_sigma) with ``lag_damping_per_rev`` (NaN where failed or not run) and
    ``status`` ("ok", "failed", "missing" or "not run").
    """
    cts = sorted({float(c) for s in AERO_SERIES for f in (13, 14)
                  if (ds := series_sweep(data, s, f)) is not None for c in ds.ct_sigma.values})
    lag = np.full((len(AERO_SERIES), len(cts)), np.nan)
    status = np.full(lag.shape, "not run", dtype=object)
    for i, s in enumerate(AERO_SERIES):
        parts = []
        f13 = series_sweep(data, s)
        if (f13 is not None and FULLSCALE_LAYUPS[1] in f13.layup.values
                and FIG14_MU in [float(m) for m in f13.mu.values]):
            parts.append(f13.sel(layup=FULLSCALE_LAYUPS[1], mu=FIG14_MU))
        f14 = series_sweep(data, s, 14)
        if f14 is not None:
            parts.append(f14)
        for part in parts:
            for c in part.ct_sigma.values:
                j = cts.index(float(c))
                status[i, j] = str(part["status"].sel(ct_sigma=c).values)
                if "lag_damping_per_rev" in part:
                    lag[i, j] = float(part["lag_damping_per_rev"].sel(ct_sigma=c))
    return xr.Dataset(
        {"lag_damping_per_rev": (("series", "ct_sigma"), lag,
                                 {"units": "1/rev", "long_name": "lag 1 damping (> 0 stable)"}),
         "status": (("series", "ct_sigma"), status.astype(str),
                    {"long_name": "point status: ok, failed, missing or not run"})},
        coords={"series": [s.name for s in AERO_SERIES], "ct_sigma": cts},
        attrs={"layup": FULLSCALE_LAYUPS[1], "mu": FIG14_MU, "Conventions": "CF-1.10"})


def _series(s: AeroSeries, data: Mapping[str, xr.Dataset]) -> xr.DataArray | None:
    ds = series_sweep(data, s)
    return None if ds is None or "lag_damping_per_rev" not in ds else ds["lag_damping_per_rev"]


def aero_findings(data: Mapping[str, xr.Dataset]) -> list[dict[str, object]]:
    """The paper's statements on Figs. 13-14 beside ours, from the :func:`aero_grids` sweeps.

    Returns
    -------
    list of dict
        ``paper`` (the statement), ``ours`` (text), ``agree`` (True, False, or None where
        a series is missing or the seed makes no statement).
    """
    qs, us, pp = (_series(s, data) for s in AERO_SERIES)
    rows: list[dict[str, object]] = []
    neg = FULLSCALE_LAYUPS[1]
    if qs is not None and neg in qs.layup.values:
        mus = [float(m) for m in qs.mu.values if m >= 0.2]
        parts, rising = [], True
        for c in qs.ct_sigma.values:
            v = qs.sel(layup=neg, ct_sigma=c, mu=mus).values
            rising &= bool(len(v) > 1 and np.all(np.diff(v) > 0))
            parts.append(f"C_T/sigma {float(c):g}: " + ", ".join(
                f"{x:.4f}" for x in qs.sel(layup=neg, ct_sigma=c).values))
        rows.append({"paper": "negative pitch-lag: lag damping rises with mu except near "
                              "hover (Fig. 13)",
                     "ours": "quasi-steady over mu = " + ", ".join(
                         f"{float(m):g}" for m in qs.mu.values) + ": " + "; ".join(parts),
                     "agree": rising if len(mus) > 1 else None})
    if qs is not None and us is not None:
        high = [float(m) for m in us.mu.values if m > 0.3]
        diffs = 100 * (us.sel(mu=high) / qs.sel(mu=high, layup=us.layup) - 1)
        ok = diffs.values[np.isfinite(diffs.values)]
        rows.append({"paper": "unsteady less stable than quasi-steady at mu > 0.3, both "
                              "layups (Fig. 13)",
                     "ours": (f"unsteady - quasi-steady: {ok.min():+.1f} .. {ok.max():+.1f} % "
                              f"({ok.size} points at mu = "
                              + ", ".join(f"{m:g}" for m in high) + ")"
                              if ok.size else "no point of both series converged"),
                     "agree": bool(np.all(ok < 0)) if ok.size else None})
    f14 = fig14_dataset(data)
    lag = f14["lag_damping_per_rev"]
    if np.isfinite(lag.sel(series="qs")).any() and np.isfinite(lag.sel(series="unsteady")).any():
        d = (lag.sel(series="unsteady") - lag.sel(series="qs")).dropna("ct_sigma")
        top = f14.ct_sigma.values.max()
        q10, u10 = float(lag.sel(series="qs", ct_sigma=top)), float(
            lag.sel(series="unsteady", ct_sigma=top))
        rows.append({"paper": "the unsteady decrement grows with thrust (Fig. 14)",
                     "ours": "unsteady - quasi-steady at mu = 0.35: " + ", ".join(
                         f"{float(c):g}: {1e3 * float(v):+.2f}e-3" for c, v in
                         zip(d.ct_sigma.values, d.values, strict=True)) + " /rev",
                     "agree": bool(np.all(np.diff(d.values) < 0)) if d.size > 1 else None})
        rows.append({"paper": "at C_T/sigma = 0.1 unsteady unstable, quasi-steady stable "
                              "(Fig. 14)",
                     "ours": f"C_T/sigma {top:g}: quasi-steady {q10:+.4f}, unsteady "
                             + (f"{u10:+.4f} /rev" if np.isfinite(u10) else "failed"),
                     "agree": bool(u10 < 0 < q10) if np.isfinite(u10) else None})
    if qs is not None and pp is not None:
        rel = 100 * (pp / qs - 1)

        def span(values) -> str:
            v = np.asarray(values, float).ravel()
            v = v[np.isfinite(v)]
            return f"{v.min():+.1f} .. {v.max():+.1f} %" if v.size else "no point"

        mus = [float(m) for m in rel.mu.values]
        rows.append({"paper": "(not in the seed: Pitt-Peters dynamic inflow in the stability "
                              "equations)",
                     "ours": "least damped lag form against the single blade: hover "
                             + span(rel.sel(mu=[m for m in mus if m == 0.0]).values)
                             + ", mu >= 0.2 "
                             + span(rel.sel(mu=[m for m in mus if m >= 0.2]).values),
                     "agree": None})
    return rows
