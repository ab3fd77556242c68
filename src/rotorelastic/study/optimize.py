"""Gradient-based tailoring: ply angles and ply thicknesses of the box walls, per wall and
per station, for the largest least lag damping over a set of flight conditions, under
frequency and section constraints.

The problem (a design file, ``config.schema.DesignSpec``; :func:`design_problem`)
---------------------------------------------------------------------------------
Variables x: each a ply angle (deg) of some plies of some walls, with a sign per wall
(the symmetric and antisymmetric families of ``study.tailor`` are two signs), or the ply
thickness (m) of some walls, at every box section of the blade or at the stations named.
Each is bounded, [lower, upper]; the optimizer works on x scaled to [0, 1].

Objective: the least lag damping zeta_min(x) = min_i zeta_i(x) over the conditions (mu_i,
C_T/sigma_i), each trimmed (``study.advance.walk``: the case's models, the propulsive
trim of its vehicle or the wind-tunnel trim, hover by the thrust trim) and analysed by
Floquet theory. The minimum is not differentiable where two conditions cross, so SLSQP
maximizes an added variable t under zeta_i(x) >= t (the epigraph form).

Constraints: each listed rotating frequency (``modes.rotating_modes`` of the blade at the
case's rotor speed, the k-th mode of its kind) at least ``margin`` from every integer per
rev, |omega - round(omega)| >= margin; frequency bounds per mode; bounds on EA, GJ, EI and
the mass per length of every tailored section.

Derivatives
-----------
zeta_i: the total derivative through the trim (``stability.sensitivity.
trimmed_sensitivity``: the implicit function theorem on the converged trim and the
adjoint of the Magnus product). Each variable is a sensitivity parameter
(:class:`DesignParameter`) whose perturbed rotor is the case rebuilt at x +- h e_j, modal
basis included, its basis vectors put in the design's order and signs
(``RotorModel.aligned_to``): the reduced models of neighbouring designs are then one
smooth family of matrices, whose eigenvalue derivative is that of the objective the
optimizer sees (the basis moves with the design: holding it fixed was measured to miss
the derivative by 20 % to a factor of 4 on the model rotor's ply angles). The differences
are central ones at 1e-3 of each variable's larger bound: two rebuilt rotors per variable,
shared by the conditions, and two linearizations per variable and condition (forward
differences, half of that, were measured to miss a small derivative near a stationary
point by 20-50 %). Frequencies and section properties: central differences too (a modal
or a section analysis per side, milliseconds).

A design whose trim fails at some condition gets zeta_i = -1 /rev there with a zero
derivative (far below any design, so the optimizer backs off), and is recorded.

COBYLA (derivative-free) takes the same problem in the same scaled variables, the
minimum itself as its objective, with the bounds as constraints.
"""

from __future__ import annotations

import enum
import math
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass, field, replace
from typing import Any

import numpy as np
from numpy.typing import NDArray
from scipy.optimize import minimize

from rotorelastic.config import build_blade
from rotorelastic.config.build import (
    case_models,
    resolve_walls,
    section_from_spec,
    wall_ply_thicknesses,
)
from rotorelastic.config.schema import (
    BoxSectionSpec,
    DesignSpec,
    FESectionSpec,
    WallsSpec,
    WallThicknessSpec,
)
from rotorelastic.config.units import parse_quantity
from rotorelastic.config.vehicle import case_target
from rotorelastic.errors import InputError, SolutionError
from rotorelastic.models import FlightCondition, PerturbationInflow, SteadyInflow, TrimKind
from rotorelastic.modes import rotating_modes
from rotorelastic.rotor import RotorModel
from rotorelastic.section import ShearModel
from rotorelastic.section.box import WALL_NAMES
from rotorelastic.section.laminate import parse_layup
from rotorelastic.stability.analysis import lag_mode_index
from rotorelastic.study.advance import stability_rotor, walk

FAILED_DAMPING = -1.0
"""Lag damping given to a condition whose trim or analysis fails (per rev)."""

RELATIVE_STEP = 1e-3
"""Differences of a variable, a fraction of its larger bound's size."""

