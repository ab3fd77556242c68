# args: section
# field: material
preset: model_rotor
section: {material: unobtainium}
