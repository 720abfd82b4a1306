"""The self-contained HTML report: encoding round trips, bad input, and the page in a real browser.

The browser is the system Chromium (/usr/bin/chromium) driven by Playwright, WebGL through
SwiftShader; the test fails (it does not skip) when Chromium is missing. The paper design's parts
are built once per module (solids, display meshes at 0.02 mm, FS frames from the 3D check's
vertex map), and one page of that report serves the browser tests, each of which puts the view
back as it found it.
"""

from __future__ import annotations

import base64
import gzip
import io
import json
import math
import re
from pathlib import Path

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st
from PIL import Image

from hdcad.errors import SpecError
from hdcad.report.html import (
    PART_LABELS,
    Animation,
    DisplayMesh,
    check_charts,
    format_value,
    report_files,
    report_tables,
    report_value,
    write_report_html,
)

CHROMIUM = "/usr/bin/chromium"
CHROMIUM_ARGS = ["--enable-unsafe-swiftshader"]
BACKGROUND = np.array([0xF4, 0xF6, 0xF9])
PAPER_ANGLES = np.linspace(0.0, 360.0, 37)


# ---- a synthetic drive: tubes of known shape ----


def tube(r_in: float, r_out: float, z0: float, z1: float, n: int = 48):
    """A closed tube (annulus extruded along Z), outward-oriented: (V, F)."""
    a = np.linspace(0.0, 2 * np.pi, n, endpoint=False)
    rings = [(r_out, z0), (r_out, z1), (r_in, z1), (r_in, z0)]
    V = np.array([[r * np.cos(t), r * np.sin(t), z] for r, z in rings for t in a])
    F = []
    for ring in range(4):
        nxt = (ring + 1) % 4
        for i in range(n):
            j = (i + 1) % n
            a0, a1, b0, b1 = ring * n + i, ring * n + j, nxt * n + i, nxt * n + j
            F += [[a0, a1, b1], [a0, b1, b0]]
    F = np.array(F)
    # orient outward: positive signed volume
    vol = np.einsum("ij,ij->i", V[F[:, 0]], np.cross(V[F[:, 1]], V[F[:, 2]])).sum() / 6.0
    return V, (F if vol > 0 else F[:, ::-1])


def synthetic_meshes():
    fs = tube(8.0, 9.0, 0.0, 10.0)
    cs = tube(9.2, 12.0, 6.0, 10.0)
    cam = tube(3.0, 7.5, 6.5, 9.5)
    return [
        DisplayMesh("flexspline", "Flexspline", (0.78, 0.78, 0.80), *fs, "flexspline"),
        DisplayMesh("circular_spline", "Circular spline", (0.35, 0.45, 0.62), *cs, "circular_spline"),
        DisplayMesh("wave_generator_cam", "WG cam", (0.86, 0.55, 0.20), *cam, "wave_generator"),
    ]


def elliptic_warp(V: np.ndarray, phi: float, w: float = 0.4, turn_per_rad: float = 0.01) -> np.ndarray:
    """Radial wave w·cos 2(a + φ) (z ≥ 5 only) and a rigid turn of the whole part by φ·turn_per_rad."""
    a = np.arctan2(V[:, 1], V[:, 0])
    r = np.hypot(V[:, 0], V[:, 1]) + np.where(V[:, 2] >= 5.0, w * np.cos(2 * (a + phi)), 0.0)
    b = a + phi * turn_per_rad
    return np.column_stack([r * np.cos(b), r * np.sin(b), V[:, 2]])


SYNTH_ANGLES = np.linspace(0.0, 360.0, 13)


def synthetic_animation(meshes, angles=SYNTH_ANGLES):
    V = meshes[0].vertices
    return Animation("flexspline", angles, np.stack([elliptic_warp(V, math.radians(a)) for a in angles]))


SYNTH_REPORT = {
    "name": "synthetic",
    "versions": {"hdcad": "0.1.0"},
    "design": {"reduction_ratio": 80.0, "contact": {"phi_deg": [-17.5, -14.25]}},
    "dimensions": {"cup": {"face_width": 4.0}},
    "warnings": ["a warning with <b>markup</b>"],
    "checks": {"check_2d": {"passed": True, "max_backlash_arcsec": 1.25e-4, "reason": None}},
}


def write_synthetic(folder: Path, **changes):
    meshes = synthetic_meshes()
    args = dict(
        title="synthetic drive",
        meshes=meshes,
        animation=synthetic_animation(meshes),
        report=SYNTH_REPORT,
        charts=[("play", "WG angle φ [deg]", "backlash [arcsec]", [("ccw", [0, 90, 180], [1.0, None, 3.0])])],
        tables=report_tables(SYNTH_REPORT),
        files=[("report.json", "report.json", "numbers")],
    )
    args.update(changes)
    return write_report_html(folder / "report.html", **args)