SECTION_QUANTITIES = {"axial": (0, 0), "torsion": (3, 3), "flap": (4, 4), "lag": (5, 5)}
"""Section bounds read off the 6x6 stiffness (``frames.GENERALIZED_STRAINS`` order)."""


class VariableKind(enum.Enum):
    ANGLE = "angle"
    THICKNESS = "thickness"


@dataclass(frozen=True)
class DesignVariable:
    """One design variable (the module docstring): an angle in deg or a thickness in m."""

    name: str
    kind: VariableKind
    walls: tuple[tuple[str, float], ...]
    start: float
    lower: float
    upper: float
    plies: tuple[int, ...] | None = None
    stations: tuple[int, ...] | None = None

    @property
    def units(self) -> str:
        return "deg" if self.kind is VariableKind.ANGLE else "m"

    @property
    def size(self) -> float:
        """The scale of its difference steps: its larger bound's size."""
        return max(abs(self.lower), abs(self.upper))


@dataclass(frozen=True)
class DesignProblem:
    """Variables, conditions and constraints of a tailoring (the module docstring)."""

    variables: tuple[DesignVariable, ...]
    conditions: tuple[FlightCondition, ...]
    trim: TrimKind = TrimKind.PROPULSIVE
    margin_modes: tuple[str, ...] = ()
    margin: float = 0.0
    frequency_bounds: tuple[tuple[str, float, float], ...] = ()
    section_bounds: tuple[tuple[str, float, float], ...] = ()
    method: str = "slsqp"
    max_iterations: int = 30
    tolerance: float = 1e-4

    @property
    def lower(self) -> NDArray[np.float64]:
        return np.array([v.lower for v in self.variables])

    @property
    def upper(self) -> NDArray[np.float64]:
        return np.array([v.upper for v in self.variables])

    @property
    def start(self) -> NDArray[np.float64]:
        return np.array([v.start for v in self.variables])

    @property
    def modes(self) -> tuple[str, ...]:
        """Every mode a constraint names."""
        return tuple(dict.fromkeys((*self.margin_modes, *(m for m, _, _ in
                                                          self.frequency_bounds))))


# ---------------------------------------------------------------------------------------
# The design file
# ---------------------------------------------------------------------------------------


def _mode_name(text: str, where: str) -> str:
    parts = text.split()
    if len(parts) != 2 or parts[0] not in ("flap", "lag", "torsion", "axial") or not (
            parts[1].isdigit() and int(parts[1]) >= 1):
        raise InputError(where, text, 'a mode by kind and number, e.g. "lag 1", "torsion 1"')
    return f"{parts[0]} {int(parts[1])}"


