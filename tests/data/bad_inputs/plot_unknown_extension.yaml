# args: fanplot --rpm 0:600:300 --plot fan.xyz
# field: --plot
preset: model_rotor