def embedded(path: Path) -> tuple[dict, bytes, dict]:
    """(manifest, decoded geometry buffer, report) read back from a written page."""
    text = path.read_text(encoding="utf-8")

    def block(element_id: str) -> str:
        m = re.search(rf'<script type="[^"]+" id="{element_id}"[^>]*>(.*?)</script>', text, re.S)
        assert m, element_id
        return m.group(1)

    manifest = json.loads(block("hdcad-manifest"))
    geometry = gzip.decompress(base64.b64decode(block("hdcad-geometry")))
    return manifest, geometry, json.loads(block("hdcad-report"))


def view(buffer: bytes, desc: dict) -> np.ndarray:
    """One array of the buffer: byte planes put back in order, frame differences summed (mod 2¹⁶)."""
    dtype = np.dtype({"f32": "<f4", "u16": "<u2", "u32": "<u4", "i16": "<i2"}[desc["type"]])
    n = desc["length"]
    raw = np.frombuffer(buffer, dtype=np.uint8, count=n * dtype.itemsize, offset=desc["offset"])
    if desc.get("planes"):
        raw = np.ascontiguousarray(raw.reshape(dtype.itemsize, n).T)
    out = raw.view(dtype).reshape(-1)
    if desc.get("delta_of"):
        summed = np.cumsum(out.reshape(-1, desc["delta_of"]).astype(np.int64), axis=0)
        out = (((summed + 32768) % 65536) - 32768).astype(dtype).reshape(-1)
    return out


def decoded_frames(manifest: dict, buffer: bytes, part: dict) -> np.ndarray:
    """The frames as the viewer reconstructs them: rest + step · Int16 of the moving coordinates."""
    a = manifest["animations"][0]
    rest = view(buffer, part["vertices"]).astype(float).reshape(-1, 3)
    moving = view(buffer, a["moving"]).astype(int)
    comps = a["components"]
    Q = view(buffer, a["frames"]).reshape(len(a["wg_angle_deg"]), moving.size, len(comps))
    out = np.repeat(rest[None], len(a["wg_angle_deg"]), axis=0)
    for c_i, c in enumerate(comps):
        out[:, moving, c] = rest[moving, c] + a["step_mm"] * Q[:, :, c_i]
    return out


# ---- Python side: encoding, values, bad input ----


def test_geometry_and_frames_round_trip(tmp_path):
    """The embedded buffer decodes to the given meshes (Float32) and frames (within step/2)."""
    meshes = synthetic_meshes()
    anim = synthetic_animation(meshes)
    path, size = write_synthetic(tmp_path)
    assert size == path.stat().st_size
    manifest, buffer, report = embedded(path)
    assert report == json.loads(json.dumps(SYNTH_REPORT))
    for mesh, part in zip(meshes, manifest["parts"]):
        V = view(buffer, part["vertices"]).reshape(-1, 3)
        assert np.array_equal(V, mesh.vertices.astype(np.float32))
        assert np.array_equal(view(buffer, part["faces"]).reshape(-1, 3), mesh.faces)
    a = manifest["animations"][0]
    rest32 = meshes[0].vertices.astype(np.float32).astype(float)
    frames = decoded_frames(manifest, buffer, manifest["parts"][0])
    # the viewer adds step·Q to the Float32 rest positions
    err = np.abs(frames - (anim.vertices - meshes[0].vertices[None] + rest32[None]))
    assert err.max() <= 0.5 * a["step_mm"] * (1 + 1e-9)
    assert a["step_mm"] == pytest.approx(np.abs(anim.vertices - meshes[0].vertices[None]).max() / 32767)
    assert a["components"] == [0, 1]  # the warp keeps z: no z frames stored
    # vertices below z = 5 only turn rigidly; they move too (the turn), so every vertex has frames
    assert len(view(buffer, a["moving"])) == meshes[0].vertices.shape[0]


def test_static_vertices_get_no_frames(tmp_path):
    """Vertices that never move are left out of the frames (here: all below z = 5)."""
    meshes = synthetic_meshes()
    V = meshes[0].vertices
    angles = np.linspace(0.0, 360.0, 9)
    no_turn = Animation(
        "flexspline", angles, np.stack([elliptic_warp(V, math.radians(a), turn_per_rad=0.0) for a in angles])
    )
    write_synthetic(tmp_path, animation=no_turn)
    manifest, buffer, _ = embedded(tmp_path / "report.html")
    moving = view(buffer, manifest["animations"][0]["moving"])
    assert np.array_equal(np.sort(moving), np.nonzero(V[:, 2] >= 5.0)[0])
    frames = decoded_frames(manifest, buffer, manifest["parts"][0])
    assert np.abs(frames - no_turn.vertices).max() < 0.5 * manifest["animations"][0]["step_mm"] + 1e-6


