# args: modes
# field: YAML
rotor:
	radius: "1 m"