def design_problem(spec: DesignSpec, case) -> DesignProblem:
    """The problem of a design file over a case (errors name the design file's field)."""
    variables = []
    for i, v in enumerate(spec.variables):
        where = f"variables[{i}]"
        dim = "angle" if v.type == "angle" else "length"
        values = {}
        for key in ("start", "lower", "upper"):
            value = parse_quantity(getattr(v, key), dim, f"{where}.{key}")
            values[key] = math.degrees(value) if v.type == "angle" else value
        lo, hi, x0 = values["lower"], values["upper"], values["start"]
        if not lo < hi:
            raise InputError(f"{where}.upper", v.upper,
                             f"above lower ({v.lower})")
        if not lo <= x0 <= hi:
            raise InputError(f"{where}.start", v.start, f"within [{v.lower}, {v.upper}]")
        if v.type == "angle" and not (-90.0 <= lo and hi <= 90.0):
            raise InputError(f"{where}.lower", f"[{v.lower}, {v.upper}]",
                             "ply angles within [-90, 90] deg (a ply at theta + 180 deg is "
                             "the same ply)")
        if v.type == "thickness":
            if not lo > 0.0:
                raise InputError(f"{where}.lower", v.lower, "a positive thickness")
            if v.plies is not None:
                raise InputError(f"{where}.plies", v.plies, "plies name an angle's plies; a "
                                 "thickness sets every ply of its walls")
            if any(s != 1.0 for s in v.walls.values()):
                raise InputError(f"{where}.walls", dict(v.walls), "signs of +1: a thickness "
                                 "has no sign")
        if v.plies is not None and (not v.plies or min(v.plies) < 1):
            raise InputError(f"{where}.plies", v.plies, "ply numbers from 1 (outer surface)")
        if any(s not in (-1.0, 1.0) for s in v.walls.values()):
            raise InputError(f"{where}.walls", dict(v.walls), "signs of +1 or -1")
        variables.append(DesignVariable(
            v.name, VariableKind(v.type), tuple(v.walls.items()), x0, lo, hi,
            None if v.plies is None else tuple(v.plies),
            None if v.stations is None else tuple(v.stations)))
    names = [v.name for v in variables]
    if len(set(names)) != len(names):
        raise InputError("variables", names, "distinct names")
    default_ct = case.flight.ct_sigma if case.flight is not None else None
    conditions = []
    for i, c in enumerate(spec.conditions):
        cts = c.ct_sigma if c.ct_sigma is not None else default_ct
        if cts is None:
            raise InputError(f"conditions[{i}].ct_sigma", "(missing)",
                             "a C_T / sigma, here or in the case's flight")
        conditions.append(FlightCondition(float(c.mu), float(cts)))
    margin_modes: tuple[str, ...] = ()
    margin = 0.0
    if spec.frequency_margin is not None:
        margin_modes = tuple(_mode_name(m, f"frequency_margin.modes[{k}]")
                             for k, m in enumerate(spec.frequency_margin.modes))
        margin = float(spec.frequency_margin.margin)
    bounds = []
    for mode, (least, largest) in spec.frequencies.items():
        name = _mode_name(mode, f"frequencies.{mode}")
        lo_v = -math.inf if least is None else float(least)
        hi_v = math.inf if largest is None else float(largest)
        if not lo_v < hi_v:
            raise InputError(f"frequencies.{mode}", [least, largest], "least below largest")
        bounds.append((name, lo_v, hi_v))
    section = []
    if spec.section_bounds is not None:
        for key, pair in spec.section_bounds.model_dump().items():
            if pair is None:
                continue
            lo_v = -math.inf if pair[0] is None else float(pair[0])
            hi_v = math.inf if pair[1] is None else float(pair[1])
            if not lo_v < hi_v:
                raise InputError(f"section_bounds.{key}", list(pair), "least below largest")
            section.append((key, lo_v, hi_v))
    if any(v.kind is VariableKind.THICKNESS for v in variables):
        from rotorelastic.config.build import flight_air

        if flight_air(case) is None:
            k = next(i for i, v in enumerate(variables) if v.kind is VariableKind.THICKNESS)
            raise InputError(f"variables[{k}].type", "thickness",
                             "a case with its air (flight.density or flight.altitude): a "
                             "ply thickness changes the blade's inertia, so its Lock number "
                             "must follow from the air, not be held")
    problem = DesignProblem(tuple(variables), tuple(conditions), TrimKind(spec.trim),
                            margin_modes, margin, tuple(bounds), tuple(section), spec.method,
                            spec.max_iterations, spec.tolerance)
    design_case(case, problem, problem.start)  # every variable reaches a box of this case
    return problem


# ---------------------------------------------------------------------------------------
# A design's case
# ---------------------------------------------------------------------------------------


def _is_box(section) -> bool:
    return isinstance(section, BoxSectionSpec) or (
        isinstance(section, FESectionSpec) and section.mesh is None)


def _box_sections(case) -> list[tuple[int | None, Any]]:
    """(station, section spec) of every box section: the uniform section (station None)
    or each station of a spanwise blade whose section is a box."""
    blade = case.blade
    if blade is not None and isinstance(blade.stations, tuple):
        return [(i, st.section) for i, st in enumerate(blade.stations) if _is_box(st.section)]
    return [(None, case.section)] if _is_box(case.section) else []


def _fmt(angles: Sequence[float]) -> str:
    return "[" + "/".join(f"{a:.12g}" for a in angles) + "]"


