"""The per-variant job of a batch: a plain top-level function, picklable for process pools and Dask.

:func:`run_variant` validates one spec dict, runs the requested stages and writes the variant's
folder ``<out_dir>/<variant id>/`` in one step: everything goes to a hidden temp folder first,
which is renamed into place only when every stage succeeded. A failure leaves nothing behind and
is returned as ``status: "failed"`` with the reason (the job itself never raises).

A variant id names the values the sweep changed and ends in a short content hash, e.g.
``paper-1-80_deviation_coefficient=1.015_eccentric_distance=0.96_3fa2b1c9d0``: readable in a file
browser, unique per spec.

Files of a variant folder:

- ``spec.yaml``: the validated spec (every default filled in);
- ``report.json``: the design summary (stage ``profile``) plus the results of later stages;
- ``flank.csv``: the FS flank points (stage ``profile``);
- ``check.json``: stage ``check`` (:func:`hdcad.pipeline.check_2d`);
- the build's folder ``<name>/`` (STEP, STL, 3MF, its report.json): stage ``build``
  (:func:`hdcad.pipeline.build`);
- ``manifest.json``: spec hash, hdcad version, stages, time: the cache key of a re-run.
"""

from __future__ import annotations

import json
import re
import time
from pathlib import Path
from typing import Any

from .. import __version__
from ..errors import HdcadError
from ..fileio import staged_folder
from ..spec.loading import spec_hash, spec_yaml_text, validate_spec_dict

MANIFEST = "manifest.json"
REPORT = "report.json"


MAX_ID_LENGTH = 150
"""Longest variant folder name (file systems allow 255 bytes; leave room for staging suffixes)."""


def _value_text(value) -> str:
    if isinstance(value, bool):
        text = "true" if value else "false"
    elif isinstance(value, float):
        text = f"{value:.6g}"
    elif isinstance(value, (list, tuple)):
        text = "+".join(_value_text(v) for v in value)
    else:
        text = str(value)
    return re.sub(r"[^A-Za-z0-9.+-]+", "-", text).strip("-") or "-"


def varied_label(varied: dict | None) -> str:
    """``deviation_coefficient=1.015_eccentric_distance=0.96``: the changed values, folder-safe.

    Each key is named by its last part (the whole dotted path where two last parts collide).
    """
    if not varied:
        return ""
    leaves = [key.rsplit(".", 1)[-1] for key in varied]
    names = [leaf if leaves.count(leaf) == 1 else key for leaf, key in zip(leaves, varied)]
    return "_".join(f"{name}={_value_text(value)}" for name, value in zip(names, varied.values()))


def variant_id(spec, varied: dict | None = None) -> str:
    """``<spec name>_<changed key>=<value>…_<first 10 hex digits of the spec's content hash>``.

    Stable across runs; the hash keeps it unique when the label is cut to :data:`MAX_ID_LENGTH`.
    """
    digest = spec_hash(spec)[:10]
    label = varied_label(varied)
    head = f"{spec.name}_{label}" if label else spec.name
    head = head[: MAX_ID_LENGTH - len(digest) - 1]
    return f"{head}_{digest}"


def read_manifest(folder: Path) -> dict | None:
    try:
        return json.loads((Path(folder) / MANIFEST).read_text(encoding="utf-8"))
    except (OSError, ValueError):
        return None


def is_current(folder: Path, digest: str, stages) -> bool:
    """True when the folder holds a finished run of this spec, stages and hdcad version."""
    manifest = read_manifest(folder)
    return bool(
        manifest
        and manifest.get("spec_hash") == digest
        and manifest.get("hdcad_version") == __version__
        and list(manifest.get("stages", [])) == list(stages)
        and manifest.get("status") == "ok"
    )


def cached_record(folder: Path) -> dict:
    """The record of a finished variant, re-read from its folder (for a skipped re-run)."""
    manifest = read_manifest(folder) or {}
    report = json.loads((Path(folder) / REPORT).read_text(encoding="utf-8"))
    return {
        "id": Path(folder).name,
        "status": "ok",
        "reason": "",
        "time_s": manifest.get("time_s"),
        "cached": True,
        "spec_hash": manifest.get("spec_hash"),
        "summary": report.get("summary", {}),
        "checks": report.get("checks", {}),
    }


def _run_stages(spec, folder: Path, stages) -> dict:
    """profile (the whole design) always; then the 2D check and the build if asked."""
    from .. import pipeline
    from ..report.text import flank_csv

    design = pipeline.design_drive(spec=spec, source=spec.name)
    (folder / "flank.csv").write_text(flank_csv(design.flanks), encoding="utf-8")
    checks: dict = {}
    if "check" in stages:
        report = pipeline.check_2d(design)
        (folder / "check.json").write_text(json.dumps(report, indent=2), encoding="utf-8")
        checks["check"] = report["summary"]
    if "build" in stages:
        # one process per variant: the batch runs its variants side by side on the cores already
        result = pipeline.build(design, folder, background=False)
        checks["build"] = {"files": result.report["files"], "checks_passed": result.checks_passed}
    return {"summary": design.summary_dict(), "checks": checks}


def run_variant(spec_dict: dict, out_dir: str, stages=("profile",), varied: dict | None = None) -> dict:
    """Run one variant and write its folder ``<out_dir>/<variant id>`` (all or nothing).

    Args:
        spec_dict: the spec as a plain dict (as from YAML).
        out_dir: the batch output folder (must exist and be writable; shared with Dask workers).
        stages: names from ``profile``, ``check``, ``build``; ``profile`` always runs.
        varied: the values the sweep changed (dotted key → value), for the folder name.
    Returns:
        ``{id, status ("ok"|"failed"), reason, time_s, cached, spec_hash, summary, checks}``.
    """
    started = time.perf_counter()
    stages = list(stages)
    record: dict[str, Any] = {
        "id": None,
        "status": "failed",
        "reason": "",
        "time_s": None,
        "cached": False,
        "spec_hash": None,
        "summary": {},
        "checks": {},
    }
    try:
        spec = validate_spec_dict(spec_dict)
        digest = spec_hash(spec)
        record["id"], record["spec_hash"] = variant_id(spec, varied), digest
        with staged_folder(Path(out_dir) / record["id"]) as tmp:
            (tmp / "spec.yaml").write_text(spec_yaml_text(spec), encoding="utf-8")
            results = _run_stages(spec, tmp, stages)
            elapsed = time.perf_counter() - started
            (tmp / REPORT).write_text(json.dumps(results, indent=2), encoding="utf-8")
            manifest = {
                "id": record["id"],
                "spec_hash": digest,
                "hdcad_version": __version__,
                "stages": stages,
                "status": "ok",
                "time_s": elapsed,
            }
            (tmp / MANIFEST).write_text(json.dumps(manifest, indent=2), encoding="utf-8")
        record.update(status="ok", time_s=elapsed, **results)
    except HdcadError as err:
        record["reason"] = str(err)
    except Exception as err:  # noqa: BLE001 - a variant's failure must not stop the batch
        record["reason"] = f"unexpected {type(err).__name__}: {err}"
    if record["time_s"] is None:
        record["time_s"] = time.perf_counter() - started
    return record
