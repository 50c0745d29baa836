"""Offscreen rendering and MP4 playback: frames show the face, the video holds its audio, and
bad input or a failed render never leaves a half-written MP4 under the final name."""

from __future__ import annotations

import subprocess
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.errors import OutputError, RuntimeLayerError, SafetyError, SpeechError
from facekit.runtime.pipeline import foreign_channels
from facekit.viz import render as render_module
from facekit.viz.playback import frame_times, simulate_playback
from facekit.viz.render import (
    BACKGROUND_RGB,
    Rasteriser,
    build_camera,
    render_video,
    vertex_normals,
)

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def _jaw_sequence(frames: int = 20) -> CoefficientSequence:
    values = np.zeros((frames, 51))
    values[:, JAW] = np.linspace(0.0, 1.0, frames)
    return CoefficientSequence.from_rate(values, 25.0)


def _background_mask(image: np.ndarray) -> np.ndarray:
    background = np.round(np.asarray(BACKGROUND_RGB) * 255)
    return np.abs(image.astype(np.int64) - background).sum(axis=2) <= 3


def _wav(path, seconds: float = 1.0):  # type: ignore[no-untyped-def]
    import soundfile

    rate = 16000
    time = np.arange(int(seconds * rate)) / rate
    soundfile.write(str(path), (0.3 * np.sin(2 * np.pi * 220 * time)).astype(np.float32), rate)
    return path


def test_vertex_normals_of_a_plane_point_along_its_normal(tiny_spec):
    normals = vertex_normals(tiny_spec.neutral, tiny_spec.faces)
    assert np.allclose(np.abs(normals[:, 2]), 1.0)


def test_rasteriser_fills_the_frame_and_the_jaw_moves_lower_pixels(tiny_spec):
    camera = build_camera(tiny_spec.neutral, 128, 128)
    rasteriser = Rasteriser(tiny_spec.faces, camera)
    neutral = rasteriser.draw(tiny_spec.neutral)
    assert neutral.shape == (128, 128, 3) and neutral.dtype == np.uint8
    covered = ~_background_mask(neutral)
    assert covered.mean() > 0.7  # the 10 cm grid fills the frame but for the margin
    jaw = tiny_spec.blendshape_names.index("jawOpen")
    opened = rasteriser.draw(tiny_spec.neutral + tiny_spec.blendshapes[jaw])
    changed = np.abs(opened.astype(int) - neutral.astype(int)).sum(axis=2) > 6
    rows = np.nonzero(changed)[0]
    assert changed.sum() > 50
    assert rows.mean() > 64  # the jaw hangs below the middle of the image (y down)


def test_channels_the_robot_lacks_are_ignored_and_reported(tiny_spec):
    values = np.zeros((5, 51))
    values[:, BLENDSHAPE_NAMES.index("eyeBlinkLeft")] = 0.5
    assert foreign_channels(tiny_spec, values) == ("eyeBlinkLeft",)
    playback = simulate_playback(tiny_spec, values)
    assert playback.result.ignored_channels == ("eyeBlinkLeft",)
    assert "ignored eyeBlinkLeft" in playback.result.notes("speech.csv")[0]
    values[:] = 0.0
    values[:, JAW] = 1.0
    assert foreign_channels(tiny_spec, values) == ()


def test_simulate_playback_shapes_and_target(tiny_spec):
    playback = simulate_playback(tiny_spec, _jaw_sequence())
    assert playback.skin.shape == (20, 100, 3) and playback.target.shape == (20, 100, 3)
    assert playback.commands.shape == (20, 4)
    jaw = tiny_spec.blendshape_names.index("jawOpen")
    assert np.allclose(playback.target[-1], tiny_spec.target_blendshapes[jaw], atol=1e-6)
    assert playback.rate_hz == pytest.approx(25.0)
    assert np.abs(playback.skin[-1]).max() > 1e-3


def test_frame_times_cover_the_duration():
    assert frame_times(1.0, 25.0)[-1] == pytest.approx(1.0)
    assert len(frame_times(0.99, 25.0)) == 25
    with pytest.raises(RuntimeLayerError, match="fps"):
        frame_times(1.0, 0.0)
    with pytest.raises(RuntimeLayerError, match=r"\[1, 240\] frames/s, got 1000000000\.0"):
        frame_times(1.0, 1e9)