def _designed_section(case, spec, station: int | None, problem: DesignProblem,
                      x: NDArray, where: str):
    walls = resolve_walls(spec, where)
    angles = {w: list(parse_layup(walls[w], f"{where}.walls.{w}")) for w in WALL_NAMES}
    thickness = wall_ply_thicknesses(case, spec, where)
    for k, v in enumerate(problem.variables):
        if v.stations is not None and station not in v.stations:
            continue
        for wall, sign in v.walls:
            if v.kind is VariableKind.THICKNESS:
                thickness[wall] = float(x[k])
                continue
            plies = range(1, len(angles[wall]) + 1) if v.plies is None else v.plies
            for p in plies:
                if p > len(angles[wall]):
                    raise InputError(f"variables[{k}].plies", v.plies,
                                     f"plies of the {wall} wall at {where}: 1 to "
                                     f"{len(angles[wall])}")
                angles[wall][p - 1] = sign * float(x[k])
    update: dict[str, Any] = {"layup": None,
                              "walls": WallsSpec(**{w: _fmt(angles[w]) for w in WALL_NAMES})}
    if any(v.kind is VariableKind.THICKNESS for v in problem.variables):
        # the thicknesses are SI floats already (validated as lengths where they were read)
        update["wall_ply_thickness"] = WallThicknessSpec.model_construct(
            None, **{w: float(t) for w, t in thickness.items()})
    return spec.model_copy(update=update)


def design_case(case, problem: DesignProblem, x: Sequence[float] | NDArray):
    """The case with its box sections set to the design x (in the variables' units).

    A design with thickness variables changes the blade's mass: its case leaves out the
    rotor's ``lock_number`` and ``mass_per_length``, which state (and check) the given
    blade, so that the Lock number follows from the case's air and the new inertia."""
    values = np.asarray(x, float)
    if case.rotor is not None and any(v.kind is VariableKind.THICKNESS
                                      for v in problem.variables):
        case = case.model_copy(update={"rotor": case.rotor.model_copy(
            update={"lock_number": None, "mass_per_length": None})})
    boxes = _box_sections(case)
    if not boxes:
        raise InputError("section", type(case.section).__name__,
                         "tailoring needs box sections (box, or fe without a mesh file)")
    stations = {s for s, _ in boxes}
    for k, v in enumerate(problem.variables):
        if v.stations is not None:
            miss = [s for s in v.stations if s not in stations]
            if miss:
                raise InputError(f"variables[{k}].stations", v.stations,
                                 f"stations with a box section: "
                                 f"{sorted(s for s in stations if s is not None)}")
    if boxes[0][0] is None:
        return case.model_copy(update={"section": _designed_section(
            case, case.section, None, problem, values, "section")})
    done = {s: _designed_section(case, spec, s, problem, values,
                                 f"blade.stations[{s}].section")
            for s, spec in boxes}
    stations_new = tuple(st.model_copy(update={"section": done[i]}) if i in done else st
                         for i, st in enumerate(case.blade.stations))
    return case.model_copy(update={"blade": case.blade.model_copy(
        update={"stations": stations_new})})


# ---------------------------------------------------------------------------------------
# Evaluations
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DesignPoint:
    """One evaluated design.

    Attributes
    ----------
    x : ndarray
        The variables (deg or m).
    lag_damping : ndarray
        Per condition (per rev; ``FAILED_DAMPING`` where the trim failed).
    frequencies : dict
        The constrained modes' rotating frequencies (per rev).
    sections : ndarray (n_bounds, n_stations)
        The bounded section properties at every tailored section (SI).
    failed : tuple of str
        Errors of the conditions that failed.
    gradient : ndarray or None
        d zeta_i / dx_j (n_conditions, n_variables), where it was formed.
    constraint_gradient : ndarray or None
        d g_k / dx_j of :func:`constraint_values`, with it.
    """

    x: NDArray[np.float64]
    lag_damping: NDArray[np.float64]
    frequencies: dict[str, float]
    sections: NDArray[np.float64]
    failed: tuple[str, ...] = ()
    gradient: NDArray[np.float64] | None = None
    constraint_gradient: NDArray[np.float64] | None = None

    @property
    def min_lag_damping(self) -> float:
        return float(np.min(self.lag_damping))


