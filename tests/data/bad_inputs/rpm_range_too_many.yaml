# args: fanplot --rpm 0:1000:1e-9
# field: --rpm
preset: model_rotor
