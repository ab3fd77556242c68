# args: modes --elements 0
# field: --elements
preset: model_rotor
