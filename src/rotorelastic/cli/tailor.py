"""``rotorelastic tailor``: ply angles of the box walls for the most stable lag mode."""

from __future__ import annotations

import enum
from pathlib import Path
from typing import Annotated, Any

import typer

from rotorelastic.cli import app
from rotorelastic.cli._options import (
    PLOT_SUFFIXES,
    PatternChoice,
    or_none,
    output_path,
    print_json,
    stderr_console,
)
from rotorelastic.cli.stability import _enum, _range
from rotorelastic.errors import InputError


class MethodChoice(enum.StrEnum):
    """The optimizer of a tailoring."""

    COBYLA = "cobyla"
    SLSQP = "slsqp"


def _design(d) -> dict[str, Any]:
    # null where missing: the angles of a preset reference, the damping of a failed trim
    return {"side_deg": or_none(d.side_deg), "top_bottom_deg": or_none(d.top_bottom_deg),
            "lag_damping_per_rev": [or_none(x) for x in d.lag_damping],
            "min_lag_damping_per_rev": or_none(d.min_lag_damping),
            "torsion_per_rev": or_none(d.torsion_per_rev), "lag_per_rev": or_none(d.lag_per_rev)}


@app.command()
def tailor(
    case: Annotated[Path, typer.Argument(help="Case file (YAML) with a box section and vehicle")],
    mu: Annotated[str, typer.Option(help="Advance ratios, START:STOP:STEP")] = "0.1:0.4:0.15",
    pattern: Annotated[PatternChoice, typer.Option(help="Signs of the outer plies")] = (
        PatternChoice.SYMMETRIC),
    torsion_min: Annotated[float, typer.Option(
        help="Smallest rotating torsion frequency, per rev")] = 4.5,
    start: Annotated[str, typer.Option(help="Starting SIDE,TOP_BOTTOM angles, deg")] = "-30,0",
    max_evaluations: Annotated[int, typer.Option(help="Designs evaluated at most (>= 4)")] = 30,
    reference: Annotated[str, typer.Option(help="Preset layup to compare with")] = (
        "antisymmetric_a"),
    design: Annotated[Path | None, typer.Option(
        help="Design file (YAML): variables, conditions, constraints, optimizer")] = None,
    method: Annotated[MethodChoice | None, typer.Option(
        help="cobyla (derivative-free) or slsqp (total derivatives through the trim); "
        "default cobyla, or the design file's")] = None,
    plot: Annotated[Path | None, typer.Option(
        help="Convergence history figure (.png, .pdf, .svg); slsqp or a design file")] = None,
    json_out: Annotated[bool, typer.Option("--json", help="Print one JSON document")] = False,
) -> None:
    """Outer-ply angles of the side and top/bottom walls that maximize the least lag damping
    over the advance ratios (propulsive trim), with torsion frequency >= --torsion-min; or
    the design file's problem (--design)."""
    from rotorelastic.config import load_case
    from rotorelastic.study.tailor import WallPattern, wall_layups
    from rotorelastic.study.tailor import tailor as run

    output_path("--plot", plot, PLOT_SUFFIXES)
    if design is not None:
        given = {"--mu": mu != "0.1:0.4:0.15", "--pattern": pattern != PatternChoice.SYMMETRIC,
                 "--torsion-min": torsion_min != 4.5, "--start": start != "-30,0",
                 "--max-evaluations": max_evaluations != 30,
                 "--reference": reference != "antisymmetric_a"}
        for name, used in given.items():
            if used:
                raise InputError(name, "given with --design",
                                 "the design file states the problem: leave it out")
        _designed(load_case(case), design, method, plot, json_out)
        return
    mus = _range("--mu", mu)
    how = _enum("--pattern", pattern, WallPattern, "symmetric, antisymmetric")
    try:
        x0 = tuple(float(v) for v in start.split(","))
    except ValueError:
        x0 = ()
    if len(x0) != 2:
        raise InputError("--start", start, "SIDE,TOP_BOTTOM in deg, e.g. -30,0")
    cfg = load_case(case)
    if cfg.vehicle is None:
        raise InputError("vehicle", "(missing)", "the propulsive trim needs the case's vehicle")
    from rich.progress import Progress

    from rotorelastic.config import preset_layups

    if reference and reference not in preset_layups():
        raise InputError("--reference", reference,
                         f"a preset layup: {', '.join(preset_layups())}")
    if method is MethodChoice.SLSQP:
        from rotorelastic.study.optimize import angle_problem

        c, problem = angle_problem(cfg, how, [float(m) for m in mus], torsion_min,
                                   (x0[0], x0[1]), max_evaluations)
        _solved(c, problem, "slsqp", plot, json_out, reference or None, how)
        return
    if plot is not None:
        raise InputError("--plot", str(plot), "a convergence history of --method slsqp or a "
                         "--design file")

    with Progress(console=stderr_console(), transient=True) as bar:
        task = bar.add_task("tailoring: designs", total=max_evaluations)

        def progress(done: int, total: int) -> None:
            bar.update(task, completed=done, total=total)

        res = run(cfg, [float(m) for m in mus], how, torsion_min, x0, max_evaluations,
                  reference=reference or None, progress=progress)
    best = res.optimum
    walls = wall_layups(best.side_deg, best.top_bottom_deg, how)
    doc = {
        "pattern": how.value,
        "advance_ratios": list(res.advance_ratios),
        "torsion_min_per_rev": res.torsion_min,
        "optimum": {**_design(best), "walls": walls.model_dump()},
        "reference": None if res.reference is None else {"layup": res.reference_name,
                                                         **_design(res.reference)},
        "evaluations": len(res.history),
        "converged": res.converged,
        "message": res.message,
        "history": [_design(d) for d in res.history],
    }
    if json_out:
        print_json(doc, "tailor")
        return
    typer.echo(f"optimum ({how.value}): side {best.side_deg:.2f} deg, top/bottom "
               f"{best.top_bottom_deg:.2f} deg after {len(res.history)} designs")
    typer.echo(f"  walls: top {walls.top}, bottom {walls.bottom}, left {walls.left}, "
               f"right {walls.right}")
    typer.echo(f"  min lag damping {best.min_lag_damping:.5f} /rev over mu = "
               f"{', '.join(f'{m:g}' for m in res.advance_ratios)}; torsion "
               f"{best.torsion_per_rev:.3f} /rev, lag {best.lag_per_rev:.3f} /rev")
    if res.reference is not None:
        r = res.reference
        typer.echo(f"  {res.reference_name}: min lag damping {r.min_lag_damping:.5f} /rev, "
                   f"torsion {r.torsion_per_rev:.3f} /rev, lag {r.lag_per_rev:.3f} /rev")


