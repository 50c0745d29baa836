"""Loading face rigs: OBJ folders, glTF/GLB with morph targets, npz; units; bad input."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest
from file_damage import damage_file
from hypothesis import given, settings
from hypothesis import strategies as st

from facekit.arkit import BLENDSHAPE_NAMES, live_link_csv_name, suffix_name
from facekit.errors import FacekitError, InvalidChoiceError, OutputError, RigError
from facekit.rig import FaceRig, load_rig, save_rig_npz, save_rig_obj_folder
from facekit.rig.obj import read_obj
from facekit.rig.units import detect_units


def small_rig(names: tuple[str, ...] = ("eyeBlinkLeft", "jawOpen", "mouthSmileLeft")) -> FaceRig:
    """A 12 x 10 vertex curved sheet about 0.15 m across with a few smooth blendshapes."""
    x, y = np.meshgrid(np.linspace(-0.07, 0.07, 12), np.linspace(-0.1, 0.1, 10))
    z = 0.05 - 4.0 * (x**2 + y**2)
    neutral = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1)
    faces = []
    for row in range(9):
        for col in range(11):
            a = row * 12 + col
            faces += [[a, a + 1, a + 12], [a + 1, a + 13, a + 12]]
    rng = np.random.default_rng(0)
    displacements = 0.004 * rng.standard_normal((len(names), len(neutral), 3))
    return FaceRig(neutral, np.asarray(faces), names, displacements, name="sheet")


def write_obj(path: Path, vertices: np.ndarray, faces: np.ndarray) -> None:
    lines = [f"v {a:.9f} {b:.9f} {c:.9f}" for a, b, c in vertices]
    lines += [f"f {a} {b} {c}" for a, b, c in faces + 1]
    path.write_text("\n".join(lines) + "\n")


def write_glb(
    rig: FaceRig, path: Path, names: list[str] | None = None, scale: float = 1.0,
    node: dict[str, list[float]] | None = None, sparse: bool = False,
) -> None:  # fmt: skip
    """A GLB with one mesh whose morph targets are the rig's blendshapes.

    Args:
        node: glTF node transform (``translation``, ``rotation``, ``scale``) of the mesh.
        sparse: store the morph targets as sparse accessors (only the moved vertices).
    """
    import pygltflib

    positions = (rig.neutral * scale).astype(np.float32)
    indices = rig.faces.astype(np.uint32).ravel()
    deltas = [(d * scale).astype(np.float32) for d in rig.displacements]
    blob = positions.tobytes() + indices.tobytes()
    if not sparse:
        blob += b"".join(d.tobytes() for d in deltas)
    views, accessors = [], []
    offset = 0

    def add(array: np.ndarray, component: int, kind: str, count: int, bounds: bool) -> int:
        nonlocal offset
        views.append(pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=array.nbytes))
        extra = {}
        if bounds:
            extra = {"min": array.min(axis=0).tolist(), "max": array.max(axis=0).tolist()}
        accessors.append(
            pygltflib.Accessor(
                bufferView=len(views) - 1, componentType=component, count=count, type=kind,
                **extra,
            )
        )  # fmt: skip
        offset += array.nbytes
        return len(accessors) - 1

    position_accessor = add(positions, pygltflib.FLOAT, "VEC3", len(positions), True)
    index_accessor = add(indices, pygltflib.UNSIGNED_INT, "SCALAR", len(indices), False)
    if sparse:
        target_accessors = []
        for d in deltas:
            where = np.nonzero(np.abs(d).max(axis=1) > 0.002 * scale)[0].astype(np.uint32)
            values = np.ascontiguousarray(d[where])
            views.append(pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=where.nbytes))
            offset += where.nbytes
            views.append(
                pygltflib.BufferView(buffer=0, byteOffset=offset, byteLength=values.nbytes)
            )
            offset += values.nbytes
            blob += where.tobytes() + values.tobytes()
            accessors.append(
                pygltflib.Accessor(
                    componentType=pygltflib.FLOAT, count=len(d), type="VEC3",
                    sparse=pygltflib.Sparse(
                        count=len(where),
                        indices=pygltflib.AccessorSparseIndices(
                            bufferView=len(views) - 2, componentType=pygltflib.UNSIGNED_INT
                        ),
                        values=pygltflib.AccessorSparseValues(bufferView=len(views) - 1),
                    ),
                )
            )  # fmt: skip
            target_accessors.append(len(accessors) - 1)
            d[np.setdiff1d(np.arange(len(d)), where)] = 0.0  # what the file holds
    else:
        target_accessors = [add(d, pygltflib.FLOAT, "VEC3", len(d), True) for d in deltas]
    primitive = pygltflib.Primitive(
        attributes=pygltflib.Attributes(POSITION=position_accessor),
        indices=index_accessor,
        targets=[{"POSITION": a} for a in target_accessors],
    )
    mesh = pygltflib.Mesh(
        primitives=[primitive],
        weights=[0.0] * len(deltas),
        extras={"targetNames": names or list(rig.blendshape_names)},
    )
    gltf = pygltflib.GLTF2(
        scene=0,
        scenes=[pygltflib.Scene(nodes=[0])],
        nodes=[pygltflib.Node(mesh=0, **(node or {}))],
        meshes=[mesh],
        accessors=accessors,
        bufferViews=views,
        buffers=[pygltflib.Buffer(byteLength=len(blob))],
    )
    gltf.set_binary_blob(blob)
    gltf.save_binary(str(path))


def assert_same_rig(a: FaceRig, b: FaceRig, atol: float) -> None:
    assert a.blendshape_names == b.blendshape_names
    np.testing.assert_array_equal(a.faces, b.faces)
    np.testing.assert_allclose(a.neutral, b.neutral, atol=atol, rtol=0)
    np.testing.assert_allclose(a.displacements, b.displacements, atol=atol, rtol=0)


# ---------------------------------------------------------------------------- the FLAME rig


@pytest.fixture(scope="module")
def flame_rig(flame_rig_dir: Path) -> FaceRig:
    return load_rig(flame_rig_dir)


def test_flame_rig_loads_in_file_order(flame_rig: FaceRig, flame_rig_dir: Path) -> None:
    assert flame_rig.num_vertices == 5023
    assert flame_rig.faces.shape == (9976, 3)
    assert flame_rig.blendshape_names == BLENDSHAPE_NAMES
    assert flame_rig.missing_names == ()
    first = next(
        line for line in (flame_rig_dir / "ABase.obj").read_text().splitlines()
        if line.startswith("v ")
    )  # fmt: skip
    np.testing.assert_allclose(flame_rig.neutral[0], [float(v) for v in first.split()[1:]])
    jaw = np.linalg.norm(flame_rig.displacement("jawOpen"), axis=1).max()
    assert 0.045 < jaw < 0.05  # the data README: jawOpen 48 mm
    assert any("assumed m" in note for note in flame_rig.notes)
    assert flame_rig.vertex_regions.shape == (5023,)


# ---------------------------------------------------------------------------- OBJ reader

PLAIN = "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nv 9 9 9\n"


@pytest.mark.parametrize(
    "faces",
    ["usemtl a\nf 1 2 3\nusemtl b\ng lower\nf 2 4 3\n",  # materials and groups: no split
     "f 1/1/1 2/2/1 3/3/1\nf 2//1 4//1 3//1\n",  # texture and normal indices
     "f -5 -4 -3\nf -4 -2 -3\n"],  # negative (relative) indices
)  # fmt: skip
def test_obj_reader_keeps_file_order(tmp_path: Path, faces: str) -> None:
    (tmp_path / "m.obj").write_text("# comment\nvt 0 0\nvn 0 0 1\n" + PLAIN + faces)
    vertices, triangles = read_obj(tmp_path / "m.obj")
    np.testing.assert_array_equal(vertices[4], [9, 9, 9])  # unreferenced vertex kept in place
    np.testing.assert_array_equal(triangles, [[0, 1, 2], [1, 3, 2]])


def test_obj_reader_polygons_colours_and_tabs(tmp_path: Path) -> None:
    text = "v\t0 0 0\nv 1 0 0 0.5 0.5 0.5\nv 1 1 0\nv 0 1 0\nf 1 2 3 4\n"
    (tmp_path / "q.obj").write_text(text)
    vertices, triangles = read_obj(tmp_path / "q.obj")
    assert vertices.shape == (4, 3)
    np.testing.assert_array_equal(triangles, [[0, 1, 2], [0, 2, 3]])  # fan-triangulated quad


@pytest.mark.parametrize(
    ("text", "message"),
    [("v 0 0\n", r"line 1: a vertex needs 3 numbers"),
     (PLAIN + "f 1 2 x\n", r"line 6: bad face"),
     (PLAIN + "f 1 2\n", r"line 6: a face needs 3 or more"),
     (PLAIN, "no faces"),
     ("v 0 0 0\nf 1 1 1\n", "1 vertices, at least 4 needed"),
     (PLAIN + "f 1 2 7\n", r"faces index vertices 1\.\.7 but the file has 5 vertices"),
     (PLAIN + "v inf 0 0\nf 1 2 3\n", "1 vertices have NaN or infinite")],
)  # fmt: skip
def test_obj_reader_errors(tmp_path: Path, text: str, message: str) -> None:
    (tmp_path / "bad.obj").write_text(text)
    with pytest.raises(RigError, match=message):
        read_obj(tmp_path / "bad.obj")


@st.composite
def _obj_texts(draw: st.DrawFn) -> tuple[str, bool]:
    """OBJ text in the shapes exporters write (comments, vt lines, slashed indices, trailing
    spaces, every kind of line end) and whether it is plain (triangles, 3 numbers a vertex,
    no tabs: what the vectorised reader takes); otherwise colours, tabs or quads as well."""
    plain = draw(st.booleans())
    count = draw(st.integers(4, 12))
    number = st.floats(-1e3, 1e3, allow_nan=False, width=32).map(lambda x: f"{x:.6g}")
    extras = st.just("") if plain else st.sampled_from(["", " 0.5 0.5 0.5"])
    lines = ["# exported"]
    for _ in range(count):
        lead = "v " if plain else draw(st.sampled_from(["v ", "v\t"]))
        xyz = " ".join(draw(st.lists(number, min_size=3, max_size=3)))
        lines.append(lead + xyz + draw(extras) + draw(st.sampled_from(["", " "])))
        if draw(st.booleans()):
            lines.append("vt 0.5 0.5")
    for _ in range(draw(st.integers(1, 6))):
        size = 3 if plain else draw(st.integers(3, 4))
        corners = draw(st.lists(st.integers(1, count), min_size=size, max_size=size))
        style = draw(st.sampled_from(["{}", "{}/1", "{}//2", "{}/1/2"]))
        lines.append("f " + " ".join(style.format(c) for c in corners))
    end = draw(st.sampled_from(["\n", "\r\n"] if plain else ["\n", "\r\n", "\r"]))
    return end.join(lines) + end, plain


@given(_obj_texts())
@settings(max_examples=150, deadline=None)
def test_both_obj_readers_read_what_the_file_says(case: tuple[str, bool]) -> None:
    import tempfile

    from facekit.rig import obj

    text, plain = case
    lines = text.splitlines()
    rows = [[float(f) for f in line.split()[1:4]] for line in lines if line.split()[:1] == ["v"]]
    triangles = []
    for line in lines:
        if line.split()[:1] == ["f"]:
            corners = [int(field.split("/")[0]) - 1 for field in line.split()[1:]]
            triangles += [
                (corners[0], corners[k], corners[k + 1]) for k in range(1, len(corners) - 1)
            ]
    expected = np.array(rows).reshape(-1, 3), np.array(triangles).reshape(-1, 3)
    fast = obj._parse_plain_obj(text)
    if plain:  # the vectorised reader takes every plain file, whatever its line ends
        assert fast is not None
    if fast is not None:
        np.testing.assert_array_equal(fast[0], expected[0])
        np.testing.assert_array_equal(fast[1], expected[1])
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "m.obj"
        path.write_bytes(text.encode())
        vertices, faces = read_obj(path)
    np.testing.assert_array_equal(vertices, expected[0])
    np.testing.assert_array_equal(faces, expected[1])


# ---------------------------------------------------------------------------- round trips


def test_obj_folder_npz_round_trip_is_exact(tmp_path: Path) -> None:
    rig = small_rig()
    save_rig_obj_folder(rig, tmp_path / "rig")
    loaded = load_rig(tmp_path / "rig")
    assert_same_rig(loaded, rig, atol=1.5e-6)
    written = save_rig_npz(loaded, tmp_path / "rig.npz")
    again = load_rig(written)
    assert_same_rig(again, loaded, atol=0.0)
    np.testing.assert_array_equal(again.vertex_regions, loaded.vertex_regions)
    assert again.name == loaded.name and again.notes == loaded.notes


def test_glb_morph_targets_load_equal(tmp_path: Path) -> None:
    rig = small_rig()
    write_glb(rig, tmp_path / "face.glb")
    loaded = load_rig(tmp_path / "face.glb")
    assert_same_rig(loaded, rig, atol=1e-7)  # float32 storage
    assert loaded.name == "face"


def test_glb_node_transform_is_applied(tmp_path: Path) -> None:
    rig = small_rig()
    half_turn_about_y = [0.0, 1.0, 0.0, 0.0]  # quaternion (x, y, z, w)
    node = {"translation": [1.0, 2.0, 3.0], "rotation": half_turn_about_y, "scale": [2.0] * 3}
    write_glb(rig, tmp_path / "moved.glb", scale=0.5, node=node)
    loaded = load_rig(tmp_path / "moved.glb")
    flip = np.array([-1.0, 1.0, -1.0])
    np.testing.assert_allclose(loaded.neutral, rig.neutral * flip + [1.0, 2.0, 3.0], atol=1e-6)
    np.testing.assert_allclose(loaded.displacements, rig.displacements * flip, atol=1e-7)


def test_glb_skinned_mesh_ignores_its_node_transform(tmp_path: Path) -> None:
    import pygltflib

    rig = small_rig()
    write_glb(rig, tmp_path / "skinned.glb", node={"translation": [5.0, 0.0, 0.0]})
    gltf = pygltflib.GLTF2().load(str(tmp_path / "skinned.glb"))
    gltf.nodes[0].skin = 0
    gltf.nodes.append(pygltflib.Node(name="root_joint"))
    gltf.skins = [pygltflib.Skin(joints=[1])]
    gltf.save_binary(str(tmp_path / "skinned.glb"))
    np.testing.assert_allclose(load_rig(tmp_path / "skinned.glb").neutral, rig.neutral, atol=1e-7)


def test_glb_sparse_morph_targets(tmp_path: Path) -> None:
    rig = small_rig()
    expected = rig.displacements.astype(np.float32).astype(np.float64)
    expected[np.abs(expected).max(axis=2) <= 0.002] = 0.0
    write_glb(rig, tmp_path / "sparse.glb", sparse=True)
    loaded = load_rig(tmp_path / "sparse.glb")
    assert 0 < np.count_nonzero(loaded.displacements[..., 0]) < rig.displacements[..., 0].size
    np.testing.assert_allclose(loaded.displacements, expected, atol=1e-7)


def test_glb_in_centimetres_with_live_link_names(tmp_path: Path) -> None:
    rig = small_rig()
    write_glb(rig, tmp_path / "face.glb", [suffix_name(n) for n in rig.blendshape_names], 100.0)
    loaded = load_rig(tmp_path / "face.glb")
    assert_same_rig(loaded, rig, atol=1e-6)
    assert any("assumed cm" in note for note in loaded.notes)


@pytest.mark.parametrize(("units", "scale"), [("cm", 100.0), ("mm", 1000.0)])
def test_units_detected_and_explicit(tmp_path: Path, units: str, scale: float) -> None:
    rig = small_rig()
    folder = tmp_path / "rig"
    folder.mkdir()
    write_obj(folder / "ABase.obj", rig.neutral * scale, rig.faces)
    for b, name in enumerate(rig.blendshape_names):
        write_obj(folder / f"{name}.obj", (rig.neutral + rig.displacements[b]) * scale, rig.faces)
    detected = load_rig(folder)
    assert any(f"assumed {units}" in note for note in detected.notes)
    assert_same_rig(detected, rig, atol=1e-9)
    explicit = load_rig(folder, units=units)
    assert_same_rig(explicit, rig, atol=1e-9)
    assert any(f"units given as {units}" in note for note in explicit.notes)


def test_ambiguous_units_are_reported(tmp_path: Path) -> None:
    rig = small_rig(())
    folder = tmp_path / "rig"
    folder.mkdir()
    diagonal = np.linalg.norm(np.ptp(rig.neutral, axis=0))
    write_obj(folder / "neutral.obj", rig.neutral * (70.0 / diagonal), rig.faces)
    loaded = load_rig(folder)  # 70 units: 0.7 m in cm or 0.07 m in mm
    assert any("assumed cm" in n and "mm would also be plausible" in n for n in loaded.notes)
    assert load_rig(folder, units="mm").neutral.max() < 0.1


def test_displacement_files_are_refused(rig_folder: Path) -> None:
    rig = small_rig()
    write_obj(rig_folder / "jawOpen.obj", rig.displacements[1], rig.faces)
    with pytest.raises(RigError, match=r"jawOpen\.obj .* looks like displacements"):
        load_rig(rig_folder)


def test_detect_units_picks_plausible_size() -> None:
    unit_box = np.array([[0.0, 0.0, 0.0], [0.15, 0.22, 0.1]])
    assert detect_units(unit_box) == "m"
    assert detect_units(unit_box * 100) == "cm"
    assert detect_units(unit_box * 1000) == "mm"


def test_live_link_file_names_missing_and_ignored_shapes(tmp_path: Path) -> None:
    rig = small_rig()
    folder = tmp_path / "rig"
    folder.mkdir()
    write_obj(folder / "neutral.obj", rig.neutral, rig.faces)
    spellings = ["EyeBlinkLeft", "jawOpen", "mouthSmile_L"]
    for b, spelled in enumerate(spellings):
        write_obj(folder / f"{spelled}.obj", rig.neutral + rig.displacements[b], rig.faces)
    write_obj(folder / "tongueOut.obj", rig.neutral + 0.01, rig.faces)
    (folder / "notes.txt").write_text("not a mesh")
    loaded = load_rig(folder)
    assert loaded.blendshape_names == rig.blendshape_names
    assert len(loaded.missing_names) == 48
    assert any("tongueOut.obj ignored" in note for note in loaded.notes)
    assert any("48 blendshapes missing" in note and "browInnerUp" in note for note in loaded.notes)


def test_region_override_file(tmp_path: Path) -> None:
    rig = small_rig()
    save_rig_obj_folder(rig, tmp_path / "rig")
    (tmp_path / "regions.json").write_text(json.dumps({"nose": [0, 1, 2], "static": [5]}))
    loaded = load_rig(tmp_path / "rig", regions=tmp_path / "regions.json")
    assert loaded.vertex_regions[[0, 1, 2]].tolist() == ["nose"] * 3
    assert loaded.vertex_regions[5] == "static"
    (tmp_path / "regions.yaml").write_text("brow:\n  - 7\n")
    assert load_rig(tmp_path / "rig", regions=tmp_path / "regions.yaml").vertex_regions[7] == "brow"


# ---------------------------------------------------------------------------- bad input


@pytest.fixture
def rig_folder(tmp_path: Path) -> Path:
    folder = tmp_path / "rig"
    save_rig_obj_folder(small_rig(), folder)
    return folder


def test_missing_path(tmp_path: Path) -> None:
    with pytest.raises(RigError, match="does not exist"):
        load_rig(tmp_path / "nowhere")


def test_unsupported_extension(tmp_path: Path) -> None:
    (tmp_path / "face.fbx").write_bytes(b"x")
    with pytest.raises(RigError, match=r"unsupported file type '\.fbx'.*\.npz, \.glb, \.gltf"):
        load_rig(tmp_path / "face.fbx")


def test_single_obj_file_asks_for_the_folder(rig_folder: Path) -> None:
    with pytest.raises(RigError, match="pass the folder that holds it"):
        load_rig(rig_folder / "neutral.obj")


def test_bad_units_choice(rig_folder: Path) -> None:
    with pytest.raises(InvalidChoiceError, match="valid choices: m, cm, mm"):
        load_rig(rig_folder, units="inch")


def test_wrong_explicit_units(rig_folder: Path) -> None:
    with pytest.raises(RigError, match=r"with units 'mm'.*suggests m"):
        load_rig(rig_folder, units="mm")


def test_implausible_size(tmp_path: Path) -> None:
    rig = small_rig(())
    folder = tmp_path / "huge"
    folder.mkdir()
    write_obj(folder / "neutral.obj", rig.neutral * 1e5, rig.faces)
    with pytest.raises(RigError, match="cannot tell the rig's units"):
        load_rig(folder)


def test_empty_folder(tmp_path: Path) -> None:
    (tmp_path / "empty").mkdir()
    with pytest.raises(RigError, match="has no OBJ files"):
        load_rig(tmp_path / "empty")


def test_no_neutral(rig_folder: Path) -> None:
    (rig_folder / "neutral.obj").unlink()
    with pytest.raises(
        RigError, match=r"no neutral face; name it neutral\.obj, ABase\.obj or Basis\.obj"
    ):
        load_rig(rig_folder)


def test_blender_basis_is_the_neutral(rig_folder: Path) -> None:
    expected = load_rig(rig_folder)
    (rig_folder / "neutral.obj").rename(rig_folder / "Basis.obj")
    rig = load_rig(rig_folder)
    assert rig.blendshape_names == expected.blendshape_names
    np.testing.assert_array_equal(rig.neutral, expected.neutral)
    np.testing.assert_array_equal(rig.displacements, expected.displacements)


def test_two_neutrals(rig_folder: Path) -> None:
    (rig_folder / "ABase.obj").write_text((rig_folder / "neutral.obj").read_text())
    with pytest.raises(RigError, match="several neutral faces"):
        load_rig(rig_folder)


def test_unknown_name_lists_valid(rig_folder: Path) -> None:
    (rig_folder / "smirk.obj").write_text((rig_folder / "neutral.obj").read_text())
    with pytest.raises(RigError, match=r"smirk\.obj is not a blendshape name.*eyeBlinkLeft, "):
        load_rig(rig_folder)


def test_duplicate_spellings(rig_folder: Path) -> None:
    (rig_folder / "jawOpen_copy").write_text("")
    (rig_folder / "JawOpen.obj").write_text((rig_folder / "jawOpen.obj").read_text())
    if (rig_folder / "JawOpen.obj").samefile(rig_folder / "jawOpen.obj"):
        pytest.skip("case-insensitive file system")
    with pytest.raises(RigError, match="both blendshape jawOpen"):
        load_rig(rig_folder)


def test_topology_mismatch_vertex_count(rig_folder: Path) -> None:
    rig = small_rig()
    write_obj(rig_folder / "jawOpen.obj", rig.neutral[:-1], rig.faces[:-9])
    with pytest.raises(
        RigError, match=r"jawOpen\.obj has 119 vertices and 189 faces, neutral neutral\.obj has "
        r"120 vertices and 198 faces"
    ):  # fmt: skip
        load_rig(rig_folder)


def test_topology_mismatch_face_indices(rig_folder: Path) -> None:
    rig = small_rig()
    write_obj(rig_folder / "jawOpen.obj", rig.neutral, rig.faces[:, [0, 2, 1]])
    with pytest.raises(RigError, match=r"jawOpen\.obj .* 198 of its 198 faces index different"):
        load_rig(rig_folder)


def test_nan_coordinates(rig_folder: Path) -> None:
    text = (rig_folder / "jawOpen.obj").read_text().splitlines()
    first = next(i for i, line in enumerate(text) if line.startswith("v "))
    text[first] = "v nan 0.0 0.0"
    (rig_folder / "jawOpen.obj").write_text("\n".join(text) + "\n")
    with pytest.raises(RigError, match=r"jawOpen\.obj: 1 vertices have NaN or infinite"):
        load_rig(rig_folder)


def test_all_faces_degenerate(tmp_path: Path) -> None:
    rig = small_rig(())
    flat = rig.neutral.copy()
    flat[:, 1] = 0.0
    flat[:, 2] = 0.0
    flat[:, 0] = np.linspace(0, 0.15, len(flat))
    folder = tmp_path / "flat"
    folder.mkdir()
    write_obj(folder / "neutral.obj", flat, rig.faces)
    with pytest.raises(RigError, match=r"all triangles are degenerate"):
        load_rig(folder)


def test_some_faces_degenerate(tmp_path: Path) -> None:
    rig = small_rig(())
    faces = rig.faces.copy()
    faces[:10, 2] = faces[:10, 1]  # 10 of 198 triangles collapse to edges
    folder = tmp_path / "rig"
    folder.mkdir()
    write_obj(folder / "neutral.obj", rig.neutral, faces)
    with pytest.raises(RigError, match=r"10 of 198 triangles are degenerate.*at most 1 "):
        load_rig(folder)


@pytest.mark.parametrize(
    "text",
    ["v 0 0\nv 1 0\nv 0 1\nv 1 1\nf 1 2 3\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 9\n",
     "garbage\n", "", "v a b c\nf 1 2 3\n", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\n"],
)  # fmt: skip
def test_malformed_obj(rig_folder: Path, text: str) -> None:
    (rig_folder / "neutral.obj").write_text(text)
    with pytest.raises(RigError, match=r"neutral\.obj"):
        load_rig(rig_folder)


def test_malformed_glb(tmp_path: Path) -> None:
    (tmp_path / "broken.glb").write_bytes(b"glTF\x02\x00\x00\x00garbage")
    with pytest.raises(RigError, match=r"broken\.glb"):
        load_rig(tmp_path / "broken.glb")
    write_glb(small_rig(), tmp_path / "cut.glb")
    data = (tmp_path / "cut.glb").read_bytes()
    (tmp_path / "cut.glb").write_bytes(data[: len(data) // 2])
    with pytest.raises(RigError, match=r"cut\.glb"):
        load_rig(tmp_path / "cut.glb")


def test_glb_unknown_and_miscounted_target_names(tmp_path: Path) -> None:
    rig = small_rig()
    write_glb(rig, tmp_path / "a.glb", ["eyeBlinkLeft", "smirk", "jawOpen"])
    with pytest.raises(RigError, match=r"morph target 'smirk' is not a blendshape name"):
        load_rig(tmp_path / "a.glb")
    write_glb(rig, tmp_path / "b.glb", ["eyeBlinkLeft"])
    with pytest.raises(RigError, match="3 morph targets but 1 target names"):
        load_rig(tmp_path / "b.glb")


def test_npz_errors(tmp_path: Path) -> None:
    (tmp_path / "junk.npz").write_bytes(b"not a zip")
    with pytest.raises(RigError, match=r"junk\.npz: not a readable npz archive \(an npz is a zip"):
        load_rig(tmp_path / "junk.npz")
    np.savez(tmp_path / "partial.npz", neutral=np.zeros((4, 3)))
    with pytest.raises(
        RigError,
        match=r"partial\.npz: missing arrays \['faces', 'blendshape_names', 'displacements'\]",
    ):
        load_rig(tmp_path / "partial.npz")
    rig = small_rig()
    np.savez(
        tmp_path / "bad.npz", neutral=rig.neutral, faces=rig.faces,
        blendshape_names=np.asarray(["jawOpen"]), displacements=rig.displacements,
    )  # fmt: skip
    with pytest.raises(RigError, match=r"bad\.npz: displacements must be \(B, U, 3\)"):
        load_rig(tmp_path / "bad.npz")


def test_npz_names_follow_the_readers_one_rule(tmp_path: Path) -> None:
    """As in rig folders and glTF: an undriven shape is noted and dropped, an unknown name
    lists the valid ones, two spellings of one shape are refused."""
    rig = small_rig()
    extra = np.concatenate([rig.displacements, rig.displacements[:1]])
    names = [*rig.blendshape_names, "tongueOut"]
    np.savez(
        tmp_path / "tongue.npz", neutral=rig.neutral, faces=rig.faces,
        blendshape_names=np.asarray(names), displacements=extra,
    )  # fmt: skip
    loaded = load_rig(tmp_path / "tongue.npz")
    assert loaded.blendshape_names == rig.blendshape_names
    np.testing.assert_array_equal(loaded.displacements, rig.displacements)
    assert any("'tongueOut' ignored: tongueOut is not driven" in n for n in loaded.notes)
    for bad, pattern in [
        ("smirk", r"tongue2\.npz: blendshape name 'smirk' is not a blendshape name; valid"),
        (
            live_link_csv_name(rig.blendshape_names[0]),
            rf"are both blendshape {rig.blendshape_names[0]}; keep one",
        ),
    ]:
        np.savez(
            tmp_path / "tongue2.npz", neutral=rig.neutral, faces=rig.faces,
            blendshape_names=np.asarray([*rig.blendshape_names, bad]), displacements=extra,
        )  # fmt: skip
        with pytest.raises(RigError, match=pattern):
            load_rig(tmp_path / "tongue2.npz")


def test_save_npz_to_missing_folder(tmp_path: Path) -> None:
    with pytest.raises(OutputError, match="folder does not exist"):
        save_rig_npz(small_rig(), tmp_path / "no" / "rig.npz")


def test_save_obj_folder_refuses_non_empty(rig_folder: Path) -> None:
    with pytest.raises(OutputError, match="exists and is not empty"):
        save_rig_obj_folder(small_rig(), rig_folder)


@pytest.mark.parametrize(
    ("content", "message"),
    [({"lips": [0]}, "unknown region 'lips'; valid: eye, brow"),
     ({"mouth": [0, 500]}, r"\[500\] outside 0\.\.119"),
     ({"mouth": [0, 1], "jaw": [1]}, "vertex 1 is listed under both 'mouth' and 'jaw'"),
     ({"mouth": "all"}, "must list integer vertex indices"),
     ([1, 2], "must map region names")],
)  # fmt: skip
def test_bad_region_overrides(rig_folder: Path, content: object, message: str) -> None:
    (rig_folder.parent / "regions.json").write_text(json.dumps(content))
    with pytest.raises(RigError, match=message):
        load_rig(rig_folder, regions=rig_folder.parent / "regions.json")


def test_region_override_file_missing_or_broken(rig_folder: Path) -> None:
    with pytest.raises(RigError, match="does not exist"):
        load_rig(rig_folder, regions=rig_folder.parent / "none.json")
    (rig_folder.parent / "r.yaml").write_text("mouth: [1, 2\n")
    with pytest.raises(RigError, match="not valid YAML"):
        load_rig(rig_folder, regions=rig_folder.parent / "r.yaml")
    (rig_folder.parent / "r.txt").write_text("{}")
    with pytest.raises(RigError, match="unsupported type"):
        load_rig(rig_folder, regions=rig_folder.parent / "r.txt")


@pytest.mark.parametrize(
    ("key", "convert", "message"),
    [
        ("neutral", lambda a: (a * 1000).astype(np.int64), "'neutral' must be a floating-point"),
        ("neutral", lambda a: a.astype(str), "'neutral' must be a floating-point array"),
        ("neutral", lambda a: a.astype(complex), "got complex128"),
        ("displacements", lambda a: a.astype(np.int32), "'displacements' must be a floating-point"),
        ("faces", lambda a: a.astype(float), "'faces' must be a integer or unsigned integer"),
        ("blendshape_names", lambda a: np.arange(len(a)), "'blendshape_names' must be a text"),
        ("neutral", lambda a: np.array(1.0), r"got float64 with shape \(\)"),
    ],
)  # fmt: skip
def test_npz_arrays_of_the_wrong_kind_are_refused_not_converted(  # type: ignore[no-untyped-def]
    tmp_path: Path, key: str, convert, message: str
) -> None:
    rig = small_rig()
    arrays = {"neutral": rig.neutral, "faces": rig.faces,
              "blendshape_names": np.asarray(rig.blendshape_names), "displacements": rig.displacements}  # fmt: skip
    arrays[key] = convert(arrays[key])
    np.savez(tmp_path / "rig.npz", **arrays)
    with pytest.raises(RigError, match=message):
        load_rig(tmp_path / "rig.npz")


@settings(max_examples=60, deadline=None)
@given(st.integers(0, 10**7), st.integers(0, 255), st.sampled_from(["cut", "byte", "zero"]))
def test_a_damaged_rig_npz_loads_or_is_a_rig_error(position: int, value: int, how: str) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = save_rig_npz(small_rig(), Path(folder) / "rig.npz")
        patch = bytes([value]) if how == "byte" else bytes(64)
        damage_file(path, position, patch, cut=how == "cut")
        try:
            load_rig(path)
        except FacekitError as error:
            assert isinstance(error, RigError), error


@settings(max_examples=60, deadline=None)
@given(st.binary(max_size=3000), st.sampled_from(["neutral.obj", "jawOpen.obj"]))
def test_any_bytes_in_an_obj_load_or_are_a_rig_error(data: bytes, name: str) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        save_rig_obj_folder(small_rig(), Path(folder) / "rig")
        (Path(folder) / "rig" / name).write_bytes(data)
        try:
            load_rig(Path(folder) / "rig")
        except FacekitError as error:
            assert isinstance(error, RigError), error


@settings(max_examples=40, deadline=None)
@given(st.integers(0, 10**7), st.integers(0, 255), st.booleans())
def test_a_damaged_glb_loads_or_is_a_rig_error(position: int, value: int, cut: bool) -> None:
    import tempfile

    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "rig.glb"
        write_glb(small_rig(), path)
        damage_file(path, position, bytes([value]), cut=cut)
        try:
            load_rig(path)
        except FacekitError as error:
            assert isinstance(error, RigError), error
