# args: modes
# field: 
42
