"""facekit's own default face: a procedurally generated stylised robot face with 51 blendshapes.

Axis convention (metres): **+Y up, +Z out of the face (the face looks along +Z), +X the
subject's own left**, so ``...Left`` blendshapes act on the +X side. The head's centre is near
the origin; the nose tip is at about z = 0.12 m.

The face is a skin shell (forehead to under the chin, wrapping round the sides to behind the
ears; open at the back, the crown and the neck, as a robot's face shell is) with

* a mouth opening whose upper and lower lips meet only at the corners,
* two almond eye openings with upper and lower lids that wrap the eyeballs,
* two spherical eyeballs, each its own connected component, centred in its socket,
* a nose with nostril wings, a brow ridge, cheeks, a chin and a jaw.

The skin is triangulated in a 2-D parameter plane ``(u, v)`` (metres along the surface near
the front: u to the subject's left, v up) where the openings are cut exactly, then embedded
on a tapered ellipsoid with the features raised along its normal. The vertex set is exactly
mirror-symmetric about x = 0.

The 51 ARKit blendshapes are smooth, localised displacement fields, each a sum over a few
weight fields of ``weight(x) * (T x - x)`` with one rigid motion ``T`` per field: the form of
linear blend skinning, so that an LBS robot with a control point per field (19 in all: jaw,
two eyeballs, four lids, four brows, two nostrils, two cheeks, two lip corners, upper and
lower lip) can reproduce them. The jaw turns about a hinge just below the ear line and slides
forward; the eyeballs turn rigidly about their centres; the lids turn about the eyeball
centres; the other fields are compactly supported bumps. ``...Right`` shapes are the exact
mirror images of ``...Left``.

``build_default_face()`` makes it in memory; ``python -m facekit.rig.default_face --out
meshes/default_face`` writes the committed OBJ folder that :func:`load_default_face` reads.
"""

from __future__ import annotations

import argparse
import math
import sys
from collections.abc import Callable, Sequence
from pathlib import Path
from typing import NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..arkit import BLENDSHAPE_NAMES, VERTEX_REGIONS, mirror_name, side_of
from ..errors import FacekitError
from ..tolerances import NEGLIGIBLE_LENGTH_M, UV_COINCIDENT, UV_ROUNDING
from .face_rig import FaceRig
from .regions import label_vertex_regions

Array = NDArray[np.float64]

#: Name of the default face rig (and of its committed folder under ``meshes/``).
DEFAULT_FACE_NAME = "default_face"

#: Where the committed OBJ folder sits in a source checkout.
COMMITTED_FACE_DIR = Path(__file__).resolve().parents[2] / "meshes" / DEFAULT_FACE_NAME

# --- head shell [m] ---------------------------------------------------------------------------
HEAD_RADII = (0.085, 0.12, 0.10)  # x (half width), y (half height), z (depth to the face)
JAW_TAPER = 0.2  # the lower face is this fraction narrower than the cranium
U_RANGE = 0.22  # |u| <= this: wraps to about 148 degrees azimuth
V_RANGE = (-0.15, 0.172)  # from under the chin to near the crown
DENSE_BOX = (0.082, -0.135, 0.112)  # |u| <= 0.082, -0.135 <= v <= 0.112: the face proper
DENSE_SPACING = 0.0048
SPARSE_SPACING = 0.012

# --- features, in the (u, v) parameter plane [m] ----------------------------------------------
MOUTH_CENTRE_V = -0.046
MOUTH_HALF_WIDTH = 0.025
MOUTH_HALF_GAP = 0.0011  # the lips part by 2.2 mm at rest: an opening, not a seam
EYE_CENTRE = (0.032, 0.027)  # left eye (u, v); the right one is mirrored
EYE_HALF_WIDTH = 0.0125
EYE_UPPER_HEIGHT = 0.0055
EYE_LOWER_HEIGHT = 0.0045
EYEBALL_RADIUS = 0.0135
LID_THICKNESS = 0.0015  # skin of the lids stays this far outside the eyeball
JAW_HINGE = (0.0, -0.005, -0.015)  # (x, y, z) of the jaw's rotation axis (parallel to X)

# --- blendshape amplitudes ----------------------------------------------------------------------
JAW_OPEN_DEG = 16.0
JAW_OPEN_SLIDE = (0.0, -0.002, 0.008)  # [m]
JAW_SIDE_DEG = 4.0
JAW_FORWARD_M = 0.006
EYE_LOOK_DEG = 25.0


