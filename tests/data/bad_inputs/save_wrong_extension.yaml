# args: trim --mu 0.1 --save out.txt
# field: --save
preset: model_rotor
