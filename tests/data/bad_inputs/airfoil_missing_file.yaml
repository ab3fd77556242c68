# args: modes
# field: blade.airfoil
preset: model_rotor
blade: {airfoil: nowhere.c81}
