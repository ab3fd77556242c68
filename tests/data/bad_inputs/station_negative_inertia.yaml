# args: modes
# field: blade.stations[1].section.inertia_lag
preset: model_rotor
blade:
  stations:
    - {radius: "0.792 in", section: {type: properties, axial: "1e7 N", torsion: "20 N*m^2", flap: "30 N*m^2", lag: "600 N*m^2", mass_per_length: "0.4 kg/m"}}
    - {radius: "52.8 in", section: {type: properties, axial: "1e7 N", torsion: "20 N*m^2", flap: "30 N*m^2", lag: "600 N*m^2", mass_per_length: "0.4 kg/m", inertia_lag: "-1e-4 kg*m"}}
