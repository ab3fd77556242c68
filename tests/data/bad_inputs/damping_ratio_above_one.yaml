# args: modes
# field: blade.damping.lag
preset: model_rotor
blade: {damping: {lag: 1.5}}
