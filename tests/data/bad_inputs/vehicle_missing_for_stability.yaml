# args: stability --mu 0.1
# field: vehicle
rotor: {blades: 4, radius: "52.8 in", chord: "3.7 in", rotor_speed: "660 rpm", lock_number: 6.5, solidity: 0.089}
section: {type: properties, axial: "1e7 N", torsion: "20 N*m^2", flap: "30 N*m^2", lag: "600 N*m^2", mass_per_length: "0.4 kg/m"}
flight: {ct_sigma: 0.08}
