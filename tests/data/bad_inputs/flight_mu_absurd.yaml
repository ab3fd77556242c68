# args: modes
# field: flight.advance_ratio
preset: model_rotor
flight: {ct_sigma: 0.08, advance_ratio: 3}
