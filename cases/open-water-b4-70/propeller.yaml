# Wageningen B4-70 propeller, P/D = 1.0 (issue 17's open-water case), as a CAD solid:
#   freerun propeller cases/open-water-b4-70/propeller.yaml
# D = 0.25 m is this case's choice (a model size; no published model diameter is used).
propeller:
  diameter: 0.25
  blades: 4
  hub_ratio: 0.167        # the series' hub
  hub:
    forward: 0.05         # m ahead of the propeller plane
    aft: 0.06             # m behind it
  blade:
    type: bseries
    pitch_ratio: 1.0
    area_ratio: 0.70
    section_form: series  # the series' own ordinates (docs/propellers.md)
cad:
  sections: 17
  chord_points: 24
output:
  directory: results
