"""The 3-D viewer of a robot face, on meshcat (which ships its own three.js viewer: offline).

A :class:`FaceViewer` builds a scene from a :class:`facekit.spec.RobotSpec`:

* :meth:`~FaceViewer.show_regions`: the skin coloured by facial region;
* :meth:`~FaceViewer.show_control_points`: every B6DOF control point with its frame (x red,
  y green, z blue), its translation bounds as a box and its rotation bounds as arcs;
* :meth:`~FaceViewer.show_weights`: one control point's skinning weights as a heat map;
* :meth:`~FaceViewer.show_blendshape`: an ARKit blendshape as the rig's target (left) and what
  the robot reaches (right), the reached skin coloured by its error;
* :meth:`~FaceViewer.animate`: playback of a coefficient sequence on the simulated robot,
  optionally beside the target face. Each frame is a morph target of one mesh, so the page
  holds (frames x vertices) floats and plays with linear interpolation between frames.

The scene is recorded in Python (:class:`SceneRecorder`, a stand-in for meshcat's server
window), so :meth:`~FaceViewer.static_html` needs no server and no network: it writes one HTML
file with meshcat's viewer inlined and the scene's commands decoded synchronously in order.
:meth:`~FaceViewer.show` displays that page inline in a notebook; :meth:`~FaceViewer.open`
starts meshcat's local server, replays the scene into it and opens the browser.

Rig convention (see :mod:`facekit.rig.default_face`): +Y up, +Z out of the face, +X the
subject's left. The scene's root maps it to meshcat's +Z-up world, the face looking along +X.
"""

from __future__ import annotations

import base64
import html
import os
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np
from numpy.typing import NDArray

from ..errors import OutputError, RuntimeLayerError, ViewerError
from ..spec.model import RobotSpec
from ..tolerances import CONTROL_RATE_HZ, NEGLIGIBLE_ANGLE_RAD, NONZERO_FLOOR
from .framing import face_basis, to_view

if TYPE_CHECKING:  # the viewer's page imports stay light; playback pulls in the runtime
    from ..coefficients import CoefficientSequence
    from .playback import SimulatedPlayback

FloatArray = NDArray[np.float64]

#: The scene's root node; everything facekit draws lives below it.
ROOT = "facekit"

#: Region colours (RGB 0..1), in :data:`facekit.arkit.VERTEX_REGIONS` terms.
REGION_COLOURS: dict[str, tuple[float, float, float]] = {
    "eye": (0.30, 0.55, 0.90),
    "brow": (0.60, 0.40, 0.80),
    "nose": (0.95, 0.65, 0.25),
    "cheek": (0.90, 0.45, 0.50),
    "mouth": (0.85, 0.20, 0.25),
    "jaw": (0.35, 0.70, 0.45),
    "static": (0.78, 0.76, 0.74),
}

#: The page's background gradient (RGB 0..1).
BACKGROUND_TOP = (0.20, 0.21, 0.24)
BACKGROUND_BOTTOM = (0.10, 0.10, 0.12)

#: Colour of skin in the playback and target views.
SKIN_COLOUR = 0xDDB39A

#: Frames of a playback the page holds at most; longer sequences are subsampled in time.
MAX_ANIMATION_FRAMES = 500

#: Scene nodes of the face views; showing one removes the others (and the control points,
#: which :meth:`FaceViewer.show_control_points` draws over whichever view is shown).
FACE_VIEWS = ("face", "weights", "blendshape", "playback", "control_points")

#: Gap between side-by-side faces, as a fraction of the face's width.
SIDE_GAP = 0.15

#: Rig (X left, Y up, Z out) -> meshcat world (Z up, face looking along +X).
RIG_TO_WORLD = np.array(
    [[0.0, 0.0, 1.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 1.0, 0.0, 0.0], [0.0, 0.0, 0.0, 1.0]]
)

