# args: modes
# field: blade.airfoil.lift_slope
preset: model_rotor
blade: {airfoil: {lift_slope: -5}}
