name: s
base: ../odd-tooth-difference.yaml
parameters:
  deformation.deviation_coefficient: [1.01, 1.02]
