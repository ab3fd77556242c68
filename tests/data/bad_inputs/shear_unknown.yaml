# args: modes
# field: shear
preset: model_rotor
shear: sometimes