def constraint_values(problem: DesignProblem, point: DesignPoint) -> NDArray[np.float64]:
    """Every constraint as g >= 0 (frequencies per rev; section bounds relative to the
    bound)."""
    g = [abs(point.frequencies[m] - round(point.frequencies[m])) - problem.margin
         for m in problem.margin_modes]
    for mode, lo, hi in problem.frequency_bounds:
        f = point.frequencies[mode]
        if math.isfinite(lo):
            g.append(f - lo)
        if math.isfinite(hi):
            g.append(hi - f)
    for (_, lo, hi), values in zip(problem.section_bounds, point.sections, strict=True):
        if math.isfinite(lo):
            g.extend((values - lo) / abs(lo) if lo else values)
        if math.isfinite(hi):
            g.extend((hi - values) / abs(hi) if hi else -values)
    return np.array(g, float)


def _frequencies(blade, modes: Sequence[str]) -> dict[str, float]:
    if not modes:
        return {}
    m = rotating_modes(blade, n_modes=12)
    seen: dict[str, int] = {}
    out: dict[str, float] = {}
    for kind, f in zip(m.kinds, m.frequency_per_rev, strict=True):
        seen[kind.value] = seen.get(kind.value, 0) + 1
        out[f"{kind.value} {seen[kind.value]}"] = float(f)
    miss = [name for name in modes if name not in out]
    if miss:
        raise InputError("modes", miss, f"among the blade's 12 lowest: {', '.join(out)}")
    return {name: out[name] for name in modes}


def _sections(case, shear: ShearModel, problem: DesignProblem) -> NDArray[np.float64]:
    if not problem.section_bounds:
        return np.zeros((0, 0))
    props = []
    for station, spec in _box_sections(case):
        where = "section" if station is None else f"blade.stations[{station}].section"
        props.append(section_from_spec(case, spec, shear, where).properties)
    rows = []
    for key, _, _ in problem.section_bounds:
        if key == "mass_per_length":
            rows.append([p.mass.mass_per_length for p in props])
        else:
            i, j = SECTION_QUANTITIES[key]
            rows.append([float(p.stiffness[i, j]) for p in props])
    return np.array(rows, float)


@dataclass(frozen=True)
class DesignParameter:
    """Variable j of a design as a ``stability.sensitivity`` parameter: the perturbed rotor
    is the case rebuilt at x + delta e_j, at the design rotor's reference mass, with its
    basis aligned to the design rotor's (the module docstring)."""

    case: object
    problem: DesignProblem
    x: tuple[float, ...]
    index: int
    shear: ShearModel
    builds: _Builds | None = field(default=None, compare=False, repr=False)
    affine = False
    structural = False

    @property
    def step(self) -> float:
        return RELATIVE_STEP

    @property
    def variable(self) -> DesignVariable:
        return self.problem.variables[self.index]

    @property
    def name(self) -> str:
        return self.variable.name

    @property
    def units(self) -> str:
        return self.variable.units

    @property
    def long_name(self) -> str:
        return f"design variable {self.name} ({self.variable.kind.value})"

    def value(self, rotor: RotorModel) -> float:
        return float(self.x[self.index])

    def scale(self, rotor: RotorModel) -> float:
        return self.variable.size

    def perturbed(self, rotor: RotorModel, delta: float) -> RotorModel:
        x = np.array(self.x)
        x[self.index] += delta
        builds = _Builds(self.case, self.problem, self.shear) if self.builds is None \
            else self.builds
        return builds.rotor(x, rotor)


class _Builds:
    """The cases, blades and aligned rotors of designs, each built once."""

    def __init__(self, case, problem: DesignProblem, shear: ShearModel) -> None:
        self.case, self.problem, self.shear = case, problem, shear
        self._blades: dict[bytes, tuple[Any, Any]] = {}
        self._rotors: dict[tuple[bytes, int], RotorModel] = {}

    def blade(self, x: NDArray):
        """(case, blade) of the design x."""
        key = np.asarray(x, float).tobytes()
        if key not in self._blades:
            c = design_case(self.case, self.problem, x)
            self._blades[key] = (c, build_blade(c, self.shear))
        return self._blades[key]

    def forget(self) -> None:
        """Drop every design built (they are rebuilt where needed)."""
        self._blades.clear()
        self._rotors.clear()

    def rotor(self, x: NDArray, reference: RotorModel) -> RotorModel:
        """The design x's rotor at the reference's mass scale, its basis aligned to the
        reference's."""
        key = (np.asarray(x, float).tobytes(), id(reference))
        if key not in self._rotors:
            c, blade = self.blade(x)
            blade = replace(blade,
                            reference_mass_per_length=reference.beam.scales.mass_per_length)
            self._rotors[key] = stability_rotor(c, self.shear, blade=blade).aligned_to(
                reference)
        return self._rotors[key]


