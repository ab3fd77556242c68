# args: modes
# field: 
- preset
- model_rotor
