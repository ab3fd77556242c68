"""``rotorelastic explain``: where a mode's damping comes from, and which model parameters
it is most sensitive to.

The case's stability rotor is trimmed at one flight condition (as ``stability``), and
the damping and frequency of every mode are differentiated with respect to named model
parameters by left and right eigenvectors (``stability.sensitivity``). The names are
those of ``standard_parameters``: ``K[i,j]`` (0-based entries of the section's 6x6
stiffness, extension, shear chordwise, shear flapwise, torsion, flap, lag), ``k_h``,
``k_v``, ``lock_number``, ``precone``, ``pretwist``, ``c_d0``, ``lift_slope``,
``damping_flap``, ``damping_lag``, ``damping_torsion``. The damping's physical
contributions (``stability.contributions``: each group of terms' share, summing to the
total under a weighting convention, and beside it the two figures that take none: the
change of the damping with the group switched off and its derivative with the group's
terms scaled) come first. The trim is propulsive (the case's vehicle) or, with
``--trim wind-tunnel``, the isolated rotor's moment trim.
"""

from __future__ import annotations

import dataclasses
import math
import re
from pathlib import Path
from typing import TYPE_CHECKING, Annotated, Any

import numpy as np
import typer
from rich.console import Console
from rich.table import Table

from rotorelastic.cli import app
from rotorelastic.cli._options import (
    PLOT_SUFFIXES,
    MethodChoice,
    ShearChoice,
    TrimChoice,
    or_none,
    output_path,
    print_json,
    stderr_console,
    write_atomically,
)
from rotorelastic.errors import InputError, SolutionError

if TYPE_CHECKING:
    from rotorelastic.stability.contributions import DampingContributions
    from rotorelastic.stability.sensitivity import Parameter, Sensitivity

_ENTRY = re.compile(r"^K\[(\d),(\d)\]$")


def parameter_name(text: str) -> str:
    """The canonical spelling of a parameter name: spaces dropped, ``K[i,j]`` with i <= j
    (the matrix is symmetric), anything else lower case."""
    t = "".join(str(text).split())
    m = _ENTRY.match(t.upper())
    if m:
        i, j = sorted((int(m.group(1)), int(m.group(2))))
        return f"K[{i},{j}]"
    return t.lower()


def choose_parameters(available: tuple[Parameter, ...],
                      names: list[str] | None) -> tuple[Parameter, ...]:
    """The parameters named on the command line (all by default); an unknown name is an
    InputError listing the valid ones."""
    by_name = {p.name: p for p in available}
    if not names:
        return available
    chosen: list[Parameter] = []
    for text in names:
        name = parameter_name(text)
        if name not in by_name:
            raise InputError("--param", text, f"one of {', '.join(by_name)}")
        if by_name[name] not in chosen:
            chosen.append(by_name[name])
    return tuple(chosen)


def contributions_rows(contrib: DampingContributions) -> list[dict[str, Any]]:
    """The JSON rows of the contributions: one per group, then the periodic remainder."""
    rows: list[dict[str, Any]] = [
        {"group": g.value, "damping_per_rev": float(d), "frequency_per_rev": float(f),
         "switched_off_damping_per_rev": float(off),
         "switched_off_change_damping_per_rev": float(change),
         "scaling_d_damping_per_rev": float(sd), "scaling_d_frequency_per_rev": float(sf)}
        for g, d, f, off, change, sd, sf in zip(
            contrib.groups, contrib.damping, contrib.frequency, contrib.switched_off_damping,
            contrib.switched_off_change_damping, contrib.scaling_damping,
            contrib.scaling_frequency, strict=True)]
    rows.append({"group": "periodic coefficients (remainder)",
                 "damping_per_rev": float(contrib.residual_damping),
                 "frequency_per_rev": float(contrib.residual_frequency),
                 "switched_off_damping_per_rev": None,
                 "switched_off_change_damping_per_rev": None,
                 "scaling_d_damping_per_rev": None, "scaling_d_frequency_per_rev": None})
    return rows


CONTRIBUTIONS_NOTE = (
    "share: the group's part of the damping with stiffness terms weighted 2, damping terms 1 "
    "and mass 0 (a convention: any weighting (a, 1+a, 2+a) of mass, damping and stiffness "
    "also sums to the total); change if off: the damping without the group less the total; "
    "d damping/ds: its derivative with the group's terms scaled by s, at s = 1 (these two "
    "take no convention)")


