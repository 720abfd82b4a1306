name: s
base: ../../../templates/paper-1-80.yaml
parameters:
  deformation.deviaton_coefficient: [1.01, 1.02]