def test_page_is_deterministic_and_self_contained(tmp_path):
    (tmp_path / "a").mkdir()
    (tmp_path / "b").mkdir()
    pa, _ = write_synthetic(tmp_path / "a")
    pb, _ = write_synthetic(tmp_path / "b")
    text = pa.read_text(encoding="utf-8")
    assert text == pb.read_text(encoding="utf-8")
    markup = re.sub(r"(<script\b[^>]*>).*?</script>", r"\1", text, flags=re.S)  # tags, not script text
    assert not re.search(r"<(link|img|iframe|object|embed)\b", markup)
    assert not re.search(r"\ssrc\s*=", markup)
    for href in re.findall(r'href="([^"]*)"', markup):
        assert not re.match(r"^[a-z][a-z0-9+.-]*:|^/", href), href
    assert "<b>markup</b>" not in text and "a warning with &lt;b&gt;markup&lt;/b&gt;" in text
    assert "default-src 'none'" in text


def test_report_value_paths_and_formatting():
    r = {"a": {"b": [10, {"c": 2.5}]}, "s": "x"}
    assert report_value(r, "a.b.0") == 10
    assert report_value(r, "a.b.1.c") == 2.5
    with pytest.raises(SpecError) as err:
        report_value(r, "a.b.7")
    assert err.value.key == "report_key" and "a.b.7" in str(err.value)
    assert [format_value(v) for v in (None, True, False, 3, 0.000123456789, 1.5e-9, -17.77689, float("inf"))] == [
        "—",
        "yes",
        "no",
        "3",
        "0.000123457",
        "1.5e-9",
        "-17.7769",
        "inf",
    ]


def test_tables_show_the_rating_the_bill_of_materials_and_the_masses():
    report = {
        "design": {
            "strength": {
                "rated_torque_nm": 16.9,
                "limiting_mechanism": "flank_pressure",
                "limits_nm": {"fatigue": 30.2},
            }
        },
        "bill_of_materials": [
            {
                "item": "wave-generator bearing",
                "designation": "61816",
                "count": 1,
                "kind": "bought",
                "dimensions": {"bore_diameter": 80.0, "outer_diameter": 100.0, "width": 10.0},
            },
            {
                "item": "socket head cap screw",
                "designation": "ISO 4762 M3 × 12",
                "count": 4,
                "kind": "bought",
                "dimensions": {"thread": "M3", "length": 12.0},
            },
        ],
        "parts": {
            "flexspline": {
                "material": "PA12",
                "mass_kg": 0.0123,
                "centre_of_mass_mm": [0.0, 0.0, 20.0],
                "principal_moments_kg_mm2": [1.0, 1.0, 2.0],
            }
        },
    }
    tables = dict(report_tables(report))
    rating = {row.report_key: row for row in tables["Strength and rating"]}
    assert rating["design.strength.rated_torque_nm"].unit == "N·m"
    assert rating["design.strength.limits_nm.fatigue"].unit == "N·m"
    bom = [row.report_key for row in tables["Bill of materials"]]
    assert "bill_of_materials.0.designation" in bom and "bill_of_materials.1.count" in bom
    assert "bill_of_materials.0.dimensions.outer_diameter" in bom
    assert report_value(report, bom[0]) == "61816"
    masses = {row.report_key: row for row in tables["Mass properties (B-rep × density)"]}
    assert masses["parts.flexspline.mass_kg"].unit == "kg" and "PA12" in masses["parts.flexspline.mass_kg"].label


@settings(max_examples=25, deadline=None)
@given(st.integers(2, 7), st.integers(1, 40), st.floats(1e-6, 50.0), st.integers(0, 2**31 - 1))
def test_any_frames_round_trip_within_half_a_step(tmp_path_factory, k, n, scale, seed):
    """Random frames of a random part (any size of motion) decode to within step/2."""
    rng = np.random.default_rng(seed)
    V = rng.normal(size=(n + 2, 3)) * 10.0
    F = np.array([[i, i + 1, i + 2] for i in range(n)])
    frames = V[None] + rng.normal(size=(k, n + 2, 3)) * scale
    frames[:, 0] = V[0]  # one vertex that never moves
    mesh = DisplayMesh("flexspline", "FS", (0.5, 0.5, 0.5), V, F, "flexspline")
    anim = Animation("flexspline", np.linspace(0.0, 360.0, k), frames)
    folder = tmp_path_factory.mktemp("random")
    write_report_html(folder / "r.html", title="random", meshes=[mesh], animation=anim)
    manifest, buffer, _ = embedded(folder / "r.html")
    got = decoded_frames(manifest, buffer, manifest["parts"][0])
    want = frames - V[None] + V.astype(np.float32).astype(float)[None]
    step = manifest["animations"][0]["step_mm"]
    assert np.abs(got - want).max() <= 0.5 * step * (1 + 1e-9) + 1e-12
    assert 0 not in view(buffer, manifest["animations"][0]["moving"])


@settings(max_examples=200, deadline=None)
@given(st.floats(allow_nan=False, allow_infinity=False, width=64))
def test_a_shown_number_reads_back_within_its_digits(x):
    """Every float a table shows parses back to the value within 6 significant digits."""
    shown = format_value(x)
    assert math.isclose(float(shown), x, rel_tol=5e-6, abs_tol=0.0) or (x == 0.0 and float(shown) == 0.0)


