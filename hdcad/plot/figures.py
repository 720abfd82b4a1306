"""The paper's figures as files (matplotlib, Agg): centrodes, loci, the tooth in its space, the
engagement sequence, and the curves of the 2D check.

Each ``figure_*`` function returns a matplotlib Figure; :func:`write_figures` saves them all as
PNG and SVG. Lengths in mm, angles in degrees on the axes.
"""

from __future__ import annotations

import dataclasses
import math
import textwrap
from pathlib import Path

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

from ..theory.conjugate import central_branch, solve_flanks  # noqa: E402
from ..theory.errors import NoConjugateFlankError  # noqa: E402
from ..theory.kinematics import PitchCurve, centrodes  # noqa: E402
from ..theory.parameters import ProfileParameters  # noqa: E402
from ..theory.tooth import CsTooth, FsTooth, place_points  # noqa: E402

FIG6_LAMBDAS = (1.0, 1.005, 0.995)


def _cs_local(cs: CsTooth, pitches=(-1, 0, 1)):
    """The CS outline over a few pitches around the studied space (CS frame)."""
    pts = np.vstack([cs.outline.polyline(), cs.outline.segments[-1].end])
    out = []
    for k in pitches:
        a = k * cs.outline.pitch_angle
        c, s = math.cos(a), math.sin(a)
        out.append(np.column_stack([pts[:, 0] * c - pts[:, 1] * s, pts[:, 0] * s + pts[:, 1] * c]))
    return np.vstack(out)


def _tooth_view(ax, cs: CsTooth, half_width: float, below: float, above: float) -> None:
    """Equal-aspect CS-frame axes [mm] around the studied space: from ``below`` the CS tip circle
    to ``above`` its root circle, ``half_width`` either side of the space centre."""
    ax.set_aspect("equal")
    ax.set_xlim(-half_width, half_width)
    ax.set_ylim(cs.boundary_radius[0] - below, cs.boundary_radius[-1] + above)
    ax.set_xlabel("x [mm]")
    ax.set_ylabel("y [mm]")
    ax.grid(True, lw=0.3)


def _centrode_axes(ax_cs, ax_tooth, params: ProfileParameters, label: str):
    curve = PitchCurve(params)
    try:
        _, hi = central_branch(curve)
    except NoConjugateFlankError:
        hi = 0.5 * math.pi
    # the part of the centrodes that matters: around the engagement, well before P runs off
    span = min(0.6 * hi, math.radians(40.0))
    theta = np.linspace(-span, span, 1201)
    c = centrodes(curve, theta)
    ax_cs.plot(c["x_p"], c["y_p"], label=f"P₁ (CS), {label}")
    ax_tooth.plot(c["u_p"], c["v_p"], label=f"P₂ (FS tooth), {label}")
    try:
        solve_flanks(params)
        status = "conjugate flank exists"
    except NoConjugateFlankError as err:
        status = "\n".join(textwrap.wrap("NO conjugate flank: " + err.reason, 48))
    return status


def figure_centrodes(params: ProfileParameters, title: str = "Fig. 3"):
    fig, (a, b) = plt.subplots(1, 2, figsize=(11, 5))
    status = _centrode_axes(a, b, params, f"λ = {params.deviation_coefficient}")
    rb = params.cs_base_radius
    t = np.linspace(-0.3, 0.3, 200)
    a.plot(-rb * np.sin(t), rb * np.cos(t), "k:", lw=0.8, label="CS base circle")
    for ax, xl, yl, name in ((a, "x [mm]", "y [mm]", "CS frame"), (b, "u [mm]", "v [mm]", "tooth frame")):
        ax.set_xlabel(xl)
        ax.set_ylabel(yl)
        ax.set_title(f"rolling-contact curve, {name}")
        ax.grid(True, lw=0.3)
        ax.legend(fontsize=8)
    fig.suptitle(f"{title}: centrodes of the FS tooth relative to the CS ({status.splitlines()[0]})", fontsize=10)
    fig.tight_layout()
    return fig


