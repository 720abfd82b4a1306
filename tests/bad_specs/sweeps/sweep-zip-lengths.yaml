name: s
base: default
mode: zip
parameters:
  deformation.deviation_coefficient: [1.01, 1.02]
  circular_spline.eccentric_distance: [1.0, 1.04, 1.08]