def _probe(path) -> str:  # type: ignore[no-untyped-def]
    import imageio_ffmpeg

    result = subprocess.run(
        [imageio_ffmpeg.get_ffmpeg_exe(), "-hide_banner", "-i", str(path)],
        capture_output=True, text=True, check=False,
    )  # fmt: skip
    return result.stderr


def test_render_video_writes_mp4_with_audio_and_frames_that_change(tmp_path, tiny_spec):
    import imageio_ffmpeg

    audio = _wav(tmp_path / "speech.wav", 0.8)
    report = render_video(
        tiny_spec, _jaw_sequence(), tmp_path / "out.mp4", audio=audio, size=64,
        side_by_side=True, progress=False,
    )  # fmt: skip
    assert report.path == tmp_path / "out.mp4" and report.frames == 20
    assert (report.width, report.height) == (128, 64)
    info = _probe(report.path)
    assert "Video: h264" in info and "Audio: aac" in info and "25 fps" in info
    reader = imageio_ffmpeg.read_frames(str(report.path))
    meta = next(reader)
    frames = [np.frombuffer(f, np.uint8).reshape(64, 128, 3) for f in reader]
    assert meta["size"] == (128, 64) and len(frames) == 20
    first, last = frames[0].astype(int), frames[-1].astype(int)
    assert np.abs(first - last).sum(axis=2).max() > 30  # the jaw moved
    assert not [p for p in tmp_path.iterdir() if p.name.startswith(".")]
    assert report.path.stat().st_mode & 0o044  # readable by others like any written file


def test_render_refuses_coefficients_beyond_the_band_without_writing(tmp_path, tiny_spec):
    values = np.zeros((10, 51))
    values[:, JAW] = 5.0  # the viewer and the renderer used to clip this silently
    with pytest.raises(SafetyError, match=r"jawOpen = 5\.0 at frame 0"):
        render_video(tiny_spec, CoefficientSequence.from_rate(values, 25.0),
                     tmp_path / "out.mp4", size=64, progress=False)  # fmt: skip
    assert list(tmp_path.iterdir()) == []
    values[:, JAW] = 1.2  # overshoot: clipped, said once
    report = render_video(tiny_spec, CoefficientSequence.from_rate(values, 25.0),
                          tmp_path / "out.mp4", size=64, progress=False)  # fmt: skip
    assert report.notes == (
        "the coefficients: clipped 10 value(s) outside [0, 1]; the worst, jawOpen = 1.2 at frame 0",
    )


def test_render_missing_audio_is_a_speech_error(tmp_path, tiny_spec):
    with pytest.raises(SpeechError, match="does not exist"):
        render_video(tiny_spec, _jaw_sequence(), tmp_path / "out.mp4",
                     audio=tmp_path / "nope.wav", progress=False)  # fmt: skip
    assert list(tmp_path.iterdir()) == []


def test_failed_render_leaves_no_partial_mp4(tmp_path, tiny_spec, monkeypatch):
    (tmp_path / "out.mp4").write_bytes(b"previous video")
    calls = {"n": 0}
    original = Rasteriser.draw_rgba

    def failing(self, vertices, colours=None):  # type: ignore[no-untyped-def]
        calls["n"] += 1
        if calls["n"] > 5:
            raise RuntimeLayerError("simulated failure mid-render")
        return original(self, vertices, colours)

    monkeypatch.setattr(Rasteriser, "draw_rgba", failing)
    with pytest.raises(RuntimeLayerError, match="mid-render"):
        render_video(tiny_spec, _jaw_sequence(), tmp_path / "out.mp4", size=64, progress=False)
    assert (tmp_path / "out.mp4").read_bytes() == b"previous video"  # untouched
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.mp4"]


def test_bad_output_folder_size_or_fps_is_refused_before_work(tmp_path, tiny_spec):
    frames = iter([np.zeros((64, 64, 4), np.uint8)] * 3)
    (tmp_path / "taken").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        render_module.encode_mp4(frames, tmp_path / "taken", (64, 64))
    for size in (70, 32, 100000):
        with pytest.raises(RuntimeLayerError, match=r"multiple of 16 px in \[64, 2160\]"):
            render_video(tiny_spec, _jaw_sequence(), tmp_path / "x.mp4", size=size, progress=False)
    for fps in (1e9, 1e-9, 0.5, 0.0, float("nan")):  # 1e-9 gave ffmpeg '-r 0'
        with pytest.raises(RuntimeLayerError, match=r"fps must be a number in \[1, 240\] frames/s"):
            render_video(tiny_spec, _jaw_sequence(), tmp_path / "x.mp4", fps=fps, progress=False)
    assert sorted(p.name for p in tmp_path.iterdir()) == ["taken"]


