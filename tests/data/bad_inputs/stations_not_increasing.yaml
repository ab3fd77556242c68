# args: modes
# field: blade.stations[1].radius
preset: model_rotor
blade: {stations: [{radius: "30 in", section: &s {type: properties, axial: "1e7 N", torsion: "20 N*m^2", flap: "30 N*m^2", lag: "600 N*m^2", mass_per_length: "0.4 kg/m"}}, {radius: "10 in", section: *s}, {radius: "52.8 in", section: *s}]}
