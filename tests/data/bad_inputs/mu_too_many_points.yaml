# args: stability --mu 0:1:1e-11
# field: --mu
preset: model_rotor
