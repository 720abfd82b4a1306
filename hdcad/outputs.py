"""The files of a build beyond the solids: 2D tooth profiles and the HTML report.

Each writer takes the :class:`hdcad.pipeline.DriveDesign`, the built parts and the build's staging
folder, writes its files there and returns their names. They import their layers lazily (the CAD
layer meshes for display, the check layer warps the flexspline for the animation, the drawing
and report layers write).
"""

from __future__ import annotations

from collections.abc import Set
from pathlib import Path
from typing import TYPE_CHECKING

if TYPE_CHECKING:
    from .report.html import Animation, DisplayMesh


def write_profiles(design, folder: Path, formats: Set[str]) -> dict[str, Path]:
    """The FS and CS transverse tooth profiles as DXF and SVG (ring + one tooth with centre lines).

    A coning-compensated FS also gets one outline per design section, each labelled with its z.
    """
    from .drawing.profiles import tooth_data_for, write_profile_dxf, write_profile_svg

    written: dict[str, Path] = {}
    sections = design.fs_section_outlines()
    blanks = {
        "flexspline": design.dimensions.cup.inner_diameter,
        "circular_spline": design.dimensions.ring.outer_diameter,
    }
    for part, outline, extra in (
        ("flexspline", design.fs.outline, sections),
        ("circular_spline", design.cs.outline, None),
    ):
        data = tooth_data_for(design.params, outline)
        kwargs = dict(
            name=f"{design.name} {part.replace('_', ' ')}", tooth_data=data, sections=extra, blank_diameter=blanks[part]
        )
        if "dxf" in formats:
            written[f"{part}_profile.dxf"] = write_profile_dxf(folder / f"{part}_profile.dxf", outline, **kwargs)
        if "svg" in formats:
            written[f"{part}_profile.svg"] = write_profile_svg(folder / f"{part}_profile.svg", outline, **kwargs)
    return written


def write_drawings(design, parts: dict, folder: Path) -> dict[str, Path]:
    """The shop sheets of the machined parts (FS, CS, cam and, when the cam has one, the bearing's
    retaining plate): ``<part>_drawing.svg`` and ``.pdf``, each with a front view, a full section,
    the dimensions with their ISO 286 fits, the tooth data (and the FS sections of a
    coning-compensated tooth), the material and the title block.

    ``parts``: the built solids by part name (those of :data:`MACHINED_PARTS` it has are drawn)."""
    from .cad.views import standard_views
    from .design.fits import drive_fits
    from .design.names import MACHINED_PARTS, TOOTHED_PARTS
    from .drawing.profiles import tooth_data_for
    from .drawing.sheets import write_drive_sheets
    from .pipeline import part_material

    views = {p: standard_views(parts[p], axial_lines=p not in TOOTHED_PARTS) for p in MACHINED_PARTS if p in parts}
    tooth = {
        "flexspline": tooth_data_for(design.params, design.fs.outline),
        "circular_spline": tooth_data_for(design.params, design.cs.outline),
    }
    sections = design.fs_section_outlines()
    fs_sections = None if sections is None else [(z, tooth_data_for(design.params, o)) for z, o in sections]
    spec = design.spec
    materials = {
        "flexspline": part_material(spec, "flexspline").name,
        "circular_spline": part_material(spec, "circular_spline").name,
        "wave_generator_cam": part_material(spec, "wave_generator").name,
        "wave_generator_retainer": part_material(spec, "wave_generator").name,
    }
    out = write_drive_sheets(
        folder,
        name=design.name,
        dims=design.dimensions,
        fits=drive_fits(design.dimensions),
        views=views,
        tooth_tables=tooth,
        wg_curve=design.wg_curve,
        fs_sections=fs_sections,
        materials=materials,
    )
    return {f"{part}_drawing.{ext}": Path(out[part][ext]) for part in out for ext in ("svg", "pdf")}


