"""Turning pydantic's validation errors into one clear :class:`~hdcad.errors.SpecError`."""

from __future__ import annotations

from pydantic import ValidationError

from ..errors import SpecError


def cross_field_error(key: str, value: object, reason: str) -> SpecError:
    """A SpecError for a check that involves several keys (raised inside a model validator)."""
    return SpecError(reason, key=key, value=value)


def _key_path(loc: tuple) -> str:
    return ".".join(str(part) for part in loc)


def from_validation_error(err: ValidationError, source: str, data: object = None) -> SpecError:
    """The first problem of a pydantic ValidationError as a SpecError naming file, key and value."""
    problems = err.errors(include_url=False)
    # a misspelt key also makes its correct spelling "missing": report the unknown key first
    problems.sort(key=lambda p: 0 if p["type"] == "extra_forbidden" else 1)
    first = problems[0]
    more = f" (and {len(problems) - 1} more problem{'s' if len(problems) > 2 else ''})" if len(problems) > 1 else ""
    inner = (first.get("ctx") or {}).get("error")
    if isinstance(inner, SpecError):
        return SpecError(inner.reason + more, key=inner.key, value=inner.value, source=source)
    key = _key_path(first["loc"])
    kind = first["type"]
    if kind == "extra_forbidden":
        reason = f"unknown key{_suggestion(first['loc'], data)}"
        return SpecError(reason + more, key=key, value=None, source=source)
    if kind == "missing":
        return SpecError("required key is missing" + more, key=key, value=None, source=source)
    reason = first["msg"]
    if kind == "value_error" and reason.startswith("Value error, "):
        reason = reason[len("Value error, "):]
    reason = reason[0].lower() + reason[1:] if reason else "invalid value"
    return SpecError(reason + more, key=key, value=first.get("input"), source=source)


def _suggestion(loc: tuple, data: object) -> str:
    """' (did you mean …?)' for a misspelt key, from the model's field names."""
    import difflib

    from .model import DriveSpec

    model = DriveSpec
    for part in loc[:-1]:
        field = model.model_fields.get(str(part))
        annotation = getattr(field, "annotation", None) if field else None
        if not (isinstance(annotation, type) and hasattr(annotation, "model_fields")):
            return ""
        model = annotation
    close = difflib.get_close_matches(str(loc[-1]), list(model.model_fields), n=1, cutoff=0.6)
    allowed = ", ".join(model.model_fields)
    if close:
        return f"; did you mean '{close[0]}'? Allowed keys here: {allowed}"
    return f"; allowed keys here: {allowed}"
