# args: modes
# field: rotr
preset: model_rotor
rotr: {}
