# args: modes
# field: blade.file.path
preset: model_rotor
blade: {file: {format: bmodes, path: none.bmi}}
