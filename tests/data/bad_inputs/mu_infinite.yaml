# args: stability --mu 0:inf:0.1
# field: --mu
preset: model_rotor
