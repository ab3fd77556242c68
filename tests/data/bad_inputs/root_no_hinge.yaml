# args: modes
# field: blade.root
preset: model_rotor
blade: {root: {flap_hinge: false, lag_hinge: false}}
