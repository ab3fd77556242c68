"""Stability against advance ratio and thrust: the library behind ``rotorelastic
stability``.

:func:`advance_ratio_sweep` runs one stability point per (C_T/sigma, mu) condition,
tracking the modes from one advance ratio to the next (each point starts from the
previous trim and pairs its modes with the previous point's), and returns frozen
:class:`StabilityPoint` records; :func:`points_dataset` turns them into an xarray
Dataset with CF ``units`` and ``long_name`` on every variable.

Trims: ``"propulsive"`` (the case's helicopter in level flight) or ``"wind-tunnel"``
(``trim.WindTunnelTrim``: thrust and zero hub moments at a shaft tilt balancing the
fuselage drag; the default with unsteady aerodynamics). With unsteady (Leishman–Beddoes)
aerodynamics either trim carries the LB loads (``stability.unsteady.unsteady_trim``).

The steady inflow of the trims is the case's ``flight.inflow`` (``inflow.SteadyInflow``:
Drees by default) unless ``inflow`` names another.
"""

from __future__ import annotations

import enum
import logging
import time
from collections.abc import Callable, Sequence
from dataclasses import dataclass
from typing import Any

import numpy as np
import xarray as xr

from rotorelastic.config.schema import Case
from rotorelastic.errors import InputError
from rotorelastic.inflow import PerturbationInflow, SteadyInflow
from rotorelastic.inflow.dynamic import MAX_HARMONICS
from rotorelastic.section import ShearModel
from rotorelastic.stability.analysis import (
    StabilityMethod,
    StabilityResult,
    lag_mode_index,
    unstable_modes,
)

LOG = logging.getLogger(__name__)


class Aerodynamics(enum.Enum):
    """Section aerodynamics of a stability point."""

    QUASI_STEADY = "quasi-steady"
    UNSTEADY = "unsteady"
    DYNAMIC_STALL = "dynamic-stall"

    @property
    def has_states(self) -> bool:
        """Leishman–Beddoes states (attached flow, or with dynamic stall)."""
        return self is not Aerodynamics.QUASI_STEADY

    def option(self, rotor):
        """The rotor's ``UnsteadyAero`` of this choice (None for quasi-steady)."""
        from rotorelastic.stability.unsteady import dynamic_stall_option, unsteady_option

        if self is Aerodynamics.UNSTEADY:
            return unsteady_option(rotor)
        if self is Aerodynamics.DYNAMIC_STALL:
            return dynamic_stall_option(rotor)
        return None


class TrimKind(enum.Enum):
    """How the rotor is trimmed before its stability is analysed."""

    PROPULSIVE = "propulsive"
    WIND_TUNNEL = "wind-tunnel"


@dataclass(frozen=True)
class StabilityPoint:
    """The modes of the rotor at one flight condition (per rev; damping > 0 is stable)."""

    mu: float
    ct_sigma: float
    method: StabilityMethod
    aero: Aerodynamics
    trim: TrimKind
    labels: tuple[str, ...]
    damping: tuple[float, ...]
    frequency: tuple[float, ...]
    shaft_tilt: float  # rad, forward positive
    collective: float  # rad, at 0.75 R
    cyclic_cosine: float  # rad
    cyclic_sine: float  # rad
    dynamic_inflow: PerturbationInflow = PerturbationInflow.NONE

    @classmethod
    def of(cls, mu: float, ct_sigma: float, method: StabilityMethod, aero: Aerodynamics,
           trim: TrimKind, result: StabilityResult, shaft_tilt: float, controls,
           dynamic_inflow: PerturbationInflow = PerturbationInflow.NONE) -> StabilityPoint:
        return cls(float(mu), float(ct_sigma), method, aero, trim, tuple(result.labels),
                   tuple(float(d) for d in result.damping),
                   tuple(float(f) for f in result.frequency), float(shaft_tilt),
                   float(controls.collective), float(controls.cosine), float(controls.sine),
                   dynamic_inflow)

    @property
    def lag_damping(self) -> float:
        """The fundamental lag mode's (its least damped multiblade form with dynamic
        inflow)."""
        return self.damping[lag_mode_index(self.labels, self.damping)]

    @property
    def lag_frequency(self) -> float:
        return self.frequency[lag_mode_index(self.labels, self.damping)]

    @property
    def least_damped(self) -> int:
        return int(np.argmin(self.damping))

    @property
    def unstable(self) -> tuple[str, ...]:
        return unstable_modes(self.labels, self.damping)

    def to_dict(self) -> dict[str, Any]:
        """The JSON record of ``rotorelastic stability --json`` (docs/cli.md)."""
        low = self.least_damped
        return {
            "mu": self.mu,
            "ct_sigma": self.ct_sigma,
            "dynamic_inflow": self.dynamic_inflow.value,
            "lag_damping_per_rev": self.lag_damping,
            "lag_frequency_per_rev": self.lag_frequency,
            "shaft_tilt_deg": float(np.rad2deg(self.shaft_tilt)),
            "least_damped": {"label": self.labels[low], "damping_per_rev": self.damping[low],
                             "frequency_per_rev": self.frequency[low]},
            "unstable_modes": list(self.unstable),
            "controls_deg": {"collective": float(np.rad2deg(self.collective)),
                             "cosine": float(np.rad2deg(self.cyclic_cosine)),
                             "sine": float(np.rad2deg(self.cyclic_sine))},
            "modes": [{"label": lab, "damping_per_rev": d, "frequency_per_rev": f}
                      for lab, d, f in zip(self.labels, self.damping, self.frequency,
                                           strict=True)],
        }

    def to_xarray(self) -> xr.Dataset:
        """The point as a Dataset over its modes."""
        return points_dataset([self])


