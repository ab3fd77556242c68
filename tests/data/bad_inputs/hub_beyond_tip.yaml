# args: modes
# field: rotor.hub_length
preset: model_rotor
rotor: {hub_length: "60 in"}
