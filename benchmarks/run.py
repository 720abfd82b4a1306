"""Benchmarks: medians of repeated runs after a warm-up, peak memory, and the machine.

    python benchmarks/run.py [--runs 5] [--json PATH]

Stages measured (paper-1-80): solver (both conjugate flanks), whole tooth outlines, the 2D
check at 360 WG angles, and a baseline: one manifold3d CrossSection intersection of the same two
ring polygons (the floor for the check). Timings are wall-clock medians.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import resource
import statistics
import time


def _median_time(fn, runs):
    fn()  # warm-up
    times = []
    for _ in range(runs):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times), times


def _cpu_model():
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def main(argv=None):
    parser = argparse.ArgumentParser(description=__doc__)
    parser.add_argument("--runs", type=int, default=5)
    parser.add_argument("--json", metavar="PATH")
    args = parser.parse_args(argv)

    t = time.perf_counter()
    from hdcad.check.check2d import CheckSettings, MeshingCheck2D
    from hdcad.spec import load_spec
    from hdcad.theory.conjugate import solve_flanks
    from hdcad.theory.kinematics import PitchCurve
    from hdcad.theory.meshing import deformed_fs_outline
    from hdcad.theory.tooth import cs_tooth, fs_tooth

    import_s = time.perf_counter() - t
    params = load_spec(None)[0].profile_parameters()
    curve = PitchCurve(params)
    fs, cs = fs_tooth(params), cs_tooth(params)
    check = MeshingCheck2D(curve, fs, cs, CheckSettings(angles=360))
    section, _ = check.fs_section(0.0)

    rows = {}
    targets = {"solver": 0.050, "tooth_outlines": None, "check_2d_360": 5.0, "baseline_one_crosssection": None}
    stages = {
        "solver": lambda: solve_flanks(params),
        "tooth_outlines": lambda: (fs_tooth(params), cs_tooth(params)),
        "check_2d_360": lambda: MeshingCheck2D(curve, fs, cs, CheckSettings(angles=360)).run(),
        "baseline_one_crosssection": lambda: (section ^ check.cs_section).area(),
    }
    for name, fn in stages.items():
        median, times = _median_time(fn, args.runs)
        rows[name] = {"median_s": median, "runs_s": times, "target_s": targets[name]}
    rows["check_2d_360"]["per_angle_over_baseline"] = (
        rows["check_2d_360"]["median_s"] / 360 / rows["baseline_one_crosssection"]["median_s"]
    )
    result = {
        "machine": {"cores": os.cpu_count(), "cpu": _cpu_model(), "python": platform.python_version()},
        "import_s": import_s,
        "peak_rss_mb": resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024,
        "fs_ring_vertices": int(deformed_fs_outline(curve, check.fs, 0.0).shape[0]),
        "stages": rows,
    }
    print(f"machine: {result['machine']['cores']} cores, {result['machine']['cpu']}")
    print(f"{'stage':28s} {'median s':>10s} {'target s':>10s}")
    for name, row in rows.items():
        target = "" if row["target_s"] is None else f"{row['target_s']:.3f}"
        flag = "" if row["target_s"] is None else ("  ok" if row["median_s"] < row["target_s"] else "  MISSED")
        print(f"{name:28s} {row['median_s']:10.4f} {target:>10s}{flag}")
    print(f"peak RSS {result['peak_rss_mb']:.0f} MB; import {import_s:.2f} s")
    if args.json:
        with open(args.json, "w") as handle:
            json.dump(result, handle, indent=2)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