def test_cli_render(tmp_path, tiny_spec, capsys):
    from facekit.cli import main
    from facekit.spec import save_spec

    save_spec(tiny_spec, tmp_path / "robot")
    write_coefficients(tmp_path / "speech.csv", _jaw_sequence())
    audio = _wav(tmp_path / "speech.wav", 0.8)
    code = main(["render", str(tmp_path / "robot"), str(tmp_path / "speech.csv"), "--audio",
                 str(audio), "-o", str(tmp_path / "speech.mp4"), "--size", "64", "--quiet"])  # fmt: skip
    assert code == 0
    assert "wrote" in capsys.readouterr().out and (tmp_path / "speech.mp4").stat().st_size > 1000
    code = main(["render", str(tmp_path / "robot"), str(tmp_path / "speech.csv"), "--audio",
                 str(tmp_path / "gone.wav"), "-o", str(tmp_path / "b.mp4"), "--quiet"])  # fmt: skip
    assert code == 1 and "gone.wav does not exist" in capsys.readouterr().err
    assert not (tmp_path / "b.mp4").exists()


def test_side_by_side_labels_are_drawn(tiny_spec):
    from facekit.viz.render import playback_frames, text_bitmap

    label = text_bitmap("robot", 12)
    assert label.shape[2] == 4 and label[..., 3].max() > 0.9
    playback = simulate_playback(tiny_spec, _jaw_sequence(4))
    frames, count, (width, height) = playback_frames(tiny_spec, playback, size=128,
                                                      side_by_side=True)  # fmt: skip
    first = next(frames)
    assert (width, height) == (256, 128) and count == 4
    for left in (0, 128):  # "rig target" over the left face, "robot (simulated)" over the right
        corner = first[2:16, left + 2 : left + 60, :3]
        assert (corner.min(axis=2) > 200).sum() > 10


# --- the head turns the displayed face --------------------------------------------------------

DESIGN = Path(__file__).resolve().parents[1] / "designs" / "default"


@pytest.fixture(scope="module")
def design_spec():  # type: ignore[no-untyped-def]
    if not (DESIGN / "robot.yaml").exists():
        pytest.skip("designs/default not present")
    from facekit.spec import load_spec

    return load_spec(DESIGN)


def _yaw_sequence(degrees: float, frames: int = 10) -> CoefficientSequence:
    head = np.zeros((frames, 3))
    head[:, 0] = np.radians(np.linspace(0.0, degrees, frames))
    return CoefficientSequence.from_rate(np.zeros((frames, 51)), 25.0, head_pose=head)


def _face_column(image: np.ndarray) -> float:
    return float(np.nonzero(~_background_mask(image[..., :3]))[1].mean())


@pytest.mark.parametrize("degrees", [12.0, -12.0])
def test_a_head_yaw_turns_the_rendered_face(design_spec, degrees):  # type: ignore[no-untyped-def]
    from facekit.kinematics import exp_so3
    from facekit.viz.render import playback_frames

    playback = simulate_playback(design_spec, _yaw_sequence(degrees), dynamics=False)
    assert playback.head_rotation is not None
    # the neck's reached rotation is the commanded yaw, about the spec's y axis
    np.testing.assert_allclose(playback.head_rotation[-1], [0, np.radians(degrees), 0], atol=1e-9)
    nose = int(np.argmax(design_spec.neutral[:, 2]))  # the most forward vertex
    shown = playback.shown(playback.skin, -1)
    about = design_spec.neutral[nose] - design_spec.head_pivot
    expected = exp_so3(np.array([0.0, np.radians(degrees), 0.0])) @ about - about
    np.testing.assert_allclose(shown[nose], expected + playback.skin[-1, nose], atol=1e-6)
    # yaw toward the subject's left (+x) moves the nose tip to +x by |r| sin(yaw), 3 cm here
    assert np.sign(shown[nose, 0]) == np.sign(degrees)
    assert abs(shown[nose, 0]) == pytest.approx(
        np.hypot(about[0], about[2]) * np.sin(np.radians(abs(degrees))), rel=0.02
    )
    assert np.allclose(playback.shown(playback.skin, 0), playback.skin[0])  # no turn yet
    frames, _, _ = playback_frames(design_spec, playback, fps=25.0, size=128)
    images = [image.copy() for image in frames]  # the rasteriser reuses its buffer
    # the subject's left is the image's right: the face moves right for a positive yaw
    shift = _face_column(images[-1]) - _face_column(images[0])
    assert np.sign(shift) == np.sign(degrees) and abs(shift) > 1.0  # the silhouette: ~1.7 px


