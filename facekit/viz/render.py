"""Offscreen software rendering of the robot face, and MP4 playback muxed with the speech audio.

No display and no GPU: a numpy z-buffer rasteriser (orthographic front view, Gouraud-shaded
Lambert lighting) draws each frame; imageio-ffmpeg's bundled ffmpeg encodes H.264 and muxes the
audio (AAC). The MP4 is written under a temporary name beside the destination and renamed onto
it only when ffmpeg has finished, so an interrupted or failed render never leaves a
half-written file under the final name.

The camera looks at the face from its front whatever the rig's frame (the spec's ``up`` and
``forward``, :mod:`facekit.viz.framing`): the subject's left appears on the image's right. In
facekit's own frame (+Y up, +Z out of the face, +X the subject's left) no turn is applied.
"""

from __future__ import annotations

import os
import time as clock
from collections.abc import Callable, Iterator
from pathlib import Path
from typing import Any, NamedTuple

import numpy as np
from numpy.typing import NDArray

from ..atomic import atomic_path
from ..coefficients import CoefficientSequence
from ..errors import OutputError, RuntimeLayerError
from ..spec.model import RobotSpec
from .framing import face_basis, to_view
from .playback import (
    SimulatedPlayback,
    check_fps,
    frame_times,
    shown_extremes,
    simulate_playback,
)

FloatArray = NDArray[np.float64]

#: Video frame rate [Hz] (the paper's control rate: one frame per control tick).
VIDEO_FPS = 25.0

#: Default image size [px] of one face; even, and a multiple of 16 for H.264 macro blocks.
DEFAULT_SIZE = 512

#: Image sizes [px] a render accepts (the largest, 4K video's height: a frame's z-buffer and
#: RGBA image stay below ~100 MB).
SIZE_RANGE_PX = (64, 2160)

#: Skin albedo (linear RGB 0..1), the colour seen through the mouth, and the background.
SKIN_RGB = (0.86, 0.70, 0.60)
CAVITY_RGB = (0.22, 0.05, 0.06)
BACKGROUND_RGB = (0.13, 0.14, 0.17)

#: Light direction towards the light (camera space, +Z towards the viewer) and its weights.
LIGHT_DIRECTION = (-0.35, 0.45, 0.82)
AMBIENT = 0.28
DIFFUSE = 0.72


class Camera(NamedTuple):
    """An orthographic camera in front of the face (:mod:`facekit.viz.framing`).

    View coordinates are ``vertices @ basis``: x the subject's left (the image's right), y the
    face's up, z towards the viewer; image x = (view x - centre x) * scale, image y flipped.

    Attributes:
        centre: (2,) metres, the view (x, y) at the image centre.
        scale: pixels per metre.
        width: image width [px].
        height: image height [px].
        basis: (3, 3) the face's left, up, forward in rig coordinates
            (:func:`facekit.viz.framing.face_basis`), or None for facekit's own frame.
    """

    centre: FloatArray
    scale: float
    width: int
    height: int
    basis: FloatArray | None = None

    def view(self, vertices: NDArray[np.floating]) -> FloatArray:
        """(U, 3) rig metres -> (U, 3) view coordinates [m]."""
        return to_view(vertices, self.basis)

    def project_view(self, points: NDArray[np.floating]) -> FloatArray:
        """(U, 3) view coordinates -> (U, 2) pixel coordinates (x right, y down)."""
        x = (points[:, 0] - self.centre[0]) * self.scale + self.width / 2.0
        y = self.height / 2.0 - (points[:, 1] - self.centre[1]) * self.scale
        return np.column_stack([x, y])

    def project(self, vertices: NDArray[np.floating]) -> FloatArray:
        """(U, 3) rig metres -> (U, 2) pixel coordinates (x right, y down)."""
        return self.project_view(self.view(vertices))


def build_camera(
    vertices: NDArray[np.floating], width: int = DEFAULT_SIZE, height: int = DEFAULT_SIZE,
    margin: float = 0.06, basis: FloatArray | None = None,
) -> Camera:  # fmt: skip
    """A camera that frames ``vertices`` (U, 3) rig metres, seen from the face's front
    (``basis``, :func:`facekit.viz.framing.face_basis`), with a relative ``margin`` on each
    side."""
    if width < 16 or height < 16:
        raise OutputError(f"image size must be at least 16x16 px, got {width}x{height}")
    points = to_view(vertices, basis)
    low, high = points[:, :2].min(axis=0), points[:, :2].max(axis=0)
    extent = np.maximum(high - low, 1e-6)
    scale = float(min(width / extent[0], height / extent[1]) * (1.0 - 2.0 * margin))
    return Camera((low + high) / 2.0, scale, int(width), int(height), basis)


