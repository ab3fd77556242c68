# args: section
# field: section.type
preset: model_rotor
section: {type: ellipse}
