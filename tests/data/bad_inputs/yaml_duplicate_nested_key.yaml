# args: section
# field: key 'layup' given twice (lines 5 and 6)
preset: model_rotor
section:
  layup: baseline
  layup: symmetric_a
