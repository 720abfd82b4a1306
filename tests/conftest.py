import functools
import math
import os
from pathlib import Path

import pytest

from hdcad.spec import load_spec
from hdcad.theory.conjugate import solve_flanks
from hdcad.theory.involute import CsToothSpace
from hdcad.theory.kinematics import PitchCurve

# The suite's two xdist workers keep both cores busy, so a build's background process would only
# add its start-up: builds run in one process here (and in the command lines the tests start),
# except the paper build below, which runs as a user's `hdcad build` does (hdcad.background).
os.environ["HDCAD_BACKGROUND"] = "0"


@pytest.fixture(scope="session")
def paper_spec():
    return load_spec(None)[0]


@pytest.fixture(scope="session")
def paper_params(paper_spec):
    return paper_spec.profile_parameters()


@pytest.fixture(scope="session")
def paper_curve(paper_params):
    return PitchCurve(paper_params)


@pytest.fixture(scope="session")
def paper_space(paper_params):
    return CsToothSpace(paper_params)


@pytest.fixture(scope="session")
def paper_flanks(paper_params):
    return solve_flanks(paper_params)


def deg(x):
    return math.degrees(x)


TEMPLATES_DIR = Path(__file__).resolve().parents[1] / "templates"


@functools.cache
def template_design(path):
    """The design of a template, solved once per test session (the designs are frozen)."""
    from hdcad.pipeline import design_drive

    return design_drive(Path(path))


# ---- the paper design built once per worker, as `hdcad build -o OUT --check --angles-3d 12` ----

PAPER_BUILD_GROUP = "paper_build"
"""The xdist group of the modules that read the paper design's build (``--dist loadgroup`` puts
them on one worker, so that the build runs once)."""

BUILDERS = {
    "hdcad.cad.assembly": ("flexspline", "lofted_flexspline", "circular_spline", "cam", "bearing_parts"),
    "hdcad.cad.mounted": ("mounted_flexspline", "bearing_as_bought"),
    "hdcad.pipeline": ("build_solids",),
}
"""The functions that build solids, where the build looks them up: each is counted."""


class BuildRun:
    """What the build returned and printed, and how often each of :data:`BUILDERS` ran."""

    def __init__(self, returncode, stdout, stderr, calls):
        self.returncode, self.stdout, self.stderr, self.calls = returncode, stdout, stderr, calls


def _counting(f, key: str, calls: dict):
    """``f``, counting its calls in ``calls[key]``."""

    def counted(*args, **kwargs):
        calls[key] = calls.get(key, 0) + 1
        return f(*args, **kwargs)

    return counted


@pytest.fixture(scope="session")
def paper_build_run(tmp_path_factory):
    """`hdcad build -o OUT --check --angles-3d 12` through the command line's main, in this process
    (profiles, drawings and STEP files in the background process, as by default), with every solid
    builder counted: (the design's folder, :class:`BuildRun`)."""
    import contextlib
    import importlib
    import io

    from hdcad.cli import main

    out = tmp_path_factory.mktemp("paper-build")
    calls: dict[str, int] = {}
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("HDCAD_BACKGROUND", "1")
        for module_name, names in BUILDERS.items():
            module = importlib.import_module(module_name)
            for name in names:
                patch.setattr(module, name, _counting(getattr(module, name), f"{module_name}.{name}", calls))
        stdout, stderr = io.StringIO(), io.StringIO()
        with contextlib.redirect_stdout(stdout), contextlib.redirect_stderr(stderr):
            code = main(["build", "-o", str(out), "--check", "--angles-3d", "12"])
    run = BuildRun(code, stdout.getvalue(), stderr.getvalue(), calls)
    assert code == 0, run.stderr + run.stdout[-2000:]
    return out / "paper-1-80", run


ONE_WORKER_MODULES = {
    "test_printing",
    "test_report_html",
    "test_drawing_sheets",
    "test_mounted",
    "test_plot",
    "test_wg_retention",
    "test_kit",
    "test_check3d",
    "test_process",
}
"""Modules whose module-scoped fixtures build solids, meshes or whole drives: each runs on one
xdist worker (``--dist loadgroup``), so that those fixtures are made once, not once per worker."""


def pytest_collection_modifyitems(config, items):
    for item in items:
        module = item.module.__name__.rsplit(".", 1)[-1] if item.module is not None else ""
        if module in ONE_WORKER_MODULES:
            item.add_marker(pytest.mark.xdist_group(module))
