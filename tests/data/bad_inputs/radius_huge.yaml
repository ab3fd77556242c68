# args: modes
# field: rotor.radius
preset: model_rotor
rotor: {radius: "5 km"}
