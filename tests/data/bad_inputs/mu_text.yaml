# args: stability --mu fast
# field: --mu
preset: model_rotor