@pytest.mark.parametrize(
    "change, key",
    [
        (dict(tables=[("t", [("missing", None, "", "design.nope")])]), "report_key"),
        (dict(tables=[("t", [("ratio", 81.0, "", "design.reduction_ratio")])]), "tables[0].rows[0]"),
        (dict(files=[("x", "https://example.com/x.step", "remote")]), "files[0].link"),
        (dict(files=[("x", "/etc/x.step", "absolute")]), "files[0].link"),
        (dict(charts=[("c", "x", "y", [("s", [1, 2], [1])])]), "charts[0].series[0]"),
        (dict(animation=Animation("cam", [0.0, 10.0], np.zeros((2, 3, 3)))), "animation.part"),
        (dict(animation=Animation("flexspline", [0.0, 10.0], np.zeros((2, 3, 3)))), "animation.vertices"),
    ],
)
def test_inconsistent_input_is_refused(tmp_path, change, key):
    with pytest.raises(SpecError) as err:
        write_synthetic(tmp_path, **change)
    assert err.value.key == key
    assert not (tmp_path / "report.html").exists()


def test_bad_meshes_and_frames_are_refused():
    V, F = tube(1.0, 2.0, 0.0, 1.0, 8)
    with pytest.raises(SpecError, match="face indices"):
        DisplayMesh("p", "P", (0.5, 0.5, 0.5), V, F + 1, "flexspline")
    with pytest.raises(SpecError, match="colour_rgb"):
        DisplayMesh("p", "P", (128, 0, 0), V, F, "flexspline")
    with pytest.raises(SpecError, match="letters"):
        DisplayMesh("p q", "P", (0.5, 0.5, 0.5), V, F, "flexspline")
    with pytest.raises(SpecError, match="finite"):
        DisplayMesh("p", "P", (0.5, 0.5, 0.5), np.where(V > 1.5, np.nan, V), F, "flexspline")
    with pytest.raises(SpecError, match="increasing"):
        Animation("p", [0.0, 20.0, 10.0], np.zeros((3, 4, 3)))
    with pytest.raises(SpecError, match="0..360"):
        Animation("p", [0.0, 400.0], np.zeros((2, 4, 3)))
    with pytest.raises(SpecError, match="unique"):
        write_report_html("unused.html", title="t", meshes=synthetic_meshes() * 2)
    with pytest.raises(SpecError, match="together") as caught:
        DisplayMesh("p", "P", (0.5, 0.5, 0.5), V, F, "flexspline", motion_vertices=V)
    assert caught.value.key == "meshes[p].motion_faces"
    with pytest.raises(SpecError, match="face indices") as caught:
        DisplayMesh("p", "P", (0.5, 0.5, 0.5), V, F, "flexspline", motion_vertices=V[:3], motion_faces=F)
    assert caught.value.key == "meshes[p].motion_faces"
    with pytest.raises(SpecError, match="k = 2"):
        Animation("p", [0.0, 10.0], np.zeros((2, 4, 3)), motion_vertices=np.zeros((3, 4, 3)))
    part = DisplayMesh("p", "P", (0.5, 0.5, 0.5), V, F, "flexspline", motion_vertices=V, motion_faces=F)
    frames = np.stack([V, V + 0.1])
    with pytest.raises(SpecError, match="both meshes") as caught:
        write_report_html("unused.html", title="t", meshes=[part], animation=Animation("p", [0.0, 10.0], frames))
    assert caught.value.key == "animation.motion_vertices"
    with pytest.raises(SpecError, match="vertices, the part") as caught:
        bad = Animation("p", [0.0, 10.0], frames, motion_vertices=frames[:, :3])
        write_report_html("unused.html", title="t", meshes=[part], animation=bad)
    assert caught.value.key == "animation.motion_vertices"


# ---- the paper design, built once ----


@pytest.fixture(scope="module")
def paper(tmp_path_factory):
    from hdcad.check.assembly3d import coning_law, settings_for
    from hdcad.check.deform3d import FsVertexMap
    from hdcad.check.sections3d import SectionAnalysis
    from hdcad.outputs import report_scene
    from hdcad.pipeline import build_solids, check_2d, design_drive

    design = design_drive(None)
    built = build_solids(design, check=False)
    meshes, anim = report_scene(design, built, PAPER_ANGLES)  # the scene hdcad build writes
    fs = meshes[0]
    assert fs.name == "flexspline"
    coning = coning_law(design.params, design.dimensions, settings_for(design.spec))
    fmap = FsVertexMap(design.params, coning, design.fs_root_radius(), fs.vertices)
    motion_map = FsVertexMap(design.params, coning, design.fs_root_radius(), fs.motion_vertices)
    c2 = check_2d(design, 36)
    sections = SectionAnalysis(design, coning, 36, design.params.module / 100.0)
    profile = [sections.scan(float(z)) for z in np.linspace(design.dimensions.z_rim, design.dimensions.z_open, 5)]
    report = json.loads(
        json.dumps(
            {
                "name": design.name,
                "versions": {"hdcad": "0.1.0"},
                "spec": {
                    "module": design.spec.module,
                    "pressure_angle_deg": design.spec.pressure_angle_deg,
                    "flexspline": {"tooth_count": design.spec.flexspline.tooth_count},
                    "circular_spline": {"tooth_count": design.spec.circular_spline.tooth_count},
                    "check": {"design_section": design.spec.check.design_section},
                },
                "design": design.summary,
                "warnings": list(design.warnings),
                "dimensions": design.dimensions.to_dict(),
                "checks": {"check_2d": c2["summary"]},
                "files": ["report.json", "flexspline.step"],
            },
            default=str,
        )
    )
    folder = tmp_path_factory.mktemp("paper")
    (folder / "report.json").write_text(json.dumps(report, indent=2))
    charts = check_charts(c2, {"face_width_profile": profile})
    tables = report_tables(report)
    path, size = write_report_html(
        folder / "report.html",
        title=f"{design.name} — harmonic drive",
        meshes=meshes,
        animation=anim,
        report=report,
        charts=charts,
        tables=tables,
        files=report_files(report["files"]),
    )
    return {
        "path": path,
        "size": size,
        "meshes": meshes,
        "anim": anim,
        "fmap": fmap,
        "motion_map": motion_map,
        "charts": charts,
        "folder": folder,
        "delta_open": float(coning.delta_at(design.dimensions.z_open)),
    }


