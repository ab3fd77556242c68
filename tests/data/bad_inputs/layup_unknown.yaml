# args: section
# field: layup
preset: model_rotor
section: {layup: no_such_layup}
