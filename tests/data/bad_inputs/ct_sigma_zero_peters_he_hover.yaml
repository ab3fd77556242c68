# args: stability --mu 0 --ct-sigma 0:0.04:0.04 --dynamic-inflow peters-he
# field: --ct-sigma
preset: model_rotor