@pytest.mark.cad
def test_paper_report_is_small(paper):
    """At most 15 MB for the paper design (display deflections, 37 FS frames)."""
    assert paper["size"] < 15e6
    triangles = sum(m.faces.shape[0] for m in paper["meshes"])
    assert triangles > 30_000  # the real parts (160 + 162 teeth), not a stand-in
    # the motion meshes: the same parts with at most half the triangles
    motion = sum(m.motion_faces.shape[0] for m in paper["meshes"])
    assert 8_000 < motion < 0.5 * triangles
    manifest, buffer, _ = embedded(paper["path"])
    a = manifest["animations"][0]
    assert a["components"] == [0, 1]
    assert a["step_mm"] < 1e-4
    # as stored, the diaphragm face (z = 0, no deformation) turns rigidly with the output:
    # 360°/80 = 4.5° counter-clockwise per WG turn (reduction ratio Zf/(Zr − Zf) = 160/2)
    frames = decoded_frames(manifest, buffer, manifest["parts"][0])
    rest = paper["meshes"][0].vertices
    face = rest[:, 2] <= 1e-9
    assert face.sum() > 100
    for k in (9, 18, 36):
        turn = math.radians(PAPER_ANGLES[k] / 80.0)
        c, s = math.cos(turn), math.sin(turn)
        want = np.column_stack([rest[face, 0] * c - rest[face, 1] * s, rest[face, 0] * s + rest[face, 1] * c])
        # within the quantisation step/2 (0.04 µm) and the solver's 1e-9 rad, of a 2.2 mm turn at 360°
        assert np.abs(frames[k][face, :2] - want).max() < 0.5 * a["step_mm"] + 2e-6


# ---- the page in Chromium ----


@pytest.fixture(scope="module")
def browser():
    from playwright.sync_api import sync_playwright

    assert Path(CHROMIUM).exists(), "the browser tests need the system Chromium at /usr/bin/chromium"
    with sync_playwright() as p:
        b = p.chromium.launch(executable_path=CHROMIUM, args=CHROMIUM_ARGS)
        yield b
        b.close()


class Page:
    """A page with its console errors and every request it made."""

    def __init__(self, browser, path: Path, width: int = 1280, height: int = 800):
        self.page = browser.new_page(viewport={"width": width, "height": height})
        self.errors: list[str] = []
        self.requests: list[str] = []
        self.page.on("console", lambda m: self.errors.append(m.text) if m.type == "error" else None)
        self.page.on("pageerror", lambda e: self.errors.append(str(e)))
        self.page.on("request", lambda r: self.requests.append(r.url))
        self.url = path.resolve().as_uri()
        self.page.goto(self.url)
        self.page.wait_for_function("() => ['ready', 'error'].includes(document.body.dataset.viewer)", timeout=120_000)

    def js(self, body: str, arg=None):
        return self.page.evaluate(f"(arg) => {{ {body} }}", arg)

    def canvas(self) -> np.ndarray:
        """The WebGL drawing buffer read back right after a render (RGB, int)."""
        url = self.js("return hdcadViewer.snapshot();")
        png = base64.b64decode(url.split(",", 1)[1])
        return np.asarray(Image.open(io.BytesIO(png)).convert("RGB")).astype(int)

    def only(self, names: list[str]) -> None:
        self.js(
            "for (const [n, p] of Object.entries(hdcadViewer.parts)) p.mesh.visible = arg.includes(n); "
            "hdcadViewer.render();",
            names,
        )


def changed(a: np.ndarray, b: np.ndarray, threshold: int = 24) -> int:
    return int((np.abs(a - b).sum(axis=2) > threshold).sum())


