# args: stability --mu 0.1
# field: rotor.chord
preset: model_rotor
rotor: {chord: null}
