"""The per-variant job of a batch: a plain top-level function, picklable for process pools and Dask.

:func:`run_variant` validates one spec dict, runs the requested stages and writes the variant's
folder ``<out_dir>/<variant id>/`` in one step: everything goes to a hidden temp folder first,
which is renamed into place only when every stage succeeded. A failure leaves nothing behind and
is returned as ``status: "failed"`` with the reason (the job itself never raises).

Files of a variant folder:

- ``spec.yaml``: the validated spec (every default filled in);
- ``report.json``: the design summary (stage ``profile``) plus the results of later stages;
- ``flank.csv``: the FS flank points (stage ``profile``);
- ``check.json`` / ``build.json`` and the build's files: stages ``check`` and ``build``, which run
  :func:`hdcad.pipeline.check_2d` / ``build_outputs`` when this hdcad has them (``teeth``, run
  :func:`hdcad.pipeline.build_teeth` first, adds the whole-tooth facts to the summary);
- ``manifest.json``: spec hash, hdcad version, stages, time: the cache key of a re-run.
"""

from __future__ import annotations

import inspect
import json
import os
import shutil
import time
import uuid
from pathlib import Path

import yaml
from pydantic import ValidationError

from .. import __version__
from ..errors import HdcadError, SpecError

MANIFEST = "manifest.json"
REPORT = "report.json"

# stage name → the function of hdcad.pipeline that runs it (looked up when the stage runs)
STAGE_FUNCTIONS = {"teeth": "build_teeth", "check": "check_2d", "build": "build_outputs"}


def validate_spec_dict(spec_dict: dict, source: str = "<variant>"):
    """A DriveSpec from a dict, with the same clear SpecError as a file would give."""
    from ..spec.errors import from_validation_error
    from ..spec.model import DriveSpec

    if not isinstance(spec_dict, dict):
        raise SpecError(f"a spec must be a mapping, not a {type(spec_dict).__name__}", source=source)
    try:
        return DriveSpec.model_validate(spec_dict)
    except ValidationError as err:
        raise from_validation_error(err, source, spec_dict) from None


def variant_id(spec) -> str:
    """``<spec name>-<first 10 hex digits of the spec's content hash>``: stable across runs."""
    from ..spec.loading import spec_hash

    return f"{spec.name}-{spec_hash(spec)[:10]}"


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


def _call_stage(function, **available):
    """Call a pipeline stage with the keyword arguments it declares, from those available."""
    params = inspect.signature(function).parameters
    if any(p.kind is inspect.Parameter.VAR_KEYWORD for p in params.values()):
        return function(**available)
    return function(**{name: value for name, value in available.items() if name in params})


def _jsonable(value):
    """Stage results as JSON: dicts, dataclasses and numbers pass; the rest becomes text."""
    import dataclasses

    if dataclasses.is_dataclass(value) and not isinstance(value, type):
        value = dataclasses.asdict(value)
    try:
        return json.loads(json.dumps(value, default=lambda o: o.tolist() if hasattr(o, "tolist") else str(o)))
    except (TypeError, ValueError):
        return str(value)


def _run_stages(spec, folder: Path, stages) -> dict:
    """profile always; teeth when asked or needed by check/build; then check and build if present."""
    from .. import pipeline
    from ..report import flank_csv

    result = pipeline.solve_profile(spec=spec, source=spec.name)
    (folder / "flank.csv").write_text(flank_csv(result.flanks), encoding="utf-8")
    # every name a pipeline stage may ask for (it gets those its signature declares)
    available = dict(spec=spec, result=result, profile=result, teeth=None, out_dir=folder, out_root=folder,
                     folder=folder, source=spec.name, check_report=None)
    checks: dict = {}
    for stage in stages:
        if stage == "profile" or (stage == "teeth" and available["teeth"] is not None):
            continue
        if available["teeth"] is None and stage in ("teeth", "check", "build"):
            available["teeth"] = _stage_function(pipeline, "teeth")(result)  # adds teeth facts to the summary
            if stage == "teeth":
                continue
        out = _call_stage(_stage_function(pipeline, stage), **available)
        if stage == "check":
            available["check_report"] = out
        if out is None:
            checks[stage] = {}
            continue
        full = _jsonable(out)
        (folder / f"{stage}.json").write_text(json.dumps(full, indent=2), encoding="utf-8")
        checks[stage] = full["summary"] if isinstance(full, dict) and isinstance(full.get("summary"), dict) else full
    return {"summary": result.summary, "checks": checks}


def _stage_function(pipeline, stage: str):
    name = STAGE_FUNCTIONS[stage]
    function = getattr(pipeline, name, None)
    if function is None:
        raise SpecError(
            f"this hdcad ({__version__}) has no '{stage}' stage yet (hdcad.pipeline.{name} is missing); "
            "use stages: [profile]",
            key="stages",
            value=stage,
        )
    return function


def run_variant(spec_dict: dict, out_dir: str, stages=("profile",)) -> dict:
    """Run one variant and write its folder ``<out_dir>/<variant id>`` (all or nothing).

    Args:
        spec_dict: the spec as a plain dict (as from YAML).
        out_dir: the batch output folder (must exist and be writable; shared with Dask workers).
        stages: names from ``profile``, ``check``, ``build``; ``profile`` always runs.
    Returns:
        ``{id, status ("ok"|"failed"), reason, time_s, cached, spec_hash, summary, checks}``.
    """
    started = time.perf_counter()
    stages = list(stages)
    record = {"id": None, "status": "failed", "reason": "", "time_s": None, "cached": False,
              "spec_hash": None, "summary": {}, "checks": {}}
    tmp = None
    try:
        from ..spec.loading import spec_hash

        spec = validate_spec_dict(spec_dict)
        digest = spec_hash(spec)
        record["id"], record["spec_hash"] = variant_id(spec), digest
        out = Path(out_dir)
        target = out / record["id"]
        tmp = out / f".{record['id']}.{uuid.uuid4().hex[:8]}.tmp"
        tmp.mkdir()
        (tmp / "spec.yaml").write_text(
            yaml.safe_dump(spec.model_dump(mode="json"), sort_keys=False, allow_unicode=True), encoding="utf-8"
        )
        results = _run_stages(spec, tmp, stages)
        elapsed = time.perf_counter() - started
        (tmp / REPORT).write_text(json.dumps(results, indent=2), encoding="utf-8")
        manifest = {"id": record["id"], "spec_hash": digest, "hdcad_version": __version__, "stages": stages,
                    "status": "ok", "time_s": elapsed}
        (tmp / MANIFEST).write_text(json.dumps(manifest, indent=2), encoding="utf-8")
        _replace_folder(tmp, target)
        tmp = None
        record.update(status="ok", time_s=elapsed, **results)
    except HdcadError as err:
        record["reason"] = str(err)
    except Exception as err:  # noqa: BLE001 - a variant's failure must not stop the batch
        record["reason"] = f"unexpected {type(err).__name__}: {err}"
    finally:
        if tmp is not None:
            shutil.rmtree(tmp, ignore_errors=True)
    if record["time_s"] is None:
        record["time_s"] = time.perf_counter() - started
    return record


def _replace_folder(tmp: Path, target: Path) -> None:
    """Move a finished temp folder into place, replacing an older run of the same id."""
    old = None
    if target.exists():
        old = target.with_name(f".{target.name}.{uuid.uuid4().hex[:8]}.old")
        os.replace(target, old)
    os.replace(tmp, target)
    if old is not None:
        shutil.rmtree(old, ignore_errors=True)
