"""hdcad benchmarks: one command, medians after a warm-up, peak memory, the machine, targets.

    python benchmarks/run.py [--runs 5] [--build-runs 3] [--json out.json] [--quick]

Designs: ``paper-1-80`` (the embedded default, FS 160 / CS 162, m 0.4) and ``fs400`` (FS 400 /
CS 402, the same pitch diameter, module 0.16, built from the paper's spec dict with the paper's
proportions as in :mod:`hdcad.spec.starting`: h_r = 2.6 m, CS tip diameter m(Zr + 2) − 4 m,
λ = 1 + 0.015·162/Zr).

Stages per design (see benchmarks/README.md for what each one times):

- cheap, ``--runs`` (default 5) after one warm-up: ``solver`` (both conjugate flanks),
  ``tooth_outlines`` (whole FS and CS teeth), ``check_2d`` (360 WG angles), the baseline
  ``baseline_one_crosssection`` (one manifold3d CrossSection intersection of the same two
  polygons);
- expensive, ``--build-runs`` (default 3) after one warm-up: every solid (``build_parts`` with
  BRepCheck), every export (STEP, tessellation, STL, 3MF through ``export_all``), the 3D check at
  36 angles when ``hdcad.pipeline.check_3d`` exists, and ``hdcad build`` end to end in a fresh
  process (wall time and the child's peak RSS from ``os.wait4``); the import of
  ``hdcad.cad.assembly`` in a fresh process is timed ``--runs`` times.

Scaling: FS 100, 200, 400, 800 teeth (CS + 2, same pitch diameter): solver, CS ring build
(``rings.toothed_ring``: fit + wire + face + extrude) against a plain build123d polygon extrude
with the same number of vertices, and the 2D check (``--scaling-angles``, default 36) against one
CrossSection intersection; log-log exponents by least squares.

``--quick``: one run, no warm-up, 12 check angles, scaling at 100/200 teeth, no solids, exports or
builds (for the smoke test).
"""

from __future__ import annotations

import argparse
import json
import math
import os
import platform
import resource
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

TARGETS = {
    "solver": 0.050,
    "check_2d": 5.0,
    "solids_and_exports": 15.0,
    "check_3d": 20.0,
    "hdcad_build_e2e": 30.0,
    "hdcad_build_peak_rss_mb": 2048.0,
    "cs_ring_over_baseline": 3.0,
}
"""Targets (medians, on the 2-core benchmark machine): seconds, MB or a ratio."""

PAPER_PITCH_DIAMETER = 64.0
SCALING_TEETH = (100, 200, 400, 800)


# ---- helpers ----

def _load() -> float:
    return round(os.getloadavg()[0], 2)


def _peak_rss_mb() -> float:
    return resource.getrusage(resource.RUSAGE_SELF).ru_maxrss / 1024.0


def measure(fn, runs: int, warmup: int = 1) -> dict:
    """Median wall time of ``fn()`` over ``runs`` calls after ``warmup`` calls; the result of the
    last call is kept in ``"value"`` (dropped from the JSON)."""
    value = None
    for _ in range(warmup):
        value = fn()
    times, cpu = [], []
    load0 = _load()
    for _ in range(max(1, runs)):
        c = time.process_time()
        t = time.perf_counter()
        value = fn()
        times.append(time.perf_counter() - t)
        cpu.append(time.process_time() - c)
    return {"median_s": statistics.median(times), "min_s": min(times), "max_s": max(times), "runs_s": times,
            "cpu_median_s": statistics.median(cpu), "warmup": warmup, "load_1min": [load0, _load()], "value": value}


def _row(stage: dict, target=None, **extra) -> dict:
    row = {k: v for k, v in stage.items() if k != "value"}
    row["target_s"] = target
    row.update(extra)
    return row


def _median_of(rows: list[dict], key: str) -> float:
    return statistics.median(r[key] for r in rows)


def _cpu_model() -> str:
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                return line.split(":", 1)[1].strip()
    except OSError:
        pass
    return platform.processor()


def _ram_gb() -> float | None:
    try:
        for line in open("/proc/meminfo"):
            if line.startswith("MemTotal"):
                return round(int(line.split()[1]) / 1024 / 1024, 1)
    except OSError:
        pass
    return None