def explain_document(sens: Sensitivity, label: str, top: int | None = None) -> dict[str, Any]:
    """The JSON of ``explain``: the mode and its sensitivities, largest normalized damping
    sensitivity first (``top`` of them, all by default)."""
    m = sens.mode(label)
    order = sens.ranking(label)[: top if top else None]
    rows = []
    for k in order:
        rows.append({
            "parameter": sens.parameters[k],
            "units": sens.units[k],
            "long_name": sens.long_names[k],
            "value": float(sens.values[k]),
            "scale": float(sens.scales[k]),
            "d_damping": float(sens.d_damping[k, m]),
            "d_frequency": float(sens.d_frequency[k, m]),
            "normalized_damping": float(sens.normalized_damping[k, m]),
            "normalized_frequency": float(sens.normalized_frequency[k, m]),
        })
    return {
        "mode": {"label": label, "damping_per_rev": float(sens.damping[m]),
                 "frequency_per_rev": float(sens.frequency[m]),
                 # null where not computed (the analysis reports an infinity there)
                 "separation": or_none(sens.separation[m]),
                 "condition": or_none(sens.condition[m])},
        "method": sens.method.value,
        "held": sens.held.value,
        "units": {"d_damping": "1/rev per unit of the parameter",
                  "normalized_damping": "1/rev (scale * d/dp = d/d ln|p|; scale = the value, "
                                        "sign kept, or a reference size where it is 0)"},
        "sensitivities": rows,
    }