def test_without_neck_motion_the_render_is_the_skin_bit_for_bit(design_spec):  # type: ignore[no-untyped-def]
    from facekit.viz.render import playback_frames

    values = np.zeros((6, 51))
    values[:, JAW] = np.linspace(0.0, 0.8, 6)
    playback = simulate_playback(design_spec, values, dynamics=False)
    assert playback.head_rotation is None
    np.testing.assert_array_equal(playback.shown(playback.skin, slice(None)), playback.skin)
    neutral = design_spec.neutral
    reach = [neutral + f.min(axis=0) for f in (playback.target, playback.skin)]
    reach += [neutral + f.max(axis=0) for f in (playback.target, playback.skin)]
    from facekit.viz.framing import face_basis

    camera = build_camera(np.concatenate([neutral, *reach]), 96, 96, basis=face_basis(design_spec))
    rasteriser = Rasteriser(design_spec.faces, camera)
    frames, _, _ = playback_frames(design_spec, playback, fps=25.0, size=96)
    for k, image in enumerate(frames):
        np.testing.assert_array_equal(image, rasteriser.draw_rgba(neutral + playback.skin[k]))


def test_turn_head_rotates_about_the_pivot_and_keeps_still_frames(tiny_spec):
    from facekit.viz.playback import head_rotations, turn_head

    commands = np.zeros((3, 4))
    commands[1, 3] = 0.5  # neck.yaw: 15 deg
    rotation = head_rotations(tiny_spec, commands)
    assert rotation is not None
    np.testing.assert_allclose(rotation[1], [0, np.radians(15.0), 0])
    assert head_rotations(tiny_spec, np.zeros((3, 4))) is None
    displacement = np.zeros((3, 100, 3), np.float32)
    displacement[:, :, 1] = 0.001
    pivot = np.array([0.0, 0.0, -0.1])
    turned = turn_head(displacement, rotation, tiny_spec.neutral, pivot)
    np.testing.assert_array_equal(turned[0], displacement[0])  # no rotation: bit for bit
    moved = tiny_spec.neutral + turned[1].astype(np.float64) - pivot
    before = tiny_spec.neutral + displacement[1].astype(np.float64) - pivot
    np.testing.assert_allclose(
        np.linalg.norm(moved, axis=1), np.linalg.norm(before, axis=1), atol=1e-6
    )  # fmt: skip  (a rigid turn about the pivot)
    assert np.all(moved[:, 0] - before[:, 0] > 0)  # the plane in front of the pivot turns to +x


def _nan_wav(path: Path, seconds: float = 3.0, nan_at: float = 2.5) -> Path:
    """A float WAV whose samples turn NaN ``nan_at`` seconds in (its header is valid)."""
    import soundfile

    rate = 16000
    samples = (0.3 * np.sin(np.arange(int(seconds * rate)) / 10.0)).astype(np.float32)
    samples[int(nan_at * rate) : int(nan_at * rate) + 100] = np.nan
    soundfile.write(str(path), samples, rate, subtype="FLOAT")
    return path