def machine() -> dict:
    info = {"cores": os.cpu_count(), "cpu": _cpu_model(), "ram_gb": _ram_gb(), "python": platform.python_version(),
            "platform": platform.platform()}
    for mod in ("numpy", "manifold3d", "build123d", "OCP", "trimesh"):
        try:
            info[mod] = getattr(__import__(mod), "__version__", "?")
        except Exception:  # noqa: BLE001 - a missing optional module is just reported
            info[mod] = None
    return info


# ---- designs ----

def design_dict(fs_teeth: int | None) -> dict:
    """The paper's spec dict, or its FS ``fs_teeth`` / CS ``fs_teeth + 2`` variant with the same
    pitch diameter and the paper's proportions (hdcad.spec.starting)."""
    import yaml

    from hdcad.spec import preset_text

    data = yaml.safe_load(preset_text())
    if fs_teeth is None:
        return data
    zf, zr = int(fs_teeth), int(fs_teeth) + 2
    m = round(PAPER_PITCH_DIAMETER / zf, 6)
    data["name"] = f"fs{zf}-cs{zr}"
    data["description"] = f"benchmark variant of paper-1-80: FS {zf} / CS {zr}, m {m}, same pitch diameter"
    data["module"] = m
    data["circular_spline"].update(tooth_count=zr, eccentric_distance=round(2.6 * m, 6),
                                   tip_diameter=round(m * (zr + 2.0) - 4.0 * m, 6))
    data["flexspline"]["tooth_count"] = zf
    data["deformation"]["deviation_coefficient"] = round(1.0 + 0.015 * 162 / zr, 4)
    return data


def design_spec(fs_teeth: int | None):
    import yaml

    from hdcad.spec import load_spec, parse_spec

    if fs_teeth is None:
        return load_spec(None)[0], None
    data = design_dict(fs_teeth)
    text = yaml.safe_dump(data, sort_keys=False)
    return parse_spec(text, f"<benchmark {data['name']}>"), text


# ---- stage groups ----

def bench_cheap(spec, runs: int, warmup: int, angles: int) -> tuple[dict, object]:
    from hdcad.check.check2d import CheckSettings, MeshingCheck2D
    from hdcad.pipeline import build_teeth, check_2d, solve_profile
    from hdcad.theory.conjugate import solve_flanks

    params = spec.profile_parameters()
    rows = {}
    rows["solver"] = _row(measure(lambda: solve_flanks(params), runs, warmup), TARGETS["solver"])
    profile = solve_profile(spec=spec)
    stage = measure(lambda: build_teeth(solve_profile(spec=spec)), runs, warmup)
    teeth = stage["value"]
    rows["tooth_outlines"] = _row(stage, None, note="solve_profile + build_teeth (whole FS and CS teeth, facts)")
    del profile
    stage = measure(lambda: check_2d(teeth, angles), runs, warmup)
    report = stage["value"]
    rows["check_2d"] = _row(stage, TARGETS["check_2d"] if angles == 360 else None, angles=angles,
                            passed=bool(report.get("summary", {}).get("passed", True)))
    check = MeshingCheck2D(teeth.curve, teeth.fs, teeth.cs, CheckSettings(angles=angles))
    section, _ = check.fs_section(0.0)
    rows["baseline_one_crosssection"] = _row(measure(lambda: (section ^ check.cs_section).area(), runs, warmup))
    rows["check_2d"]["per_angle_over_baseline"] = (
        rows["check_2d"]["median_s"] / angles / rows["baseline_one_crosssection"]["median_s"])
    return rows, teeth


class _Timers:
    """Wraps module-level functions to sum their wall time per label while installed."""

    def __init__(self):
        self.seconds: dict[str, float] = {}
        self._undo = []

    def wrap(self, module, attr: str, label_of):
        original = getattr(module, attr)

        def timed(*args, **kwargs):
            t = time.perf_counter()
            try:
                return original(*args, **kwargs)
            finally:
                label = label_of(*args, **kwargs)
                self.seconds[label] = self.seconds.get(label, 0.0) + time.perf_counter() - t

        setattr(module, attr, timed)
        self._undo.append((module, attr, original))

    def restore(self):
        for module, attr, original in reversed(self._undo):
            setattr(module, attr, original)
        self._undo.clear()


