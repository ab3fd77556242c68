# args: section
# field: rotor.chord
preset: model_rotor
rotor: {chord: "(2+3)*0.01 m"}