@dataclass
class _Counts:
    evaluations: int = 0
    gradients: int = 0
    trims: int = 0


class _Designs:
    """Evaluated designs of one problem, with their points kept for the gradient."""

    def __init__(self, case, problem: DesignProblem,
                 progress: Callable[[int], None] | None) -> None:
        self.case, self.problem = case, problem
        self.shear = ShearModel(case.shear)
        self.target = case_target(case, problem.trim,
                                  hover=all(c.hover for c in problem.conditions))
        self.cache: dict[bytes, tuple[DesignPoint, RotorModel, list]] = {}
        self.history: list[DesignPoint] = []
        self.counts = _Counts()
        self.progress = progress
        self.builds = _Builds(case, problem, self.shear)
        self.last_trim: dict[int, NDArray] = {}

    def point(self, x: NDArray) -> DesignPoint:
        key = np.asarray(x, float).tobytes()
        if key not in self.cache:
            self.cache[key] = self._evaluate(np.asarray(x, float))
            self.history.append(self.cache[key][0])
            if self.progress is not None:
                self.progress(len(self.history))
        return self.cache[key][0]

    def _evaluate(self, x: NDArray):
        c, blade = self.builds.blade(x)
        freqs = _frequencies(blade, self.problem.modes)
        sections = _sections(c, self.shear, self.problem)
        rotor = stability_rotor(c, self.shear, blade=blade)
        damping, failed, steps = [], [], []
        models = case_models(c)
        for i, condition in enumerate(self.problem.conditions):
            # each condition's trim starts from the last design's trim there
            step = next(walk(rotor, [condition], self.target, models,
                             start=self.last_trim.get(i)))
            self.counts.trims += 1
            steps.append(step)
            if step.point is None:
                damping.append(FAILED_DAMPING)
                failed.append(f"mu = {condition.advance_ratio:g}: {step.error}")
            else:
                damping.append(step.point.lag_damping)
                self.last_trim[i] = step.analysis.trim.variable_history[-1]
        self.counts.evaluations += 1
        return DesignPoint(x.copy(), np.array(damping), freqs, sections, tuple(failed)), \
            rotor, steps

    def gradient(self, x: NDArray) -> tuple[NDArray, NDArray]:
        """(d zeta_i / dx_j, d g_k / dx_j) at x."""
        from rotorelastic.stability.sensitivity import trimmed_sensitivity

        point = self.point(x)
        key = np.asarray(x, float).tobytes()
        _, rotor, steps = self.cache[key]
        if point.gradient is None:
            params = [DesignParameter(self.case, self.problem, tuple(map(float, x)), j,
                                      self.shear, self.builds) for j in range(len(x))]
            grad = np.zeros((len(steps), len(x)))
            for i, step in enumerate(steps):
                if step.point is None:
                    continue
                res = step.analysis.result
                lag = lag_mode_index(res.labels, res.damping)
                sens = trimmed_sensitivity(rotor, step.analysis, params,
                                           modes=[res.labels[lag]])
                grad[i] = sens.d_damping[:, lag]
            point = replace(point, gradient=grad,
                            constraint_gradient=self._constraint_gradient(x))
            self.cache[key] = (point, rotor, steps)
            self.counts.gradients += 1
            self.builds.forget()  # the perturbed designs served this gradient alone
        assert point.gradient is not None and point.constraint_gradient is not None
        return point.gradient, point.constraint_gradient

    def _constraint_gradient(self, x: NDArray) -> NDArray:
        base = constraint_values(self.problem, self.point(x))
        out = np.zeros((len(base), len(x)))
        for j, v in enumerate(self.problem.variables):
            if not len(base):
                break
            h = RELATIVE_STEP * v.size
            sides = []
            for sign in (1.0, -1.0):
                xs = x.copy()
                xs[j] += sign * h
                c, blade = self.builds.blade(xs)
                p = DesignPoint(xs, np.zeros(0), _frequencies(blade, self.problem.modes),
                                _sections(c, self.shear, self.problem))
                sides.append(constraint_values(self.problem, p))
            out[:, j] = (sides[0] - sides[1]) / (2 * h)
        return out