@pytest.fixture(scope="module")
def paper_page(browser, paper):
    page = Page(browser, paper["path"], 1000, 720)
    # stills at the CSS resolution (the page supersamples 2× for people; 4× the pixels to read back)
    page.js("hdcadViewer.quality.still = 1; hdcadViewer.render();")
    yield page
    page.page.close()


RESET = """
hdcadViewer.play(false);
const want = {'cut-axial': false, 'cut-transverse': false, 'explode': false, 'edges': true};
for (const i of document.querySelectorAll('#panel input[type=checkbox]')) {
  if (i.checked !== (i.id in want ? want[i.id] : true)) i.click();
}
for (const p of Object.values(hdcadViewer.parts)) p.mesh.visible = true;
hdcadViewer.setExplode(false);
hdcadViewer.setAngle(0);
hdcadViewer.view('iso');
"""


@pytest.fixture()
def tidy(paper_page):
    """Every browser test starts (and leaves) the view as loaded: φ = 0, all parts, no cuts, iso."""
    paper_page.js(RESET)
    yield paper_page
    paper_page.js(RESET)
    assert not paper_page.errors, paper_page.errors


@pytest.mark.cad
def test_page_loads_offline_without_errors(paper_page):
    assert paper_page.js("return document.body.dataset.viewer;") == "ready"
    assert not paper_page.errors, paper_page.errors
    others = [u for u in paper_page.requests if u != paper_page.url and not u.startswith(("blob:", "data:"))]
    assert not others, others
    assert paper_page.url in paper_page.requests
    renderer = paper_page.js("const gl = hdcadViewer.renderer.getContext(); return gl.getParameter(gl.VERSION);")
    assert "WebGL" in renderer


def _chroma(pixels: np.ndarray) -> np.ndarray:
    p = pixels.reshape(-1, 3).astype(float)
    return np.median(p / np.maximum(p.sum(axis=1, keepdims=True), 1.0), axis=0)


@pytest.mark.cad
def test_canvas_shows_the_flexspline_and_circular_spline_in_their_colours(tidy, paper):
    page = tidy
    page.only([])
    empty = page.canvas()
    assert np.abs(empty - BACKGROUND).max() <= 2  # nothing drawn: the clear colour everywhere
    for name in ("flexspline", "circular_spline"):
        page.only([name])
        img = page.canvas()
        mask = np.abs(img - BACKGROUND).sum(axis=2) > 24
        assert mask.mean() > 0.02, name
        colour = np.array(next(m.colour_rgb for m in paper["meshes"] if m.name == name))
        # lighting scales the colour; its chromaticity (r, g, b)/(r + g + b) stays that of the part
        assert np.abs(_chroma(img[mask]) - colour / colour.sum()).max() < 0.03, name
    page.only(list(PART_LABELS))
    img = page.canvas()
    assert (np.abs(img - BACKGROUND).sum(axis=2) > 24).mean() > 0.1


@pytest.mark.cad
def test_wg_slider_deforms_the_flexspline_as_the_3d_check(tidy, paper):
    """The slider moves the FS vertices to the 3D check's warp (at a frame and between frames)."""
    page = tidy
    fmap, anim = paper["fmap"], paper["anim"]
    rest = paper["meshes"][0].vertices
    rest32 = rest.astype(np.float32).astype(float)
    at0 = np.array(page.js("return hdcadViewer.positions('flexspline');")).reshape(-1, 3)
    page.page.locator("#wg-angle").fill("90")
    at90 = np.array(page.js("return hdcadViewer.positions('flexspline');")).reshape(-1, 3)
    assert page.js("return hdcadViewer.state.phi;") == pytest.approx(90.0)
    step = embedded(paper["path"])[0]["animations"][0]["step_mm"]
    tol = 0.5 * step + 3e-6  # Int16 quantisation (step/2 = 0.04 µm) and Float32 rounding at 50 mm
    assert np.abs(at0 - (fmap(0.0) - rest + rest32)).max() < tol
    assert np.abs(at90 - (fmap(math.radians(90.0)) - rest + rest32)).max() < tol
    assert np.abs(at90 - at0).max() > 0.5  # the wave has moved by 90°: up to δ/2·2 radially
    page.page.locator("#wg-angle").fill("95")
    at95 = np.array(page.js("return hdcadViewer.positions('flexspline');")).reshape(-1, 3)
    between = 0.5 * (fmap(math.radians(90.0)) + fmap(math.radians(100.0)))
    assert np.abs(at95 - (between - rest + rest32)).max() < tol
    # halfway between frames 10° apart the interpolation strays from the warp by the chord error of
    # the radial wave (δ/2)·cos 2(a + φ): Δφ²/8 · 2δ = Δφ²·δ/4 with δ at the open end (13 µm)
    chord = math.radians(10.0) ** 2 * paper["delta_open"] / 4.0
    off = np.linalg.norm(between - fmap(math.radians(95.0)), axis=1).max()
    assert 0.8 * chord < off <= anim.interpolation_error_mm * (1 + 1e-9) < 1.3 * chord
    # the WG group is turned by -φ about Z
    assert page.js("return hdcadViewer.scene.getObjectByName('wave_generator').rotation.z;") == pytest.approx(
        -math.radians(95.0)
    )
    assert anim.vertices.shape[0] == 37


