# args: section
# field: width
preset: model_rotor
section: {width: "-1 in"}