_PAGE = """<!DOCTYPE html>
<html>
<head><meta charset="utf-8"><title>{title}</title>
<style>body {{ margin: 0; }} #meshcat-pane {{ width: 100vw; height: 100vh; overflow: hidden; }}
</style></head>
<body>
<div id="meshcat-pane"></div>
{audio}
<script>
{viewer_js}
</script>
<script>
var viewer = new MeshCat.Viewer(document.getElementById("meshcat-pane"));
(function () {{
  var commands = [{commands}];
  for (var k = 0; k < commands.length; k++) {{
    var text = atob(commands[k]);
    var bytes = new Uint8Array(text.length);
    for (var i = 0; i < text.length; i++) bytes[i] = text.charCodeAt(i);
    viewer.handle_command_bytearray(bytes);
  }}
  // "#t=SECONDS" in the address pauses the playback at that time (for stills and tests).
  var match = /[#&]t=([0-9.]+)/.exec(window.location.hash);
  if (match && viewer.animator.actions.length) {{
    viewer.animator.pause();
    viewer.animator.seek(parseFloat(match[1]));
  }}
  // The speech audio, if embedded, drives the playback: play, pause and seek follow it.
  var audio = document.getElementById("facekit-audio");
  if (audio && viewer.animator.actions.length) {{
    viewer.animator.pause();
    viewer.animator.seek(0);
    audio.addEventListener("play", function () {{
      viewer.animator.seek(audio.currentTime); viewer.animator.play(); }});
    audio.addEventListener("pause", function () {{ viewer.animator.pause(); }});
    audio.addEventListener("seeked", function () {{ viewer.animator.seek(audio.currentTime); }});
  }}
  window.facekitReady = true;
}})();
</script>
</body>
</html>
"""


class SceneRecorder:
    """A meshcat window that records the scene instead of sending it to a server.

    ``meshcat.Visualizer(window=SceneRecorder())`` accepts every drawing call; later calls for
    the same path and property replace earlier ones (as meshcat's server does), ``delete``
    drops a subtree, and :meth:`get_scene` (what ``Visualizer.static_html`` calls) returns a
    self-contained HTML page.
    """

    def __init__(self, title: str = "facekit viewer") -> None:
        self.title = title
        self.audio: tuple[bytes, str] | None = None  # (file bytes, MIME type)
        self._commands: dict[tuple[str, ...], Any] = {}

    def send(self, command: Any) -> None:
        """Record one meshcat command (``SetObject``, ``SetTransform``, ``SetProperty``,
        ``SetAnimation`` or ``Delete``)."""
        kind = type(command).__name__
        path = command.path.lower() if hasattr(command, "path") else ""
        if kind == "Delete":
            prefix = path.rstrip("/") + "/"
            for old in [k for k in self._commands if k[1] == path or k[1].startswith(prefix)]:
                del self._commands[old]
            return
        key: tuple[str, ...]
        if kind == "SetAnimation":
            key = ("set_animation", "")
        elif kind == "SetProperty":
            key = ("set_property", path, str(command.key).lower())
        else:
            key = (kind, path)
        if kind == "SetObject":  # a new object drops the properties set on the old one
            for old in [k for k in self._commands if k[0] == "set_property" and k[1] == path]:
                del self._commands[old]
        self._commands.pop(key, None)
        self._commands[key] = command

    @property
    def commands(self) -> list[Any]:
        """The recorded commands in the order they must be replayed."""
        ordered = [c for k, c in self._commands.items() if k[0] != "set_animation"]
        animation = self._commands.get(("set_animation", ""))
        return ordered + ([animation] if animation is not None else [])

    def get_scene(self) -> str:
        """The scene as one HTML page that opens from disk, without a server."""
        import meshcat
        import umsgpack

        encoded = ",\n".join(
            '"' + base64.b64encode(umsgpack.packb(c.lower())).decode("ascii") + '"'
            for c in self.commands
        )
        viewer_js = (Path(meshcat.__file__).parent / "viewer" / "dist" / "main.min.js").read_text(
            encoding="utf-8"
        )
        audio = ""
        if self.audio is not None:
            data = base64.b64encode(self.audio[0]).decode("ascii")
            audio = (
                '<audio id="facekit-audio" controls style="position: absolute; left: 8px; '
                f'bottom: 8px; z-index: 10" src="data:{self.audio[1]};base64,{data}"></audio>'
            )
        return _PAGE.format(
            title=html.escape(self.title), viewer_js=viewer_js.replace("</script", "<\\/script"),
            commands=encoded, audio=audio,
        )  # fmt: skip

    def replay(self, window: Any) -> None:
        """Send the recorded scene to a live meshcat window (a server's ``ViewerWindow``)."""
        for command in self.commands:
            window.send(command)


