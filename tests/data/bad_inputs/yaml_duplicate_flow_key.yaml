# args: modes
# field: key 'rotor_speed' given twice
preset: model_rotor
rotor: {rotor_speed: "660 rpm", rotor_speed: "600 rpm"}
