# A 12-variant sweep of the paper's 1:80 design: deviation coefficient λ × eccentric distance h_r.
# Run it with `hdcad batch templates/sweeps/paper-lambda-hr.yaml -o /tmp/sweep -j 2`.
name: paper-lambda-hr
description: "lambda x h_r around Jun & Oh's Table 1 design (lambda 1.015, h_r 1.04 mm = 2.6 m)"
base: ../paper-1-80.yaml
mode: grid
stages: [profile]
parameters:
  deformation.deviation_coefficient: [1.010, 1.015, 1.020]
  circular_spline.eccentric_distance: {start: 0.96, stop: 1.12, num: 4}
