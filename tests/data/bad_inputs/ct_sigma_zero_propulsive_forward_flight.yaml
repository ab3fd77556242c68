# args: stability --mu 0:0.2:0.1 --ct-sigma 0
# field: --ct-sigma
preset: model_rotor
