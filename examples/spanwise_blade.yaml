# A blade described along the span: copy this file and examples/spanwise_blade.csv for
# your own blade. The table gives engineering section properties at three stations
# (linear between them), with the analytic NACA 0012 inboard and a C81 table
# (spanwise_tip.c81, a tabulated analytic section) at the tip; a tip weight, a 1 % lag damping ratio and a root cut-out.
# Run:  rotorelastic modes examples/spanwise_blade.yaml --coriolis
#       rotorelastic fanplot examples/spanwise_blade.yaml --rpm 0:1200:100 --plot fan.png
name: Tapered blade from a station table
rotor:
  blades: 4
  radius: "1 m"
  chord: "0.09 m"             # reference chord of the Lock number and the solidity
  rotor_speed: "1000 rpm"
  lock_number: 6.0
  solidity: 0.1146
  hub_length: "0.1 m"
blade:
  stations: spanwise_blade.csv
  interpolation: linear
  min_elements: 10
  root_cutout: "0.2 m"
  point_masses:
    - {radius: "1 m", mass: "0.05 kg", y: "0.01 m"}
  damping: {lag: 0.01}
flight:
  ct_sigma: 0.07
