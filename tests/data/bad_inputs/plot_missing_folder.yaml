# args: fanplot --rpm 0:600:300 --plot /nonexistent/dir/fan.png
# field: --plot
preset: model_rotor
