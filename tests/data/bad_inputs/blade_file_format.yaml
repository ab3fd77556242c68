# args: modes
# field: blade.file
preset: model_rotor
blade: {file: {format: hawc2, path: x.st}}
