# args: stability --mu 0.2 --inflow peters-he --aero unsteady
# field: --inflow
preset: model_rotor