def figure_fig6(params: ProfileParameters):
    fig, axes = plt.subplots(2, 3, figsize=(14, 8))
    for col, lam in enumerate(FIG6_LAMBDAS):
        case = dataclasses.replace(params, deviation_coefficient=lam)
        status = _centrode_axes(axes[0, col], axes[1, col], case, f"λ = {lam}")
        axes[0, col].set_title(f"λ = {lam}: P₁ in the CS frame", fontsize=9)
        axes[1, col].set_title(f"λ = {lam}: P₂ in the tooth frame", fontsize=9)
        axes[0, col].text(
            0.02, 0.02, status, transform=axes[0, col].transAxes, fontsize=8, color="red" if "NO" in status else "green"
        )
        axes[0, col].set_xlabel("x [mm]")
        axes[0, col].set_ylabel("y [mm]")
        axes[1, col].set_xlabel("u [mm]")
        axes[1, col].set_ylabel("v [mm]")
        for ax in axes[:, col]:
            ax.grid(True, lw=0.3)
    fig.suptitle("Fig. 6: effect of the deviation coefficient λ on the rolling-contact curves", fontsize=10)
    fig.tight_layout()
    return fig


def figure_loci(params: ProfileParameters, fs: FsTooth, cs: CsTooth):
    """Fig. 5: loci of the FS tooth (origin M and tip corners) relative to the CS space."""
    fig, ax = plt.subplots(figsize=(7, 7))
    ax.plot(*_cs_local(cs).T, "k-", lw=1, label="CS teeth")
    for lam in sorted({params.deviation_coefficient, 1.0}):
        curve = PitchCurve(dataclasses.replace(params, deviation_coefficient=lam))
        theta = np.linspace(-0.5 * math.pi, 0.5 * math.pi, 721)
        pose = curve.pose(theta)
        top = fs.tooth_frame[np.argmax(fs.tooth_frame[:, 1])]
        corners = fs.tooth_frame[np.abs(fs.tooth_frame[:, 1] - fs.tip_height) < 1e-3]
        ax.plot(pose.x_m, pose.y_m, "--", lw=0.8, label=f"L_m (tooth origin), λ = {lam}")
        for corner in (corners[0], corners[-1]) if len(corners) else (top,):
            x, y = place_points(pose, np.array([corner[0]]), np.array([corner[1]]))
            ax.plot(x[:, 0], y[:, 0], lw=0.8, label=f"tip corner u = {corner[0]:+.3f}, λ = {lam}")
    _tooth_view(ax, cs, half_width=2.5, below=2.0, above=0.5)
    ax.legend(fontsize=7, loc="lower center")
    ax.set_title("Fig. 5: loci of the FS tooth relative to the CS", fontsize=10)
    fig.tight_layout()
    return fig


def figure_tooth_in_space(params: ProfileParameters, fs: FsTooth, cs: CsTooth, check_summary: dict | None):
    """Fig. 7: the FS tooth at the major axis inside two CS teeth, with the check's verdict."""
    curve = PitchCurve(params)
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.fill(*_cs_local(cs).T, color="#9fb3d1", alpha=0.5, lw=0)
    ax.plot(*_cs_local(cs).T, "k-", lw=1, label="CS")
    for theta_deg, style in ((0.0, "r-"), (-15.0, "m--"), (15.0, "c--")):
        pose = curve.pose(np.array([math.radians(theta_deg)]))
        x, y = place_points(pose, fs.tooth_frame[:, 0], fs.tooth_frame[:, 1])
        ax.plot(x[0], y[0], style, lw=1, label=f"FS tooth at θ = {theta_deg:+.0f}°")
    verdict = ""
    if check_summary:
        verdict = (
            f"2D check over {check_summary['angles']} WG angles: "
            f"{'PASSED' if check_summary['passed'] else 'FAILED'}; max overlap "
            f"{check_summary['max_overlap_area_mm2']:.2e} mm²"
        )
    _tooth_view(ax, cs, half_width=1.8, below=1.2, above=0.3)
    ax.legend(fontsize=8)
    ax.set_title(f"Fig. 7: FS tooth in the CS space\n{verdict}", fontsize=9)
    fig.tight_layout()
    return fig