def advance_ratio_sweep(
    case: Case,
    mu: Sequence[float],
    ct_sigma: Sequence[float],
    *,
    aero: Aerodynamics | str = Aerodynamics.QUASI_STEADY,
    trim: TrimKind | str | None = None,
    method: StabilityMethod | str = StabilityMethod.FLOQUET,
    shear: ShearModel | None = None,
    progress: Callable[[], None] | None = None,
    inflow: SteadyInflow | str | None = None,
    dynamic_inflow: PerturbationInflow | str | None = None,
    inflow_harmonics: int | None = None,
) -> list[StabilityPoint]:
    """Stability points over ``ct_sigma`` x ``mu`` (mu fastest), modes tracked along mu.

    ``trim`` defaults to propulsive with quasi-steady and wind-tunnel with unsteady
    aerodynamics (unsteady: Leishman–Beddoes attached flow; dynamic-stall: with its separated
    flow and stall states, on an airfoil table that stalls); ``inflow`` to the case's
    ``flight.inflow``; ``dynamic_inflow`` (and the
    Peters–He ``inflow_harmonics``) to the case's ``flight.dynamic_inflow``: with a model
    the stability is that of the N blades coupled through its inflow states
    (``stability.multiblade``, labels such as ``"lag 1 regressive"``); ``progress()`` is
    called after each point.
    """
    from rotorelastic.config.build import perturbation_inflow, steady_inflow

    steady = steady_inflow(case) if inflow is None else _choice(SteadyInflow, inflow, "inflow")
    case_dynamic, case_harmonics = perturbation_inflow(case)
    coupled = DynamicChoice(
        case_dynamic if dynamic_inflow is None
        else _choice(PerturbationInflow, dynamic_inflow, "dynamic-inflow"),
        case_harmonics if inflow_harmonics is None else int(inflow_harmonics))
    if not 0 <= coupled.harmonics <= MAX_HARMONICS:
        raise InputError("--inflow-harmonics", coupled.harmonics,
                         f"an integer between 0 and {MAX_HARMONICS}")
    aero_model: Aerodynamics = _choice(Aerodynamics, aero, "aero")
    aero = aero_model
    method = _choice(StabilityMethod, method, "method")
    trim = _choice(TrimKind, trim, "trim") if trim is not None else (
        TrimKind.WIND_TUNNEL if aero.has_states else TrimKind.PROPULSIVE)
    if case.rotor is None:
        raise InputError("rotor", "(missing)", "the case needs a rotor (or preset: model_rotor)")
    if steady is SteadyInflow.PETERS_HE and aero.has_states:
        raise InputError("--inflow", steady.value,
                         "drees, uniform or pitt-peters with --aero unsteady or dynamic-stall "
                         "(the Peters–He trim iterates quasi-steady trims)")
    tick = progress or (lambda: None)
    if trim is TrimKind.PROPULSIVE:
        return _propulsive(case, mu, ct_sigma, shear, method, tick, steady, aero_model, coupled)
    return _wind_tunnel(case, mu, ct_sigma, aero, shear, method, tick, steady, coupled)