def bench_solids_exports(teeth, build_runs: int, warmup: int, workdir: Path) -> dict:
    """build_parts + export_all as the pipeline calls them, ``build_runs`` times after a warm-up."""
    import hdcad.cad.export as export_mod
    from hdcad.cad.assembly import PRINTABLE_PARTS, build_parts
    from hdcad.pipeline import drive_dimensions

    spec, params = teeth.profile.spec, teeth.profile.params
    dims = drive_dimensions(teeth)
    deflection = spec.mesh.deflection_for(params.module)
    angular = math.radians(spec.mesh.angular_deflection_deg)
    runs = []
    for k in range(warmup + build_runs):
        load0 = _load()
        info: dict = {}
        c0 = time.process_time()
        t0 = time.perf_counter()
        parts = build_parts(teeth.fs.outline, teeth.cs.outline, teeth.curve, dims.cup, dims.ring, dims.bearing,
                            dims.wave_generator, report=info)
        build_s = time.perf_counter() - t0
        timers = _Timers()
        timers.wrap(export_mod, "write_step", lambda shape, path: "step:" + Path(path).stem)
        timers.wrap(export_mod, "tessellate", lambda shape, *a, **k: "tessellate:" + str(shape.label))
        timers.wrap(export_mod, "write_stl", lambda path, V, F: "stl:" + Path(path).stem)
        timers.wrap(export_mod, "write_3mf", lambda path, meshes: "3mf")
        exp: dict = {}
        try:
            t0 = time.perf_counter()
            export_mod.export_all(parts, workdir / f"run{k}", deflection=deflection, angular_deflection=angular,
                                  printable=PRINTABLE_PARTS, report=exp)
            export_s = time.perf_counter() - t0
            cpu_s = time.process_time() - c0
        finally:
            timers.restore()
        sec = timers.seconds
        run = {"build_s": build_s, "export_s": export_s, "total_s": build_s + export_s, "cpu_s": cpu_s,
               "parts_s": dict(info["seconds"]),
               "step_s": sum(v for key, v in sec.items() if key.startswith("step:")),
               "tessellate_s": sum(v for key, v in sec.items() if key.startswith("tessellate:")),
               "stl_s": sum(v for key, v in sec.items() if key.startswith("stl:")),
               "3mf_s": sec.get("3mf", 0.0), "detail_s": sec, "load_1min": [load0, _load()],
               "triangles": {n: m["triangles"] for n, m in exp["meshes"].items()},
               "mesh_volume_error": {n: m["mesh_volume"] / m["brep_volume"] - 1.0 for n, m in exp["meshes"].items()}}
        if k >= warmup:
            runs.append(run)
        last_parts = parts
    rows = {}
    for name in last_parts:
        key = name if name in runs[0]["parts_s"] else "bearing"
        rows.setdefault(f"solid:{key}", {"median_s": statistics.median(r["parts_s"][key] for r in runs),
                                         "runs_s": [r["parts_s"][key] for r in runs], "target_s": None})
    for key in ("fit_fs", "fit_cs", "check"):
        label = {"check": "solid:brepcheck_all"}.get(key, f"solid:{key}")
        rows[label] = {"median_s": statistics.median(r["parts_s"][key] for r in runs),
                       "runs_s": [r["parts_s"][key] for r in runs], "target_s": None}
    rows["solids_all"] = {"median_s": _median_of(runs, "build_s"), "runs_s": [r["build_s"] for r in runs],
                          "target_s": None}
    for key, label in (("step_s", "export:step"), ("tessellate_s", "export:tessellate"), ("stl_s", "export:stl"),
                       ("3mf_s", "export:3mf"), ("export_s", "exports_all")):
        rows[label] = {"median_s": _median_of(runs, key), "runs_s": [r[key] for r in runs], "target_s": None}
    for name in last_parts:
        rows[f"export:step:{name}"] = {"median_s": statistics.median(r["detail_s"][f"step:{name}"] for r in runs),
                                       "target_s": None}
        rows[f"export:tessellate:{name}"] = {
            "median_s": statistics.median(r["detail_s"][f"tessellate:{name}"] for r in runs), "target_s": None,
            "triangles": runs[-1]["triangles"][name], "mesh_volume_error": runs[-1]["mesh_volume_error"][name]}
    rows["export:step:assembly"] = {"median_s": statistics.median(r["detail_s"]["step:assembly"] for r in runs),
                                    "target_s": None}
    rows["solids_and_exports"] = {"median_s": _median_of(runs, "total_s"), "runs_s": [r["total_s"] for r in runs],
                                  "min_s": min(r["total_s"] for r in runs), "max_s": max(r["total_s"] for r in runs),
                                  "target_s": TARGETS["solids_and_exports"], "warmup": warmup,
                                  "cpu_median_s": _median_of(runs, "cpu_s"),
                                  "load_1min": [r["load_1min"] for r in runs]}
    return rows


