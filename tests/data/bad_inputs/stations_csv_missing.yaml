# args: modes
# field: blade.stations
preset: model_rotor
blade: {stations: missing.csv}
