"""The paper's Table 1 results as printed: (summary key / parameter attribute, printed value, decimals)."""

TABLE1 = [
    ("fs_pitch_diameter", "flexspline_pitch_diameter", 61.95, 2),
    ("radial_deformation", "radial_deformation", 1.72, 2),
    ("major_axis_diameter", "major_axis_diameter", 63.66, 2),
    ("cs_relative_pitch_diameter", "cs_relative_pitch_diameter", 62.72, 2),
    ("cs_base_radius", "cs_base_radius", 30.45, 2),
    ("cs_reference_diameter", "cs_reference_diameter", 64.8, 1),
    ("cs_generating_pitch_diameter", "cs_generating_pitch_diameter", 65.6, 1),
    ("cs_space_width", "cs_space_width", 0.92, 2),
]
