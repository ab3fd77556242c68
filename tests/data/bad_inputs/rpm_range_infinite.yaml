# args: fanplot --rpm 0:inf:10
# field: --rpm
preset: model_rotor