class _Opening(NamedTuple):
    """An opening bounded by ``v = vc + upper * f(t)`` above and ``vc - lower * f(t)`` below."""

    uc: float
    vc: float
    half_width: float
    upper: float
    lower: float
    exponent: float

    def profile(self, t: Array) -> Array:
        return np.clip(1.0 - t**2, 0.0, None) ** self.exponent

    def margins(self, u: Array, grow: float = 0.0) -> tuple[Array, Array, NDArray[np.bool_]]:
        """(upper v, lower v, inside-the-width mask) of the opening grown by ``grow``."""
        t = (u - self.uc) / (self.half_width + grow)
        f = self.profile(t)
        return self.vc + (self.upper + grow) * f, self.vc - (self.lower + grow) * f, np.abs(t) < 1

    def contains(
        self, uv: Array, grow: float = 0.0, eps: float = UV_COINCIDENT
    ) -> NDArray[np.bool_]:
        top, bottom, within = self.margins(uv[:, 0], grow)
        return within & (uv[:, 1] < top - eps) & (uv[:, 1] > bottom + eps)

    def ring(self, grow: float, spacing: float) -> Array:
        """Points on the boundary grown by ``grow``, corners shared by both sides, (N, 2)."""
        t = np.linspace(-1.0, 1.0, 2001)
        f = self.profile(t)
        u = self.uc + (self.half_width + grow) * t
        points = []
        for sign, height in ((1.0, self.upper + grow), (-1.0, self.lower + grow)):
            v = self.vc + sign * height * f
            length = np.concatenate([[0.0], np.cumsum(np.hypot(np.diff(u), np.diff(v)))])
            count = max(math.ceil(length[-1] / spacing), 2)
            at = np.linspace(0.0, length[-1], count + 1)
            side = np.stack([np.interp(at, length, u), np.interp(at, length, v)], axis=1)
            points.append(side if sign > 0 else side[1:-1])
        return np.concatenate(points)


MOUTH = _Opening(0.0, MOUTH_CENTRE_V, MOUTH_HALF_WIDTH, MOUTH_HALF_GAP, MOUTH_HALF_GAP, 1.0)
LEFT_EYE = _Opening(*EYE_CENTRE, EYE_HALF_WIDTH, EYE_UPPER_HEIGHT, EYE_LOWER_HEIGHT, 0.75)


def _smoothstep(x: Array) -> Array:
    x = np.clip(x, 0.0, 1.0)
    return x * x * (3.0 - 2.0 * x)


def _bump(du: Array | float, dv: Array | float, radius_u: float, radius_v: float) -> Array:
    """Wendland-style C2 bump: 1 at the centre, 0 beyond the ellipse of the given radii."""
    r2 = (np.asarray(du) / radius_u) ** 2 + (np.asarray(dv) / radius_v) ** 2
    return np.asarray(np.clip(1.0 - r2, 0.0, None) ** 3, dtype=np.float64)


def _smooth_max(a: Array, b: Array | float, k: float) -> Array:
    return 0.5 * (a + b + np.sqrt((a - b) ** 2 + k * k))


# ------------------------------------------------------------------------------------- skin mesh


def _hex_grid(u_max: float, v_min: float, v_max: float, spacing: float) -> Array:
    rows = []
    row_height = spacing * math.sqrt(3.0) / 2.0
    for k in range(math.floor((v_max - v_min) / row_height) + 1):
        v = v_min + k * row_height
        columns = spacing * (np.arange(-400, 401) + 0.5 * (k % 2))
        columns = columns[np.abs(columns) <= u_max + UV_ROUNDING]
        rows.append(np.stack([columns, np.full_like(columns, v)], axis=1))
    return np.concatenate(rows)


def _openings() -> tuple[_Opening, ...]:
    right_eye = LEFT_EYE._replace(uc=-LEFT_EYE.uc)
    return MOUTH, LEFT_EYE, right_eye


def _skin_parameters() -> Array:
    """(S, 2) skin vertices in the parameter plane, exactly mirror-symmetric in u."""
    u_box, v_box_low, v_box_high = DENSE_BOX
    dense = _hex_grid(u_box, v_box_low, v_box_high, DENSE_SPACING)
    sparse = _hex_grid(U_RANGE, V_RANGE[0], V_RANGE[1], SPARSE_SPACING)
    margin = 0.6 * SPARSE_SPACING
    keep = (np.abs(sparse[:, 0]) > u_box + margin) | (sparse[:, 1] < v_box_low - margin)
    keep |= sparse[:, 1] > v_box_high + margin
    points = [dense, sparse[keep]]
    mouth_rings = (0.0, 0.0018, 0.0042, 0.0072)
    eye_rings = (0.0, 0.0018, 0.0040, 0.0066)
    for opening, grows, spacings in (
        (MOUTH, mouth_rings, (0.0022, 0.0026, 0.0032, 0.0038)),
        (LEFT_EYE, eye_rings, (0.0018, 0.0022, 0.0028, 0.0034)),
    ):
        cleared = opening.contains(points[0], grows[-1] + 0.55 * DENSE_SPACING)
        points[0] = points[0][~cleared]
        for grow, spacing in zip(grows, spacings, strict=True):
            points.append(opening.ring(grow, spacing))
    uv = np.concatenate(points)
    uv[np.abs(uv[:, 0]) < UV_COINCIDENT, 0] = 0.0
    half = uv[uv[:, 0] > 0.0]
    middle = uv[uv[:, 0] == 0.0]
    uv = np.concatenate([middle, half, half * [-1.0, 1.0]])
    _, unique = np.unique(np.round(uv, 9), axis=0, return_index=True)
    return uv[np.sort(unique)]


