"""``rotorelastic stability``: lag damping over advance ratio and thrust."""

from __future__ import annotations

import contextlib
import json
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from rotorelastic.cli import app
from rotorelastic.cli._options import (
    PLOT_SUFFIXES,
    check_finite,
    output_path,
    parse_range,
    write_atomically,
)
from rotorelastic.errors import InputError

if TYPE_CHECKING:
    from rotorelastic.section import ShearModel
    from rotorelastic.stability.analysis import StabilityMethod

AERO_CHOICES = ("quasi-steady", "unsteady")


def _range(name: str, text: str) -> np.ndarray:
    """Advance ratios (0 to 1) or thrust coefficients C_T/sigma (0 to 0.3)."""
    if name == "--ct-sigma":
        values = parse_range(name, text, 0.0, 0.3)
        if values.min() <= 0.0:
            raise InputError(name, text, "C_T/sigma > 0")
        return values
    return parse_range(name, text, 0.0, 1.0)


def _enum(name: str, value: str, kind: type, allowed: str):
    try:
        return kind(value)
    except ValueError:
        raise InputError(name, value, f"must be one of {allowed}") from None


def stability_rows(cfg: Any, mu: np.ndarray, ct_sigma: np.ndarray, aero: str,
                   shear: ShearModel | None, method: StabilityMethod,
                   trim_kind: str = "wind-tunnel", progress: bool = False) -> list[dict[str, Any]]:
    """One row per (C_T/sigma, mu) condition (the JSON of docs/cli.md); ``progress``
    shows a bar on stderr when there is more than one condition."""
    with _progress(progress and len(mu) * len(ct_sigma) > 1, len(mu) * len(ct_sigma)) as tick:
        return _stability_rows(cfg, mu, ct_sigma, aero, shear, method, trim_kind, tick)


@contextlib.contextmanager
def _progress(show: bool, total: int):
    """A progress bar on stderr (stdout stays for results); yields the step function."""
    if not show:
        yield lambda: None
        return
    from rich.progress import Progress

    with Progress(console=Console(stderr=True), transient=True) as bar:
        task = bar.add_task("stability points", total=total)
        yield lambda: bar.advance(task)


def _stability_rows(cfg, mu, ct_sigma, aero, shear, method, trim_kind, tick):
    from rotorelastic.stability.equilibrium import analyse, moment_trim
    from rotorelastic.stability.unsteady import analyse_unsteady, unsteady_option
    from rotorelastic.study.analyses import stability_rotor
    if aero not in AERO_CHOICES:
        raise InputError("--aero", aero, "must be quasi-steady or unsteady")
    if trim_kind not in ("propulsive", "wind-tunnel"):
        raise InputError("--trim", trim_kind, "must be propulsive or wind-tunnel")
    if trim_kind == "propulsive" and aero == "unsteady":
        raise InputError("--trim", trim_kind, "unsteady aerodynamics runs with --trim wind-tunnel "
                         "(the propulsive trim uses quasi-steady loads)")
    if trim_kind == "propulsive":
        return _propulsive_rows(cfg, mu, ct_sigma, shear, method, tick)
    if cfg.rotor is None:
        raise InputError("rotor", "(missing)", "the case needs a rotor (or preset: model_rotor)")
    rotor = stability_rotor(cfg, shear)
    drag = cfg.vehicle.flat_plate_area if cfg.vehicle is not None else 0.0
    rows = []
    for cts in ct_sigma:
        controls, reference = None, None
        for m in mu:
            eq = moment_trim(rotor, float(cts), float(m), drag, initial=controls)
            if aero == "unsteady":
                _, res, _ = analyse_unsteady(rotor, unsteady_option(rotor), eq, method,
                                             reference)
            else:
                _, res = analyse(rotor, eq, method, reference)
            controls, reference = eq.controls, res
            rows.append(_row(m, cts, res, eq.flight.shaft_tilt, eq.controls))
            tick()
    return rows


def _row(mu, ct_sigma, res, shaft_tilt: float, controls) -> dict[str, Any]:
    """One JSON row: the condition, the lag mode, the trim and every mode."""
    return {
        "mu": float(mu),
        "ct_sigma": float(ct_sigma),
        "lag_damping_per_rev": res.lag_damping,
        "lag_frequency_per_rev": res.lag_frequency,
        "shaft_tilt_deg": float(np.rad2deg(shaft_tilt)),
        "least_damped": {
            "label": res.labels[res.least_damped],
            "damping_per_rev": float(res.damping[res.least_damped]),
            "frequency_per_rev": float(res.frequency[res.least_damped]),
        },
        "unstable_modes": list(res.unstable),
        "controls_deg": {
            "collective": float(np.rad2deg(controls.collective)),
            "cosine": float(np.rad2deg(controls.cosine)),
            "sine": float(np.rad2deg(controls.sine)),
        },
        "modes": [
            {"label": lab, "damping_per_rev": float(d), "frequency_per_rev": float(f)}
            for lab, d, f in zip(res.labels, res.damping, res.frequency, strict=True)
        ],
    }


