"""Plots: region violins, coefficient timelines over a waveform, actuator traces."""

from __future__ import annotations

import numpy as np
import pytest
from PIL import Image

from facekit.coefficients import CoefficientSequence
from facekit.errors import CoefficientFileError, InvalidChoiceError, OutputError
from facekit.viz.plots import (
    TIMELINE_CHANNELS,
    actuator_trace_plot,
    coefficient_timeline_plot,
    region_violin_plot,
    tracking_violin_plot,
)


def _image(path):  # type: ignore[no-untyped-def]
    with Image.open(path) as image:
        assert image.format == "PNG"
        return np.asarray(image.convert("RGB")).astype(np.int64)


def _sequence(frames: int = 60) -> CoefficientSequence:
    time = np.arange(frames) / 25.0
    values = np.zeros((frames, 51))
    values[:, 17] = 0.5 + 0.5 * np.sin(2 * np.pi * 1.5 * time)  # jawOpen
    return CoefficientSequence.from_rate(values, 25.0)


def test_region_violin_plot_writes_png_with_single_samples(tmp_path):
    path = region_violin_plot(
        {"mouth": [1.0, 2.0, 3.5], "nose": [0.7], "jaw": []}, tmp_path / "v.png",
        "error [mm]", "title", reference={"nose": 1.76},
    )  # fmt: skip
    image = _image(path)
    assert image.shape[0] > 100 and image.std() > 10
    assert not list(tmp_path.glob(".*part*"))


def test_region_violin_plot_missing_folder_is_output_error(tmp_path):
    (tmp_path / "taken").mkdir()
    with pytest.raises(OutputError, match="is a folder"):
        region_violin_plot({"mouth": [1.0]}, tmp_path / "taken", "mm", "t")
    assert not list((tmp_path / "taken").iterdir())


def test_coefficient_timeline_draws_waveform_and_curves(tmp_path):
    from facekit.arkit import BLENDSHAPE_NAMES

    values = np.zeros((60, 51))
    jaw = BLENDSHAPE_NAMES.index("jawOpen")
    values[:, jaw] = np.linspace(0.0, 1.0, 60)
    sequence = CoefficientSequence.from_rate(values, 25.0)
    samples = np.sin(np.linspace(0, 200, 16000 * 2)).astype(np.float32) * 0.5
    with_audio = coefficient_timeline_plot(
        sequence, tmp_path / "a.png", waveform=(samples, 16000.0)
    )
    without = coefficient_timeline_plot(sequence, tmp_path / "b.png", names=["jawOpen", "JawOpen"])
    taller, shorter = _image(with_audio), _image(without)
    assert taller.shape[0] > shorter.shape[0]  # the waveform panel
    # The rising jawOpen curve is coloured (tab10 blue), not just axes and text.
    blue = (np.abs(shorter - np.array([31, 119, 180])).sum(axis=2) < 60).sum()
    assert blue > 200


def test_coefficient_timeline_picks_most_active_channels(tmp_path):
    values = np.random.default_rng(0).random((40, 51)) * 0.1
    values[:, :3] += 0.8
    path = coefficient_timeline_plot(
        CoefficientSequence.from_rate(values, 25.0), tmp_path / "c.png"
    )
    assert _image(path).std() > 10
    assert TIMELINE_CHANNELS >= 3


def test_coefficient_timeline_unknown_name(tmp_path):
    with pytest.raises(InvalidChoiceError, match="smirk"):
        coefficient_timeline_plot(_sequence(), tmp_path / "d.png", names=["smirk"])
    with pytest.raises(CoefficientFileError, match="not driven"):
        coefficient_timeline_plot(_sequence(), tmp_path / "d.png", names=["tongueOut"])
    assert not (tmp_path / "d.png").exists()


def test_actuator_traces_draw_limits_and_both_traces(tmp_path, tiny_spec):
    time = np.arange(50) / 25.0
    commands = np.zeros((50, 4))
    commands[:, 2] = np.clip(np.sin(time * 3), 0.0, 1.0)
    servo = commands * 0.8
    path = actuator_trace_plot(time, commands, tiny_spec, tmp_path / "t.png", servo_commands=servo)
    image = _image(path)
    red = (np.abs(image - np.array([214, 39, 40])).sum(axis=2) < 60).sum()
    orange = (np.abs(image - np.array([255, 127, 14])).sum(axis=2) < 60).sum()
    assert red > 100 and orange > 20  # limit lines and the servo trace


def test_actuator_traces_shape_errors(tmp_path, tiny_spec):
    time = np.arange(10) / 25.0
    with pytest.raises(OutputError, match=r"\(T, A\) = \(10, 4\)"):
        actuator_trace_plot(time, np.zeros((10, 3)), tiny_spec, tmp_path / "t.png")
    with pytest.raises(OutputError, match="servo_commands"):
        actuator_trace_plot(time, np.zeros((10, 4)), tiny_spec, tmp_path / "t.png",
                            servo_commands=np.zeros((9, 4)))  # fmt: skip
    assert not (tmp_path / "t.png").exists()


def test_tracking_report_violin_uses_region_plot(tmp_path, tiny_spec):
    from facekit.runtime.tracking import validate_tracking

    values = np.zeros((30, 51))
    values[:, 17] = np.linspace(0, 1, 30)  # jawOpen
    report = validate_tracking(tiny_spec, values)
    image = _image(tracking_violin_plot(report, tmp_path / "tracking.png"))
    assert image.std() > 10
