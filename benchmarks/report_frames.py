"""Frame times of the HTML report's animation in headless Chromium (software WebGL, SwiftShader).

    python benchmarks/report_frames.py [--frames 200] [--report PATH] [--keep DIR] [--wg-step 5] [--json out.json]

Without ``--report`` it writes the paper design's report first (embedded default spec
paper-1-80: FS 160 / CS 162, m 0.4) with the scene ``hdcad build`` writes
(:func:`hdcad.outputs.report_scene`): every part meshed at the report's display deflection
(:func:`hdcad.report.html.display_deflection`: teeth 0.02 mm / 0.3 rad, the smooth WG parts
0.1 mm / 0.8 rad) and simplified by 0.01 mm, with a motion mesh per part (0.1 mm) that the
viewer draws while the view moves; the FS deformed by the 3D check's vertex map
(:class:`hdcad.check.deform3d.FsVertexMap` with the check's coning law) at the WG angles
0°, 5°, …, 360° (``--wg-step``); the 2D check's curves at 72 WG angles and 11 sections across the
face width. Then it opens the page from ``file://`` in the system Chromium (``/usr/bin/chromium``,
no download) with its own defaults for a machine without a GPU (software compositing, WebGL on
SwiftShader, which ``--enable-unsafe-swiftshader`` allows), presses Play and records
``requestAnimationFrame`` time stamps over ``--frames`` frames; it prints the median and the 95th
percentile of the frame intervals [ms], the page size and the triangle counts.

Target: median ≤ 33 ms (30 frames per second) in a 1280 × 800 window.
"""

from __future__ import annotations

import argparse
import json
import math
import os
import statistics
import sys
import tempfile
import time
from pathlib import Path

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--enable-unsafe-swiftshader"]
TARGET_MEDIAN_MS = 33.0


def paper_report(folder: Path, angles=None) -> tuple[Path, int, dict]:
    """Write the paper design's report.html (and report.json) into folder; (path, size, facts)."""
    import numpy as np

    from hdcad.check.assembly3d import coning_law, settings_for
    from hdcad.check.sections3d import SectionAnalysis
    from hdcad.outputs import report_scene
    from hdcad.pipeline import build_solids, check_2d, design_drive
    from hdcad.report.html import (
        check_charts,
        report_files,
        report_tables,
        write_report_html,
    )

    t0 = time.perf_counter()
    design = design_drive(None)
    built = build_solids(design, check=False)
    meshes, anim = report_scene(design, built, angles)
    fs = meshes[0]
    coning = coning_law(design.params, design.dimensions, settings_for(design.spec))
    c2 = check_2d(design, 72)
    sections = SectionAnalysis(design, coning, 36, design.params.module / 100.0)
    profile = [sections.scan(float(z)) for z in np.linspace(design.dimensions.z_rim, design.dimensions.z_open, 11)]
    report = json.loads(
        json.dumps(
            {
                "name": design.name,
                "design": design.summary,
                "warnings": list(design.warnings),
                "dimensions": design.dimensions.to_dict(),
                "checks": {"check_2d": c2["summary"]},
                "files": ["report.json"],
            },
            default=str,
        )
    )
    (folder / "report.json").write_text(json.dumps(report, indent=2))
    path, size = write_report_html(
        folder / "report.html",
        title=f"{design.name} — harmonic drive",
        meshes=meshes,
        animation=anim,
        report=report,
        charts=check_charts(c2, {"face_width_profile": profile}),
        tables=report_tables(report),
        files=report_files(report["files"]),
    )
    facts = {
        "seconds_to_write": time.perf_counter() - t0,
        "triangles": sum(int(m.faces.shape[0]) for m in meshes),
        "motion_triangles": sum(int((m.faces if m.motion_faces is None else m.motion_faces).shape[0]) for m in meshes),
        "fs_vertices": int(fs.vertices.shape[0]),
        "fs_frames": len(anim.wg_angle_deg),
        "interpolation_error_mm": anim.interpolation_error_mm,
    }
    return path, size, facts