def _propulsive_rows(cfg, mu, ct_sigma, shear, method, tick) -> list[dict[str, Any]]:
    """Rows about the propulsive trim of the case's helicopter (the seed's coupled trim)."""
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.stability.trimmed import trimmed_stability
    from rotorelastic.study.analyses import stability_rotor
    if cfg.vehicle is None:
        raise InputError("vehicle", "(missing)", "--trim propulsive needs the case's vehicle")
    rotor = stability_rotor(cfg, shear)
    vehicle = build_vehicle(cfg)
    rows = []
    for cts in ct_sigma:
        reference, initial = None, None
        for m in mu:
            point = trimmed_stability(rotor, vehicle, float(cts), float(m), method,
                                      reference=reference, initial=initial)
            res, tr = point.result, point.trim
            reference = res
            initial = tr.variable_history[-1] if len(tr.variable_history) else None
            rows.append(_row(m, cts, res, tr.shaft_tilt, tr.controls))
            tick()
    return rows


@app.command()
def stability(
    case: Annotated[Path, typer.Argument(help="Case file (YAML)")],
    mu: Annotated[str, typer.Option(help="Advance ratios, START:STOP:STEP or one value")] = "0",
    ct_sigma: Annotated[str | None, typer.Option(
        "--ct-sigma", help="C_T/sigma, START:STOP:STEP or one value (default: case)")] = None,
    aero: Annotated[str, typer.Option(help="quasi-steady or unsteady")] = "quasi-steady",
    shear: Annotated[str | None, typer.Option(help="kim, unity or none")] = None,
    method: Annotated[str, typer.Option(help="floquet or constant")] = "floquet",
    json_out: Annotated[bool, typer.Option("--json", help="Print one JSON document")] = False,
    plot: Annotated[Path | None, typer.Option(help="Lag damping against mu (PNG)")] = None,
    trim_kind: Annotated[str | None, typer.Option(
        "--trim", help="propulsive (free flight, the default with quasi-steady aero) or "
        "wind-tunnel (moment trim; the default with unsteady aero)")] = None,
) -> None:
    """Aeroelastic stability (lag damping) of the trimmed rotor over advance ratio."""
    from rotorelastic.config import load_case
    from rotorelastic.section import ShearModel
    from rotorelastic.stability.analysis import StabilityMethod
    mus = _range("--mu", mu)
    output_path("--plot", plot, PLOT_SUFFIXES)
    cfg = load_case(case)
    if ct_sigma is None:
        if cfg.flight is None:
            raise InputError("--ct-sigma", "(missing)", "give --ct-sigma or flight.ct_sigma")
        cts = np.array([cfg.flight.ct_sigma])
    else:
        cts = _range("--ct-sigma", ct_sigma)
    shear_model = None if shear is None else _enum("--shear", shear, ShearModel, "kim, unity, none")
    how = _enum("--method", method, StabilityMethod, "floquet, constant")
    trim_note = ""
    if trim_kind is None:
        trim_kind = "wind-tunnel" if aero == "unsteady" else "propulsive"
        if aero == "unsteady":
            trim_note = " (the default with unsteady aerodynamics)"
    rows = stability_rows(cfg, mus, cts, aero, shear_model, how, trim_kind,
                          progress=not json_out)
    check_finite(rows, "stability")
    if plot is not None:
        from rotorelastic.plots.stability import damping_plot

        series = {}
        for c in cts:
            sel = [r for r in rows if r["ct_sigma"] == float(c)]
            series[f"C_T/sigma = {c:g}"] = ([r["mu"] for r in sel],
                                            [r["lag_damping_per_rev"] for r in sel])
        title = f"{cfg.name or case.stem}: {how.value}, {aero}"
        write_atomically(plot, lambda tmp: damping_plot(series, tmp, title=title))
    if json_out:
        doc = {"method": how.value, "aero": aero, "trim": trim_kind, "rows": rows}
        typer.echo(json.dumps(doc, indent=2))
        return
    table = Table(title=f"Lag damping ({how.value}, {aero}, {trim_kind} trim{trim_note})")
    for col in ("C_T/sigma", "mu", "lag damping /rev", "lag freq /rev", "shaft tilt deg",
                "least damped", "/rev"):
        table.add_column(col, justify="right")
    for r in rows:
        low = r["least_damped"]
        table.add_row(f"{r['ct_sigma']:.3f}", f"{r['mu']:.3f}", f"{r['lag_damping_per_rev']:.5f}",
                      f"{r['lag_frequency_per_rev']:.4f}", f"{r['shaft_tilt_deg']:.2f}",
                      low["label"], f"{low['damping_per_rev']:.5f}")
    console = Console(width=130)
    console.print(table)
    for r in rows:
        if r["unstable_modes"]:
            console.print(f"UNSTABLE at C_T/sigma = {r['ct_sigma']:.3f}, mu = {r['mu']:.3f}: "
                          + ", ".join(r["unstable_modes"]))
