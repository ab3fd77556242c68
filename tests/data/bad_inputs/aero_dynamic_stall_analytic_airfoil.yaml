# args: stability --mu 0.3 --aero dynamic-stall
# field: unsteady.model.airfoil
preset: model_rotor