def test_audio_with_nan_samples_is_refused_before_rendering(tmp_path, tiny_spec, capsys):
    """A NaN WAV printed ffmpeg's AAC error, then 'wrote ... with audio' with rc 0 (the
    header check passed); now the samples are checked before any work, as animate does."""
    from facekit.cli import main
    from facekit.spec import save_spec

    audio = _nan_wav(tmp_path / "wnan.wav")
    with pytest.raises(SpeechError, match=r"wnan\.wav has NaN or infinite samples"):
        render_video(tiny_spec, _jaw_sequence(), tmp_path / "out.mp4", audio=audio, size=64,
                     progress=False)  # fmt: skip
    save_spec(tiny_spec, tmp_path / "robot")
    write_coefficients(tmp_path / "two.csv", _jaw_sequence())
    code = main(["render", str(tmp_path / "robot"), str(tmp_path / "two.csv"), "-o",
                 str(tmp_path / "r7.mp4"), "--size", "64", "--audio", str(audio), "--quiet"])  # fmt: skip
    out = capsys.readouterr()
    assert code == 1 and "wnan.wav has NaN or infinite samples" in out.err
    assert "wrote" not in out.out and "aac" not in out.err
    assert sorted(p.name for p in tmp_path.iterdir()) == ["robot", "two.csv", "wnan.wav"]


def test_a_failed_audio_mux_is_an_error_not_a_success(tmp_path, tiny_spec, monkeypatch):
    """Whatever ffmpeg refuses in the audio (here NaN samples past the sample check), the
    render fails with ffmpeg's reason and leaves nothing: no video without sound."""
    audio = _nan_wav(tmp_path / "wnan.wav")
    monkeypatch.setattr(render_module, "_check_audio", lambda path: Path(path))
    (tmp_path / "out.mp4").write_bytes(b"previous video")
    with pytest.raises(OutputError, match=r"ffmpeg could not add the audio .*wnan\.wav to the "
                       r"video \(.*NaN.*\); nothing was written"):  # fmt: skip
        render_video(tiny_spec, _jaw_sequence(), tmp_path / "out.mp4", audio=audio, size=64,
                     progress=False)  # fmt: skip
    assert (tmp_path / "out.mp4").read_bytes() == b"previous video"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out.mp4", "wnan.wav"]


def test_cli_render_refuses_an_fps_ffmpeg_cannot_take(tmp_path, tiny_spec, capsys):
    """``--fps 1e-9`` passed the (0, 240] check and ffmpeg got '-r 0' (its multi-line dump)."""
    from facekit.cli import main
    from facekit.spec import save_spec

    save_spec(tiny_spec, tmp_path / "robot")
    write_coefficients(tmp_path / "two.csv", _jaw_sequence())
    code = main(["render", str(tmp_path / "robot"), str(tmp_path / "two.csv"), "-o",
                 str(tmp_path / "r.mp4"), "--size", "64", "--fps", "1e-9", "--quiet"])  # fmt: skip
    err = capsys.readouterr().err
    assert code == 1 and "fps must be a number in [1, 240] frames/s, got 1e-09" in err
    assert "ffmpeg" not in err.lower() and not (tmp_path / "r.mp4").exists()


def test_frame_times_take_the_renders_one_fps_range():
    """MIN_FPS lived in render.py and frame_times checked (0, MAX_FPS] itself: 0.5 fps passed
    it. One home now (playback.check_fps), the same range and message everywhere."""
    from facekit.viz.playback import MAX_FPS, MIN_FPS, check_fps

    assert (MIN_FPS, MAX_FPS) == (1.0, 240.0)
    for fps in (0.5, 1e-9, 240.5, float("inf"), True):
        with pytest.raises(RuntimeLayerError, match=r"fps must be a number in \[1, 240\] frames/s"):
            frame_times(1.0, fps)
    assert check_fps(1) == 1.0 and len(frame_times(2.0, MIN_FPS)) == 3


def test_a_failed_mux_names_ffmpegs_first_error_line(tmp_path, monkeypatch):
    """The docstring said 'its last error line', the code took the first: the first is the
    cause (the last is usually 'Conversion failed!'); both now say first."""
    stderr = (
        "[aac @ 0x5] Input contains (near) NaN/+-Inf\nError submitting frame\nConversion failed!\n"
    )

    def failed(command, **kwargs):
        return subprocess.CompletedProcess(command, 1, "", stderr)

    monkeypatch.setattr(subprocess, "run", failed)
    audio = tmp_path / "a.wav"
    with pytest.raises(
        OutputError, match=r"\(\[aac @ 0x5\] Input contains \(near\) NaN/\+-Inf\)"
    ) as info:
        render_module._mux_audio(tmp_path / "v.mp4", audio, tmp_path / "o.mp4", tmp_path / "x.mp4")
    assert "Conversion failed" not in str(info.value)
    assert "first error line" in (render_module._mux_audio.__doc__ or "")
