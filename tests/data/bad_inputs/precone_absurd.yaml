# args: modes
# field: rotor.precone
preset: model_rotor
rotor: {precone: "80 deg"}
