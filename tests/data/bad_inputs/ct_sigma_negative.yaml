# args: stability --ct-sigma -0.1
# field: --ct-sigma
preset: model_rotor