# ---------------------------------------------------------------------------------------
# The optimizers
# ---------------------------------------------------------------------------------------


@dataclass(frozen=True)
class DesignResult:
    """The optimum of :func:`optimize_design`, every evaluated design and the iterates.

    Attributes
    ----------
    optimum : DesignPoint
        The best feasible evaluated design (constraints within 1e-6).
    start : DesignPoint
    history : tuple of DesignPoint
        Every evaluated design, in order.
    iterates : tuple of DesignPoint
        The optimizer's iterate after each iteration (the start first).
    converged : bool
    message : str
    evaluations, gradients, trims : int
        Designs evaluated, gradients formed, trims solved.
    seconds : float
        Wall time of the optimization.
    """

    problem: DesignProblem
    optimum: DesignPoint
    start: DesignPoint
    history: tuple[DesignPoint, ...]
    iterates: tuple[DesignPoint, ...]
    converged: bool
    message: str
    evaluations: int
    gradients: int
    trims: int
    seconds: float = field(default=math.nan)


FEASIBLE = 1e-6
"""Constraint violation below which a design counts as feasible."""


def optimize_design(case, problem: DesignProblem, *, method: str | None = None,
                    progress: Callable[[int], None] | None = None) -> DesignResult:
    """Maximize the least lag damping over the problem's conditions (the module docstring)
    by SLSQP with total derivatives through the trim, or COBYLA.

    Raises
    ------
    SolutionError
        No evaluated design is feasible, or every condition of the start fails.
    """
    how = problem.method if method is None else method
    if how not in ("slsqp", "cobyla"):
        raise InputError("method", how, "slsqp or cobyla")
    if how == "slsqp":
        models = case_models(case)
        if (models.aero.has_states or models.inflow is SteadyInflow.PETERS_HE
                or models.dynamic_inflow is not PerturbationInflow.NONE
                or models.fixed_frame):
            raise InputError("method", "slsqp",
                             f"the single blade with quasi-steady loads and a steady inflow "
                             f"(Drees, uniform, Pitt-Peters) for the derivatives through the "
                             f"trim (this case: {models.describe()}); cobyla takes any models")
    began = time.perf_counter()
    designs = _Designs(case, problem, progress)
    lo, hi = problem.lower, problem.upper
    span = hi - lo

    def physical(z: NDArray) -> NDArray:
        return lo + np.clip(z[: len(lo)], 0.0, 1.0) * span

    z0 = (problem.start - lo) / span
    start = designs.point(physical(z0))
    if len(start.failed) == len(problem.conditions):
        raise SolutionError("every condition of the starting design failed: "
                            + "; ".join(start.failed))
    scale = max(abs(start.min_lag_damping), 1e-3)
    n = len(lo)
    iterates = [start]

    def record(z) -> None:
        iterates.append(designs.point(physical(np.asarray(z))))

    if how == "slsqp":
        # SLSQP's first quasi-Newton Hessian is the identity: the damping is scaled so that
        # its first step moves the variables by a tenth of their ranges
        grad0, _ = designs.gradient(physical(z0))
        scale = max(10.0 * float(np.abs(grad0 * span[None, :]).max()), 1e-9)

        def objective(w):
            return -w[n]

        def objective_grad(w):
            g = np.zeros(n + 1)
            g[n] = -1.0
            return g

        def damping_margin(w):
            return designs.point(physical(w)).lag_damping / scale - w[n]

        def damping_jac(w):
            grad, _ = designs.gradient(physical(w))
            return np.hstack([grad * span[None, :] / scale, -np.ones((len(grad), 1))])

        def constraints(w):
            return constraint_values(problem, designs.point(physical(w)))

        def constraints_jac(w):
            _, grad = designs.gradient(physical(w))
            return np.hstack([grad * span[None, :], np.zeros((len(grad), 1))])

        cons = [{"type": "ineq", "fun": damping_margin, "jac": damping_jac}]
        if len(constraint_values(problem, start)):
            cons.append({"type": "ineq", "fun": constraints, "jac": constraints_jac})
        w0 = np.append(z0, start.min_lag_damping / scale)
        res = minimize(objective, w0, jac=objective_grad, method="SLSQP",
                       bounds=[(0.0, 1.0)] * n + [(None, None)], constraints=cons,
                       callback=record,
                       options={"maxiter": problem.max_iterations,
                                "ftol": problem.tolerance})
    else:
        def objective(z):
            return -designs.point(physical(z)).min_lag_damping / scale

        cons = [{"type": "ineq", "fun": lambda z: z}, {"type": "ineq", "fun": lambda z: 1 - z}]
        if len(constraint_values(problem, start)):
            cons.append({"type": "ineq",
                         "fun": lambda z: constraint_values(problem, designs.point(physical(z)))})
        res = minimize(objective, z0, method="COBYLA", constraints=cons, callback=record,
                       options={"rhobeg": 0.1, "maxiter": problem.max_iterations,
                                "tol": problem.tolerance, "catol": FEASIBLE})
        iterates.append(designs.point(physical(res.x)))
    feasible = [p for p in designs.history if not p.failed and (
        not len(g := constraint_values(problem, p)) or g.min() >= -FEASIBLE)]
    if not feasible:
        raise SolutionError("no evaluated design meets the constraints")
    best = max(feasible, key=lambda p: p.min_lag_damping)
    return DesignResult(problem, best, start, tuple(designs.history), tuple(iterates),
                        bool(res.success), str(res.message), designs.counts.evaluations,
                        designs.counts.gradients, designs.counts.trims,
                        time.perf_counter() - began)




