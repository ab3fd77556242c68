"""Aeroelastic tailoring: ply angles of the box walls for the most stable lag mode.

The design variables are the angles of the two outer plies of each wall laminate
``[theta_2/(90/0)_3]`` (the Table 2 family of the seed paper): one angle ``side`` for the
side walls (left = trailing edge, right = leading edge; pitch-lag coupling) and one angle
``top_bottom`` for the top and bottom walls (pitch-flap coupling). The wall pattern fixes
the signs:

``SYMMETRIC``: top = bottom = theta_tb, left = right = theta_s (Symmetric A at
theta_s = +30, B at -30, C at theta_tb = +30, D at -30).
``ANTISYMMETRIC``: top = -theta_tb, bottom = +theta_tb, left = -theta_s, right = +theta_s
(circumferentially uniform, extension-twist: Antisymmetric A at (30, 30), B at (-30, -30)).

The objective is the smallest lag damping over a set of advance ratios, each about the
propulsively trimmed equilibrium (``study.advance.walk``: ``trim.trim`` and
``stability.analyse`` with the case's models), maximized by COBYLA (derivative-free;
each evaluation is a few trims) subject to the rotating fundamental torsion frequency
>= a minimum (4.5 /rev by default). A ply at theta + 180 deg is the same ply, so the
search is unbounded and each angle is wrapped into
[-90, 90) (:func:`wrap_deg`) before the design is built. The angles are those of
``config/data/layups.yaml``: on the top and bottom walls from x toward the leading edge, on
the side walls from x toward up.
"""

from __future__ import annotations

import enum
import math
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field

import numpy as np
from scipy.optimize import minimize

from rotorelastic.config import build_blade, preset_layups
from rotorelastic.config.build import case_models
from rotorelastic.config.schema import WallsSpec
from rotorelastic.config.vehicle import case_target
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.models import FlightCondition, TrimKind
from rotorelastic.modes import rotating_modes
from rotorelastic.section import ShearModel
from rotorelastic.study.advance import stability_rotor, walk
from rotorelastic.study.design import fundamental_frequencies


class WallPattern(enum.Enum):
    """Signs of the outer-ply angles on the four walls (see the module docstring)."""

    SYMMETRIC = "symmetric"
    ANTISYMMETRIC = "antisymmetric"


def wrap_deg(angle: float) -> float:
    """The same ply direction in [-90, 90) deg."""
    return float((float(angle) + 90.0) % 180.0 - 90.0)


def wall_layups(side_deg: float, top_bottom_deg: float,
                pattern: WallPattern = WallPattern.SYMMETRIC) -> WallsSpec:
    """Wall layups ``[theta_2/(90/0)_3]`` for the two design angles (deg)."""
    s, t = float(side_deg), float(top_bottom_deg)
    lam = "[{:.6g}_2/(90/0)_3]".format
    if pattern is WallPattern.SYMMETRIC:
        return WallsSpec(top=lam(t), bottom=lam(t), left=lam(s), right=lam(s))
    return WallsSpec(top=lam(-t), bottom=lam(t), left=lam(-s), right=lam(s))


def with_walls(case, walls: WallsSpec):
    """A copy of the case with its box sections' wall layups replaced.

    A box is the thin-walled one (``type: box``) or the finite-element one (``type: fe``
    without a mesh file: the same walls, every ply meshed). A spanwise blade
    (``blade.stations``) is tailored at every station whose section is a box (the other
    stations, e.g. a root fitting given by its stiffnesses, keep theirs); a uniform blade
    in its ``section``.
    """
    from rotorelastic.config.schema import BoxSectionSpec, FESectionSpec

    def is_box(section) -> bool:
        return isinstance(section, BoxSectionSpec) or (
            isinstance(section, FESectionSpec) and section.mesh is None)

    blade = case.blade
    if blade is not None and isinstance(blade.stations, tuple):
        stations = tuple(
            st.model_copy(update={"section": st.section.model_copy(
                update={"layup": None, "walls": walls})})
            if is_box(st.section) else st
            for st in blade.stations
        )
        if not any(is_box(st.section) for st in stations):
            raise InputError("blade.stations", "no box section",
                             "tailoring needs box sections at some stations")
        return case.model_copy(update={"blade": blade.model_copy(update={"stations": stations})})
    sec = case.section
    if not is_box(sec):
        raise InputError("section", type(case.section).__name__,
                         "tailoring needs a box section (box, or fe without a mesh file)")
    section = sec.model_copy(update={"layup": None, "walls": walls})
    return case.model_copy(update={"section": section})


@dataclass(frozen=True)
class Design:
    """One evaluated design.

    Attributes
    ----------
    side_deg, top_bottom_deg : float
        Outer-ply angles (deg).
    lag_damping : tuple of float
        Lag damping per rev at each advance ratio (nan where the trim failed).
    torsion_per_rev : float
        Rotating fundamental torsion frequency (per rev).
    lag_per_rev : float
        Rotating fundamental lag frequency (per rev): the ply angles move it too.
    """

    side_deg: float
    top_bottom_deg: float
    lag_damping: tuple[float, ...]
    torsion_per_rev: float
    lag_per_rev: float = math.nan

    @property
    def min_lag_damping(self) -> float:
        d = np.asarray(self.lag_damping)
        return float(np.min(d)) if np.all(np.isfinite(d)) else -math.inf


@dataclass(frozen=True)
class TailorResult:
    """The optimum of :func:`tailor` with the designs it evaluated and a reference layup."""

    pattern: WallPattern
    advance_ratios: tuple[float, ...]
    torsion_min: float
    optimum: Design
    history: tuple[Design, ...]
    reference_name: str
    reference: Design | None
    converged: bool
    message: str = field(default="")