def vertex_normals(vertices: NDArray[np.floating], faces: NDArray[np.int64]) -> FloatArray:
    """(U, 3) unit area-weighted vertex normals of a triangle mesh."""
    points = np.asarray(vertices, dtype=np.float64)
    corners = points[faces]
    face_normals = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])
    flat = faces.ravel()
    normals = np.column_stack(
        [np.bincount(flat, np.repeat(face_normals[:, k], 3), minlength=len(points)) for k in range(3)]
    )  # fmt: skip
    length = np.linalg.norm(normals, axis=1, keepdims=True)
    return normals / np.maximum(length, 1e-20)


def _silhouette_path(xy: FloatArray) -> Any:
    """The convex hull of projected points as a closed matplotlib path (display coordinates)."""
    from matplotlib.path import Path as MplPath
    from scipy.spatial import ConvexHull

    hull = xy[ConvexHull(xy).vertices]
    return MplPath(np.vstack([hull, hull[:1]]), closed=True)


class Rasteriser:
    """Draws one mesh topology at one image size: Gouraud-shaded triangles in depth order.

    Matplotlib's Agg renderer (C++, no display) fills the triangles that face the viewer, far
    to near (painter's algorithm on each triangle's mean depth; seen from the front the face is
    nearly a height field, so this matches a z-buffer). Behind them the head's silhouette in the
    first frame drawn is filled with the cavity colour, which shows through the mouth and eye
    openings.

    Args:
        faces: (F, 3) triangles.
        camera: the view.
    """

    def __init__(self, faces: NDArray[np.int64], camera: Camera) -> None:
        from matplotlib.backends.backend_agg import RendererAgg
        from matplotlib.transforms import IdentityTransform

        self.faces = np.ascontiguousarray(faces, dtype=np.int64)
        self.camera = camera
        light = np.asarray(LIGHT_DIRECTION, dtype=np.float64)
        self.light = light / np.linalg.norm(light)
        self.skin = np.asarray(SKIN_RGB, dtype=np.float64)
        self.cavity = np.asarray(CAVITY_RGB, dtype=np.float64)
        self.background = np.asarray(BACKGROUND_RGB, dtype=np.float64)
        self._renderer = RendererAgg(camera.width, camera.height, 72)
        self._identity = IdentityTransform()
        from matplotlib.path import Path as MplPath

        w, h = camera.width, camera.height
        self._frame = MplPath([(0, 0), (w, 0), (w, h), (0, h), (0, 0)], closed=True)
        self._silhouette: Any = None

    def draw(
        self, vertices: NDArray[np.floating], colours: NDArray[np.floating] | None = None
    ) -> NDArray[np.uint8]:
        """Render one frame.

        Args:
            vertices: (U, 3) rig metres.
            colours: optional (U, 3) per-vertex albedo 0..1 (default: skin).

        Returns:
            (height, width, 3) uint8 sRGB image (a copy).
        """
        return self.draw_rgba(vertices, colours)[..., :3].copy()

    def draw_rgba(
        self, vertices: NDArray[np.floating], colours: NDArray[np.floating] | None = None
    ) -> NDArray[np.uint8]:
        """Render one frame into the renderer's own opaque RGBA buffer (valid until the next call).

        Returns:
            (height, width, 4) uint8, alpha 255 everywhere.
        """
        camera = self.camera
        points = camera.view(vertices)  # shading, culling and depth in view coordinates
        faces = self.faces
        xy = camera.project_view(points)
        xy[:, 1] = camera.height - xy[:, 1]  # Agg's y axis points up
        corners = points[faces]
        facing = np.cross(corners[:, 1] - corners[:, 0], corners[:, 2] - corners[:, 0])[:, 2]
        front = np.flatnonzero(facing > 0)
        order = front[np.argsort(corners[front, :, 2].sum(axis=1), kind="stable")]
        normals = vertex_normals(points, faces)
        intensity = AMBIENT + DIFFUSE * np.clip(normals @ self.light, 0.0, 1.0)
        albedo = self.skin if colours is None else np.asarray(colours, dtype=np.float64)
        lit = np.ones((len(points), 4))
        lit[:, :3] = np.clip(albedo * intensity[:, None], 0.0, 1.0)
        renderer = self._renderer
        gc = renderer.new_gc()
        gc.set_antialiased(False)
        renderer.draw_path(gc, self._frame, self._identity, tuple(self.background))
        if self._silhouette is None:
            self._silhouette = _silhouette_path(xy)
        gc.set_antialiased(True)
        renderer.draw_path(gc, self._silhouette, self._identity, tuple(self.cavity))
        renderer.draw_gouraud_triangles(gc, xy[faces[order]], lit[faces[order]], self._identity)
        gc.restore()
        return np.asarray(renderer.buffer_rgba())


