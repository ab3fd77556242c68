# args: modes --modes -3
# field: --modes
preset: model_rotor
