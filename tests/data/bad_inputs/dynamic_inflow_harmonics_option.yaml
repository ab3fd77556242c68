# args: stability --mu 0 --dynamic-inflow peters-he --inflow-harmonics 17
# field: --inflow-harmonics
preset: model_rotor
