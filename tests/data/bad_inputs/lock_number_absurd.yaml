# args: modes
# field: rotor.lock_number
preset: model_rotor
rotor: {lock_number: 1e9}