def _skin_triangles(uv: Array) -> NDArray[np.int64]:
    """Delaunay triangles of the skin, less those inside or spanning an opening."""
    from scipy.spatial import Delaunay

    triangles = Delaunay(uv).simplices.astype(np.int64)
    inside = np.zeros(len(triangles), dtype=bool)
    for opening in _openings():
        inside |= opening.contains(uv[triangles].mean(axis=1))
        # an edge between two margin vertices that are not neighbours along the margin is a
        # chord across the opening (e.g. joining the upper lip to the lower lip)
        top, bottom, _ = opening.margins(uv[:, 0])
        within = np.abs(uv[:, 0] - opening.uc) <= opening.half_width + UV_ROUNDING
        on_margin = within & (
            (np.abs(uv[:, 1] - top) < UV_COINCIDENT) | (np.abs(uv[:, 1] - bottom) < UV_COINCIDENT)
        )
        margin = np.nonzero(on_margin)[0]
        angle = np.arctan2(
            uv[margin, 1] - opening.vc, (uv[margin, 0] - opening.uc) / opening.half_width
        )
        rank = np.full(len(uv), -1)
        rank[margin[np.argsort(angle)]] = np.arange(len(margin))
        for i in range(3):
            a, b = rank[triangles[:, i]], rank[triangles[:, (i + 1) % 3]]
            gap = np.abs(a - b)
            neighbours = (gap == 1) | (gap == len(margin) - 1)
            inside |= (a >= 0) & (b >= 0) & ~neighbours
    triangles = triangles[~inside]
    corners = uv[triangles]
    edge_a = corners[:, 1] - corners[:, 0]
    edge_b = corners[:, 2] - corners[:, 0]
    signed = edge_a[:, 0] * edge_b[:, 1] - edge_a[:, 1] * edge_b[:, 0]
    triangles = triangles[signed > UV_ROUNDING]  # drop hull slivers; keep counter-clockwise order
    used = np.zeros(len(uv), dtype=bool)
    used[triangles.ravel()] = True
    if not used.all():
        raise FacekitError(f"default face: {np.count_nonzero(~used)} skin vertices lost")
    return triangles


def _base_surface(uv: Array) -> Array:
    """(S, 3) tapered ellipsoid at parameters (u, v)."""
    rx, ry, rz = HEAD_RADII
    azimuth = uv[:, 0] / rx
    elevation = uv[:, 1] / ry
    taper = 1.0 - JAW_TAPER * _smoothstep(-elevation / 1.1)
    return np.stack(
        [
            rx * taper * np.sin(azimuth) * np.cos(elevation),
            ry * np.sin(elevation),
            rz * np.cos(azimuth) * np.cos(elevation),
        ],
        axis=1,
    )


def _base_normal(uv: Array) -> Array:
    step = 1e-5
    along_u, along_v = np.array([step, 0.0]), np.array([0.0, step])
    du = _base_surface(uv + along_u) - _base_surface(uv - along_u)
    dv = _base_surface(uv + along_v) - _base_surface(uv - along_v)
    normal = np.cross(du, dv)
    return normal / np.linalg.norm(normal, axis=1, keepdims=True)


