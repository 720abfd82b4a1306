"""Spec layer: YAML → validated pydantic model → frozen parameters for the math."""

from .loading import DEFAULT_PRESET, load_spec, parse_spec, preset_text, spec_hash
from .model import DriveSpec

__all__ = ["DEFAULT_PRESET", "DriveSpec", "load_spec", "parse_spec", "preset_text", "spec_hash"]
