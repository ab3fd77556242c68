# args: fanplot --rpm 0:600:300 --plot /tmp
# field: --plot
preset: model_rotor
