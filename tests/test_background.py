"""The build's background process (hdcad.background) and the exact transport of solids."""

import os

import pytest

from hdcad.background import ENVIRONMENT_SWITCH, BackgroundJobs, background_default
from hdcad.errors import KernelError, SpecError


def whose_pid(x):
    return os.getpid(), x * 2


def refuse(value):
    raise SpecError("must be positive", key="flexspline.tooth_count", value=value)


def die(code):
    os._exit(code)


def test_jobs_run_in_a_second_process_and_are_read_in_any_order():
    with BackgroundJobs(True) as jobs:
        first, second = jobs.submit("doubling", whose_pid, 2), jobs.submit("doubling", whose_pid, 21)
        (pid_b, b), (pid_a, a) = jobs.result(second), jobs.result(first)
    assert (a, b) == (4, 42)
    assert pid_a == pid_b != os.getpid()


def test_without_a_second_process_a_job_runs_at_once_and_raises_at_once():
    with BackgroundJobs(False) as jobs:
        pid, value = jobs.result(jobs.submit("doubling", whose_pid, 5))
        assert (pid, value) == (os.getpid(), 10)
        with pytest.raises(SpecError, match="flexspline.tooth_count"):
            jobs.submit("refusing", refuse, -3)


def test_an_error_in_the_second_process_is_raised_with_its_key_and_value():
    with BackgroundJobs(True) as jobs:
        future = jobs.submit("refusing", refuse, -3)
        with pytest.raises(SpecError) as caught:
            jobs.result(future)
    assert caught.value.key == "flexspline.tooth_count" and caught.value.value == -3
    assert "must be positive" in str(caught.value)


def test_a_failed_job_is_raised_at_the_next_stage_not_only_at_its_result():
    import time

    with BackgroundJobs(True) as jobs:
        jobs.submit("refusing", refuse, -3)
        deadline = time.monotonic() + 60.0
        with pytest.raises(SpecError, match="must be positive"):
            while time.monotonic() < deadline:
                jobs.raise_failed()
                time.sleep(0.05)


def test_a_dead_worker_is_a_kernel_error_saying_what_it_was_doing():
    with BackgroundJobs(True) as jobs:
        future = jobs.submit("writing the STEP files", die, 3)
        said = f"writing the STEP files in the background process.*{ENVIRONMENT_SWITCH}=0"
        with pytest.raises(KernelError, match=said):
            jobs.result(future)


def test_the_default_follows_the_cores_and_the_switch(monkeypatch):
    monkeypatch.setattr(os, "cpu_count", lambda: 2)
    monkeypatch.setenv(ENVIRONMENT_SWITCH, "1")
    assert background_default() is True
    monkeypatch.setenv(ENVIRONMENT_SWITCH, "0")
    assert background_default() is False
    monkeypatch.setenv(ENVIRONMENT_SWITCH, "1")
    monkeypatch.setattr(os, "cpu_count", lambda: 1)
    assert background_default() is False


def test_solids_cross_exactly_with_label_and_colour():
    import pickle

    import build123d as bd
    import numpy as np

    from hdcad.cad.transport import pack_shapes, unpack_shapes

    cyl = bd.Solid.make_cylinder(3.0, 5.0).rotate(bd.Axis.X, 17.0).translate((0.1, 0.2, 0.3))
    cyl.label, cyl.color = "cam", bd.Color(0.86, 0.55, 0.2)
    ball = bd.Solid.make_sphere(1.25)
    balls = bd.Compound([ball.moved(bd.Location((10.0 * np.cos(a), 10.0 * np.sin(a), 1.0))) for a in (0.1, 1.3, 2.9)])
    balls.label = "bearing_balls"
    parts = {"cam": cyl, "bearing_balls": balls}
    back = unpack_shapes(pickle.loads(pickle.dumps(pack_shapes(parts))))
    assert list(back) == list(parts)
    for name, shape in parts.items():
        got = back[name]
        assert type(got) is type(shape) and got.label == shape.label, name
        assert (got.color is None) == (shape.color is None), name
        if shape.color is not None:
            assert tuple(got.color) == tuple(shape.color), name
        before = np.array([(v.X, v.Y, v.Z) for v in shape.vertices()])
        after = np.array([(v.X, v.Y, v.Z) for v in got.vertices()])
        assert np.array_equal(before, after), name  # bit for bit: no float32 location on the way
        assert got.volume == shape.volume, name
    assert len(back["bearing_balls"].solids()) == 3


def test_a_script_without_a_main_guard_runs_once(tmp_path):
    """A user's script that builds at module level: the worker does not run it a second time."""
    import subprocess
    import sys

    script = tmp_path / "unguarded.py"
    script.write_text(
        "import os\n"
        "from hdcad.background import BackgroundJobs\n"
        "print('script ran', flush=True)\n"
        "with BackgroundJobs(True) as jobs:\n"
        "    print('worker', jobs.result(jobs.submit('a pid', os.getpid)) != os.getpid(), flush=True)\n"
    )
    proc = subprocess.run([sys.executable, str(script)], capture_output=True, text=True, timeout=120)
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout.splitlines() == ["script ran", "worker True"]
