# args: stability --mu 0
# field: flight.inflow_harmonics
preset: model_rotor
flight:
  ct_sigma: 0.08
  dynamic_inflow: peters-he
  inflow_harmonics: -1
