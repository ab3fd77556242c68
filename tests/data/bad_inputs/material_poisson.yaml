# args: section
# field: nu12
preset: model_rotor
materials: {m1: {E1: "100 GPa", E2: "10 GPa", G12: "5 GPa", nu12: 3, density: "1500 kg/m^3"}}
section: {material: m1}