def bench_check_3d(teeth, build_runs: int, warmup: int, angles: int = 36) -> dict:
    import inspect

    import hdcad.pipeline as pipeline

    fn = getattr(pipeline, "check_3d", None)
    if fn is None:
        return {"check_3d": {"skipped": "hdcad.pipeline.check_3d does not exist (yet)", "target_s": TARGETS["check_3d"]}}
    params = inspect.signature(fn).parameters
    if "angles" in params:
        call = lambda: fn(teeth, angles=angles)  # noqa: E731
    else:
        call = lambda: fn(teeth)  # noqa: E731
    try:
        stage = measure(call, build_runs, warmup)
    except Exception as err:  # noqa: BLE001 - a broken optional stage is reported, not fatal
        return {"check_3d": {"skipped": f"check_3d failed: {type(err).__name__}: {err}",
                             "target_s": TARGETS["check_3d"]}}
    return {"check_3d": _row(stage, TARGETS["check_3d"], angles=angles if "angles" in params else "spec default")}


def _child(cmd: list[str], cwd=None) -> tuple[float, float, int, str]:
    """Run cmd; (wall s, the child's peak RSS MB from os.wait4, return code, stdout)."""
    t = time.perf_counter()
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=cwd)
    out = proc.stdout.read()
    proc.stderr.read()
    _, status, usage = os.wait4(proc.pid, 0)
    wall = time.perf_counter() - t
    proc.returncode = os.waitstatus_to_exitcode(status)
    return wall, usage.ru_maxrss / 1024.0, proc.returncode, out.decode(errors="replace")


def bench_e2e(yaml_text: str | None, build_runs: int, warmup: int, workdir: Path) -> dict:
    workdir.mkdir(parents=True, exist_ok=True)
    spec_args = []
    if yaml_text is not None:
        spec_path = workdir / "spec.yaml"
        spec_path.write_text(yaml_text)
        spec_args = [str(spec_path)]
    walls, peaks, inner = [], [], []
    loads = []
    for k in range(warmup + build_runs):
        out = workdir / f"e2e{k}"
        load0 = _load()
        wall, peak, rc, _ = _child([sys.executable, "-m", "hdcad", "build", *spec_args, "-o", str(out)])
        if rc != 0:
            return {"hdcad_build_e2e": {"skipped": f"hdcad build exited {rc}", "target_s": TARGETS["hdcad_build_e2e"]}}
        if k >= warmup:
            walls.append(wall)
            peaks.append(peak)
            loads.append([load0, _load()])
            report = json.loads(next(out.glob("*/report.json")).read_text())
            inner.append({"build_s": report["build"]["seconds_total"], **report["export"]["seconds"]})
    return {
        "hdcad_build_e2e": {"median_s": statistics.median(walls), "min_s": min(walls), "max_s": max(walls),
                            "runs_s": walls, "warmup": warmup, "target_s": TARGETS["hdcad_build_e2e"],
                            "load_1min": loads, "report_seconds": inner},
        "hdcad_build_peak_rss_mb": {"median_mb": statistics.median(peaks), "max_mb": max(peaks), "runs_mb": peaks,
                                    "target_mb": TARGETS["hdcad_build_peak_rss_mb"]},
    }


