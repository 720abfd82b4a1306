"""The one base error of hdcad and its user-facing leaves.

Every error a user can cause derives from :class:`HdcadError`; the CLI prints its message and
exits with code 2 (bad input) or 1 (a design that fails its checks). Errors are picklable so
that they cross process pools and Dask workers.
"""

from __future__ import annotations


class HdcadError(Exception):
    """Base of all errors hdcad raises on purpose."""

    exit_code = 2


class SpecError(HdcadError, ValueError):
    """A spec that cannot be accepted.

    The message follows ``<file>: <key path> = <value> — <why>; <what to try>``.

    Attributes:
        source: the file (or ``<embedded default>``), may be empty.
        key: dotted key path (``circular_spline.tooth_count``), may be empty.
        value: the offending value, as the user wrote it.
        reason: why it is refused and what is allowed.
    """

    def __init__(self, reason: str, key: str = "", value: object = None, source: str = ""):
        self.reason = reason
        self.key = key
        self.value = value
        self.source = source
        where = ": ".join(part for part in (source, key) if part)
        shown = f" = {value!r}" if key and value is not None else ""
        head = f"{where}{shown} — " if where else ""
        super().__init__(f"{head}{reason}")

    def __reduce__(self):
        return (type(self), (self.reason, self.key, self.value, self.source))


class KernelError(HdcadError, RuntimeError):
    """The CAD or mesh kernel failed while building something; says what and gives a hint."""

    exit_code = 1

    def __init__(self, what: str, hint: str, cause: str = ""):
        self.what = what
        self.hint = hint
        self.cause = cause
        detail = f" ({cause})" if cause else ""
        super().__init__(f"kernel failure while {what}{detail}; {hint}")

    def __reduce__(self):
        return (type(self), (self.what, self.hint, self.cause))
