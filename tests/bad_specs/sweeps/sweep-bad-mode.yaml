name: s
base: default
mode: random
parameters:
  deformation.deviation_coefficient: [1.01, 1.02]
