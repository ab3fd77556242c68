# args: modes
# field: YAML
preset: model_rotor
rotor: {radius: "1 m"
