# A design file for gradient-based tailoring of the model rotor's box (examples/tailoring.yaml
# is the case). Run:
#   rotorelastic tailor examples/tailoring.yaml --design examples/tailoring_design.yaml \
#       --plot convergence.png
# SLSQP maximizes the least lag damping over the conditions with total derivatives through
# the trim; `method: cobyla` takes the same problem without derivatives.
variables:
  - name: side            # the side walls' two outer plies, antisymmetric (pitch-lag family)
    type: angle
    walls: {left: -1, right: 1}
    plies: [1, 2]
    start: 10 deg
    lower: -60 deg
    upper: 60 deg
  - name: top_bottom      # the top and bottom walls' two outer plies (pitch-flap family)
    type: angle
    walls: {top: -1, bottom: 1}
    plies: [1, 2]
    start: 10 deg
    lower: -60 deg
    upper: 60 deg
conditions:               # propulsive trims at the case's C_T/sigma (0.08)
  - {mu: 0.0}
  - {mu: 0.2}
frequency_margin:         # rotating frequencies at least 0.1 /rev from every n/rev
  modes: [lag 1, flap 2, torsion 1]
  margin: 0.1
frequencies:
  torsion 1: [4.5, null]  # per rev
section_bounds:
  torsion: [9 N m^2, null]
method: slsqp
max_iterations: 30
tolerance: 1.0e-6
