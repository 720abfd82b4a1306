"""The benchmark script's --quick mode runs and writes sane JSON (not a timed test: no speed asserts)."""

from __future__ import annotations

import json
import math
import subprocess
import sys
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]

pytest.importorskip("manifold3d")
pytest.importorskip("build123d")


def _positive(x) -> bool:
    return isinstance(x, (int, float)) and math.isfinite(x) and x > 0.0


def test_quick_benchmark_json(tmp_path):
    out = tmp_path / "bench.json"
    proc = subprocess.run([sys.executable, str(ROOT / "benchmarks" / "run.py"), "--quick", "--json", str(out)],
                          capture_output=True, text=True, timeout=120, cwd=ROOT)
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "solver" in proc.stdout and "scaling" in proc.stdout
    data = json.loads(out.read_text())
    assert data["settings"]["quick"] is True
    machine = data["machine"]
    assert machine["cores"] >= 1 and machine["cpu"]
    design = data["designs"]["paper-1-80"]
    assert (design["fs_teeth"], design["cs_teeth"]) == (160, 162)
    stages = design["stages"]
    for name in ("solver", "tooth_outlines", "check_2d", "baseline_one_crosssection"):
        row = stages[name]
        assert _positive(row["median_s"]), name
        assert len(row["runs_s"]) >= 1 and all(_positive(t) for t in row["runs_s"]), name
        assert row["min_s"] <= row["median_s"] <= row["max_s"], name
    assert stages["solver"]["target_s"] == pytest.approx(0.05)
    assert stages["check_2d"]["angles"] == 12
    assert _positive(stages["check_2d"]["per_angle_over_baseline"])
    assert _positive(design["peak_rss_mb_after"]) and _positive(data["peak_rss_mb"])
    scaling = data["scaling"]
    assert [s["fs_teeth"] for s in scaling["series"]] == [100, 200]
    for s in scaling["series"]:
        assert s["cs_teeth"] == s["fs_teeth"] + 2
        assert s["module"] == pytest.approx(64.0 / s["fs_teeth"])
        assert s["polygon_vertices"] > 2 * s["cs_teeth"]
        for key in ("solver_s", "cs_ring_s", "baseline_polygon_extrude_s", "check_2d_s", "baseline_one_crosssection_s",
                    "cs_ring_over_baseline"):
            assert _positive(s[key]), key
    for key in ("solver_s", "cs_ring_s", "check_2d_s"):
        assert math.isfinite(scaling["loglog_exponent"][key])