def report_scene(design, built, wg_angles_deg=None) -> tuple[list[DisplayMesh], Animation]:
    """The report's 3D scene: a display mesh of every built part (tessellated at the report's
    display deflection, then simplified, with a coarser motion mesh for when the view moves) and
    the FS frames over the WG cycle from the 3D check's vertex map (``wg_angles_deg``, default
    :data:`hdcad.report.html.REPORT_WG_ANGLES_DEG`), for both of the FS's meshes."""
    from .cad.assembly import PART_COLOURS
    from .cad.tessellate import tessellate
    from .check.assembly3d import coning_law, settings_for
    from .check.deform3d import FsVertexMap
    from .mesh.display import simplify_mesh
    from .report.html import (
        PART_LABELS,
        REPORT_WG_ANGLES_DEG,
        DisplayMesh,
        animation_from_warp,
        display_deflection,
        display_simplify_tolerance,
        motion_deflection,
        part_group,
    )

    module = design.params.module
    still_tol, motion_tol = display_simplify_tolerance(module)
    shown = []
    for name, shape in built.parts.items():
        lin, ang = display_deflection(name, module)
        V, F = tessellate(shape, lin, ang, lofted=name in built.lofted)
        Vs, Fs = simplify_mesh(V, F, still_tol)
        coarse = motion_deflection(name)
        if coarse is None:
            Vm, Fm = simplify_mesh(Vs, Fs, motion_tol)
        else:
            Vm, Fm = simplify_mesh(*tessellate(shape, *coarse, lofted=name in built.lofted), motion_tol)
        shown.append(
            DisplayMesh(
                name,
                PART_LABELS.get(name, name),
                PART_COLOURS.get(name, (0.7, 0.7, 0.7)),
                Vs,
                Fs,
                part_group(name),
                motion_vertices=Vm,
                motion_faces=Fm,
            )
        )
    fs = next(m for m in shown if m.name == "flexspline")
    coning = coning_law(design.params, design.dimensions, settings_for(design.spec))
    root_radius = design.fs_root_radius()
    warp = FsVertexMap(design.params, coning, root_radius, fs.vertices)
    assert fs.motion_vertices is not None  # every part above has its motion mesh
    motion_warp = FsVertexMap(design.params, coning, root_radius, fs.motion_vertices)
    animation = animation_from_warp(
        "flexspline",
        warp,
        REPORT_WG_ANGLES_DEG if wg_angles_deg is None else wg_angles_deg,
        "the 3D check's vertex map",
        motion_warp=motion_warp,
    )
    return shown, animation


def write_report_html(
    design,
    built,
    folder: Path,
    report: dict,
    files: list[str],
    check_2d: dict | None = None,
    check_3d: dict | None = None,
) -> Path:
    """report.html: the drive in 3D (display meshes), the FS deformation over the WG cycle (frames of
    the 3D check's vertex map), the check charts, the tables of report.json and the file links."""
    from .report.html import check_charts, report_files, report_tables
    from .report.html import write_report_html as write_page

    shown, animation = report_scene(design, built)
    path, _ = write_page(
        folder / "report.html",
        title=f"{design.name} — harmonic drive",
        meshes=shown,
        animation=animation,
        report=report,
        charts=check_charts(check_2d, check_3d),
        tables=report_tables(report),
        files=report_files(files),
    )
    return path


DRIVE_PRINTED = ("flexspline", "circular_spline", "wave_generator_cam", "wave_generator_retainer")
"""The drive's own parts that go on the print plates (the bearing is bought)."""
KIT_PRINTED = ("housing", "motor_mount", "coupling", "output_flange")
"""The kit's printed parts."""
PLATE_MATERIAL = {
    "flexspline": "PETG",
    "circular_spline": "PETG",
    "wave_generator_cam": "PETG",
    "wave_generator_retainer": "PETG",
}
"""Material hints of the drive's printed parts on the plate (the kit names its own)."""
OWN_MATERIAL = {
    "flexspline": "flexspline",
    "circular_spline": "circular_spline",
    "wave_generator_cam": "wave_generator",
    "wave_generator_retainer": "wave_generator",
}
"""The spec's ``materials`` key of each of the drive's own parts."""


