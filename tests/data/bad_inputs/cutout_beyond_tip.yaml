# args: modes
# field: blade.root_cutout
preset: model_rotor
blade: {root_cutout: "80 in"}