def bench_import(runs: int) -> dict:
    code = "import time; t = time.perf_counter(); import hdcad.cad.assembly; print(time.perf_counter() - t)"
    inner, walls, peaks = [], [], []
    for _ in range(max(1, runs)):
        wall, peak, rc, out = _child([sys.executable, "-c", code])
        if rc == 0:
            inner.append(float(out.strip().splitlines()[-1]))
            walls.append(wall)
            peaks.append(peak)
    bare, _, _, _ = _child([sys.executable, "-c", "pass"])
    # the heaviest top-level imports from -X importtime (cumulative µs)
    proc = subprocess.run([sys.executable, "-X", "importtime", "-c", "import hdcad.cad.assembly"],
                          capture_output=True, text=True)
    top = []
    for line in proc.stderr.splitlines():
        parts = line.split("|")
        if len(parts) == 3 and parts[0].startswith("import time:") and parts[1].strip().isdigit():
            name = parts[2].rstrip()
            if not name.startswith("  "):  # top level under the root
                top.append((int(parts[1].strip()) / 1e6, name.strip()))
    top.sort(reverse=True)
    return {"import_hdcad_cad_assembly": {"median_s": statistics.median(inner) if inner else None, "runs_s": inner,
                                          "process_wall_median_s": statistics.median(walls) if walls else None,
                                          "python_startup_s": bare, "peak_rss_mb": max(peaks) if peaks else None,
                                          "top_imports_s": top[:8], "target_s": None}}


def _polygon_extrude(vertices_xy, outer_radius: float, width: float):
    import build123d as bd

    poly = bd.Wire.make_polygon([(float(x), float(y), 0.0) for x, y in vertices_xy], close=True)
    circle = bd.Wire([bd.Edge.make_circle(outer_radius)])
    return bd.Solid.extrude(bd.Face(circle, [poly]), (0.0, 0.0, width))


def bench_scaling(teeth_counts, runs: int, warmup: int, angles: int) -> dict:
    import numpy as np

    from hdcad.check.check2d import CheckSettings, MeshingCheck2D
    from hdcad.cad.rings import fit_pitch, ring_wire, toothed_ring
    from hdcad.pipeline import build_teeth, check_2d, solve_profile
    from hdcad.theory.conjugate import solve_flanks

    series = []
    for zf in teeth_counts:
        spec, _ = design_spec(zf)
        params = spec.profile_parameters()
        teeth = build_teeth(solve_profile(spec=spec))
        width, r_out = 10.0, 0.5 * PAPER_PITCH_DIAMETER + 4.0
        solver = measure(lambda: solve_flanks(params), runs, warmup)
        ring = measure(lambda: toothed_ring(teeth.cs.outline, width, r_out), runs, warmup)
        vertices = np.array([(v.X, v.Y) for v in ring_wire(fit_pitch(teeth.cs.outline)).vertices()])
        vertices = vertices[np.argsort(np.arctan2(vertices[:, 1], vertices[:, 0]), kind="stable")]
        base = measure(lambda: _polygon_extrude(vertices, r_out, width), runs, warmup)
        chk = measure(lambda: check_2d(teeth, angles), runs, warmup)
        check = MeshingCheck2D(teeth.curve, teeth.fs, teeth.cs, CheckSettings(angles=angles))
        section, _ = check.fs_section(0.0)
        one = measure(lambda: (section ^ check.cs_section).area(), runs, warmup)
        series.append({
            "fs_teeth": zf, "cs_teeth": zf + 2, "module": params.module,
            "solver_s": solver["median_s"], "cs_ring_s": ring["median_s"], "cs_ring_faces": len(ring["value"].faces()),
            "baseline_polygon_extrude_s": base["median_s"], "polygon_vertices": int(len(vertices)),
            "cs_ring_over_baseline": ring["median_s"] / base["median_s"],
            "check_2d_s": chk["median_s"], "check_2d_angles": angles,
            "baseline_one_crosssection_s": one["median_s"],
            "check_2d_per_angle_over_baseline": chk["median_s"] / angles / one["median_s"],
            "load_1min": [solver["load_1min"][0], one["load_1min"][1]],
        })
    z = np.log([s["fs_teeth"] for s in series])
    exponents = {}
    for key in ("solver_s", "cs_ring_s", "baseline_polygon_extrude_s", "check_2d_s", "baseline_one_crosssection_s"):
        if len(series) >= 2:
            exponents[key] = float(np.polyfit(z, np.log([s[key] for s in series]), 1)[0])
    verdict = {key: ("linear or better" if e <= 1.15 else "worse than linear") for key, e in exponents.items()}
    return {"series": series, "loglog_exponent": exponents, "per_tooth": verdict, "runs": runs, "warmup": warmup}


