# args: modes
# field: preset
preset: [model_rotor]
