# args: modes
# field: preset
preset: {name: model_rotor}
