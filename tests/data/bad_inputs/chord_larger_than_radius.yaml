# args: modes
# field: rotor.chord
preset: model_rotor
rotor: {chord: "60 in"}
