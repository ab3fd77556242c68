# args: section --station 9
# field: --station
preset: model_rotor