def _designed(cfg, path: Path, method, plot: Path | None, json_out: bool) -> None:
    from rotorelastic.config import load_design
    from rotorelastic.study.optimize import design_problem

    problem = design_problem(load_design(path), cfg)
    _solved(cfg, problem, problem.method if method is None else method.value, plot, json_out,
            None, None)


def _point(problem, p) -> dict[str, Any]:
    from rotorelastic.study.optimize import constraint_values

    g = constraint_values(problem, p)
    return {"variables": {v.name: float(x) for v, x in zip(problem.variables, p.x,
                                                            strict=True)},
            "lag_damping_per_rev": [float(d) for d in p.lag_damping],
            "min_lag_damping_per_rev": p.min_lag_damping,
            "frequencies_per_rev": dict(p.frequencies),
            "largest_violation": float(max(0.0, -g.min())) if len(g) else 0.0,
            "failed": list(p.failed)}


def _solved(cfg, problem, method: str, plot: Path | None, json_out: bool,
            reference: str | None, pattern) -> None:
    """Run the design problem, print it and draw its history."""
    from rich.progress import Progress

    from rotorelastic.study.optimize import optimize_design

    with Progress(console=stderr_console(), transient=True) as bar:
        task = bar.add_task(f"tailoring ({method}): designs", total=None)
        res = optimize_design(cfg, problem, method=method,
                              progress=lambda n: bar.update(task, completed=n))
    ref = None
    if reference is not None:
        from rotorelastic.study.tailor import reference_design

        ref = reference_design(cfg, reference, [c.advance_ratio for c in problem.conditions],
                               pattern, problem.conditions[0].ct_sigma)
    units = {"deg": ("deg", 1.0), "m": ("mm", 1e3)}
    iterations = [_point(problem, p) for p in res.iterates]
    doc: dict[str, Any] = {
        "method": method,
        "conditions": [{"mu": c.advance_ratio, "ct_sigma": c.ct_sigma}
                       for c in problem.conditions],
        "variable_units": {v.name: v.units for v in problem.variables},
        "optimum": _point(problem, res.optimum),
        "start": _point(problem, res.start),
        "reference": None if ref is None else {"layup": reference, **_design(ref)},
        "iterations": iterations,
        "evaluations": res.evaluations,
        "gradients": res.gradients,
        "trims": res.trims,
        "converged": res.converged,
        "message": res.message,
        "seconds": res.seconds,
    }
    if plot is not None:
        from rotorelastic.cli._options import write_atomically
        from rotorelastic.plots import save_figure
        from rotorelastic.plots.design import convergence_figure

        shown = [units[v.units] for v in problem.variables]
        fig = convergence_figure(
            [p.min_lag_damping for p in res.iterates],
            [r["largest_violation"] for r in iterations],
            [[x * s for x, (_, s) in zip(p.x, shown, strict=True)] for p in res.iterates],
            [v.name for v in problem.variables], [u for u, _ in shown],
            [v.lower * s for v, (_, s) in zip(problem.variables, shown, strict=True)],
            [v.upper * s for v, (_, s) in zip(problem.variables, shown, strict=True)],
            title=f"{method}: {res.evaluations} designs, {res.gradients} gradients, "
            f"{res.trims} trims")
        write_atomically(plot, lambda tmp: save_figure(fig, tmp))
    if json_out:
        print_json(doc, "tailor")
        return
    best = res.optimum
    typer.echo(f"optimum ({method}) after {res.evaluations} designs, {res.gradients} "
               f"gradients, {res.trims} trims ({res.message}):")
    for v, x in zip(problem.variables, best.x, strict=True):
        unit, s = units[v.units]
        typer.echo(f"  {v.name}: {x * s:.4g} {unit}")
    typer.echo(f"  min lag damping {best.min_lag_damping:.5f} /rev over mu = "
               f"{', '.join(f'{c.advance_ratio:g}' for c in problem.conditions)} (start "
               f"{res.start.min_lag_damping:.5f})")
    for name, f in best.frequencies.items():
        typer.echo(f"  {name}: {f:.3f} /rev")
    if ref is not None:
        typer.echo(f"  {reference}: min lag damping {ref.min_lag_damping:.5f} /rev")
