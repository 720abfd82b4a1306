name: s
base: no-such-spec.yaml
parameters:
  deformation.deviation_coefficient: [1.01, 1.02]
