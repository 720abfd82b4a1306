# The 1:80 harmonic drive of Jun & Oh (KAIST), Table 1: the design the seed paper works out.
# It is hdcad's embedded default; the numbers are the paper's, not a manufacturer's.
name: paper-1-80
description: "Jun & Oh, Table 1: Zr 162 / Zf 160, m 0.4, alpha0 20 deg, x_r 1.0, lambda 1.015, h_r 1.04 mm"
module: 0.4                  # mm
pressure_angle_deg: 20.0     # tool pressure angle alpha0
circular_spline:
  tooth_count: 162           # Zr
  profile_shift: 1.0         # x_r
  eccentric_distance: 1.04   # h_r, mm: d_r = m*Zr = d_or + 2*h_r
  tooth_height_in_modules: 1.6
  tip_diameter: 64.0         # CS inner (tip) diameter, mm
flexspline:
  tooth_count: 160
  cup:
    rim_thickness: 0.8
    wall_thickness: 1.2
deformation:
  deviation_coefficient: 1.015   # Ishikawa's lambda (Table 1's "1.015")
solver:
  arc_length: paper          # the paper's s = integral of r dtheta
  flank_points: 101
