# args: tailor --reference no_such --max-evaluations 4
# field: --reference
preset: model_rotor
