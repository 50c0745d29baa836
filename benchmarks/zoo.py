"""The rig zoo: face rigs of the kinds designers bring, made from what exists.

Every member is built from the FLAME rig in ``../shared/data/flame-arkit`` (skipped where it is
absent) or from facekit's default face, into a cache folder outside the repository (default
``$XDG_CACHE_HOME/facekit/zoo``, else ``~/.cache/facekit/zoo``), as a user would have it on
disk: an OBJ folder or a GLB, in the member's units and frame. Nothing from ../shared is
committed; members are rebuilt when missing (``--rebuild``: always).

Members (issue 11 item 5):

* ``flame``: FLAME as shipped: full head with neck and the back of the head, eyeballs that
  rotate in ``eyeLook*``.
* ``flame_face_no_eyes_cm``: the face only (the skin the shapes move and a margin), eyeballs
  removed (open sockets), in centimetres: ``eyeLook*`` move only eyelid skin.
* ``flame_face_no_eyes_10k_cm``: the same face with two rings of margin, subdivided once
  (9,615 vertices): the kind of rig issue 11's reporter has (a 9,409-vertex scan-based face,
  centimetres, eyes not in the rig), at its resolution and under the 10k-vertex time target.
* ``flame_static_eyes``: eyeballs kept as separate meshes that no shape moves.
* ``flame_decimated``: quadric decimation to about 2,500 vertices (new topology).
* ``flame_subdivided``: one Loop subdivision, about 20,000 vertices (new topology).
* ``flame_zup_mm``: Z-up, facing -Y, the origin 1 m below and beside the face, millimetres.
* ``flame_asymmetric``: a left/right-unequal warp, left shapes x1.15, right x0.9.
* ``default_face``: facekit's own face.
* ``default_face_teeth_tongue``: with upper teeth (static), lower teeth and a tongue moving
  rigidly with the jaw.
* ``default_face_glb_cm``: a GLB, one primitive per component (face, two eyeballs), its node
  scaling centimetres to metres.

Usage: python benchmarks/zoo.py [--cache DIR] [--rebuild] [--data DIR] [NAME ...]
(prints where each member is).
"""

from __future__ import annotations

import argparse
import os
from pathlib import Path
from typing import NamedTuple

import numpy as np
from reference import SHARED_DATA, add_data_argument

from facekit.rig import FaceRig, load_default_face, load_rig, save_rig_obj_folder
from facekit.rig.components import find_components
from facekit.rig.edit import (
    break_symmetry,
    decimate_rig,
    face_only,
    freeze_components,
    move_rig,
    remove_components,
    subdivide_rig,
    with_teeth_and_tongue,
)
from facekit.rig.gltf import save_rig_glb


def default_cache() -> Path:
    """``$XDG_CACHE_HOME/facekit/zoo`` or ``~/.cache/facekit/zoo``."""
    base = os.environ.get("XDG_CACHE_HOME") or str(Path.home() / ".cache")
    return Path(base) / "facekit" / "zoo"


#: The default face's OBJ folder in the repository.
DEFAULT_FACE = Path(__file__).resolve().parents[1] / "meshes" / "default_face"

#: Z-up, facing -Y: x stays, the old up (+Y) becomes +Z, the old forward (+Z) becomes -Y.
Z_UP_FACING_MINUS_Y = np.array([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]])


def build_member(name: str, flame: FaceRig | None, default: FaceRig, out: Path) -> Path:
    """Build one member into ``out`` (an OBJ folder, or ``out.glb``); returns its path."""
    if name == "default_face_glb_cm":
        path = out.with_suffix(".glb")
        parts = find_components(default).labels
        rig = move_rig(default, scale=100.0)
        save_rig_glb(rig, path, parts=parts, node={"scale": [0.01, 0.01, 0.01]})
        return path
    if name == "default_face":
        rig = default
    elif name == "default_face_teeth_tongue":
        rig = with_teeth_and_tongue(default)
    else:
        if flame is None:
            raise FileNotFoundError("FLAME rig not found")
        rig = {
            "flame": lambda: flame,
            "flame_face_no_eyes_cm": lambda: move_rig(
                face_only(remove_components(flame, "eyeball")), scale=100.0
            ),
            "flame_face_no_eyes_10k_cm": lambda: move_rig(
                subdivide_rig(face_only(remove_components(flame, "eyeball"), rings=2)), scale=100.0
            ),
            "flame_static_eyes": lambda: freeze_components(flame, "eyeball"),
            "flame_decimated": lambda: decimate_rig(flame, 2500),
            "flame_subdivided": lambda: subdivide_rig(flame),
            "flame_zup_mm": lambda: move_rig(
                flame, Z_UP_FACING_MINUS_Y, np.array([300.0, -200.0, 1000.0]), scale=1000.0
            ),
            "flame_asymmetric": lambda: break_symmetry(flame),
        }[name]()
    save_rig_obj_folder(rig, out, decimals=7)
    return out


