# args: stability --mu 3
# field: --mu
preset: model_rotor
