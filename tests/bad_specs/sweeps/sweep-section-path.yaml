name: s
base: default
parameters:
  deformation: [1.01, 1.02]
