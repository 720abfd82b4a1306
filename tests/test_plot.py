"""`hdcad plot` writes the paper's figures as readable PNG and SVG files."""

import subprocess
import sys

import pytest

FIGURES = ("fig3_centrodes", "fig5_loci", "fig6_deviation_coefficient", "fig7_tooth_in_space", "fig8_engagement",
           "check_2d_curves")


@pytest.fixture(scope="module")
def figure_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("figs")
    proc = subprocess.run([sys.executable, "-m", "hdcad", "plot", "-o", str(out), "--angles", "36"],
                          capture_output=True, text=True)
    assert proc.returncode == 0, proc.stderr
    return out


@pytest.mark.parametrize("name", FIGURES)
def test_figure_files_are_real_png_and_svg(figure_dir, name):
    png = (figure_dir / f"{name}.png").read_bytes()
    assert png[:8] == b"\x89PNG\r\n\x1a\n" and len(png) > 10_000
    svg = (figure_dir / f"{name}.svg").read_text()
    assert svg.lstrip().startswith("<?xml") and "</svg>" in svg
    assert "mm" in svg or "deg" in svg  # axes carry units (text kept as glyph ids is fine too)


def test_fig6_says_where_no_conjugate_flank_exists(figure_dir):
    from hdcad.plot.figures import FIG6_LAMBDAS, figure_fig6
    from hdcad.spec import load_spec

    fig = figure_fig6(load_spec(None)[0].profile_parameters())
    texts = [t.get_text().replace("\n", " ") for ax in fig.axes for t in ax.texts]
    assert any(t.startswith("NO conjugate flank") and "base circle" in t for t in texts)
    assert sum("conjugate flank exists" in t for t in texts) == 2  # λ = 1 and 1.005 solve
    assert 0.995 in FIG6_LAMBDAS
    assert not list(figure_dir.glob(".figures-*"))
