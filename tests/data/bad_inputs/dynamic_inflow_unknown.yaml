# args: stability --mu 0
# field: flight.dynamic_inflow
preset: model_rotor
flight:
  ct_sigma: 0.08
  dynamic_inflow: vortex-ring
