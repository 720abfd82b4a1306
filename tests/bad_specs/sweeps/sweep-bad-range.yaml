name: s
base: default
parameters:
  deformation.deviation_coefficient: {start: 1.01, stop: 1.02}
