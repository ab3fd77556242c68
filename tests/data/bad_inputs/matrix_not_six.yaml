# args: modes
# field: matrix
preset: model_rotor
blade: {stations: [{radius: "0.792 in", section: &s {type: matrix, matrix: [[1,0],[0,1]], mass_per_length: "0.4 kg/m"}}, {radius: "52.8 in", section: *s}]}
