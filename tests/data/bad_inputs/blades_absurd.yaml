# args: modes
# field: rotor.blades
preset: model_rotor
rotor: {blades: 1000000000000000000000000000000}