@pytest.mark.cad
def test_motion_meshes_follow_the_same_warp_and_give_way_to_the_full_ones(tidy, paper):
    """While the view moves it draws the coarser motion meshes, deformed by the 3D check's warp of
    their own vertices; when it stops, the full meshes are back."""
    page = tidy
    fs = paper["meshes"][0]
    rest = fs.motion_vertices
    rest32 = rest.astype(np.float32).astype(float)
    step = embedded(paper["path"])[0]["animations"][0]["motion"]["step_mm"]
    tol = 0.5 * step + 3e-6
    page.js("hdcadViewer.setAngle(90);")
    at90 = np.array(page.js("return hdcadViewer.motionPositions('flexspline');")).reshape(-1, 3)
    assert at90.shape == rest.shape
    assert np.abs(at90 - (paper["motion_map"](math.radians(90.0)) - rest + rest32)).max() < tol
    assert page.js("return hdcadViewer.drawingMotionMeshes();") is False
    page.page.locator("#play").click()
    page.page.wait_for_function("() => hdcadViewer.drawingMotionMeshes()", timeout=30_000)
    drawn = page.js("return hdcadViewer.parts.flexspline.mesh.geometry.index.count / 3;")
    assert drawn == fs.motion_faces.shape[0]
    page.page.locator("#play").click()
    page.page.wait_for_function("() => !hdcadViewer.drawingMotionMeshes()", timeout=30_000)
    assert page.js("return hdcadViewer.parts.flexspline.mesh.geometry.index.count / 3;") == fs.faces.shape[0]


@pytest.mark.cad
def test_wg_angle_changes_the_image_of_the_flexspline(tidy):
    page = tidy
    page.only(["flexspline"])
    page.js("hdcadViewer.view('top');")
    a = page.canvas()
    again = page.canvas()
    assert changed(a, again) == 0  # the same view draws the same pixels
    page.page.locator("#wg-angle").fill("45")
    b = page.canvas()
    assert changed(a, b) > 500


@pytest.mark.cad
def test_section_planes_cut_the_parts(tidy):
    page = tidy
    base = page.canvas()
    page.page.locator("#cut-axial").check()
    axial = page.canvas()
    assert page.js("return hdcadViewer.parts.flexspline.material.clippingPlanes.length;") == 1
    assert changed(base, axial) > 0.05 * base.shape[0] * base.shape[1]
    page.page.locator("#cut-axial").uncheck()
    assert changed(base, page.canvas()) == 0
    page.page.locator("#cut-transverse").check()
    z_lo = page.js("return parseFloat(document.getElementById('cut-z').min);")
    page.page.locator("#cut-z").fill("45")
    t45 = page.canvas()
    page.page.locator("#cut-z").fill("25")
    t25 = page.canvas()
    assert changed(base, t45) > 1000 and changed(t45, t25) > 1000
    plane = page.js("return hdcadViewer.parts.circular_spline.material.clippingPlanes[0].constant;")
    assert plane == pytest.approx(25.0)
    assert z_lo <= 0.0 + 1e-9  # the slider reaches the diaphragm (z = 0)


@pytest.mark.cad
def test_part_toggles_hide_and_show(tidy):
    page = tidy
    base = page.canvas()
    page.page.locator('input[data-part="circular_spline"]').uncheck()
    no_cs = page.canvas()
    assert changed(base, no_cs) > 0.05 * base.shape[0] * base.shape[1]
    page.page.locator('input[data-group="wave_generator"]').uncheck()
    assert not any(
        page.js(
            "return Object.values(hdcadViewer.parts).filter(p => p.info.group === 'wave_generator')"
            ".map(p => p.mesh.visible);"
        )
    )
    page.page.locator('input[data-group="wave_generator"]').check()
    page.page.locator('input[data-part="circular_spline"]').check()
    assert changed(base, page.canvas()) == 0


@pytest.mark.cad
def test_exploded_view_separates_the_parts(tidy):
    page = tidy
    base = page.canvas()
    page.page.locator("#explode").check()
    page.page.wait_for_function("() => hdcadViewer.state.explode === 1")
    lifts = page.js(
        "return Object.fromEntries(Object.entries(hdcadViewer.parts).map(([n, p]) => [n, p.holder.position.z]));"
    )
    assert lifts["flexspline"] == 0.0
    assert lifts["circular_spline"] > 9.3  # clear of the FS rim (face width 9.3 mm)
    assert lifts["bearing_cage"] > lifts["circular_spline"]
    assert changed(base, page.canvas()) > 1000


