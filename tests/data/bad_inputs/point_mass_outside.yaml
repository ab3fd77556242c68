# args: modes
# field: blade.point_masses[0]
preset: model_rotor
blade: {point_masses: [{radius: "60 in", mass: "0.01 kg"}]}
