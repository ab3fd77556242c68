# args: modes
# field: rotor.blades
preset: model_rotor
rotor: {blades: 0}
