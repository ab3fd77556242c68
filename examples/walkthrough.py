"""Walkthrough: case -> section -> modes -> trim -> stability -> sweep -> plot, with the
public API alone (``import rotorelastic as re_``).

Run:  python examples/walkthrough.py   (about a minute: two trims and five stability points)

The script is run by the test suite (tests/unit/test_examples.py), so it stays true.
"""

import tempfile
from pathlib import Path

import rotorelastic as rel
from rotorelastic.config.vehicle import build_vehicle
from rotorelastic.plots import damping_plot, save_figure

# Case: the seed paper's model rotor with the baseline layup (any case file works:
# rel.load_case("my_rotor.yaml")).
case = rel.load_case_data({"preset": "model_rotor"})

# Section: the 6x6 stiffness with its couplings, and the shear correction factors.
section = rel.build_section(case).properties
print(f"EI_flap = {section.stiffness[4, 4]:.2f} N m^2, k_h, k_v = "
      f"{section.shear_correction[0]:.3f}, {section.shear_correction[1]:.3f}")

# Modes: rotating frequencies about the centrifugal steady state.
modes = rel.rotating_modes(rel.build_blade(case), n_modes=5)
print(", ".join(f"{k.value} {f:.3f} /rev" for k, f in
                zip(modes.kinds, modes.frequency_per_rev, strict=True)))

# Trim: hover on a balance to the case's thrust, with the case's models (loads, inflow).
rotor = rel.build_rotor_model(case)
models = rel.case_models(case)
hover = rel.trim_rotor(rotor, rel.FlightCondition(0.0, case.flight.ct_sigma),
                       rel.WindTunnelTrim(), models)
print(f"hover: C_T/sigma = {hover.hub.coefficients[2] / rotor.solidity:.4f}, "
      f"collective {hover.controls.collective * 57.2958:.2f} deg")

# Stability at one condition: the helicopter trimmed in level flight at mu = 0.3, then
# the modes about that trim (the same two verbs every route of the package uses).
cruise = rel.trim_rotor(rotor, rel.FlightCondition(0.3, case.flight.ct_sigma),
                        rel.PropulsiveTrim(build_vehicle(case)), models)
point = rel.analyse(rotor, cruise)
print(f"mu = 0.30: lag damping {point.lag_damping:+.4f} /rev, shaft tilt "
      f"{cruise.shaft_tilt * 57.2958:.2f} deg forward")

# Stability and a sweep: the propulsively trimmed helicopter over advance ratio.
points = rel.advance_ratio_sweep(case, [0.0, 0.1, 0.2, 0.3], [0.08])
for p in points:
    print(f"mu = {p.mu:.2f}: lag damping {p.lag_damping:+.4f} /rev at C_T/sigma = "
          f"{p.ct_sigma:.2f}; least damped {p.labels[p.least_damped]}")
data = rel.points_dataset(points)
print(data["lag_damping"].attrs["units"], data["lag_damping"].attrs["long_name"])

# Plot: lag damping against advance ratio, from the sweep's points. The plot functions
# return a matplotlib Figure (shown as is in a notebook); save_figure writes it.
figure = damping_plot(points, title="Model rotor, baseline layup")
out = save_figure(figure, Path(tempfile.mkdtemp()) / "lag_damping.png")
print(f"figure written: {out.name}, {out.stat().st_size} bytes")
