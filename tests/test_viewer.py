"""The meshcat viewer: scene contents, the offline static page, notebook display, errors, and
the page opened in headless Chromium (skipped where no Chromium is installed)."""

from __future__ import annotations

import shutil
import subprocess
import webbrowser
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, write_coefficients
from facekit.errors import InvalidChoiceError, RuntimeLayerError, SpeechError, ViewerError
from facekit.viz.viewer import FaceViewer

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def _jaw_steps(frames_closed: int = 25, frames_open: int = 25) -> CoefficientSequence:
    values = np.zeros((frames_closed + frames_open, 51))
    values[frames_closed:, JAW] = 1.0
    return CoefficientSequence.from_rate(values, 25.0)


def _paths(viewer: FaceViewer) -> list[str]:
    assert viewer.recorder is not None
    return [c.path.lower() for c in viewer.recorder.commands if hasattr(c, "path")]


def test_static_page_is_self_contained(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    page = viewer.static_html()
    assert page.startswith("<!DOCTYPE html>") and "new MeshCat.Viewer" in page
    assert "fetch(" not in page.split("var viewer = new MeshCat.Viewer")[1]  # decoded in order
    assert 'src="http' not in page and "src='http" not in page
    assert "/meshcat/facekit/face" in _paths(viewer)


def test_recorder_replaces_and_deletes_like_the_server(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    before = len(viewer.recorder.commands)  # type: ignore[union-attr]
    viewer.show_regions()
    assert len(viewer.recorder.commands) == before  # type: ignore[union-attr]
    viewer.show_control_points()
    points = [p for p in _paths(viewer) if "/control_points/" in p]
    assert any(p.endswith("/jaw/translation_bounds") for p in points)
    assert any("/mouth_corner_left/rotation_bounds/" in p for p in points)
    viewer.show_blendshape("jawOpen")
    assert not [p for p in _paths(viewer) if "/control_points" in p or p.endswith("/face")]


def test_replay_sends_the_scene_in_order(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    viewer.animate(_jaw_steps(3, 3))

    class Window:
        def __init__(self) -> None:
            self.sent: list[str] = []

        def send(self, command) -> None:  # type: ignore[no-untyped-def]
            self.sent.append(type(command).__name__)

    window = Window()
    viewer.recorder.replay(window)  # type: ignore[union-attr]
    assert window.sent[-1] == "SetAnimation" and "SetObject" in window.sent


def test_blendshape_target_vs_reached_error(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    error = viewer.show_blendshape("JawOpen")  # Live Link spelling
    b = tiny_spec.blendshape_names.index("jawOpen")
    expected = np.linalg.norm(tiny_spec.blendshapes[b] - tiny_spec.target_blendshapes[b], axis=1)
    assert np.allclose(error, expected * 1e3)
    assert {"/meshcat/facekit/blendshape/target", "/meshcat/facekit/blendshape/reached"} <= set(
        _paths(viewer)
    )
    with pytest.raises(InvalidChoiceError, match="eyeBlinkLeft"):
        viewer.show_blendshape("eyeBlinkLeft")  # ARKit, but not in this spec
    with pytest.raises(InvalidChoiceError, match="unknown ARKit blendshape name 'smirk'"):
        viewer.show_blendshape("smirk")


def test_weights_heat_map(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    weights = viewer.show_weights("jaw")
    assert np.array_equal(weights, tiny_spec.weights[:, 1])
    with pytest.raises(InvalidChoiceError, match="mouth_corner_left"):
        viewer.show_weights("nose_tip")


def test_animation_frames_and_subsampling(tiny_spec):
    viewer = FaceViewer(tiny_spec)
    assert viewer.animate(_jaw_steps(10, 10)) == 20
    assert viewer.animate(_jaw_steps(50, 50), max_frames=30) == 25  # every 4th of 100
    assert len(viewer.static_html()) > 100_000
    assert {"/meshcat/facekit/playback/robot", "/meshcat/facekit/playback/target"} <= set(
        _paths(viewer)
    )
    assert viewer.animate(_jaw_steps(2, 2), side_by_side=False) == 4
    assert "/meshcat/facekit/playback/target" not in _paths(viewer)
    with pytest.raises(RuntimeLayerError, match="max_frames"):
        viewer.animate(_jaw_steps(), max_frames=1)


def test_animation_ignores_and_reports_channels_the_robot_lacks(tiny_spec):
    from facekit.viz.playback import simulate_playback

    values = np.zeros((5, 51))
    values[:, BLENDSHAPE_NAMES.index("mouthPucker")] = 0.7
    playback = simulate_playback(tiny_spec, values, source="hello.csv")
    assert playback.result.notes("hello.csv") == [
        "hello.csv: ignored mouthPucker (the robot was not designed for them)"
    ]
    assert FaceViewer(tiny_spec).animate(None, playback=playback) == 5
    with pytest.raises(RuntimeLayerError, match="coefficients or a simulated playback"):
        FaceViewer(tiny_spec).animate(None)


def test_audio_embedding(tiny_spec, tmp_path):
    import soundfile

    viewer = FaceViewer(tiny_spec)
    with pytest.raises(SpeechError, match="does not exist"):
        viewer.attach_audio(tmp_path / "missing.wav")
    soundfile.write(str(tmp_path / "s.wav"), np.zeros(1600, np.float32), 16000)
    viewer.attach_audio(tmp_path / "s.wav")
    viewer.animate(_jaw_steps(3, 3))
    page = viewer.static_html()
    assert 'id="facekit-audio"' in page and "data:audio/" in page


def test_notebook_display_and_save(tiny_spec, tmp_path):
    viewer = FaceViewer(tiny_spec)
    shown = viewer.show(height=300)
    assert "<iframe srcdoc=" in shown.data and "300px" in shown.data
    written = viewer.save_html(tmp_path / "v.html")
    assert written.read_text(encoding="utf-8") == viewer.static_html()
    from facekit.errors import OutputError

    (tmp_path / "taken").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        viewer.save_html(tmp_path / "taken")
    assert viewer.save_html(tmp_path / "new" / "v.html").exists()  # folders are made


def test_open_without_a_browser_is_a_viewer_error(tiny_spec, monkeypatch):
    import meshcat

    def no_browser(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise webbrowser.Error("could not locate runnable browser")

    def no_server(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise AssertionError("the server must not start without a browser")

    monkeypatch.setattr(webbrowser, "get", no_browser)
    monkeypatch.setattr(meshcat, "Visualizer", no_server)
    with pytest.raises(ViewerError, match="--html"):
        FaceViewer.__new__(FaceViewer).open()


def test_cli_view_html(tiny_spec, tmp_path, capsys):
    from facekit.cli import main
    from facekit.spec import save_spec

    save_spec(tiny_spec, tmp_path / "robot")
    write_coefficients(tmp_path / "s.csv", _jaw_steps(3, 3))
    assert main(["view", str(tmp_path / "robot"), "--html", str(tmp_path / "a.html")]) == 0
    assert main(["view", str(tmp_path / "robot"), "--coeffs", str(tmp_path / "s.csv"),
                 "--html", str(tmp_path / "b.html")]) == 0  # fmt: skip
    assert main(["view", str(tmp_path / "robot"), "--blendshape", "jawOpen",
                 "--html", str(tmp_path / "c.html")]) == 0  # fmt: skip
    assert "target (left) vs reached (right)" in capsys.readouterr().out
    assert main(["view", str(tmp_path / "robot"), "--audio", "x.wav", "--html", "d.html"]) == 1
    assert "--audio goes with --coeffs" in capsys.readouterr().err
    values = np.zeros((4, 51))
    values[:, BLENDSHAPE_NAMES.index("eyeBlinkRight")] = 1.0
    values[:, BLENDSHAPE_NAMES.index("jawOpen")] = 5.0  # beyond the overshoot band
    write_coefficients(tmp_path / "other.csv", CoefficientSequence.from_rate(values, 25.0))
    assert main(["view", str(tmp_path / "robot"), "--coeffs", str(tmp_path / "other.csv"),
                 "--html", str(tmp_path / "e.html")]) == 1  # fmt: skip
    assert "jawOpen = 5.0" in capsys.readouterr().err and not (tmp_path / "e.html").exists()
    assert main(["view", str(tmp_path / "robot"), "--coeffs", str(tmp_path / "other.csv"),
                 "--html", str(tmp_path / "e.html"), "--clip"]) == 0  # fmt: skip
    error = capsys.readouterr().err
    assert "ignored eyeBlinkRight" in error and "clipped 4 value(s)" in error
    assert main(["view", str(tmp_path / "robot"), "--coeffs", str(tmp_path / "other.csv"),
                 "--html", str(tmp_path / "other.csv")]) == 1  # fmt: skip
    assert "is also an input" in capsys.readouterr().err


# -- headless Chromium ---------------------------------------------------------------------------

CHROMIUM_NAMES = ("chromium", "chromium-browser", "google-chrome", "google-chrome-stable")


def _chromium() -> str:
    for name in CHROMIUM_NAMES:
        found = shutil.which(name)
        if found:
            return found
    pytest.skip(f"no Chromium installed (looked for {', '.join(CHROMIUM_NAMES)}); "
                "on Debian: apt-get install -y chromium")  # fmt: skip


def _screenshot(browser: str, url: str, out: Path, profile: Path) -> np.ndarray:
    from PIL import Image

    command = [
        browser, "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic",
        "--no-first-run", "--disable-background-networking", "--disable-component-update",
        "--disable-sync", f"--user-data-dir={profile}", "--use-gl=swiftshader",
        "--enable-unsafe-swiftshader", "--hide-scrollbars", "--window-size=640,480",
        "--virtual-time-budget=6000", f"--screenshot={out}", url,
    ]  # fmt: skip
    result = subprocess.run(command, capture_output=True, text=True, timeout=120, check=False)
    assert out.is_file(), f"chromium wrote no screenshot: {result.stderr[-2000:]}"
    with Image.open(out) as image:
        return np.asarray(image.convert("RGB")).astype(np.int64)


@pytest.fixture(scope="module")
def quick_default_spec(default_draft_design):  # type: ignore[no-untyped-def]
    """The default face's draft design (the session's, designed once per run)."""
    return default_draft_design.spec


@pytest.mark.slow
def test_static_page_in_headless_chromium_shows_the_moving_face(tmp_path, quick_default_spec):
    browser = _chromium()
    viewer = FaceViewer(quick_default_spec)
    viewer.animate(_jaw_steps(25, 25), side_by_side=False, dynamics=False)
    page = viewer.save_html(tmp_path / "viewer.html")
    closed = _screenshot(browser, page.as_uri() + "#t=0.4", tmp_path / "closed.png", tmp_path / "p")
    opened = _screenshot(browser, page.as_uri() + "#t=1.8", tmp_path / "open.png", tmp_path / "p")
    assert closed.shape == (480, 640, 3)
    # Skin is lit 0xDDB39A: red well above blue; meshcat's background is grey-blue.
    face = (closed[..., 0] - closed[..., 2]) > 25
    rows, columns = np.nonzero(face)
    assert face.mean() > 0.12, f"the face covers only {face.mean():.1%} of the frame"
    assert np.ptp(rows) > 0.5 * 480 and np.ptp(columns) > 0.2 * 640
    changed = np.abs(opened - closed).sum(axis=2) > 40
    assert changed.sum() > 200, "the two animation frames look the same"
    change_rows, change_columns = np.nonzero(changed)
    top, bottom = rows.min(), rows.max()
    # The mouth and jaw: the lower part of the face, around its vertical centre line.
    assert np.median(change_rows) > top + 0.55 * (bottom - top)
    assert abs(np.median(change_columns) - np.median(columns)) < 0.15 * np.ptp(columns)


def test_the_viewer_turns_the_face_with_the_neck(tiny_spec, monkeypatch):  # type: ignore[no-untyped-def]
    import facekit.viz.viewer as viewer_module
    from facekit.viz.playback import simulate_playback

    morphs: list[np.ndarray] = []
    original = viewer_module._morph_mesh

    def capture(*args, morphs_out=morphs, **kwargs):  # type: ignore[no-untyped-def]
        if kwargs.get("morphs") is not None:
            morphs_out.append(np.asarray(kwargs["morphs"]))
        return original(*args, **kwargs)

    monkeypatch.setattr(viewer_module, "_morph_mesh", capture)
    head = np.zeros((6, 3))
    head[:, 0] = np.radians(np.linspace(0.0, 15.0, 6))  # the tiny robot's neck turns 30 deg/unit
    sequence = CoefficientSequence.from_rate(np.zeros((6, 51)), 25.0, head_pose=head)
    playback = simulate_playback(tiny_spec, sequence, dynamics=False)
    FaceViewer(tiny_spec).animate(None, playback=playback, side_by_side=False)
    (shown,) = morphs
    np.testing.assert_array_equal(shown, playback.shown(playback.skin, np.arange(6)))
    assert np.all(shown[0] == playback.skin[0])  # frame 0: no turn
    # the face turned rigidly about the pivot (the origin here) by the yaw, about +y
    angle = np.radians(15.0)
    turn = np.array(
        [[np.cos(angle), 0, np.sin(angle)], [0, 1, 0], [-np.sin(angle), 0, np.cos(angle)]]
    )
    face = tiny_spec.neutral + playback.skin[-1]
    np.testing.assert_allclose(shown[-1], face @ turn.T - tiny_spec.neutral, atol=1e-6)
    still = simulate_playback(tiny_spec, _jaw_steps(3, 3), dynamics=False)
    morphs.clear()
    FaceViewer(tiny_spec).animate(None, playback=still, side_by_side=False)
    np.testing.assert_array_equal(morphs[0], still.skin)  # no neck motion: the skin as it is
