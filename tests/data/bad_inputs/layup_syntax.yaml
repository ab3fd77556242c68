# args: section
# field: walls.top
preset: model_rotor
section: {layup: null, walls: {top: "[90/0", bottom: "[0]", left: "[0]", right: "[0]"}}
