# args: stability --mu 0 --plot /proc/fan.png
# field: --plot
preset: model_rotor