def _relief(uv: Array) -> Array:
    """(S,) height of the facial features above the base surface [m]."""
    u, v = uv[:, 0], uv[:, 1]
    au = np.abs(u)
    # nose: a ridge from the bridge to the tip, nostril wings beside its base
    along = _smoothstep((0.036 - v) / 0.042)
    width = 0.0065 + 0.0045 * along
    below_tip = _smoothstep((v + 0.021) / 0.015)
    below_bridge = 1.0 - _smoothstep((v - 0.03) / 0.02)
    nose = (0.003 + 0.019 * along**1.5) * np.exp(-((u / width) ** 2)) * below_tip * below_bridge
    nose += 0.0065 * _bump(au - 0.0125, v + 0.0135, 0.0085, 0.0075)
    brow = 0.0055 * np.exp(-(((v - 0.046) / 0.0085) ** 2)) * np.exp(-((au / 0.055) ** 4))
    socket = -0.010 * _bump(au - EYE_CENTRE[0], v - EYE_CENTRE[1], 0.023, 0.017)
    cheeks = 0.008 * _bump(au - 0.046, v + 0.02, 0.03, 0.03)
    muzzle = 0.011 * _bump(u, v - MOUTH_CENTRE_V, 0.048, 0.036)
    lip_span = _bump(u, 0.0, MOUTH_HALF_WIDTH + 0.004, 1.0)
    upper_lip = 0.0028 * np.exp(-(((v - MOUTH_CENTRE_V - 0.0035) / 0.0032) ** 2)) * lip_span
    lower_lip = 0.0036 * np.exp(-(((v - MOUTH_CENTRE_V + 0.0045) / 0.0038) ** 2)) * lip_span
    chin = 0.009 * _bump(u, v + 0.098, 0.024, 0.02)
    return nose + brow + socket + cheeks + muzzle + upper_lip + lower_lip + chin


def _eyeball_centre(side: float) -> Array:
    """(3,) centre of the left (side=+1) or right (-1) eyeball [m]."""
    centre_uv = np.array([[side * EYE_CENTRE[0], EYE_CENTRE[1]]])
    surface = _base_surface(centre_uv) + _relief(centre_uv)[:, None] * _base_normal(centre_uv)
    # straight behind the opening's centre (the eyes look along +Z), its front 1 mm proud
    return surface[0] - np.array([0.0, 0.0, EYEBALL_RADIUS - 0.001])


def _skin_positions(uv: Array) -> Array:
    positions = _base_surface(uv) + _relief(uv)[:, None] * _base_normal(uv)
    # the lids wrap their eyeball: push skin near each eye out to the ball plus the lid
    for side in (1.0, -1.0):
        centre = _eyeball_centre(side)
        zone = _bump(uv[:, 0] - side * EYE_CENTRE[0], uv[:, 1] - EYE_CENTRE[1], 0.024, 0.019)
        offset = positions - centre
        distance = np.linalg.norm(offset, axis=1)
        wrapped = _smooth_max(distance, EYEBALL_RADIUS + LID_THICKNESS, 0.002)
        target = centre + offset * (wrapped / distance)[:, None]
        frontal = zone * (offset[:, 2] > 0)
        positions += frontal[:, None] * (target - positions)
    return positions


def _eyeball_mesh(subdivisions: int = 2) -> tuple[Array, NDArray[np.int64]]:
    """Unit icosphere (162 vertices and 320 outward triangles at 2 subdivisions).

    Built here rather than taken from a mesh library so that the committed face does not
    change with a library's version; symmetric under x -> -x.
    """
    golden = (1.0 + math.sqrt(5.0)) / 2.0
    points = [
        [-1, golden, 0], [1, golden, 0], [-1, -golden, 0], [1, -golden, 0],
        [0, -1, golden], [0, 1, golden], [0, -1, -golden], [0, 1, -golden],
        [golden, 0, -1], [golden, 0, 1], [-golden, 0, -1], [-golden, 0, 1],
    ]  # fmt: skip
    vertices = [np.asarray(p, dtype=np.float64) / np.linalg.norm(p) for p in points]
    faces = [
        (0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4),
        (11, 10, 2), (10, 7, 6), (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8),
        (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10), (8, 6, 7), (9, 8, 1),
    ]  # fmt: skip
    for _ in range(subdivisions):
        midpoints: dict[tuple[int, int], int] = {}
        refined = []
        for a, b, c in faces:
            corner_midpoints = []
            for start, end in ((a, b), (b, c), (c, a)):
                key = (min(start, end), max(start, end))
                if key not in midpoints:
                    middle = vertices[start] + vertices[end]
                    vertices.append(middle / np.linalg.norm(middle))
                    midpoints[key] = len(vertices) - 1
                corner_midpoints.append(midpoints[key])
            ab, bc, ca = corner_midpoints
            refined += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        faces = refined
    return np.asarray(vertices), np.asarray(faces, dtype=np.int64)


# -------------------------------------------------------------------------------- the geometry


class _Geometry(NamedTuple):
    neutral: Array  # (U, 3)
    faces: NDArray[np.int64]  # (F, 3)
    uv: Array  # (S, 2) parameters of the skin vertices, which come first
    normal: Array  # (S, 3) base-surface normal of the skin vertices
    eyeballs: dict[float, NDArray[np.int64]]  # side -> vertex indices
    eye_centres: dict[float, Array]  # side -> (3,)


