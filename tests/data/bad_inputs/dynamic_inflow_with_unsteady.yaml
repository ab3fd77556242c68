# args: stability --mu 0 --dynamic-inflow pitt-peters --aero unsteady
# field: --dynamic-inflow
preset: model_rotor
