"""The JSON Schema of a spec, for editors (YAML language servers complete and check with it).

Use it with a first line ``# yaml-language-server: $schema=hdcad-spec.schema.json`` in a spec, after
``hdcad schema -o hdcad-spec.schema.json``.
"""

from __future__ import annotations

import json

from .. import __version__
from .model import DriveSpec

SCHEMA_DIALECT = "https://json-schema.org/draft/2020-12/schema"


def spec_schema() -> dict:
    """DriveSpec.model_json_schema() with a $schema dialect, an $id-free title and the version."""
    schema = DriveSpec.model_json_schema()
    schema = {"$schema": SCHEMA_DIALECT, **schema}
    schema["title"] = "hdcad drive spec"
    schema["description"] = (
        f"A harmonic-drive spec for hdcad {__version__}. Lengths in mm, angles in degrees (keys ending _deg)."
    )
    return schema


def schema_text() -> str:
    return json.dumps(spec_schema(), indent=2, ensure_ascii=False) + "\n"
