name: s
base: default
stages: [profile, paint]
parameters:
  deformation.deviation_coefficient: [1.01, 1.02]
