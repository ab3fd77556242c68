# args: modes
# field: case file
name: café