def angle_problem(case, pattern, advance_ratios: Sequence[float], torsion_min: float,
                  start: tuple[float, float], max_iterations: int,
                  ct_sigma: float | None = None):
    """The two-angle problem of ``study.tailor`` (outer plies ``[theta_2/(90/0)_3]`` of the
    side and top/bottom walls, signs of the wall pattern, torsion frequency at least
    ``torsion_min``) as a :class:`DesignProblem` over the case with those walls: (case,
    problem). The angles are bounded to [-90, 90] deg."""
    from rotorelastic.study.tailor import WallPattern, wall_layups, with_walls

    c = with_walls(case, wall_layups(start[0], start[1], pattern))
    anti = -1.0 if pattern is WallPattern.ANTISYMMETRIC else 1.0
    cts = ct_sigma if ct_sigma is not None else (
        c.flight.ct_sigma if c.flight is not None else None)
    if cts is None:
        raise InputError("flight.ct_sigma", "(missing)", "the conditions' C_T / sigma")
    variables = (
        DesignVariable("side", VariableKind.ANGLE, (("left", anti), ("right", 1.0)),
                       float(start[0]), -90.0, 90.0, (1, 2)),
        DesignVariable("top_bottom", VariableKind.ANGLE, (("top", anti), ("bottom", 1.0)),
                       float(start[1]), -90.0, 90.0, (1, 2)),
    )
    for v in variables:
        if not -90.0 <= v.start <= 90.0:
            raise InputError("--start", v.start, "angles within [-90, 90] deg for slsqp")
    problem = DesignProblem(variables, tuple(FlightCondition(float(m), float(cts))
                                             for m in advance_ratios),
                            frequency_bounds=(("torsion 1", float(torsion_min), math.inf),),
                            max_iterations=int(max_iterations))
    return c, problem


__all__ = [
    "DesignParameter",
    "DesignPoint",
    "DesignProblem",
    "DesignResult",
    "DesignVariable",
    "VariableKind",
    "angle_problem",
    "constraint_values",
    "design_case",
    "design_problem",
    "optimize_design",
]
