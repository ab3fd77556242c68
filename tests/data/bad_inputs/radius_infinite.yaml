# args: modes
# field: rotor.radius
preset: model_rotor
rotor: {radius: "1e400 m"}
