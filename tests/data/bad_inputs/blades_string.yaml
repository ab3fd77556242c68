# args: modes
# field: rotor.blades
preset: model_rotor
rotor: {blades: four}
