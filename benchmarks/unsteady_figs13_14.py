"""The seed paper's Figs. 13-14: lag damping, quasi-steady vs unsteady aerodynamics.

Full-scale BO-105-like rotor (preset ``fullscale_rotor``), baseline and negative
pitch-lag layups; wind-tunnel trim (``trim.DragBalanceTrim``: at the drag-balance shaft
tilt) with quasi-steady loads, then one stability point per aerodynamic model about the
trimmed equilibrium (``stability.analyse`` of the equilibrium, at the trimmed controls;
Floquet, 8 modes, 72 azimuths).
Prints JSON lines and the time of each unsteady point.
Run: ``python benchmarks/unsteady_figs13_14.py [fig13|fig14]``.
"""

from __future__ import annotations

import json
import sys
import time

import numpy as np

from rotorelastic.config import build_blade, load_case_data
from rotorelastic.models import FlightCondition, Models
from rotorelastic.rotor import build_rotor
from rotorelastic.stability import analyse
from rotorelastic.stability.linearize import select_modes
from rotorelastic.trim import DragBalanceTrim, trim

SPEED_OF_SOUND = 340.3


def rotor_for(layup: str):
    cfg = load_case_data({"preset": "fullscale_rotor", "section": {"layup": layup}})
    blade = build_blade(cfg)
    spec = cfg.rotor
    kw = dict(blades=spec.blades, chord=spec.chord, lock_number=spec.lock_number,
              tip_mach=spec.rotor_speed * spec.radius / SPEED_OF_SOUND, n_modes=8,
              reference_pitch=np.deg2rad(8.0))
    kinds = build_rotor(blade, **kw).modes.kinds
    return build_rotor(blade, mode_selection=select_modes(kinds), **kw), cfg


def point(rotor, cfg, ct_sigma, mu, initial, refs):
    solution = trim(rotor, FlightCondition(mu, ct_sigma),
                    DragBalanceTrim(cfg.vehicle.flat_plate_area), initial=initial)
    qs = analyse(rotor, solution, reference=refs[0]).result
    t = time.perf_counter()
    unsteady = analyse(rotor, solution.equilibrium, Models(aero="unsteady"),
                       reference=refs[1])
    dt = time.perf_counter() - t
    return solution.variable_history[-1], qs, unsteady.result, unsteady.equilibrium, dt


def main(which: str) -> None:
    if which == "fig13":
        cases = [(lay, 0.08, mu) for lay in ("fullscale_baseline", "fullscale_negative_pitch_lag")
                 for mu in (0.0, 0.1, 0.2, 0.3, 0.35, 0.4)]
    else:
        cases = [("fullscale_negative_pitch_lag", cts, 0.35)
                 for cts in (0.06, 0.07, 0.08, 0.09, 0.10)]
    rotors = {}
    prev = {}
    for layup, cts, mu in cases:
        if layup not in rotors:
            rotors[layup] = rotor_for(layup)
        rotor, cfg = rotors[layup]
        initial, refs = prev.get(layup, (None, (None, None)))
        variables, qs, us, ueq, dt = point(rotor, cfg, cts, mu, initial, refs)
        prev[layup] = (variables, (qs, us))
        print(json.dumps({"layup": layup, "ct_sigma": cts, "mu": mu,
                          "lag_qs": qs.lag_damping, "lag_us": us.lag_damping,
                          "freq_qs": qs.lag_frequency, "freq_us": us.lag_frequency,
                          "unsteady_iterations": ueq.iterations, "unsteady_point_s": dt,
                          "states": int(us.vectors.shape[0])}), flush=True)


if __name__ == "__main__":
    main(sys.argv[1] if len(sys.argv) > 1 else "fig13")