def measure(path: Path, frames: int, width: int = 1280, height: int = 800, extra_args: tuple = ()) -> dict:
    """Open the page, press Play, and time ``frames`` animation frames (ms between rAF stamps)."""
    from playwright.sync_api import sync_playwright

    with sync_playwright() as p:
        browser = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS + list(extra_args))
        page = browser.new_page(viewport={"width": width, "height": height})
        errors: list[str] = []
        page.on("pageerror", lambda e: errors.append(str(e)))
        page.on("console", lambda m: errors.append(m.text) if m.type == "error" else None)
        t0 = time.perf_counter()
        page.goto(path.resolve().as_uri())
        page.wait_for_function("() => ['ready', 'error'].includes(document.body.dataset.viewer)", timeout=120_000)
        load_s = time.perf_counter() - t0
        if page.evaluate("() => document.body.dataset.viewer") != "ready":
            raise RuntimeError(f"the viewer did not start: {errors}")
        page.evaluate("() => hdcadViewer.startFrameLog()")
        page.click("#play")
        page.wait_for_function(f"() => hdcadViewer.frameLogLength() > {frames}", timeout=600_000, polling=250)
        stamps = page.evaluate("() => hdcadViewer.stopFrameLog()")
        scale = page.evaluate("() => hdcadViewer.quality.current / (window.devicePixelRatio || 1)")
        page.click("#play")
        triangles = int(page.evaluate("() => document.getElementById('viewport').dataset.triangles"))
        browser.close()
    dt = [b - a for a, b in zip(stamps, stamps[1:])][:frames]
    dt_sorted = sorted(dt)
    p95 = dt_sorted[min(len(dt_sorted) - 1, math.ceil(0.95 * len(dt_sorted)) - 1)]
    return {
        "frames": len(dt),
        "median_ms": statistics.median(dt),
        "p95_ms": p95,
        "mean_ms": statistics.fmean(dt),
        "max_ms": max(dt),
        "page_load_s": load_s,
        "triangles": triangles,
        "errors": errors,
        "window": [width, height],
        "motion_resolution_scale": scale,
    }


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--frames", type=int, default=200, help="animation frames to time (default 200)")
    parser.add_argument(
        "--report", type=Path, default=None, help="an existing report.html (default: write the paper design's)"
    )
    parser.add_argument("--keep", type=Path, default=None, help="write the paper report into this folder and keep it")
    parser.add_argument("--wg-step", type=float, default=5.0, help="WG angle between FS frames [deg] (default 5)")
    parser.add_argument(
        "--chromium-arg",
        action="append",
        default=[],
        metavar="ARG",
        help="a further Chromium switch (repeatable), e.g. --disable-gpu-compositing",
    )
    parser.add_argument("--json", type=Path, default=None, help="write the figures as JSON")
    args = parser.parse_args(argv)
    out: dict = {}
    with tempfile.TemporaryDirectory() as tmp:
        if args.report is None:
            folder = args.keep or Path(tmp)
            folder.mkdir(parents=True, exist_ok=True)
            n = round(360.0 / args.wg_step)
            path, size, facts = paper_report(folder, [360.0 * i / n for i in range(n + 1)])
            out.update(facts)
        else:
            path, size = args.report, args.report.stat().st_size
        out["page_bytes"] = size
        out["load_average_before"] = os.getloadavg()[0]
        out.update(measure(path, args.frames, extra_args=tuple(args.chromium_arg)))
        out["chromium_args"] = CHROMIUM_ARGS + args.chromium_arg
        out["load_average_after"] = os.getloadavg()[0]
    verdict = "ok" if out["median_ms"] <= TARGET_MEDIAN_MS else "MISSED"
    moving = f" ({out['motion_triangles']:,} while moving)" if "motion_triangles" in out else ""
    print(
        f"report.html: {out['page_bytes'] / 1e6:.2f} MB, {out['triangles']:,} triangles{moving}, "
        f"loaded in {out['page_load_s']:.2f} s"
    )
    print(
        f"frame interval over {out['frames']} frames: median {out['median_ms']:.1f} ms, "
        f"95th percentile {out['p95_ms']:.1f} ms, max {out['max_ms']:.1f} ms "
        f"(target median ≤ {TARGET_MEDIAN_MS:.0f} ms: {verdict})"
    )
    print(
        f"drawn at {100 * out['motion_resolution_scale']:.0f} % resolution while playing (adaptive); "
        f"1-minute load average {out['load_average_before']:.2f} before, {out['load_average_after']:.2f} after "
        f"on {os.cpu_count()} cores"
    )
    if out["errors"]:
        print("page errors:", *out["errors"], sep="\n  ")
    if args.json:
        args.json.write_text(json.dumps(out, indent=2))
    return 0 if not out["errors"] else 1


if __name__ == "__main__":
    sys.exit(main())
