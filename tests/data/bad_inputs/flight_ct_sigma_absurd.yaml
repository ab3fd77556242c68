# args: modes
# field: flight.ct_sigma
preset: model_rotor
flight: {ct_sigma: 5}
