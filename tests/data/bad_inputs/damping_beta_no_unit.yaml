# args: modes
# field: blade.damping.stiffness_proportional
preset: model_rotor
blade: {damping: {stiffness_proportional: 0.001}}