@dataclass(frozen=True)
class DynamicChoice:
    """The stability's inflow: a :class:`PerturbationInflow` and its Peters–He harmonics."""

    choice: PerturbationInflow = PerturbationInflow.NONE
    harmonics: int = 1

    def analyse(self, rotor, equilibrium, method: StabilityMethod,
                reference: StabilityResult | None, aero=None):
        """The modes about an equilibrium: single blade, or the coupled multiblade system;
        with an ``UnsteadyAero`` the equilibrium is re-solved with its states first
        (``stability.unsteady.analyse_unsteady``)."""
        from rotorelastic.stability.equilibrium import analyse
        from rotorelastic.stability.multiblade import dynamic_inflow_stability
        from rotorelastic.stability.unsteady import analyse_unsteady, unsteady_equilibrium

        model = self.choice.model()
        if model is None:
            if aero is None:
                return analyse(rotor, equilibrium, method, reference)[1]
            return analyse_unsteady(rotor, aero, equilibrium, method, reference)[1]
        if aero is not None:
            equilibrium = unsteady_equilibrium(rotor, aero, equilibrium.controls,
                                               equilibrium.flight, quasi_steady=equilibrium)
        return dynamic_inflow_stability(rotor, equilibrium, model, method,
                                        harmonics=self.harmonics, aero=aero).result


def stability_point(
    case: Case,
    mu: float,
    ct_sigma: float | None = None,
    *,
    aero: Aerodynamics | str = Aerodynamics.QUASI_STEADY,
    trim: TrimKind | str | None = None,
    method: StabilityMethod | str = StabilityMethod.FLOQUET,
    shear: ShearModel | None = None,
    inflow: SteadyInflow | str | None = None,
    dynamic_inflow: PerturbationInflow | str | None = None,
    inflow_harmonics: int | None = None,
) -> StabilityPoint:
    """The modes of the case's rotor at one flight condition: trim, then stability.

    The one entry point from a case to a stability result (``.to_xarray()`` for a
    Dataset); ``ct_sigma`` defaults to the case's flight condition, ``trim`` as in
    :func:`advance_ratio_sweep`. For a rotor already built, see
    ``stability.trimmed_stability``.
    """
    if ct_sigma is None:
        if case.flight is None:
            raise InputError("ct_sigma", None, "give C_T/sigma or the case's flight.ct_sigma")
        ct_sigma = case.flight.ct_sigma
    return advance_ratio_sweep(case, [mu], [ct_sigma], aero=aero, trim=trim, method=method,
                               shear=shear, inflow=inflow, dynamic_inflow=dynamic_inflow,
                               inflow_harmonics=inflow_harmonics)[0]


def _choice(kind, value, name: str):
    if isinstance(value, kind):
        return value
    try:
        return kind(value)
    except ValueError:
        allowed = ", ".join(k.value for k in kind)
        raise InputError(f"--{name}", value, f"must be one of {allowed}") from None


def _settings(steady: SteadyInflow):
    from rotorelastic.trim import TrimSettings

    return TrimSettings(inflow=steady.model())


def _wind_tunnel(case, mu, ct_sigma, aero, shear, method, tick,
                 steady: SteadyInflow = SteadyInflow.DREES,
                 coupled: DynamicChoice = DynamicChoice()) -> list[StabilityPoint]:
    from rotorelastic.stability.equilibrium import drag_shaft_tilt
    from rotorelastic.stability.trimmed import trimmed_equilibrium
    from rotorelastic.stability.unsteady import unsteady_trim
    from rotorelastic.study.analyses import stability_rotor
    from rotorelastic.trim import WindTunnelTrim
    from rotorelastic.trim.finite_state import trim_with_inflow

    rotor = stability_rotor(case, shear)
    drag = case.vehicle.flat_plate_area if case.vehicle is not None else 0.0
    points = []
    for cts in ct_sigma:
        initial, reference = None, None
        for m in mu:
            start = time.perf_counter()
            tilt = drag_shaft_tilt(float(m), float(cts) * rotor.solidity, drag)
            target = WindTunnelTrim(float(cts), tilt)
            if aero.has_states:  # trimmed with the LB loads (load correction)
                lb = aero.option(rotor)
                solution = unsteady_trim(rotor, lb, float(m), target, _settings(steady),
                                         initial=initial).solution
                eq = trimmed_equilibrium(solution)
                res = coupled.analyse(rotor, eq, method, reference, aero=lb)
            else:
                solution = trim_with_inflow(rotor, float(m), target, steady,
                                            harmonics=coupled.harmonics, initial=initial)
                eq = trimmed_equilibrium(solution)
                res = coupled.analyse(rotor, eq, method, reference)
            initial, reference = solution.variable_history[-1], res
            points.append(StabilityPoint.of(m, cts, method, aero, TrimKind.WIND_TUNNEL, res,
                                            tilt, eq.controls, coupled.choice))
            _done(points[-1], start)
            tick()
    return points


