# args: modes
# field: preset
preset: bo105
