# args: modes
# field: rotor.radius
preset: model_rotor
rotor: {radius: 1.3}
