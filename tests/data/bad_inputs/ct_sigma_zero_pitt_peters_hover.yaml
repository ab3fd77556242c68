# args: stability --mu 0 --ct-sigma 0 --inflow pitt-peters
# field: --ct-sigma
preset: model_rotor
