# args: modes --shear maybe
# field: --shear
preset: model_rotor
