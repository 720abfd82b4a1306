"""The paper's Table 1, from its inputs, rounded as printed."""

import pytest


@pytest.mark.parametrize(
    "attribute, printed, decimals",
    [
        ("fs_pitch_diameter", 61.95, 2),
        ("radial_deformation", 1.72, 2),
        ("major_axis_diameter", 63.66, 2),
        ("cs_relative_pitch_diameter", 62.72, 2),
        ("cs_base_radius", 30.45, 2),
        ("cs_reference_diameter", 64.8, 1),
        ("cs_generating_pitch_diameter", 65.6, 1),
        ("cs_space_width", 0.92, 2),
    ],
)
def test_table1_number(paper_params, attribute, printed, decimals):
    assert round(getattr(paper_params, attribute), decimals) == pytest.approx(printed, abs=1e-12)


def test_table1_inputs_are_the_embedded_default(paper_params):
    p = paper_params
    assert (p.cs_tooth_count, p.fs_tooth_count) == (162, 160)
    assert p.module == 0.4 and p.cs_profile_shift == 1.0
    assert p.deviation_coefficient == 1.015 and p.eccentric_distance == 1.04
    assert p.cs_tooth_height == pytest.approx(1.6 * 0.4)
    assert p.cs_tip_diameter == 64.0
    assert p.reduction_ratio == 80.0