def evaluate(case, side_deg: float, top_bottom_deg: float, advance_ratios: Sequence[float],
             pattern: WallPattern = WallPattern.SYMMETRIC, ct_sigma: float | None = None,
             walls: WallsSpec | None = None, torsion_min: float = -math.inf) -> Design:
    """Lag damping over the advance ratios (propulsive trim) and torsion frequency of a design.

    ``walls`` overrides the angles (e.g. a preset layup as the reference). A design whose
    torsion frequency is below ``torsion_min`` is not trimmed (its damping is nan).
    """
    c = with_walls(case, walls or wall_layups(side_deg, top_bottom_deg, pattern))
    shear = ShearModel(c.shear)
    freq = fundamental_frequencies(rotating_modes(build_blade(c, shear), n_modes=10))
    if freq["torsion"] < torsion_min:
        return Design(float(side_deg), float(top_bottom_deg), (math.nan,) * len(advance_ratios),
                      float(freq["torsion"]), float(freq["lag"]))
    rotor = stability_rotor(c, shear)
    cts = float(ct_sigma if ct_sigma is not None else c.flight.ct_sigma)
    conditions = [FlightCondition(float(mu), cts) for mu in advance_ratios]
    damping = [math.nan if step.point is None else step.point.lag_damping
               for step in walk(rotor, conditions, case_target(c, TrimKind.PROPULSIVE),
                                case_models(c))]
    return Design(float(side_deg), float(top_bottom_deg), tuple(damping),
                  float(freq["torsion"]), float(freq["lag"]))


def reference_design(case, layup: str, advance_ratios: Sequence[float],
                     pattern: WallPattern = WallPattern.SYMMETRIC,
                     ct_sigma: float | None = None) -> Design:
    """A preset layup evaluated as a design (:func:`evaluate`; its angles nan)."""
    w = preset_layups()[layup]
    return evaluate(case, math.nan, math.nan, advance_ratios, pattern, ct_sigma,
                    walls=WallsSpec(top=w.top, bottom=w.bottom, left=w.left, right=w.right))


def tailor(
    case,
    advance_ratios: Sequence[float] = (0.1, 0.25, 0.4),
    pattern: WallPattern = WallPattern.SYMMETRIC,
    torsion_min: float = 4.5,
    start: tuple[float, float] = (-30.0, 0.0),
    max_evaluations: int = 30,
    step_deg: float = 15.0,
    ct_sigma: float | None = None,
    reference: str | None = "antisymmetric_a",
    progress: Callable[[int, int], None] | None = None,
) -> TailorResult:
    """Maximize the minimum lag damping over ``advance_ratios`` by the two ply angles.

    ``progress(done, total)`` is called after each evaluated design (total: the most
    evaluations, plus one for the reference layup).

    Parameters
    ----------
    case : Case
        A case with a box section (its walls are replaced) and a vehicle.
    advance_ratios : sequence of float
        mu at which the helicopter is trimmed and the lag damping found (-).
    pattern : WallPattern
    torsion_min : float
        Smallest allowed rotating torsion frequency (per rev).
    start : (side_deg, top_bottom_deg)
        Starting angles (deg).
    max_evaluations : int
        Designs evaluated by COBYLA at most (>= 4). A design below ``torsion_min`` costs
        one modal analysis, no trims.
    step_deg : float
        COBYLA's initial trust radius (deg).
    ct_sigma : float, optional
        Weight coefficient over solidity (default: the case's).
    reference : str, optional
        Preset layup evaluated the same way for comparison.
    """
    mus = tuple(float(m) for m in advance_ratios)
    if not mus:
        raise InputError("advance_ratios", mus, "at least one advance ratio")
    if max_evaluations < 4:
        raise InputError("max_evaluations", max_evaluations, "at least 4 (COBYLA, 2 angles)")
    if reference is not None and reference not in preset_layups():
        raise InputError("reference", reference, f"a preset layup: {', '.join(preset_layups())}")
    with_walls(case, wall_layups(0.0, 0.0, pattern))  # a case tailoring can change
    history: list[Design] = []
    cache: dict[tuple[float, float], Design] = {}

    def design(x) -> Design:
        key = (round(wrap_deg(x[0]), 9), round(wrap_deg(x[1]), 9))
        if key not in cache:
            cache[key] = evaluate(case, key[0], key[1], mus, pattern, ct_sigma,
                                  torsion_min=torsion_min)
            history.append(cache[key])
            if progress is not None:
                progress(len(history), max_evaluations + (reference is not None))
        return cache[key]

    def objective(x):
        m = design(x).min_lag_damping
        return -m if math.isfinite(m) else 1.0  # a failed trim: far worse than any design

    cons = [{"type": "ineq", "fun": lambda x: design(x).torsion_per_rev - torsion_min}]
    res = minimize(objective, np.asarray(start, float), method="COBYLA", constraints=cons,
                   options={"rhobeg": step_deg, "maxiter": max_evaluations, "tol": 0.5})
    feasible = [d for d in history if d.torsion_per_rev >= torsion_min
                and math.isfinite(d.min_lag_damping)]
    if not feasible:
        raise SolutionError("no evaluated design meets the torsion frequency constraint")
    best = max(feasible, key=lambda d: d.min_lag_damping)
    ref = None
    if reference is not None:
        ref = reference_design(case, reference, mus, pattern, ct_sigma)
        if progress is not None:
            total = max_evaluations + 1
            progress(total, total)
    return TailorResult(pattern, mus, float(torsion_min), best, tuple(history),
                        reference or "", ref, bool(res.success), str(res.message))


__all__ = [
    "Design",
    "TailorResult",
    "WallPattern",
    "evaluate",
    "reference_design",
    "tailor",
    "wall_layups",
    "with_walls",
    "wrap_deg",
]