def text_bitmap(text: str, height_px: int) -> NDArray[np.float32]:
    """White text on transparent: (h, w, 4) float32 RGBA 0..1, about ``height_px`` tall."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    dpi = 100.0
    figure = Figure(figsize=(height_px * 0.62 * len(text) / dpi, height_px * 1.5 / dpi), dpi=dpi)
    figure.patch.set_alpha(0.0)
    figure.text(0.0, 0.22, text, fontsize=height_px * 72.0 / dpi, color="white")
    canvas = FigureCanvasAgg(figure)
    canvas.draw()
    return np.asarray(canvas.buffer_rgba(), dtype=np.float32) / 255.0


def _overlay(image: NDArray[np.uint8], bitmap: NDArray[np.float32], left: int, top: int) -> None:
    """Alpha-blend ``bitmap`` (h, w, 4) onto RGBA ``image`` in place at (left, top), clipped."""
    height = min(bitmap.shape[0], image.shape[0] - top)
    width = min(bitmap.shape[1], image.shape[1] - left)
    if height <= 0 or width <= 0:
        return
    region = image[top : top + height, left : left + width, :3]
    alpha = bitmap[:height, :width, 3:4]
    region[:] = (region * (1.0 - alpha) + bitmap[:height, :width, :3] * 255.0 * alpha + 0.5).astype(
        np.uint8
    )


class RenderReport(NamedTuple):
    """What :func:`render_video` wrote.

    Attributes:
        path: the MP4.
        frames: video frames.
        fps: frame rate [Hz].
        width: video width [px].
        height: video height [px].
        audio: the muxed audio file, or None.
        seconds_simulate: wall time of IK and simulation [s].
        seconds_render: wall time of rasterising and encoding [s].
        notes: what the value rule clipped and which channels the robot ignored, one line
            each (see :meth:`facekit.runtime.pipeline.SimulationResult.notes`).
    """

    path: Path
    frames: int
    fps: float
    width: int
    height: int
    audio: Path | None
    seconds_simulate: float
    seconds_render: float
    notes: tuple[str, ...] = ()


def _check_audio(audio: str | os.PathLike[str] | None) -> Path | None:
    """The audio file to mux, checked before any work: header and every sample
    (:func:`facekit.speech.audio.check_audio_file`; SpeechError naming a missing, unreadable
    or NaN/inf file)."""
    if audio is None:
        return None
    from ..speech.audio import check_audio_file

    return check_audio_file(Path(audio)).path


def _mux_audio(video: Path, audio: Path, out: Path, destination: Path) -> None:
    """Copy the H.264 stream of ``video`` into ``out`` with ``audio`` encoded as AAC.

    ffmpeg runs as a child whose exit status and messages are read here (imageio-ffmpeg's
    writer reports neither: a failed audio encode left a video without sound behind a
    success message).

    Raises:
        OutputError: ffmpeg failed; the message has its first error line (the cause, e.g.
            "Input contains (near) NaN/+-Inf"; the lines after it are consequences such as
            "Conversion failed!").
    """
    import subprocess

    import imageio_ffmpeg

    command = [
        imageio_ffmpeg.get_ffmpeg_exe(), "-y", "-v", "error", "-nostdin", "-i", str(video),
        "-i", str(audio), "-map", "0:v:0", "-map", "1:a:0", "-c:v", "copy", "-c:a", "aac",
        "-f", "mp4", "-movflags", "+faststart", str(out),
    ]  # fmt: skip
    try:
        done = subprocess.run(command, capture_output=True, text=True, errors="replace")
    except OSError as error:
        raise OutputError(f"{destination}: cannot run ffmpeg to add the audio ({error})") from None
    if done.returncode != 0:
        lines = [line.strip() for line in done.stderr.splitlines() if line.strip()]
        reason = lines[0] if lines else f"exit status {done.returncode}"  # the cause
        raise OutputError(
            f"{destination}: ffmpeg could not add the audio {audio} to the video ({reason}); "
            "nothing was written"
        )


def encode_mp4(
    frames: Iterator[NDArray[np.uint8]],
    path: str | os.PathLike[str],
    size: tuple[int, int],
    fps: float = VIDEO_FPS,
    audio: str | os.PathLike[str] | None = None,
) -> Path:
    """Encode RGB frames (and optionally audio) to an MP4, atomically
    (:func:`facekit.atomic.atomic_path`).

    Args:
        frames: (height, width, 4) uint8 RGBA images (alpha ignored).
        path: destination MP4.
        size: (width, height) [px].
        fps: frame rate [Hz].
        audio: optional audio file muxed in as AAC.

    Raises:
        OutputError: the folder cannot be written or ffmpeg fails (writing the frames or
            adding the audio); nothing is left under ``path``.
        SpeechError: the audio file is missing, unreadable or has NaN or infinite samples.
    """
    return _encode_mp4(frames, path, size, fps, _check_audio(audio))


def _encode_mp4(
    frames: Iterator[NDArray[np.uint8]],
    path: str | os.PathLike[str],
    size: tuple[int, int],
    fps: float,
    audio_path: Path | None,
) -> Path:
    """:func:`encode_mp4` with its audio already checked (:func:`_check_audio`)."""
    import imageio_ffmpeg

    destination = Path(path)
    output = ["-f", "mp4", "-movflags", "+faststart", "-preset", "veryfast"]
    with atomic_path(destination, suffix=".mp4") as temporary:
        # with audio, the frames go to a second temporary file and the audio is added after
        video = temporary if audio_path is None else temporary.with_suffix(".video.mp4")
        try:
            writer = imageio_ffmpeg.write_frames(
                str(video), size, pix_fmt_in="rgba", fps=fps, codec="libx264", quality=None,
                bitrate=None, macro_block_size=16, ffmpeg_log_level="error", output_params=output,
            )  # fmt: skip
            try:
                writer.send(None)
                for frame in frames:
                    writer.send(np.ascontiguousarray(frame))
                writer.close()
            except (OSError, RuntimeError) as error:
                writer.close()
                # imageio-ffmpeg appends its command line and an empty stderr section
                reason = (str(error).strip().splitlines() or [type(error).__name__])[0]
                raise OutputError(
                    f"{destination}: ffmpeg could not write the video ({reason})"
                ) from None
            except BaseException:
                writer.close()
                raise
            if audio_path is not None:
                _mux_audio(video, audio_path, temporary, destination)
        finally:
            if video != temporary:
                video.unlink(missing_ok=True)
    return destination


def playback_frames(
    spec: RobotSpec,
    playback: SimulatedPlayback,
    *,
    fps: float = VIDEO_FPS,
    size: int = DEFAULT_SIZE,
    side_by_side: bool = False,
    progress: Callable[[int], None] | None = None,
) -> tuple[Iterator[NDArray[np.uint8]], int, tuple[int, int]]:
    """The video frames of a simulated playback, generated lazily.

    Args:
        spec: the robot.
        playback: from :func:`facekit.viz.playback.simulate_playback`.
        fps: video frame rate [Hz]; frames are interpolated linearly in time.
        size: height (and width of each face) [px].
        side_by_side: the rig's target face on the left, the robot on the right.
        progress: called with 1 after each frame.

    Returns:
        (frames, frame count, (width, height)).
    """
    neutral = spec.neutral
    reach = []
    for frames in (playback.target, playback.skin):
        low, high = shown_extremes(playback, frames)
        reach += [neutral + low, neutral + high]
    camera = build_camera(np.concatenate([neutral, *reach]), size, size, basis=face_basis(spec))
    rasteriser = Rasteriser(spec.faces, camera)
    times = frame_times(float(playback.time[-1]), fps)
    position = np.interp(times, playback.time, np.arange(len(playback.time), dtype=np.float64))
    width = size * (2 if side_by_side else 1)
    target_label = text_bitmap("rig target", max(size // 28, 8))
    robot_label = text_bitmap("robot (simulated)", max(size // 28, 8))

    def generate() -> Iterator[NDArray[np.uint8]]:
        for where in position:
            lower = int(np.floor(where))
            upper = min(lower + 1, len(playback.time) - 1)
            fraction = np.float32(where - lower)

            def blend(frames: NDArray[np.float32], lower: int = lower, upper: int = upper,
                      fraction: np.float32 = fraction) -> NDArray[np.float32]:  # fmt: skip
                pair = playback.shown(frames, np.array([lower, upper]))  # turned with the head
                return pair[0] * (1 - fraction) + pair[1] * fraction

            if side_by_side:
                target = rasteriser.draw_rgba(neutral + blend(playback.target)).copy()
                robot = np.concatenate(
                    [target, rasteriser.draw_rgba(neutral + blend(playback.skin))], axis=1
                )
                for label, left in ((target_label, 0), (robot_label, size)):
                    _overlay(robot, label, left + size // 32, size // 32)
            else:
                robot = rasteriser.draw_rgba(neutral + blend(playback.skin))
            if progress is not None:
                progress(1)
            yield robot

    return generate(), len(times), (width, size)


def check_video_format(size: int, fps: float) -> None:
    """Refuse an image size or frame rate a render cannot produce (before any work).

    Raises:
        RuntimeLayerError: ``size`` is not a multiple of 16 in :data:`SIZE_RANGE_PX`, or
            ``fps`` is not a render's frame rate (:func:`facekit.viz.playback.check_fps`).
    """
    low, high = SIZE_RANGE_PX
    if not (isinstance(size, int) and size % 16 == 0 and low <= size <= high):
        raise RuntimeLayerError(
            f"size must be a multiple of 16 px in [{low}, {high}] (the image height), got {size!r}"
        )
    check_fps(fps)


def render_video(
    spec: RobotSpec,
    coefficients: CoefficientSequence | FloatArray,
    path: str | os.PathLike[str],
    *,
    audio: str | os.PathLike[str] | None = None,
    fps: float = VIDEO_FPS,
    size: int = DEFAULT_SIZE,
    side_by_side: bool = False,
    dynamics: bool = True,
    clip: bool = False,
    strict: bool = False,
    progress: bool = True,
    source: str = "the coefficients",
    playback: SimulatedPlayback | None = None,
) -> RenderReport:
    """Render the robot face driven by coefficients to an MP4 with the audio.

    Args:
        spec: the robot.
        coefficients: a :class:`facekit.coefficients.CoefficientSequence` or (T, 51) array at
            the spec's control rate.
        path: destination MP4 (written atomically).
        audio: optional speech file muxed in.
        fps: video frame rate [Hz], in [1, 240] (:func:`facekit.viz.playback.check_fps`).
        size: image height (and width per face) [px], a multiple of 16 in
            :data:`SIZE_RANGE_PX`.
        side_by_side: also draw the rig's target face (left).
        dynamics: simulate servo dynamics.
        clip: clip every out-of-range coefficient (the value rule's ``--clip``).
        strict: refuse any coefficient outside [0, 1] (``--strict``).
        progress: show a tqdm progress bar on stderr.
        source: the coefficients' origin, for error messages.
        playback: an already simulated playback of ``coefficients`` (skips the simulation).

    Raises:
        RuntimeLayerError: a bad size or frame rate, or a single frame.
        SafetyError: coefficients the value rule refuses.
        SpeechError: missing or unreadable audio, or audio with NaN or infinite samples
            (checked before any work).
        OutputError: the MP4 cannot be written (or ffmpeg cannot add the audio).
    """
    from tqdm import tqdm

    check_video_format(size, fps)
    audio_path = _check_audio(audio)  # decoded once, before any work
    started = clock.perf_counter()
    if playback is None:
        playback = simulate_playback(
            spec, coefficients, dynamics=dynamics, clip=clip, strict=strict, source=source
        )
    if len(playback.time) < 2:
        raise RuntimeLayerError(f"{source} has a single frame; a video needs at least two")
    simulated = clock.perf_counter()
    with tqdm(desc="render", unit="frame", disable=not progress, leave=False) as bar:
        frames, count, dimensions = playback_frames(
            spec, playback, fps=fps, size=size, side_by_side=side_by_side, progress=bar.update
        )
        bar.total = count
        written = _encode_mp4(frames, path, dimensions, fps, audio_path)
    finished = clock.perf_counter()
    return RenderReport(
        written, count, float(fps), dimensions[0], dimensions[1],
        None if audio is None else Path(audio), simulated - started, finished - simulated,
        tuple(playback.result.notes(source)),
    )  # fmt: skip
