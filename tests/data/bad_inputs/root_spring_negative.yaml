# args: modes
# field: blade.root
preset: model_rotor
blade: {root: {lag_spring: "-5 N*m/rad"}}
