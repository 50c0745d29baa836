"""The one offline pipeline: the same take gives the same result from every consumer."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES, LIVE_LINK_CSV_NAMES, LIVE_LINK_POSE_NAMES
from facekit.cli import main
from facekit.coefficients import CoefficientSequence, read_coefficients
from facekit.errors import RuntimeLayerError, SafetyError
from facekit.runtime.decoder import RobotDecoder
from facekit.runtime.pipeline import (
    CHUNK_FRAMES,
    PipelineOptions,
    simulate_sequence,
    skin_chunks,
)
from facekit.runtime.tracking import validate_tracking
from facekit.spec import save_spec
from facekit.viz.playback import simulate_playback

JAW = BLENDSHAPE_NAMES.index("jawOpen")


def livelink_take(path: Path, frames: int = 150, *, peak: float = 1.2) -> Path:
    """A Live Link Face take at 60 fps with jittered timecodes, head pose and an overshoot."""
    rng = np.random.default_rng(7)
    header = ["Timecode", "BlendShapeCount", *LIVE_LINK_CSV_NAMES, *LIVE_LINK_POSE_NAMES]
    rows = [",".join(header)]
    jaw = LIVE_LINK_CSV_NAMES.index("JawOpen")
    smile = LIVE_LINK_CSV_NAMES.index("MouthSmileLeft")
    for k in range(frames):
        t = k / 60 + rng.uniform(-0.002, 0.002) * (k > 0)
        second, frame = divmod(t * 60, 60)
        values = ["0"] * len(LIVE_LINK_CSV_NAMES)
        values[jaw] = repr(float(peak * (0.5 + 0.5 * np.sin(2 * np.pi * 1.5 * t))))
        values[smile] = "0.3"
        pose = [repr(float(0.1 * np.sin(t))), repr(float(0.05 * np.cos(t))), "0.0", *["0"] * 6]
        stamp = f"10:00:{int(second):02d}:{frame:06.3f}"
        rows.append(",".join([stamp, "61", *values, *pose]))
    path.write_text("\n".join(rows) + "\n")
    return path


def test_simulate_viewer_and_tracking_agree_on_a_live_link_take(tiny_spec, tmp_path: Path) -> None:
    take = livelink_take(tmp_path / "take.csv")
    robot = tmp_path / "robot"
    save_spec(tiny_spec, robot)
    sequence = read_coefficients(take)
    assert sequence.head_pose is not None and sequence.values.max() > 1.0  # overshoot

    # facekit simulate
    out = tmp_path / "out.npz"
    assert main(["simulate", str(robot), str(take), "-o", str(out), "--dynamics"]) == 0
    with np.load(out) as data:
        simulated = {name: data[name] for name in data.files}
    # the viewer's (and the renderer's) playback
    playback = simulate_playback(tiny_spec, sequence, dynamics=True, source=str(take))
    # the tracking report
    report = validate_tracking(tiny_spec, {"take": sequence}, dynamics=True)

    np.testing.assert_array_equal(simulated["commands"], playback.commands)
    np.testing.assert_array_equal(simulated["servo_commands"], playback.servo_commands)
    np.testing.assert_array_equal(simulated["time"] - simulated["time"][0], playback.time)
    np.testing.assert_array_equal(simulated["head_pose"], playback.result.sequence.head_pose)
    assert playback.result.check.clipped > 0  # the overshoot was clipped, the same for all
    decoded = RobotDecoder(tiny_spec).decode(playback.coefficients)
    skin = np.concatenate([s for _, s in skin_chunks(tiny_spec, playback.result)])
    np.testing.assert_array_equal(playback.skin, skin.astype(np.float32))
    np.testing.assert_array_equal(
        simulated["vertices"], (tiny_spec.neutral + skin).astype(np.float32)
    )
    distance = np.linalg.norm(skin - decoded, axis=2) * 1e3
    for region, errors in report.errors_mm.items():
        np.testing.assert_array_equal(
            errors, distance[:, tiny_spec.vertex_regions == region].mean(1)
        )
    assert report.frames == (len(simulated["time"]),)


def test_one_resampling_rule_and_chunks_do_not_change_results(tiny_spec) -> None:
    frames = 2 * CHUNK_FRAMES + 17
    values = np.zeros((frames, 51))
    values[:, JAW] = 0.5 + 0.5 * np.sin(np.arange(frames) / 7.0)
    even = CoefficientSequence.from_rate(values, tiny_spec.control_rate_hz)
    result = simulate_sequence(tiny_spec, even)
    assert result.sequence.time is even.time  # on the grid: used as it is, not resampled
    as_array = simulate_sequence(tiny_spec, values)
    np.testing.assert_array_equal(result.commands, as_array.commands)
    # one pass over all frames gives the same commands as the chunked pipeline
    from facekit.runtime.ik import build_ik
    from facekit.runtime.simulator import Simulator

    whole = build_ik(tiny_spec).solve_batch(values)
    np.testing.assert_allclose(result.commands, whole, atol=1e-12)
    servo = Simulator(tiny_spec, dynamics=True).run(whole, with_skin=False).servo_commands
    np.testing.assert_allclose(result.servo_commands, servo, atol=1e-12)


def test_value_rule_and_options(tiny_spec) -> None:
    values = np.zeros((10, 51))
    values[:, JAW] = 0.2
    values[4, JAW] = 3.0
    with pytest.raises(SafetyError, match=r"jawOpen = 3\.0 at frame 4"):
        simulate_sequence(tiny_spec, values, source="x.csv")
    clipped = simulate_sequence(tiny_spec, values, PipelineOptions(clip=True))
    assert clipped.check.clipped == 1 and clipped.sequence.values.max() == 1.0
    assert clipped.notes("x.csv") == [
        "x.csv: clipped 1 value(s) outside [0, 1]; the worst, jawOpen = 3 at frame 4"
    ]
    with pytest.raises(RuntimeLayerError, match="not both"):
        PipelineOptions(clip=True, strict=True)
    smooth = simulate_sequence(tiny_spec, np.clip(values, 0, 1), PipelineOptions(smooth=True))
    assert smooth.sequence.values.min() >= 0.0 and smooth.sequence.values.max() <= 1.0
    with pytest.raises(RuntimeLayerError, match=r"\(T, 51\)"):
        simulate_sequence(tiny_spec, np.zeros((4, 50)))