# ---- output ----

def _flag(value, target) -> str:
    if target is None or value is None:
        return ""
    return "ok" if value < target else "MISSED"


def print_table(result: dict) -> None:
    m = result["machine"]
    print(f"machine: {m['cores']} cores, {m['cpu']}, {m['ram_gb']} GB RAM, Python {m['python']}; "
          f"load (1 min) at start {result['load_1min']['start']}, end {result['load_1min']['end']}")
    print(f"runs: cheap stages {result['settings']['runs']} after {result['settings']['warmup']} warm-up; "
          f"solids/exports/3D/build {result['settings']['build_runs']} after {result['settings']['warmup']} warm-up")
    for design, rows in result["designs"].items():
        print(f"\n== {design} ==")
        print(f"{'stage':34s} {'median s':>10s} {'min':>9s} {'max':>9s} {'target':>8s}  verdict  [CPU s]")
        for name, row in rows["stages"].items():
            if "skipped" in row:
                print(f"{name:34s} {'skipped':>10s}  ({row['skipped']})")
                continue
            if "median_mb" in row:
                print(f"{name:34s} {row['median_mb']:8.0f}MB {'':9s} {row['max_mb']:7.0f}MB {row['target_mb']:6.0f}MB  "
                      f"{_flag(row['median_mb'], row['target_mb'])}")
                continue
            med = row.get("median_s")
            if med is None:
                continue
            target = row.get("target_s")
            lo = f"{row['min_s']:9.4f}" if "min_s" in row else " " * 9
            hi = f"{row['max_s']:9.4f}" if "max_s" in row else " " * 9
            tgt = f"{target:8.3f}" if target is not None else " " * 8
            extra = ""
            if "per_angle_over_baseline" in row:
                extra = f"  ({row['angles']} angles; per angle {row['per_angle_over_baseline']:.1f}× one CrossSection)"
            if "triangles" in row:
                extra = f"  ({row['triangles']} tris, ΔV {row['mesh_volume_error'] * 100:+.3f} %)"
            cpu = f"  [cpu {row['cpu_median_s']:.3f}]" if "cpu_median_s" in row else ""
            print(f"{name:34s} {med:10.4f} {lo} {hi} {tgt}  {_flag(med, target)}{extra}{cpu}")
        print(f"peak RSS of this process after {design}: {rows['peak_rss_mb_after']:.0f} MB")
    imp = result.get("import")
    if imp:
        row = imp["import_hdcad_cad_assembly"]
        print(f"\nimport hdcad.cad.assembly in a fresh process: median {row['median_s']:.2f} s "
              f"(process wall {row['process_wall_median_s']:.2f} s, bare python {row['python_startup_s']:.2f} s)")
    sc = result.get("scaling")
    if sc:
        print(f"\n== scaling (same pitch diameter, tooth difference 2; {sc['runs']} runs after {sc['warmup']} warm-up) ==")
        print(f"{'FS z':>5s} {'solver s':>9s} {'CS ring s':>10s} {'polygon s':>10s} {'ring/poly':>9s} "
              f"{'check2d s':>10s} {'1 CS s':>9s} {'angle/1CS':>9s}")
        for s in sc["series"]:
            ratio_flag = _flag(s["cs_ring_over_baseline"], TARGETS["cs_ring_over_baseline"])
            print(f"{s['fs_teeth']:5d} {s['solver_s']:9.4f} {s['cs_ring_s']:10.4f} {s['baseline_polygon_extrude_s']:10.4f} "
                  f"{s['cs_ring_over_baseline']:8.2f}× {s['check_2d_s']:10.3f} {s['baseline_one_crosssection_s']:9.5f} "
                  f"{s['check_2d_per_angle_over_baseline']:8.1f}×  ring {ratio_flag} (target ≤ 3×); "
                  f"check at {s['check_2d_angles']} angles")
        print("log-log exponents (time ∝ z^k): " + ", ".join(
            f"{k.removesuffix('_s')} {v:.2f} ({sc['per_tooth'][k]})" for k, v in sc["loglog_exponent"].items()))