def figure_engagement(params: ProfileParameters, fs: FsTooth, cs: CsTooth, step_deg: float = 20.0):
    """Fig. 8: the FS tooth moving through the engagement, one outline every ``step_deg`` of WG angle."""
    curve = PitchCurve(params)
    fig, ax = plt.subplots(figsize=(8, 6))
    ax.plot(*_cs_local(cs, (-2, -1, 0, 1, 2)).T, "k-", lw=1, label="CS")
    phis = np.radians(np.arange(-80.0, 80.0 + 1e-9, step_deg))
    pose = curve.pose(curve.theta_of_phi(phis))
    x, y = place_points(pose, fs.tooth_frame[:, 0], fs.tooth_frame[:, 1])
    for j, phi in enumerate(phis):
        ax.plot(x[j], y[j], lw=0.8, label=f"φ = {math.degrees(phi):+.0f}°")
    _tooth_view(ax, cs, half_width=3.5, below=2.5, above=0.3)
    ax.legend(fontsize=7, ncol=3, loc="lower center")
    ax.set_title(f"Fig. 8: FS tooth through the engagement, every {step_deg:.0f}° of WG angle", fontsize=10)
    fig.tight_layout()
    return fig


def figure_check_curves(report: dict):
    """Overlap area, min clearance and backlash over the WG angle."""
    phi = np.asarray(report["wg_angle_deg"])
    fig, axes = plt.subplots(3, 1, figsize=(9, 8), sharex=True)
    axes[0].plot(phi, report["overlap_area_mm2"], "r-")
    axes[0].set_ylabel("overlap area [mm²]")
    clearance = np.array([np.nan if c is None else c for c in report["min_clearance_mm"]], float)
    axes[1].plot(phi, clearance * 1000.0, "b-")
    axes[1].set_ylabel("min clearance [µm]")
    backlash = np.array([[np.nan if v is None else v for v in row] for row in report["backlash_arcsec"]], float)
    axes[2].plot(phi, backlash[:, 0], label="counter-clockwise")
    axes[2].plot(phi, backlash[:, 1], label="clockwise")
    axes[2].set_ylabel("backlash [arcsec]")
    axes[2].set_xlabel("WG angle φ [deg]")
    axes[2].legend(fontsize=8)
    for ax in axes:
        ax.grid(True, lw=0.3)
    s = report["summary"]
    fig.suptitle(f"2D meshing check: {'PASSED' if s['passed'] else 'FAILED: ' + str(s['reason'])}", fontsize=10)
    fig.tight_layout()
    return fig


def write_figures(out_dir, params: ProfileParameters, fs: FsTooth, cs: CsTooth, check_report: dict | None) -> list[Path]:
    """Write every figure as PNG and SVG into ``out_dir``; return the paths."""
    out = Path(out_dir)
    out.mkdir(parents=True, exist_ok=True)
    figures = {
        "fig3_centrodes": figure_centrodes(params),
        "fig6_deviation_coefficient": figure_fig6(params),
        "fig5_loci": figure_loci(params, fs, cs),
        "fig7_tooth_in_space": figure_tooth_in_space(params, fs, cs, check_report and check_report["summary"]),
        "fig8_engagement": figure_engagement(params, fs, cs),
    }
    if check_report:
        figures["check_2d_curves"] = figure_check_curves(check_report)
    written = []
    for name, fig in figures.items():
        for ext in ("png", "svg"):
            path = out / f"{name}.{ext}"
            fig.savefig(path, dpi=120)
            written.append(path)
        plt.close(fig)
    return written