def printed_parts(design, built) -> list[str]:
    """The parts that go on the print plates, in plate order."""
    names = [n for n in DRIVE_PRINTED if n in built.parts]
    if design.kit is not None:
        names += [n for n in KIT_PRINTED if n in built.parts]
    return names


def _pose(design, name: str):
    """The 3×3 rotation taking a part from the assembly frame into its print pose: the drive's parts
    are already in theirs (the cup stands on its diaphragm, the ring and the cam lie flat)."""
    import numpy as np

    if design.kit is not None and name in KIT_PRINTED:
        return np.asarray(design.kit.print_pose(name))[:3, :3]
    return np.eye(3)


def write_plates(design, meshes: dict, names: list[str], folder: Path) -> dict[str, Path]:
    """Plate-ready 3MF files: every printed part in its print pose, packed on the spec's bed without
    overlap, with the slicer settings; one file per plate (``printable.3mf``, or
    ``printable-1.3mf`` … when the parts need several beds)."""
    from .mesh.plate import PrintPart, pack_plates, write_plate_3mf

    spec = design.spec
    bed = tuple(spec.print.bed_size) if spec.print is not None else (250.0, 210.0)
    settings = None
    if spec.print is not None:
        settings = {
            "layer_height": spec.print.layer_height,
            "nozzle_diameter": spec.print.nozzle_diameter,
            "extrusion_width": spec.print.line_width,
        }
    from .pipeline import part_material

    parts = []
    for name in names:
        V, F = meshes[name]
        if design.kit is not None and name in KIT_PRINTED:
            hint = design.kit.material_hint(name)
        elif spec.print is not None:  # the material the drive is rated in
            hint = part_material(spec, OWN_MATERIAL[name]).name
        else:
            hint = PLATE_MATERIAL[name]
        parts.append(PrintPart(name, V, F, orientation=_pose(design, name), material_hint=hint))
    plates = pack_plates(parts, bed[0], bed[1])
    written = {}
    for k, (members, placements) in enumerate(plates, start=1):
        file = "printable.3mf" if len(plates) == 1 else f"printable-{k}.3mf"
        written[file] = write_plate_3mf(folder / file, members, placements, bed=bed, print_settings=settings)
    return written


def part_properties(design, parts: dict) -> dict[str, dict]:
    """Per part (as made or bought): material, mass, centre of mass and inertia from the B-rep and
    the density."""
    from .cad.massprops import mass_properties
    from .design.materials import material
    from .pipeline import part_material

    out = {}
    for name, shape in parts.items():
        if name in OWN_MATERIAL:
            mat = part_material(design.spec, OWN_MATERIAL[name])
        elif design.kit is not None and name in KIT_PRINTED:
            mat = material(design.kit.material_hint(name))
        else:  # bought steel parts: bearing races, balls, cage, output bearing
            mat = material("C45")
        props = mass_properties(shape, mat.density_kg_m3)
        out[name] = {"material": mat.name, **props.to_dict()}
    return out


def bill_of_materials(design) -> list[dict]:
    """The bill of materials as JSON-ready lines (made parts, the bearing, screws, key, the kit's parts)."""
    from .design.bom import drive_bom
    from .pipeline import part_material, process_of

    names = {"flexspline": "flexspline", "circular_spline": "circular_spline", "wave_generator": "wave_generator"}
    materials = {k: part_material(design.spec, k).name for k in names}
    processes = {
        "flexspline": process_of(design.spec, "flexspline").process,
        "circular_spline": process_of(design.spec, "circular_spline").process,
        "wave_generator": "fdm" if design.spec.print is not None else "machined",
    }
    kit_items = design.kit.bom() if design.kit is not None else ()
    lines = drive_bom(
        design.dimensions,
        materials=materials,
        processes=processes,
        printed=design.spec.print is not None,
        kit_items=kit_items,
    )
    return [line.to_dict() for line in lines]