def _morph_mesh(
    vertices: NDArray[np.floating], faces: NDArray[np.int64], material: Any,
    colours: NDArray[np.floating] | None = None,
    morphs: NDArray[np.floating] | None = None,
) -> Any:  # fmt: skip
    """A meshcat mesh object, optionally with per-vertex colours and relative morph targets."""
    import meshcat.geometry as g

    class _Geometry(g.Geometry):
        def lower(self, object_data: Any) -> dict[str, Any]:
            attributes = {"position": g.pack_numpy_array(np.asarray(vertices, np.float32).T)}
            if colours is not None:
                attributes["color"] = g.pack_numpy_array(np.asarray(colours, np.float32).T)
            data: dict[str, Any] = {
                "attributes": attributes,
                "index": g.pack_numpy_array(np.asarray(faces, np.uint32).T),
            }
            if morphs is not None:
                data["morphAttributes"] = {
                    "position": [
                        {**g.pack_numpy_array(np.asarray(m, np.float32).T), "name": str(k)}
                        for k, m in enumerate(morphs)
                    ]
                }
                data["morphTargetsRelative"] = True
            return {"uuid": self.uuid, "type": "BufferGeometry", "data": data}

    return g.Mesh(_Geometry(), material)


def colour_map(values: NDArray[np.floating], vmax: float, name: str = "viridis") -> FloatArray:
    """(N,) values in [0, vmax] -> (N, 3) RGB 0..1 through a matplotlib colour map."""
    from matplotlib import colormaps

    scaled = np.clip(
        np.asarray(values, dtype=np.float64) / max(float(vmax), NONZERO_FLOOR), 0.0, 1.0
    )
    return np.asarray(colormaps[name](scaled))[:, :3]


def _translation(offset: Any) -> FloatArray:
    matrix = np.eye(4)
    matrix[:3, 3] = offset
    return matrix