def _build_geometry() -> _Geometry:
    uv = _skin_parameters()
    triangles = _skin_triangles(uv)
    skin = _skin_positions(uv)
    unit, sphere_faces = _eyeball_mesh()
    vertices = [skin]
    faces = [triangles]
    eyeballs: dict[float, NDArray[np.int64]] = {}
    centres: dict[float, Array] = {}
    offset = len(skin)
    for side in (1.0, -1.0):
        centre = _eyeball_centre(side)
        vertices.append(centre + EYEBALL_RADIUS * unit)
        faces.append(sphere_faces + offset)
        eyeballs[side] = np.arange(offset, offset + len(unit))
        centres[side] = centre
        offset += len(unit)
    return _Geometry(
        np.concatenate(vertices), np.concatenate(faces), uv, _base_normal(uv), eyeballs, centres
    )


# ------------------------------------------------------------------------------ the blendshapes


def _rotate(points: Array, centre: Array, axis: Sequence[float], angle: float) -> Array:
    """(N, 3) displacement of ``points`` rotated by ``angle`` rad about an axis line."""
    k = np.asarray(axis, dtype=np.float64)
    k = k / np.linalg.norm(k)
    r = points - centre
    rotated = r * math.cos(angle) + np.cross(k, r) * math.sin(angle)
    rotated += np.outer(r @ k, k) * (1.0 - math.cos(angle))
    return rotated - r


_X_AXIS, _Y_AXIS, _Z_AXIS = (1.0, 0.0, 0.0), (0.0, 1.0, 0.0), (0.0, 0.0, 1.0)


class _Fields:
    """The weight fields of the skin, one per control site (the skin vertices only).

    Every blendshape is a sum of ``weight(x) * (T x - x)`` over these fields with one rigid
    motion ``T`` per field and shape: exactly the form of linear blend skinning, so an LBS
    robot with a control point per field can reproduce the shapes. Sides are ``+1`` (the
    subject's left, +X) and ``-1``.
    """

    def __init__(self, geometry: _Geometry) -> None:
        self.g = geometry
        self.x = geometry.neutral[: len(geometry.uv)]
        self.u = geometry.uv[:, 0]
        self.v = geometry.uv[:, 1]
        sides = (1.0, -1.0)
        beyond_face = np.abs(self.u) / HEAD_RADII[0] - 1.2
        self.jaw = (1.0 - self._upper_side()) * (1.0 - _smoothstep(beyond_face / 0.6))
        # the mouth: an envelope around the lips, split into two corners, upper and lower lip
        dv = self.v - MOUTH_CENTRE_V
        beyond_corner = np.clip(np.abs(self.u) - MOUTH_HALF_WIDTH, 0.0, None)
        zone = _bump(beyond_corner, dv / np.where(dv > 0, 0.02, 0.016), 0.016, 1.0)
        corner_share = {
            s: _bump(self.u - s * MOUTH_HALF_WIDTH, dv, 0.021, 0.019) for s in sides
        }  # fmt: skip
        rest = zone * (1.0 - corner_share[1.0] - corner_share[-1.0])
        self.corner = {s: zone * corner_share[s] for s in sides}
        self.upper_lip = rest * self._upper_side()
        self.lower_lip = rest * (1.0 - self._upper_side())
        self.cheek = {s: self.site(s, 0.045, -0.025, 0.026, 0.028) for s in sides}
        self.ala = {s: self.site(s, 0.011, -0.008, 0.013, 0.014) for s in sides}
        self.inner_brow = {s: self.site(s, 0.017, 0.049, 0.019, 0.017) for s in sides}
        self.outer_brow = {s: self.site(s, 0.047, 0.046, 0.02, 0.017) for s in sides}
        self.upper_lid: dict[float, Array] = {}
        self.lower_lid: dict[float, Array] = {}
        self.closure: dict[float, float] = {}
        for s in sides:
            closure = self._lid_closure(s)
            taper = closure / closure.max()
            upper, lower = self._lids(s)
            self.upper_lid[s] = upper * taper
            self.lower_lid[s] = lower * taper
            self.closure[s] = float(closure.max())

    def site(self, side: float, u: float, v: float, radius_u: float, radius_v: float) -> Array:
        """A bump around the point (side * u, v) of the parameter plane."""
        return _bump(side * self.u - u, self.v - v, radius_u, radius_v)

    def _upper_side(self) -> Array:
        """1 above the mouth line, 0 below; sharp across the opening, soft beyond the corners."""
        beyond = np.clip(np.abs(self.u) - MOUTH_HALF_WIDTH, 0.0, None)
        line = MOUTH_CENTRE_V + 0.25 * beyond  # rises gently towards the jaw hinge
        width = 0.9 * MOUTH_HALF_GAP + np.minimum(0.6 * beyond, 0.02)
        sharp = _smoothstep(0.5 + (self.v - line) / (2.0 * width))
        # the skin at the corners is shared by both lips: blend there over a few millimetres
        soft = _smoothstep(0.5 + (self.v - line) / (2.0 * 0.006))
        near_corner = np.exp(-(((np.abs(self.u) - MOUTH_HALF_WIDTH) / 0.005) ** 2))
        return sharp + near_corner * (soft - sharp)

    def _lid_closure(self, side: float) -> Array:
        """Angle [rad] about the eyeball centre from upper to lower lid margin, per vertex."""
        du = side * self.u - EYE_CENTRE[0]
        centre = self.g.eye_centres[side]
        ring = LEFT_EYE.ring(0.0, 0.0018)
        ring_xyz = _skin_positions(ring * [side, 1.0])
        elevation = np.arctan2(ring_xyz[:, 1] - centre[1], ring_xyz[:, 2] - centre[2])
        ring_du = ring[:, 0] - EYE_CENTRE[0]
        margin = {}
        for name, on_side in (
            ("top", ring[:, 1] >= EYE_CENTRE[1]),
            ("bottom", ring[:, 1] < EYE_CENTRE[1]),
        ):
            order = np.argsort(ring_du[on_side])
            margin[name] = np.interp(du, ring_du[on_side][order], elevation[on_side][order])
        closure = np.where(np.abs(du) < EYE_HALF_WIDTH, margin["top"] - margin["bottom"], 0.0)
        return np.clip(closure, 1e-6, None)

    def _lids(self, side: float) -> tuple[Array, Array]:
        """(upper, lower) lid weights: 1 at the margin, fading over the lid."""
        du = side * self.u - EYE_CENTRE[0]
        top, bottom, _ = LEFT_EYE.margins(du + EYE_CENTRE[0])
        lateral = 1.0 - _smoothstep((np.abs(du) - EYE_HALF_WIDTH) / 0.006)
        above = self.v > EYE_CENTRE[1]
        upper = above * _bump(np.clip(self.v - top, 0.0, None), 0.0, 0.012, 1.0) * lateral
        lower = ~above * _bump(np.clip(bottom - self.v, 0.0, None), 0.0, 0.009, 1.0) * lateral
        return upper, lower


