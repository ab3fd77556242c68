# args: section
# field: section.walls.top
preset: model_rotor
section: {layup: null, walls: {top: "[90/0]_100000000s", bottom: "[0]", left: "[0]", right: "[0]"}}
