"""Quick start: from a composite box layup to rotating frequencies and a hover response.

Run:  python examples/quickstart.py

The script is run by the test suite (tests/unit/test_examples.py), so it stays true.
"""

import numpy as np

import rotorelastic as rel

# 1. The seed paper's model rotor (Table 1) with the negative pitch-lag layup of Table 2.
case = rel.load_case_data({"preset": "model_rotor", "section": {"layup": "symmetric_b"}})

# 2. Section stiffness with its couplings and shear correction factors (SI units).
section = rel.build_section(case).properties
k_h, k_v = section.shear_correction
print(f"GJ = {section.stiffness[3, 3]:.3f} N m^2, twist-lag coupling "
      f"{section.stiffness[3, 5]:+.3f} N m^2, k_h = {k_h:.3f}, k_v = {k_v:.3f}")

# 3. Rotating frequencies at 660 rpm about the centrifugal steady state.
modes = rel.rotating_modes(rel.build_blade(case), n_modes=6)
for kind, f in zip(modes.kinds, modes.frequency_per_rev, strict=True):
    print(f"{kind.value:8s} {f:7.3f} /rev")

# 4. Hover, trimmed on a balance to the paper's C_T/sigma = 0.08 (collective for the
#    thrust, cyclics for zero hub moments), with momentum inflow, by time finite elements.
rotor = rel.build_rotor_model(case)
hover = rel.trim_rotor(rotor, rel.FlightCondition(0.0, case.flight.ct_sigma),
                       rel.WindTunnelTrim(), rel.case_models(case))
tip = hover.response.tip(np.array([0.0]))
print(f"hover C_T/sigma = {hover.hub.coefficients[2] / rotor.solidity:.4f} at "
      f"theta_0.75 = {np.rad2deg(hover.controls.collective):.2f} deg; tip flap "
      f"{tip['flap'][0]:.4f} R, lag {tip['lag'][0]:+.4f} R, power C_P = {hover.power:.3e}")