def _vector(side: float, outward: float, up: float, forward: float) -> Array:
    """A translation [m] in a side's frame: ``outward`` is towards that side's ear."""
    return np.array([side * outward, up, forward])


def _blendshapes(geometry: _Geometry) -> dict[str, Array]:
    """The 51 displacement fields, (U, 3) metres each."""
    f = _Fields(geometry)
    skin = slice(0, len(geometry.uv))
    sides = ((1.0, "Left"), (-1.0, "Right"))
    shapes: dict[str, Array] = {}

    def shape(name: str) -> Array:
        shapes[name] = np.zeros((len(geometry.neutral), 3))
        return shapes[name]

    def move(target: Array, weight: Array, translation: Array) -> None:
        target[skin] += weight[:, None] * translation

    def turn(
        target: Array, weight: Array, centre: Array, axis: Sequence[float], angle: float,
        translation: Sequence[float] = (0.0, 0.0, 0.0),
    ) -> None:  # fmt: skip
        motion = _rotate(f.x, centre, axis, angle) + np.asarray(translation)
        target[skin] += weight[:, None] * motion

    # jaw: one rigid motion about the hinge, blended by the jaw weight --------------------------
    hinge = np.asarray(JAW_HINGE)
    turn(shape("jawOpen"), f.jaw, hinge, _X_AXIS, math.radians(JAW_OPEN_DEG), JAW_OPEN_SLIDE)
    for side, suffix in sides:
        turn(shape("jaw" + suffix), f.jaw, hinge, _Y_AXIS, side * math.radians(JAW_SIDE_DEG))
    move(shape("jawForward"), f.jaw, np.array([0.0, -0.001, JAW_FORWARD_M]))

    # eyes: eyeballs rigid; lids rotate about the eyeball centre --------------------------------
    look = math.radians(EYE_LOOK_DEG)
    for side, suffix in sides:
        centre = geometry.eye_centres[side]
        upper, lower, closure = f.upper_lid[side], f.lower_lid[side], f.closure[side]
        d = shape("eyeBlink" + suffix)
        turn(d, upper, centre, _X_AXIS, 0.85 * closure)  # positive pitch turns the front down
        turn(d, lower, centre, _X_AXIS, -0.15 * closure)
        d = shape("eyeWide" + suffix)
        turn(d, upper, centre, _X_AXIS, -math.radians(8.0))
        turn(d, lower, centre, _X_AXIS, math.radians(2.0))
        d = shape("eyeSquint" + suffix)
        turn(d, upper, centre, _X_AXIS, 0.1 * closure)
        turn(d, lower, centre, _X_AXIS, -0.3 * closure)
        move(d, f.cheek[side], _vector(side, 0.0, 0.0015, 0.0005))
        ball = geometry.eyeballs[side]
        for name, axis, angle, upper_follow, lower_follow in (
            ("eyeLookUp", _X_AXIS, -look, 0.3, 0.2),
            ("eyeLookDown", _X_AXIS, look, 0.35, 0.2),
            ("eyeLookOut", _Y_AXIS, side * look, 0.1, 0.1),  # positive yaw turns it to +X
            ("eyeLookIn", _Y_AXIS, -side * look, 0.1, 0.1),
        ):
            d = shape(name + suffix)
            d[ball] = _rotate(geometry.neutral[ball], centre, axis, angle)
            turn(d, upper, centre, axis, upper_follow * angle)
            turn(d, lower, centre, axis, lower_follow * angle)

    # brows, nose, cheeks: translations of bumps ------------------------------------------------
    move(
        shape("browInnerUp"), f.inner_brow[1.0] + f.inner_brow[-1.0], np.array([0.0, 0.006, 0.0005])
    )
    for side, suffix in sides:
        d = shape("browDown" + suffix)
        move(d, f.inner_brow[side], _vector(side, -0.0015, -0.005, -0.0008))
        move(d, f.outer_brow[side], _vector(side, -0.001, -0.0035, -0.0005))
        move(shape("browOuterUp" + suffix), f.outer_brow[side], _vector(side, 0.0005, 0.006, 0.0))
        move(shape("noseSneer" + suffix), f.ala[side], _vector(side, -0.0005, 0.0035, -0.001))
        move(shape("cheekSquint" + suffix), f.cheek[side], _vector(side, 0.0005, 0.0042, 0.0012))
    d = shape("cheekPuff")
    for side, _ in sides:
        centre_uv = np.array([[side * 0.045, -0.025]])
        move(d, f.cheek[side], 0.007 * _base_normal(centre_uv)[0])

    # mouth: corners, upper lip and lower lip -------------------------------------------------
    upper_centre = _skin_positions(np.array([[0.0, MOUTH_CENTRE_V + MOUTH_HALF_GAP]]))[0]
    lower_centre = _skin_positions(np.array([[0.0, MOUTH_CENTRE_V - MOUTH_HALF_GAP]]))[0]
    ramp = 0.0025 / 0.03  # [rad] a 2.5 mm change 30 mm to the side of the lip centre
    for side, suffix in sides:
        corner = f.corner[side]
        d = shape("mouthSmile" + suffix)
        move(d, corner, _vector(side, 0.006, 0.008, -0.003))
        move(d, f.cheek[side], _vector(side, 0.001, 0.003, 0.0005))
        move(shape("mouthFrown" + suffix), corner, _vector(side, 0.002, -0.006, -0.001))
        move(shape("mouthDimple" + suffix), corner, _vector(side, 0.003, 0.0005, -0.004))
        move(shape("mouthStretch" + suffix), corner, _vector(side, 0.008, -0.002, -0.002))
        # one side of a lip: a translation plus a roll about Z that fades it across the middle
        d = shape("mouthPress" + suffix)
        turn(d, f.upper_lip, upper_centre, _Z_AXIS, -side * 0.4 * ramp, (0.0, -0.001, -0.0008))
        turn(d, f.lower_lip, lower_centre, _Z_AXIS, side * 0.4 * ramp, (0.0, 0.001, -0.0008))
        move(d, corner, _vector(side, 0.0, 0.0, -0.001))
        d = shape("mouthLowerDown" + suffix)
        turn(d, f.lower_lip, lower_centre, _Z_AXIS, -side * ramp, (0.0, -0.003, 0.0005))
        move(d, corner, _vector(side, 0.0, -0.001, 0.0))
        d = shape("mouthUpperUp" + suffix)
        turn(d, f.upper_lip, upper_centre, _Z_AXIS, side * ramp, (0.0, 0.003, 0.0005))
        move(d, corner, _vector(side, 0.0, 0.001, 0.0))
    lips = f.upper_lip + f.lower_lip
    d = shape("mouthClose")
    move(d, f.upper_lip, np.array([0.0, -0.0025, 0.0005]))
    move(d, f.lower_lip, np.array([0.0, 0.0045, 0.001]))
    d = shape("mouthFunnel")
    move(d, f.upper_lip, np.array([0.0, 0.002, 0.005]))
    move(d, f.lower_lip, np.array([0.0, -0.003, 0.005]))
    d = shape("mouthPucker")
    move(d, lips, np.array([0.0, 0.0, 0.007]))
    for side, _ in sides:
        move(shapes["mouthFunnel"], f.corner[side], _vector(side, -0.004, 0.0, 0.003))
        move(d, f.corner[side], _vector(side, -0.007, 0.0, 0.005))
    move(shape("mouthRollLower"), f.lower_lip, np.array([0.0, 0.002, -0.004]))
    move(shape("mouthRollUpper"), f.upper_lip, np.array([0.0, -0.0015, -0.004]))
    move(shape("mouthShrugLower"), f.lower_lip, np.array([0.0, 0.004, 0.002]))
    move(shape("mouthShrugUpper"), f.upper_lip, np.array([0.0, 0.003, 0.001]))
    everything = lips + f.corner[1.0] + f.corner[-1.0]
    move(shape("mouthLeft"), everything, np.array([0.008, 0.0, -0.001]))
    move(shape("mouthRight"), everything, np.array([-0.008, 0.0, -0.001]))
    return shapes


