# args: modes
# field: rotor.solidity
preset: model_rotor
rotor: {solidity: 2}
