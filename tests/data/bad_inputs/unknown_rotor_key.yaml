# args: modes
# field: rotor.radus
preset: model_rotor
rotor: {radus: "1 m"}