class FaceViewer:
    """The 3-D scene of one robot face.

    Args:
        spec: the robot.
        visualizer: a ``meshcat.Visualizer`` to draw into; default: one on a
            :class:`SceneRecorder` (offline; :meth:`static_html`, :meth:`show`, :meth:`open`).
    """

    def __init__(self, spec: RobotSpec, visualizer: Any = None) -> None:
        import meshcat

        self.spec = spec
        self.recorder: SceneRecorder | None = None
        if visualizer is None:
            self.recorder = SceneRecorder(title=f"facekit: {spec.name}")
            visualizer = meshcat.Visualizer(window=self.recorder)
        self.vis = visualizer
        self.root = visualizer[ROOT]
        # the camera looks at the face from its front whatever the rig's frame (framing.py)
        self.basis = face_basis(spec)
        view = to_view(spec.neutral, self.basis)
        extent = view.max(axis=0) - view.min(axis=0)
        self.width_m, self.height_m, self.depth_m = (float(e) for e in extent)
        centre = (view.max(axis=0) + view.min(axis=0)) / 2.0
        self.centre = centre if self.basis is None else self.basis @ centre  # rig coordinates

        self._setup_stage()
        self.show_regions()

    # -- the stage ----------------------------------------------------------------------------
    def _setup_stage(self) -> None:
        self.vis["/Grid"].set_property("visible", False)
        self.vis["/Axes"].set_property("visible", False)
        self.vis["/Background"].set_property("top_color", list(BACKGROUND_TOP))
        self.vis["/Background"].set_property("bottom_color", list(BACKGROUND_BOTTOM))
        root = RIG_TO_WORLD.copy()
        if self.basis is not None:  # rig -> the face's frame (left, up, forward) -> world
            root[:3, :3] = RIG_TO_WORLD[:3, :3] @ self.basis.T
        root[:3, 3] = -root[:3, :3] @ self.centre  # the face's centre at the origin
        #: (4, 4) rig -> meshcat world: the face's centre at the origin, looking along +X.
        self.rig_to_world = root
        self.root.set_transform(root)
        self.frame_camera(1.0)

    def _beside(self, offset: float) -> FloatArray:
        """(4, 4) a shift by ``offset`` metres along the subject's left (a side-by-side face)."""
        if self.basis is None:
            return _translation([offset, 0.0, 0.0])
        return _translation(offset * self.basis[:, 0])

    def frame_camera(self, width_factor: float) -> None:
        """Place the camera in front of the face so ``width_factor`` face widths fit.

        meshcat's camera has a 75 degree vertical field of view; a 4:3 window is assumed.
        """
        needed = max(self.height_m, self.width_m * max(width_factor, 1.0) / (4.0 / 3.0))
        distance = self.depth_m / 2.0 + needed / (2.0 * np.tan(np.radians(37.5)) * 0.85)
        # The camera lives in meshcat's y-up "rotated" frame: x forward stays x.
        self.vis["/Cameras/default/rotated/<object>"].set_property("position", [distance, 0.0, 0.0])

    def _clear(self, *names: str) -> None:
        for name in names:
            self.root[name].delete()

    def _material(self, **kwargs: Any) -> Any:
        import meshcat.geometry as g

        return g.MeshLambertMaterial(**kwargs)

    # -- static views -------------------------------------------------------------------------
    def show_regions(self) -> None:
        """The neutral face coloured by vertex region (replaces the other face views)."""
        self._clear(*FACE_VIEWS)
        colours = np.array(
            [REGION_COLOURS.get(r, REGION_COLOURS["static"]) for r in self.spec.vertex_regions]
        )
        self.root["face"].set_object(
            _morph_mesh(self.spec.neutral, self.spec.faces, self._material(vertexColors=True),
                        colours=colours)
        )  # fmt: skip
        self.frame_camera(1.0)

    def show_control_points(self, bounds: bool = True, axis_mm: float = 8.0) -> None:
        """Every control point: a sphere at its pivot, its frame, optionally its B6DOF bounds.

        Args:
            bounds: draw the translation bounds (box) and rotation bounds (one arc per axis).
            axis_mm: length of the drawn frame axes [mm].
        """
        import meshcat.geometry as g

        self._clear("control_points")
        axis = axis_mm * 1e-3
        for point in self.spec.control_points:
            node = self.root["control_points"][point.name]
            pose = np.eye(4)
            pose[:3, :3] = point.frame
            pose[:3, 3] = point.pivot
            node.set_transform(pose)
            colour = 0xFFD400 if point.kind == "skin" else 0x00D0FF
            node["pivot"].set_object(g.Sphere(axis * 0.18), g.MeshLambertMaterial(color=colour))
            ends = np.zeros((3, 6))
            ends[:, 1], ends[:, 3], ends[:, 5] = (axis, 0, 0), (0, axis, 0), (0, 0, axis)
            rgb = np.repeat(np.eye(3), 2, axis=0).T
            node["frame"].set_object(
                g.LineSegments(g.PointsGeometry(ends, color=rgb),
                               g.LineBasicMaterial(vertexColors=True, linewidth=2))
            )  # fmt: skip
            if not bounds:
                continue
            low, high = point.translation_bounds_mm[:, 0], point.translation_bounds_mm[:, 1]
            size = np.maximum((high - low) * 1e-3, 1e-4)
            node["translation_bounds"].set_object(
                g.Box(size.tolist()),
                g.MeshBasicMaterial(color=colour, wireframe=True, opacity=0.6),
            )
            node["translation_bounds"].set_transform(_translation((low + high) / 2.0 * 1e-3))
            for k, axis_name in enumerate("xyz"):
                arc = self._rotation_arc(point.rotation_bounds_deg[k], k, axis * 0.8)
                if arc is None:
                    continue
                node["rotation_bounds"][axis_name].set_object(
                    g.Line(g.PointsGeometry(arc),
                           g.LineBasicMaterial(color=[0xFF4040, 0x40FF40, 0x4080FF][k]))
                )  # fmt: skip

    @staticmethod
    def _rotation_arc(bounds_deg: FloatArray, axis: int, radius: float) -> FloatArray | None:
        """(3, N) points of the arc a reference vector sweeps about local ``axis`` over bounds."""
        low, high = np.radians(bounds_deg)
        if high - low < NEGLIGIBLE_ANGLE_RAD:
            return None
        angles = np.linspace(low, high, 24)
        u, v = (axis + 1) % 3, (axis + 2) % 3
        points = np.zeros((3, len(angles)))
        points[u] = radius * np.cos(angles)
        points[v] = radius * np.sin(angles)
        return points

    def show_weights(self, control_point: str, colormap: str = "inferno") -> FloatArray:
        """One control point's skinning weights as a heat map on the neutral face.

        Args:
            control_point: its name.
            colormap: a matplotlib colour map (0 -> first colour, 1 -> last).

        Returns:
            (U,) the weights drawn.

        Raises:
            InvalidChoiceError: unknown control point.
        """
        from ..errors import require_choice

        names = [p.name for p in self.spec.control_points]
        require_choice("control point", control_point, tuple(names))
        weights = self.spec.weights[:, names.index(control_point)]
        self._clear(*FACE_VIEWS)
        self.root["weights"].set_object(
            _morph_mesh(self.spec.neutral, self.spec.faces, self._material(vertexColors=True),
                        colours=colour_map(weights, 1.0, colormap))
        )  # fmt: skip
        self.frame_camera(1.0)
        return weights

    def show_blendshape(self, name: str, vmax_mm: float | None = None) -> FloatArray:
        """A blendshape at weight 1: the rig's target (left) and the robot's reach (right).

        The reached face is coloured by each vertex's distance to the target (viridis, 0 to
        ``vmax_mm``); the target face in skin colour.

        Args:
            name: an ARKit name the spec carries (any accepted spelling).
            vmax_mm: the error at the top of the colour map [mm]; default: this shape's maximum.

        Returns:
            (U,) per-vertex error [mm].

        Raises:
            InvalidChoiceError: the spec has no such blendshape.
        """
        from ..arkit import canonical_name
        from ..errors import require_choice

        canonical = canonical_name(name)
        require_choice("blendshape", canonical, self.spec.blendshape_names)
        b = self.spec.blendshape_names.index(canonical)
        target = self.spec.neutral + self.spec.target_blendshapes[b]
        reached = self.spec.neutral + self.spec.blendshapes[b]
        error_mm = np.linalg.norm(reached - target, axis=1) * 1e3
        top = float(vmax_mm) if vmax_mm else max(float(error_mm.max()), 1e-3)
        self._clear(*FACE_VIEWS)
        shift = self.width_m * (1.0 + SIDE_GAP) / 2.0
        node = self.root["blendshape"]
        node["target"].set_object(
            _morph_mesh(target, self.spec.faces, self._material(color=SKIN_COLOUR))
        )
        # the subject's left is the viewer's right: the target goes to the subject's right
        node["target"].set_transform(self._beside(-shift))
        node["reached"].set_object(
            _morph_mesh(reached, self.spec.faces, self._material(vertexColors=True),
                        colours=colour_map(error_mm, top))
        )  # fmt: skip
        node["reached"].set_transform(self._beside(shift))
        self.frame_camera(2.0 + SIDE_GAP)
        return error_mm

    # -- playback -----------------------------------------------------------------------------
    def animate(
        self,
        coefficients: CoefficientSequence | FloatArray | None,
        *,
        side_by_side: bool = True,
        dynamics: bool = True,
        clip: bool = False,
        strict: bool = False,
        max_frames: int = MAX_ANIMATION_FRAMES,
        playback: SimulatedPlayback | None = None,
        source: str = "the coefficients",
    ) -> int:
        """Play a coefficient sequence on the simulated robot (IK + servo simulator).

        Args:
            coefficients: a :class:`facekit.coefficients.CoefficientSequence` or (T, 51)
                array at the spec's control rate (ignored when ``playback`` is given).
            side_by_side: the rig's target face beside the robot's (target on the viewer's
                left).
            dynamics: simulate servo dynamics.
            clip: clip every out-of-range coefficient (the value rule's ``--clip``).
            strict: refuse any coefficient outside [0, 1] (``--strict``).
            max_frames: frames the page holds at most (longer playbacks are subsampled).
            playback: an already simulated :class:`facekit.viz.playback.SimulatedPlayback`.
            source: where the coefficients came from, for error messages.

        Returns:
            The number of animation frames in the scene.

        Raises:
            SafetyError: coefficients the value rule refuses.
            RuntimeLayerError: a bad shape, or neither coefficients nor a playback.
        """
        from meshcat.animation import Animation, AnimationClip

        from .playback import simulate_playback

        if max_frames < 2:
            raise RuntimeLayerError(f"max_frames must be at least 2, got {max_frames}")
        if playback is None:
            if coefficients is None:
                raise RuntimeLayerError("animate needs coefficients or a simulated playback")
            playback = simulate_playback(
                self.spec, coefficients, dynamics=dynamics, clip=clip, strict=strict,
                source=source,
            )  # fmt: skip
        count = len(playback.time)
        step = max(1, int(np.ceil(count / max_frames)))
        rows = np.arange(0, count, step)
        fps = float(playback.rate_hz) / step if count > 1 else CONTROL_RATE_HZ
        self._clear(*FACE_VIEWS)
        shift = self.width_m * (1.0 + SIDE_GAP) / 2.0 if side_by_side else 0.0
        node = self.root["playback"]
        faces = {"robot": (playback.skin, shift)}
        if side_by_side:
            faces["target"] = (playback.target, -shift)  # the viewer's left
        animation = Animation(default_framerate=fps)
        last = len(rows) - 1
        for label, (frames, offset) in faces.items():
            node[label].set_object(
                _morph_mesh(self.spec.neutral, self.spec.faces,
                            self._material(color=SKIN_COLOUR, morphTargets=True),
                            morphs=playback.shown(frames, rows))  # turned with the head
            )  # fmt: skip
            node[label].set_transform(self._beside(offset))
            # One morph target per frame: frame k's weight rises 0 -> 1 -> 0 around key k.
            motion = AnimationClip(fps=fps)
            for k in range(len(rows)):
                track = f"morphTargetInfluences[{k}]"
                for frame, value in ((k - 1, 0.0), (k, 1.0), (k + 1, 0.0)):
                    if 0 <= frame <= last:
                        motion.set_property(frame, track, "number", value)
            animation.clips[node[label].path.append("<object>")] = motion
        self.vis.set_animation(animation, play=True, repetitions=1)
        self.frame_camera(2.0 + SIDE_GAP if side_by_side else 1.0)
        return len(rows)

    def attach_audio(self, path: str | os.PathLike[str]) -> Path:
        """Embed a speech file in the static page; its play, pause and seek drive the playback.

        Raises:
            SpeechError: the file is missing or not audio.
            ViewerError: the viewer draws into a live meshcat server (no page to embed into).
        """
        import mimetypes

        from ..speech.audio import audio_info

        file = audio_info(Path(path)).path
        if self.recorder is None:
            raise ViewerError("audio can only be embedded in the static page of an offline viewer")
        mime = mimetypes.guess_type(file.name)[0] or "audio/wav"
        self.recorder.audio = (file.read_bytes(), mime)
        return file

    # -- output -------------------------------------------------------------------------------
    def static_html(self) -> str:
        """The scene as a self-contained HTML page (meshcat's ``static_html``): no server."""
        if self.recorder is None:
            return str(self.vis.static_html())
        return self.recorder.get_scene()

    def save_html(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`static_html` atomically (:func:`facekit.atomic.atomic_write`)."""
        from ..atomic import atomic_write

        destination = Path(path)
        try:
            with atomic_write(destination) as stream:
                stream.write(self.static_html())
        except OSError as error:
            raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
        return destination

    def show(self, height: int = 480) -> Any:
        """The scene inline in a Jupyter notebook (an iframe holding the static page)."""
        from IPython.display import HTML

        source = html.escape(self.static_html(), quote=True)
        return HTML(
            f'<div style="height: {int(height)}px; width: 100%; resize: both; overflow: hidden">'
            f'<iframe srcdoc="{source}" style="width: 100%; height: 100%; border: none">'
            "</iframe></div>"
        )

    def open(self) -> Any:
        """Start meshcat's local server, replay the scene into it, open the browser.

        Returns:
            The live ``meshcat.Visualizer`` (keep it alive while you look).

        Raises:
            ViewerError: no web browser can be started.
        """
        import webbrowser

        import meshcat

        try:
            webbrowser.get()
        except webbrowser.Error:
            raise ViewerError(
                "no web browser found to open the viewer (set $BROWSER, or write a "
                "self-contained page instead: facekit view DESIGN --html FILE, or "
                "FaceViewer.save_html(FILE))"
            ) from None
        live = meshcat.Visualizer()
        if self.recorder is not None:
            self.recorder.replay(live.window)
        live.open()
        return live
