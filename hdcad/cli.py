"""The ``hdcad`` command line: thin wrappers around the library.

Exit codes: 0 success; 1 a design that fails its checks or a kernel failure; 2 bad input.
"""

from __future__ import annotations

import argparse
import json
import sys
from pathlib import Path

from . import __version__
from .errors import HdcadError


def _add_spec_argument(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("spec", nargs="?", default=None, help="YAML spec (default: the embedded paper-1-80 design)")


def _build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(prog="hdcad", description="Parametric CAD generator for harmonic drives.")
    parser.add_argument("--version", action="version", version=f"hdcad {__version__}")
    sub = parser.add_subparsers(dest="command", required=True, metavar="COMMAND")

    profile = sub.add_parser("profile", help="solve the conjugate FS tooth profile and print the design summary")
    _add_spec_argument(profile)
    profile.add_argument("--json", action="store_true", help="print the summary as JSON")
    profile.add_argument("--csv", metavar="PATH", help="write the FS flank points as CSV")
    profile.set_defaults(handler=_cmd_profile)
    return parser


def _write_atomic(path: Path, text: str) -> None:
    """Write a file in one step: a temp file beside it, then a rename."""
    from .fileio import write_text_atomic

    write_text_atomic(path, text)


def _cmd_profile(args) -> int:
    from .pipeline import solve_profile
    from .report import flank_csv, format_summary

    result = solve_profile(args.spec)
    if args.csv:
        _write_atomic(Path(args.csv), flank_csv(result.flanks))
    if args.json:
        print(json.dumps(result.summary, indent=2))
    elif not args.csv:
        print(format_summary(result.summary))
    return 0


def main(argv: list[str] | None = None) -> int:
    parser = _build_parser()
    args = parser.parse_args(argv)
    try:
        return args.handler(args)
    except HdcadError as err:
        print(f"hdcad {args.command}: error: {err}", file=sys.stderr)
        return err.exit_code
    except KeyboardInterrupt:
        print("hdcad: interrupted", file=sys.stderr)
        return 130


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