def main(argv=None) -> int:
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--runs", type=int, default=5, help="runs of the cheap stages (default 5)")
    parser.add_argument("--build-runs", type=int, default=3,
                        help="runs of solids+exports, 3D check and hdcad build (default 3)")
    parser.add_argument("--warmup", type=int, default=1, help="warm-up runs before each stage (default 1)")
    parser.add_argument("--json", metavar="PATH", help="write the results as JSON")
    parser.add_argument("--quick", action="store_true",
                        help="smoke mode: 1 run, no warm-up, 12 check angles, no solids/exports/builds")
    parser.add_argument("--designs", default="paper,400", help="comma list of paper and/or FS tooth counts")
    parser.add_argument("--check-angles", type=int, default=360)
    parser.add_argument("--scaling-angles", type=int, default=36,
                        help="WG angles of the 2D check in the scaling series (default 36)")
    parser.add_argument("--no-scaling", action="store_true")
    parser.add_argument("--no-build", action="store_true", help="skip solids, exports, 3D check, hdcad build")
    args = parser.parse_args(argv)
    if args.quick:
        args.runs, args.build_runs, args.warmup = 1, 1, 0
        args.check_angles, args.scaling_angles, args.no_build = 12, 12, True
        args.designs = "paper"
    scaling_teeth = SCALING_TEETH[:2] if args.quick else SCALING_TEETH

    result = {"machine": machine(), "load_1min": {"start": _load()},
              "settings": {"runs": args.runs, "build_runs": args.build_runs, "warmup": args.warmup,
                           "check_angles": args.check_angles, "scaling_angles": args.scaling_angles,
                           "quick": args.quick},
              "targets": TARGETS, "designs": {}}
    t0 = time.perf_counter()
    from hdcad.spec import load_spec  # noqa: F401 - time the light import once
    result["import_spec_s"] = time.perf_counter() - t0
    with tempfile.TemporaryDirectory(prefix="hdcad-bench-") as tmp:
        work = Path(tmp)
        for item in [s.strip() for s in args.designs.split(",") if s.strip()]:
            fs_teeth = None if item == "paper" else int(item)
            spec, yaml_text = design_spec(fs_teeth)
            name = spec.name
            print(f"[{name}] cheap stages ...", file=sys.stderr, flush=True)
            stages, teeth = bench_cheap(spec, args.runs, args.warmup, args.check_angles)
            if not args.no_build:
                print(f"[{name}] solids and exports ...", file=sys.stderr, flush=True)
                stages.update(bench_solids_exports(teeth, args.build_runs, args.warmup, work / name))
                print(f"[{name}] 3D check ...", file=sys.stderr, flush=True)
                stages.update(bench_check_3d(teeth, args.build_runs, args.warmup))
                print(f"[{name}] hdcad build end to end ...", file=sys.stderr, flush=True)
                stages.update(bench_e2e(yaml_text, args.build_runs, args.warmup, work / f"{name}-e2e"))
            result["designs"][name] = {"fs_teeth": spec.flexspline.tooth_count,
                                       "cs_teeth": spec.circular_spline.tooth_count,
                                       "module": spec.module, "stages": stages, "peak_rss_mb_after": _peak_rss_mb()}
            _save(args.json, result)  # partial results survive a later failure
        if not args.no_build:
            print("[import] fresh processes ...", file=sys.stderr, flush=True)
            result["import"] = bench_import(args.runs)
            _save(args.json, result)
        if not args.no_scaling:
            print("[scaling] ...", file=sys.stderr, flush=True)
            result["scaling"] = bench_scaling(scaling_teeth, args.runs, args.warmup, args.scaling_angles)
    result["load_1min"]["end"] = _load()
    result["peak_rss_mb"] = _peak_rss_mb()
    result["wall_s"] = time.perf_counter() - t0
    print_table(result)
    print(f"\npeak RSS of the benchmark process {result['peak_rss_mb']:.0f} MB; benchmark wall {result['wall_s']:.0f} s")
    _save(args.json, result)
    return 0


def _save(path, result: dict) -> None:
    if path:
        Path(path).write_text(json.dumps(result, indent=2, default=str))


if __name__ == "__main__":
    raise SystemExit(main())
