"""``facekit demo``: the whole story offline into a report folder, and its bad-input errors."""

from __future__ import annotations

import json

import numpy as np
import pytest

from facekit.cli import demo as demo_module
from facekit.cli import main

EXPECTED = {
    "robot/robot.yaml", "robot/robot.npz", "robot/report.json", "motion_space.txt",
    "motion_space_mm.png", "motion_space_relative.png", "speech.csv", "coefficients.png",
    "tracking.json", "tracking_violin.png", "actuators.png", "speech.mp4", "design.html",
    "viewer.html",
}  # fmt: skip


def test_example_audio_ships_inside_the_package():
    from facekit.speech.audio import audio_info

    info = audio_info(demo_module.EXAMPLE_AUDIO)
    assert demo_module.EXAMPLE_AUDIO.parent.name == "data" and info.duration_s > 2.0


@pytest.mark.slow
def test_demo_writes_the_report_folder(tmp_path, monkeypatch, capsys, reuse_default_design):
    import imageio_ffmpeg
    from PIL import Image

    from facekit.coefficients import read_coefficients
    from facekit.spec import load_spec

    monkeypatch.chdir(tmp_path)
    from facekit.runtime.ik import IKSolver
    from facekit.runtime.simulator import Simulator

    solved: list[int] = []
    simulated: list[int] = []
    solve_batch, run = IKSolver.solve_batch, Simulator.run

    def counting_solve(self, coefficients, head_pose=None):  # type: ignore[no-untyped-def]
        solved.append(len(coefficients))
        return solve_batch(self, coefficients, head_pose)

    def counting_run(self, commands, with_skin=True):  # type: ignore[no-untyped-def]
        simulated.append(len(commands))
        return run(self, commands, with_skin)

    monkeypatch.setattr(IKSolver, "solve_batch", counting_solve)
    monkeypatch.setattr(Simulator, "run", counting_run)
    assert main(["demo", "--quick", "--quiet"]) == 0
    assert reuse_default_design == ["default_face"]  # the session's draft design, not a new one
    out = tmp_path / "facekit-demo"  # the default folder, in the current folder
    printed = capsys.readouterr().out
    assert "fewer optimiser rounds" in printed and str(out.resolve()) in printed
    files = {p.relative_to(out).as_posix() for p in out.rglob("*") if p.is_file()}
    assert files == EXPECTED
    spec = load_spec(out / "robot")
    assert len(spec.control_points) == 21
    sequence = read_coefficients(out / "speech.csv")
    assert sequence.num_frames > 50 and sequence.channel("jawOpen").max() > 0.1
    # the behaviour layer: blinks, glances, head motion and an emotion change (happy at 40 %)
    assert sequence.channel("eyeBlinkLeft").max() > 0.9
    assert np.ptp(sequence.channel("eyeLookOutLeft") + sequence.channel("eyeLookInLeft")) > 0.05
    assert sequence.head_pose is not None and np.std(sequence.head_pose, axis=0).min() > 1e-3
    # happy 0.7 from 40 % (0.6 s ramp): the upper face it owns (cheek squint 0.35) shows at
    # once; the smile (0.49) shows through the speech mouth, fading where the speech lips shut
    cheek, smile = sequence.channel("cheekSquintLeft"), sequence.channel("mouthSmileLeft")
    change = int(0.4 * sequence.num_frames)
    settled = change + round(0.6 * sequence.rate_hz)
    assert cheek[: change - 2].max() < 0.25 < cheek[settled:].min()
    assert smile[settled:].mean() > 0.2 > 4 * smile[: change - 2].mean()
    # IK and the simulator ran once over the speech: not once per product
    assert sum(solved) == sequence.num_frames
    assert sum(simulated) == sequence.num_frames
    tracking = json.loads((out / "tracking.json").read_text())
    assert "mouth" in tracking["regions"] and tracking["dynamics"] is True
    for name in sorted(f for f in EXPECTED if f.endswith(".png")):
        with Image.open(out / name) as image:
            assert image.format == "PNG" and np.asarray(image.convert("L")).std() > 5, name
    reader = imageio_ffmpeg.read_frames(str(out / "speech.mp4"))
    meta = next(reader)
    frames = sum(1 for _ in reader)
    assert meta["audio_codec"] == "aac" and meta["fps"] == 25.0
    assert abs(frames - sequence.num_frames) <= 1
    page = (out / "viewer.html").read_text(encoding="utf-8")
    assert 'id="facekit-audio"' in page and "new MeshCat.Viewer" in page


def test_demo_bad_input_creates_nothing(tmp_path, capsys):
    assert main(["demo", "--out", str(tmp_path / "out"), "--audio", str(tmp_path / "no.wav")]) == 1
    assert "no.wav does not exist" in capsys.readouterr().err
    assert not (tmp_path / "out").exists()
    (tmp_path / "file").write_text("x")
    assert main(["demo", "--out", str(tmp_path / "file")]) == 1
    assert "is not a folder" in capsys.readouterr().err