def _propulsive(case, mu, ct_sigma, shear, method, tick,
                steady: SteadyInflow = SteadyInflow.DREES,
                aero: Aerodynamics = Aerodynamics.QUASI_STEADY,
                coupled: DynamicChoice = DynamicChoice()) -> list[StabilityPoint]:
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.stability.trimmed import trimmed_stability
    from rotorelastic.study.analyses import stability_rotor

    if aero.has_states:
        return _propulsive_unsteady(case, mu, ct_sigma, shear, method, tick, steady, aero,
                                    coupled)
    if coupled.choice is not PerturbationInflow.NONE or steady is SteadyInflow.PETERS_HE:
        return _propulsive_coupled(case, mu, ct_sigma, shear, method, tick, steady, coupled)

    if case.vehicle is None:
        raise InputError("vehicle", "(missing)", "--trim propulsive needs the case's vehicle")
    rotor = stability_rotor(case, shear)
    vehicle = build_vehicle(case)
    points = []
    for cts in ct_sigma:
        reference, initial = None, None
        for m in mu:
            start = time.perf_counter()
            point = trimmed_stability(rotor, vehicle, float(cts), float(m), method,
                                      _settings(steady), reference=reference, initial=initial)
            res, tr = point.result, point.trim
            reference = res
            initial = tr.variable_history[-1] if len(tr.variable_history) else None
            points.append(StabilityPoint.of(m, cts, method, Aerodynamics.QUASI_STEADY,
                                            TrimKind.PROPULSIVE, res, tr.shaft_tilt,
                                            tr.controls))
            _done(points[-1], start)
            tick()
    return points


def _propulsive_coupled(case, mu, ct_sigma, shear, method, tick, steady: SteadyInflow,
                        coupled: DynamicChoice) -> list[StabilityPoint]:
    """Propulsive trim (any steady inflow, Peters–He's by its iteration of trims), then
    the stability about it (multiblade with dynamic inflow); in hover a thrust trim at
    zero tilt."""
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.stability.trimmed import trimmed_equilibrium
    from rotorelastic.study.analyses import stability_rotor
    from rotorelastic.trim.finite_state import trim_with_inflow

    if case.vehicle is None:
        raise InputError("vehicle", "(missing)", "--trim propulsive needs the case's vehicle")
    rotor = stability_rotor(case, shear)
    vehicle = build_vehicle(case)
    points = []
    for cts in ct_sigma:
        initial: np.ndarray | None = None
        reference: StabilityResult | None = None
        for m in mu:
            start = time.perf_counter()
            target, guess = _free_flight(vehicle, float(m), float(cts), initial)
            tr = trim_with_inflow(rotor, float(m), target, steady, harmonics=coupled.harmonics,
                                  initial=guess)
            res = coupled.analyse(rotor, trimmed_equilibrium(tr), method, reference)
            initial = tr.variable_history[-1] if len(tr.variable_history) else None
            reference = res
            points.append(StabilityPoint.of(m, cts, method, Aerodynamics.QUASI_STEADY,
                                            TrimKind.PROPULSIVE, res, tr.shaft_tilt,
                                            tr.controls, coupled.choice))
            _done(points[-1], start)
            tick()
    return points