@app.command()
def explain(
    case: Annotated[Path, typer.Argument(help="Case file (YAML)")],
    mu: Annotated[float, typer.Option(help="Advance ratio V / (Omega R), 0 to 0.5")],
    ct_sigma: Annotated[float | None, typer.Option(
        "--ct-sigma", help="C_W/sigma (default: the case's)")] = None,
    mode: Annotated[str, typer.Option(help='Mode label, e.g. "lag 1"')] = "lag 1",
    param: Annotated[list[str] | None, typer.Option(
        "--param", help="A parameter name (repeat for several; default all), e.g. K[3,5], "
        "k_h, lock_number, precone, c_d0, damping_lag")] = None,
    top: Annotated[int, typer.Option(help="Rows of the table and bars of the plot")] = 12,
    shear: Annotated[ShearChoice | None, typer.Option(help="Shear model (default: the case's)")
                     ] = None,
    method: Annotated[MethodChoice, typer.Option(help="Floquet or constant coefficients")] = (
        MethodChoice.FLOQUET),
    trim_kind: Annotated[TrimChoice, typer.Option(
        "--trim", help="propulsive (free flight; needs the case's vehicle) or wind-tunnel "
        "(moment trim at the drag-balance shaft tilt; an isolated rotor)")] = (
        TrimChoice.PROPULSIVE),
    retrim: Annotated[bool, typer.Option(
        "--retrim", help="Total derivatives through the trim (the implicit function "
        "theorem on the converged trim; re-solved trims with the Peters-He inflow) "
        "instead of the frozen equilibrium")] = False,
    json_out: Annotated[bool, typer.Option("--json", help="Print one JSON document")] = False,
    plot: Annotated[Path | None, typer.Option(help="Bars of the top sensitivities (PNG)")
                    ] = None,
) -> None:
    """Where one mode's damping comes from, and its sensitivities to the model parameters."""
    from rotorelastic.config import load_case
    from rotorelastic.config.build import case_models
    from rotorelastic.config.vehicle import case_target
    from rotorelastic.inflow import PerturbationInflow
    from rotorelastic.models import FlightCondition, SteadyInflow, TrimKind
    from rotorelastic.section import ShearModel
    from rotorelastic.stability import analyse
    from rotorelastic.stability.analysis import StabilityMethod
    from rotorelastic.stability.contributions import damping_contributions
    from rotorelastic.stability.sensitivity import (
        point_sensitivity,
        retrimmed_sensitivity,
        standard_parameters,
        trimmed_sensitivity,
    )
    from rotorelastic.study.advance import stability_rotor
    from rotorelastic.trim import trim

    if not (math.isfinite(mu) and 0.0 <= mu <= 0.5):
        raise InputError("--mu", mu, "an advance ratio within [0, 0.5]")
    if ct_sigma is not None and not (math.isfinite(ct_sigma) and 0.0 <= ct_sigma <= 0.3):
        raise InputError("--ct-sigma", ct_sigma, "C_W/sigma within [0, 0.3]")
    if top < 1:
        raise InputError("--top", top, "at least 1")
    output_path("--plot", plot, PLOT_SUFFIXES)
    cfg = load_case(case)
    if ct_sigma is None:
        if cfg.flight is None:
            raise InputError("--ct-sigma", "(missing)", "give --ct-sigma or flight.ct_sigma")
        ct_sigma = cfg.flight.ct_sigma
    if cfg.flight is not None and cfg.flight.dynamic_inflow != "none":
        stderr_console().print(
            f"note: flight.dynamic_inflow = {cfg.flight.dynamic_inflow} is not in explain: "
            "its contributions and sensitivities are those of the single blade with the "
            "trim's steady inflow")
    rotor = stability_rotor(cfg, ShearModel(shear) if shear is not None else None)
    params = choose_parameters(standard_parameters(rotor), param)
    how = StabilityMethod(str(method))
    # the case's models, but the single blade: the sensitivities and contributions are
    # those of its system (the note above says so where the case couples the inflow)
    models = dataclasses.replace(case_models(cfg), dynamic_inflow=PerturbationInflow.NONE)
    solution = trim(rotor, FlightCondition(float(mu), float(ct_sigma)),
                    case_target(cfg, TrimKind(str(trim_kind))), models)
    point = analyse(rotor, solution, models, how)
    if mode not in point.result.labels:
        raise InputError("--mode", mode, f"one of the modes present: "
                         f"{', '.join(point.result.labels)}")
    if retrim and models.inflow is SteadyInflow.PETERS_HE:  # an iteration of trims
        sens = retrimmed_sensitivity(rotor, point, params)
    elif retrim:
        sens = trimmed_sensitivity(rotor, point, params)
    else:
        sens = point_sensitivity(rotor, point, params)
    m = sens.mode(mode)
    if not np.all(np.isfinite(sens.d_damping[:, m])):
        raise SolutionError(f"mode {mode!r} has a near-repeated eigenvalue (relative "
                            f"separation {sens.separation[m]:.2e}): its derivative depends on "
                            "the direction of the change")
    doc = explain_document(sens, mode, top)
    doc.update({"case": str(case), "mu": float(mu), "ct_sigma": float(ct_sigma),
                "trim": str(trim_kind)})
    try:
        assert solution.equilibrium is not None
        contrib = damping_contributions(rotor, solution.equilibrium, mode, how)
        doc["contributions"] = contributions_rows(contrib)
        doc["contributions_conventions"] = CONTRIBUTIONS_NOTE
    except InputError as exc:  # a load model the split does not cover (C81, unsteady)
        doc["contributions"] = None
        doc["contributions_note"] = str(exc)
    if plot is not None:
        from rotorelastic.plots import save_figure
        from rotorelastic.plots.explain import sensitivity_bars

        rows = doc["sensitivities"]
        figure = sensitivity_bars(
            [r["parameter"] for r in rows], [r["normalized_damping"] for r in rows],
            title=f"{cfg.name or case.stem}\n{mode} damping {doc['mode']['damping_per_rev']:.4f}"
                  f" /rev at mu = {mu:g} ({sens.held.value} held fixed)")
        write_atomically(plot, lambda tmp: save_figure(figure, tmp))
    if json_out:
        print_json(doc, "explain")
        return
    md = doc["mode"]
    console = Console(width=130)
    console.print(f"{mode}: damping {md['damping_per_rev']:.5f} /rev, frequency "
                  f"{md['frequency_per_rev']:.4f} /rev at mu = {mu:g}, C_W/sigma = "
                  f"{ct_sigma:g} ({how.value}; {sens.held.value} held fixed)")
    if doc["contributions"] is not None:
        shares = Table(title=f"Where the {mode} damping comes from (/rev; shares sum to the "
                             "total)")
        for col in ("group of terms", "damping share", "frequency share", "change if off",
                    "d damping/ds", "damping if off"):
            shares.add_column(col, justify="right" if col != "group of terms" else "left")

        def cell(value: float | None) -> str:
            return "" if value is None else f"{value:+.5f}"

        for r in doc["contributions"]:
            shares.add_row(r["group"], cell(r["damping_per_rev"]), cell(r["frequency_per_rev"]),
                           cell(r["switched_off_change_damping_per_rev"]),
                           cell(r["scaling_d_damping_per_rev"]),
                           cell(r["switched_off_damping_per_rev"]))
        console.print(shares)
        console.print(CONTRIBUTIONS_NOTE)
    else:
        console.print(f"contributions not split: {doc['contributions_note']}")
    table = Table(title=f"Sensitivities of the {mode} damping (largest first)")
    for col in ("parameter", "value", "units", "d damping/dp", "s d damping/dp /rev",
                "s d freq/dp /rev"):
        table.add_column(col, justify="right" if col != "parameter" else "left")
    for r in doc["sensitivities"]:
        table.add_row(r["parameter"], f"{r['value']:.5g}", r["units"], f"{r['d_damping']:.4e}",
                      f"{r['normalized_damping']:+.4e}", f"{r['normalized_frequency']:+.4e}")
    console.print(table)
    console.print("s d/dp: change per unit relative change of the parameter's size, s = "
                  "value (sign kept: s d/dp = d/d ln|p|; where the value is zero, s = "
                  "sqrt(K_ii K_jj) for a stiffness coupling, 1 deg for an angle, 0.01 for a "
                  "damping ratio)")