# ------------------------------------------------------------------------------------ public API


def build_default_face() -> FaceRig:
    """Generate the default robot face in memory, with all 51 blendshapes and region labels.

    Deterministic: every call returns the same arrays.
    """
    geometry = _build_geometry()
    shapes = _blendshapes(geometry)
    missing = [n for n in BLENDSHAPE_NAMES if n not in shapes]
    if missing:
        raise FacekitError(f"default face lacks blendshapes {missing}")
    rig = FaceRig(
        geometry.neutral,
        geometry.faces,
        BLENDSHAPE_NAMES,
        np.stack([shapes[n] for n in BLENDSHAPE_NAMES]),
        name=DEFAULT_FACE_NAME,
        notes=("facekit default robot face (generated by facekit.rig.default_face)",),
    )
    return rig.with_regions(label_vertex_regions(rig))


def load_default_face() -> FaceRig:
    """The default face: the committed ``meshes/default_face`` OBJ folder of a source checkout
    where there is one, else generated in memory (the same face to within 1e-6 m)."""
    from .loading import load_rig

    if (COMMITTED_FACE_DIR / "neutral.obj").is_file():
        return load_rig(COMMITTED_FACE_DIR, units="m")
    return build_default_face()


def _mirror_check(rig: FaceRig) -> float:
    """Largest mismatch [m] between each Left shape and its mirrored Right partner."""
    from scipy.spatial import cKDTree

    mirrored = rig.neutral * [-1.0, 1.0, 1.0]
    distance, partner = cKDTree(rig.neutral).query(mirrored)
    if distance.max() > NEGLIGIBLE_LENGTH_M:
        raise FacekitError(f"default face is not mirror-symmetric ({distance.max():.2e} m)")
    worst = 0.0
    for name in rig.blendshape_names:
        if side_of(name) != "left":
            continue
        left = rig.displacement(name)
        right = rig.displacement(mirror_name(name))
        worst = max(worst, float(np.abs(right[partner] * [-1.0, 1.0, 1.0] - left).max()))
    return worst


def main(argv: Sequence[str] | None = None, write: Callable[[str], object] = print) -> int:
    """``python -m facekit.rig.default_face --out meshes/default_face``."""
    from .obj import save_rig_obj_folder

    parser = argparse.ArgumentParser(
        prog="python -m facekit.rig.default_face",
        description="Generate facekit's default robot face as an OBJ folder (metres).",
    )
    parser.add_argument("--out", type=Path, required=True, help="folder to create (must not exist)")
    args = parser.parse_args(argv)
    try:
        rig = build_default_face()
        save_rig_obj_folder(rig, args.out)
    except FacekitError as error:
        write(f"error: {error}")
        return 1
    counts = ", ".join(
        f"{region} {np.count_nonzero(rig.vertex_regions == region)}" for region in VERTEX_REGIONS
    )
    write(
        f"wrote {args.out}: {rig.num_vertices} vertices, {len(rig.faces)} triangles, "
        f"{len(rig.blendshape_names)} blendshapes; vertices per region: {counts}; "
        f"mirror mismatch {_mirror_check(rig) * 1e3:.2e} mm"
    )
    return 0


if __name__ == "__main__":
    sys.exit(main())