def _propulsive_unsteady(case, mu, ct_sigma, shear, method, tick, steady: SteadyInflow,
                         aero: Aerodynamics, coupled: DynamicChoice) -> list[StabilityPoint]:
    """Propulsive trim with the Leishman–Beddoes loads (load correction; with dynamic
    stall's if chosen), then the unsteady stability point about it; in hover a thrust
    trim at zero tilt."""
    from rotorelastic.config.vehicle import build_vehicle
    from rotorelastic.stability.trimmed import trimmed_equilibrium
    from rotorelastic.stability.unsteady import unsteady_trim
    from rotorelastic.study.analyses import stability_rotor

    if case.vehicle is None:
        raise InputError("vehicle", "(missing)", "--trim propulsive needs the case's vehicle")
    rotor = stability_rotor(case, shear)
    vehicle = build_vehicle(case)
    lb = aero.option(rotor)
    points = []
    for cts in ct_sigma:
        reference, initial = None, None
        for m in mu:
            start = time.perf_counter()
            target, guess = _free_flight(vehicle, float(m), float(cts), initial)
            ut = unsteady_trim(rotor, lb, float(m), target, _settings(steady), initial=guess)
            tr = ut.solution
            res = coupled.analyse(rotor, trimmed_equilibrium(tr), method, reference, aero=lb)
            reference, initial = res, tr.variable_history[-1]
            points.append(StabilityPoint.of(m, cts, method, aero, TrimKind.PROPULSIVE, res,
                                            tr.shaft_tilt, tr.controls, coupled.choice))
            _done(points[-1], start)
            tick()
    return points


def _free_flight(vehicle, mu: float, ct_sigma: float, initial: np.ndarray | None):
    """The propulsive target (in hover a thrust trim at zero tilt, the hover limit) and
    the previous point's trim variables where they fit its layout."""
    from rotorelastic.stability.trimmed import HOVER_ADVANCE_RATIO
    from rotorelastic.trim import PropulsiveTrim, WindTunnelTrim

    hover = mu < HOVER_ADVANCE_RATIO
    target = WindTunnelTrim(ct_sigma, 0.0) if hover else PropulsiveTrim(vehicle, ct_sigma)
    size = 3 if hover else 7
    return target, (initial if initial is not None and len(initial) == size else None)


def _done(point: StabilityPoint, start: float) -> None:
    low = point.least_damped
    LOG.info("mu = %.3f, C_T/sigma = %.3f: lag damping %+.5f /rev, least damped %s %+.5f "
             "/rev (%.2f s)", point.mu, point.ct_sigma, point.lag_damping, point.labels[low],
             point.damping[low], time.perf_counter() - start)


def points_dataset(points: Sequence[StabilityPoint]) -> xr.Dataset:
    """Stability points as a Dataset over (point, mode), with CF units and long names.

    Modes are in each point's order (labels differ between points where modes cross);
    ``label`` holds them.
    """
    if not points:
        raise InputError("points", "[]", "at least one stability point")
    n = max(len(p.labels) for p in points)

    def padded(values, fill):
        out = np.full((len(points), n), fill, dtype=object if isinstance(fill, str) else float)
        for i, p in enumerate(points):
            out[i, : len(values(p))] = values(p)
        return out

    def var(dims, data, units, long_name):
        return (dims, data, {"units": units, "long_name": long_name})

    ds = xr.Dataset(
        {
            "mu": var("point", [p.mu for p in points], "1", "advance ratio V/(Omega R)"),
            "ct_sigma": var("point", [p.ct_sigma for p in points], "1",
                            "thrust coefficient over solidity C_T/sigma"),
            "lag_damping": var("point", [p.lag_damping for p in points], "1/rev",
                               "damping of the fundamental lag mode, -Re(eta) (> 0 stable)"),
            "lag_frequency": var("point", [p.lag_frequency for p in points], "1/rev",
                                 "frequency of the fundamental lag mode"),
            "shaft_tilt": var("point", np.rad2deg([p.shaft_tilt for p in points]), "degree",
                              "shaft tilt, forward positive"),
            "collective": var("point", np.rad2deg([p.collective for p in points]), "degree",
                              "collective pitch at 0.75 R"),
            "cyclic_cosine": var("point", np.rad2deg([p.cyclic_cosine for p in points]),
                                 "degree", "lateral cyclic theta_1c"),
            "cyclic_sine": var("point", np.rad2deg([p.cyclic_sine for p in points]), "degree",
                               "longitudinal cyclic theta_1s"),
            "damping": var(("point", "mode"), padded(lambda p: p.damping, np.nan), "1/rev",
                           "modal damping, -Re(eta) (> 0 stable)"),
            "frequency": var(("point", "mode"), padded(lambda p: p.frequency, np.nan), "1/rev",
                             "modal frequency, Im(eta)"),
            "label": var(("point", "mode"), padded(lambda p: p.labels, "").astype(str), "1",
                         "mode label (dominant basis mode by eigenvector participation)"),
        },
        attrs={"method": points[0].method.value, "aero": points[0].aero.value,
               "trim": points[0].trim.value, "Conventions": "CF-1.10"},
    )
    return ds
