# args: section
# field: key 'section' given twice
preset: model_rotor
section:
  layup: baseline
section:
  layup: symmetric_a