@pytest.mark.cad
def test_play_turns_the_wave_generator_and_deforms_the_flexspline(tidy):
    page = tidy
    page.page.locator("#speed").select_option("120")
    page.page.locator("#play").click()
    page.page.wait_for_function("() => hdcadViewer.state.phi > 10", timeout=60_000)
    page.page.locator("#play").click()
    phi = page.js("return hdcadViewer.state.phi;")
    assert page.js("return hdcadViewer.state.playing;") is False
    assert float(page.js("return document.getElementById('wg-angle').value;")) == pytest.approx(phi, abs=0.051)
    assert page.page.locator("#play").get_attribute("aria-pressed") == "false"
    moved = np.array(page.js("return hdcadViewer.positions('flexspline');"))
    page.js("hdcadViewer.setAngle(0);")
    assert np.abs(moved - np.array(page.js("return hdcadViewer.positions('flexspline');"))).max() > 0.1


@pytest.mark.cad
def test_every_keyed_number_equals_report_json(tidy, paper):
    """Each displayed value with a data-key is report.json's value at that path (formatting aside)."""
    report = json.loads((paper["folder"] / "report.json").read_text())
    shown = tidy.js("return [...document.querySelectorAll('[data-key]')].map(e => [e.dataset.key, e.textContent]);")
    assert len(shown) > 40
    numbers = 0
    for key, text in shown:
        value = report_value(report, key)
        if isinstance(value, bool):
            assert text in (("yes", "passed") if value else ("no", "failed")), key
        elif isinstance(value, (int, float)):
            assert math.isclose(float(text), value, rel_tol=5e-6, abs_tol=1e-300), (key, text, value)
            numbers += 1
        elif value is None:
            assert text == "—", key
        else:
            assert text == str(value), key
    assert numbers > 30
    keys = {k for k, _ in shown}
    for key in (
        "design.reduction_ratio",
        "design.contact.phi_deg.0",
        "dimensions.cup.face_width",
        "checks.check_2d.max_backlash_arcsec",
        "dimensions.bearing.designation",
        "warnings.0",
    ):
        assert key in keys


@pytest.mark.cad
def test_charts_are_drawn_and_follow_the_wg_angle(tidy, paper):
    page = tidy
    n = len(paper["charts"])
    assert n >= 5
    assert page.js("return document.querySelectorAll('#charts svg.chart-svg').length;") == n
    assert page.js(
        "return [...document.querySelectorAll('#charts svg path.series')].every(p => p.getAttribute('d').length > 20);"
    )
    x0 = page.js("return document.querySelector('#charts line.wg-cursor').getAttribute('x1');")
    page.page.locator("#wg-angle").fill("180")
    x1 = page.js("return document.querySelector('#charts line.wg-cursor').getAttribute('x1');")
    assert float(x1) > float(x0) + 100


def test_a_synthetic_report_interpolates_frames_and_breaks_lines_at_gaps(browser, tmp_path):
    """On the synthetic drive: positions between frames, the charts' gaps."""
    meshes = synthetic_meshes()
    path, _ = write_synthetic(tmp_path)
    page = Page(browser, path, 900, 700)
    try:
        assert not page.errors, page.errors
        V = meshes[0].vertices
        rest32 = V.astype(np.float32).astype(float)
        page.js("hdcadViewer.setAngle(45);")  # between the frames at 30° and 60°
        got = np.array(page.js("return hdcadViewer.positions('flexspline');")).reshape(-1, 3)
        f30, f60 = elliptic_warp(V, math.radians(30)), elliptic_warp(V, math.radians(60))
        want = (f30 + (45 - 30) / 30 * (f60 - f30)) - V + rest32
        step = embedded(path)[0]["animations"][0]["step_mm"]
        assert np.abs(got - want).max() < 0.5 * step + 2e-6
        # a None in a series is a gap: two separate pieces of line
        d = page.js("return document.querySelector('#charts path.series').getAttribute('d');")
        assert d.count("M") == 2
        assert not page.errors, page.errors
    finally:
        page.page.close()
    # without frames, charts or tables the page still works: the WG turns, the FS stays; a part
    # of more than 65,536 vertices has Uint32 triangles
    (tmp_path / "bare").mkdir()
    big = DisplayMesh(
        "circular_spline", "CS", (0.35, 0.45, 0.62), *tube(9.2, 12.0, 6.0, 10.0, 17000), "circular_spline"
    )
    path, _ = write_report_html(tmp_path / "bare" / "report.html", title="bare", meshes=[meshes[0], big, meshes[2]])
    assert embedded(path)[0]["parts"][1]["faces"]["type"] == "u32"
    page = Page(browser, path, 900, 700)
    try:
        assert page.js("return document.body.dataset.viewer;") == "ready"
        index = page.js("return Array.from(hdcadViewer.parts.circular_spline.mesh.geometry.index.array);")
        assert np.array_equal(np.array(index), big.faces.reshape(-1))
        rest = np.array(page.js("return hdcadViewer.positions('flexspline');"))
        page.js("hdcadViewer.setAngle(120);")
        assert np.array_equal(rest, np.array(page.js("return hdcadViewer.positions('flexspline');")))
        turn = page.js("return hdcadViewer.scene.getObjectByName('wave_generator').rotation.z;")
        assert turn == pytest.approx(-math.radians(120.0))
        assert not page.errors, page.errors
    finally:
        page.page.close()