class DesignTargets(NamedTuple):
    """Issue 11's design targets, the one home the design benchmarks check against.

    Attributes:
        region_mm: each region's median error at most this [mm].
        region_relative: each region's median relative error at most this [-].
        overall: the overall relative error at most this [-].
        blink: every blink's relative error at most this [-].
        flame_s: FLAME end to end at most this [s].
        seconds: any rig up to :attr:`seconds_vertices` vertices end to end at most this [s].
        seconds_vertices: the largest rig :attr:`seconds` holds for.
    """

    region_mm: float = 1.0
    region_relative: float = 0.2
    overall: float = 0.15
    blink: float = 0.2
    flame_s: float = 60.0
    seconds: float = 120.0
    seconds_vertices: int = 10_000

    def region_met(self, median_mm: float, median_relative: float) -> bool:
        """Whether a region's medians meet their targets."""
        return median_mm <= self.region_mm and median_relative <= self.region_relative

    def time_limit(self, name: str, vertices: int) -> float | None:
        """The end-to-end limit of a member [s]; None above :attr:`seconds_vertices`."""
        if name == "flame":
            return self.flame_s
        return self.seconds if vertices <= self.seconds_vertices else None


#: The targets every member is held to (issue 11).
TARGETS = DesignTargets()

MEMBERS: tuple[str, ...] = (
    "flame",
    "flame_face_no_eyes_cm",
    "flame_face_no_eyes_10k_cm",
    "flame_static_eyes",
    "flame_decimated",
    "flame_subdivided",
    "flame_zup_mm",
    "flame_asymmetric",
    "default_face",
    "default_face_teeth_tongue",
    "default_face_glb_cm",
)


def build_zoo(
    cache: Path, names: tuple[str, ...] = MEMBERS, data: Path = SHARED_DATA, rebuild: bool = False
) -> dict[str, Path]:
    """Build (or find) the members; returns name -> path. FLAME members are skipped without it."""
    import shutil

    flame_dir = data / "flame-arkit"
    flame = load_rig(flame_dir) if (flame_dir / "ABase.obj").exists() else None
    default = load_default_face()
    cache.mkdir(parents=True, exist_ok=True)
    found: dict[str, Path] = {}
    for name in names:
        if name.startswith("flame") and flame is None:
            print(f"skipped {name}: no FLAME rig at {flame_dir}")
            continue
        if name in ("flame", "default_face"):
            found[name] = flame_dir if name == "flame" else DEFAULT_FACE
            continue
        out = cache / name
        existing = out.with_suffix(".glb") if name.endswith("_glb_cm") else out
        if existing.exists() and not rebuild:
            found[name] = existing
            continue
        if existing.is_dir():
            shutil.rmtree(existing)
        elif existing.exists():
            existing.unlink()
        found[name] = build_member(name, flame, default, out)
    return found


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("names", nargs="*", help=f"members (default all): {', '.join(MEMBERS)}")
    parser.add_argument("--cache", type=Path, default=default_cache(), help="build folder")
    parser.add_argument("--rebuild", action="store_true", help="rebuild existing members")
    add_data_argument(parser)
    args = parser.parse_args()
    unknown = sorted(set(args.names) - set(MEMBERS))
    if unknown:
        parser.error(f"unknown members {unknown}; valid: {', '.join(MEMBERS)}")
    members = build_zoo(args.cache, tuple(args.names) or MEMBERS, args.data, args.rebuild)
    for name, path in members.items():
        print(f"{name}: {path}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
