# args: modes
# field: rotor.radius
preset: model_rotor
rotor: {radius: "9**9**9 m"}
