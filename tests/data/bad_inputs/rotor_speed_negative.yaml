# args: modes
# field: rotor.rotor_speed
preset: model_rotor
rotor: {rotor_speed: "-660 rpm"}
