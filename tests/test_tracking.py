"""Tracking validation: per-region error statistics, JSON and violin plot, input checks."""

from __future__ import annotations

import json
from pathlib import Path

import numpy as np
import pytest

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.coefficients import CoefficientSequence, read_coefficients
from facekit.errors import RuntimeLayerError, SafetyError
from facekit.runtime import validate_tracking
from facekit.viz.plots import tracking_violin_plot


def _sequence(spec, frames: int, rate: float) -> CoefficientSequence:  # type: ignore[no-untyped-def]
    t = np.arange(frames) / rate
    values = np.zeros((frames, len(BLENDSHAPE_NAMES)))
    for k, name in enumerate(spec.blendshape_names):
        values[:, BLENDSHAPE_NAMES.index(name)] = 0.5 + 0.5 * np.sin(2 * np.pi * (0.7 + k) * t)
    return CoefficientSequence.from_rate(values, rate)


def test_report_statistics_and_outputs(tiny_spec, tmp_path: Path) -> None:
    sequences = {"a": _sequence(tiny_spec, 50, 25.0), "b": _sequence(tiny_spec, 90, 50.0)}
    report = validate_tracking(tiny_spec, sequences)
    assert report.sequences == ("a", "b") and report.frames == (50, 45)  # b resampled to 25 Hz
    assert set(report.regions) == {"mouth", "jaw"}
    for name, stats in report.regions.items():
        errors = report.errors_mm[name]
        assert len(errors) == 95
        assert stats.median_mm == pytest.approx(np.median(errors))
        assert stats.p95_mm == pytest.approx(np.percentile(errors, 95))
        assert 0.0 <= stats.median_mm <= stats.p95_mm <= stats.max_mm
    summary = json.loads(report.to_json(tmp_path / "tracking.json").read_text())
    assert summary["regions"]["jaw"]["median_mm"] == pytest.approx(report.regions["jaw"].median_mm)
    assert summary["sequences"] == {"a": 50, "b": 45} and summary["dynamics"] is True
    assert summary["servo_model"]["seconds_per_60deg"] == tiny_spec.servo_model.seconds_per_60deg
    png = tracking_violin_plot(report, tmp_path / "tracking.png")
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"


def test_slow_servos_track_worse_than_ideal_ones(tiny_spec) -> None:
    import dataclasses

    slow = dataclasses.replace(
        tiny_spec, servo_model=dataclasses.replace(tiny_spec.servo_model, time_constant_s=0.1)
    )
    values = _sequence(tiny_spec, 60, 25.0).values
    ideal = validate_tracking(slow, values, dynamics=False)
    lagging = validate_tracking(slow, values, dynamics=True)
    assert lagging.regions["jaw"].median_mm > ideal.regions["jaw"].median_mm + 0.1


def test_bad_sequences(tiny_spec) -> None:
    with pytest.raises(RuntimeLayerError, match="at least one"):
        validate_tracking(tiny_spec, [])
    with pytest.raises(RuntimeLayerError, match="sequences must be"):
        validate_tracking(tiny_spec, 3)
    with pytest.raises(RuntimeLayerError, match="51"):
        validate_tracking(tiny_spec, [np.zeros((4, 50))])
    beyond = np.full((4, len(BLENDSHAPE_NAMES)), 1.6)
    with pytest.raises(SafetyError, match="at frame 0"):
        validate_tracking(tiny_spec, beyond)
    assert validate_tracking(tiny_spec, beyond, clip=True).frames == (4,)
    overshoot = np.full((4, len(BLENDSHAPE_NAMES)), 1.3)  # a filter's overshoot: clipped
    assert validate_tracking(tiny_spec, overshoot).frames == (4,)
    with pytest.raises(SafetyError, match="strict"):
        validate_tracking(tiny_spec, overshoot, strict=True)


def test_speech_clips_run_through_tracking(tiny_spec, speech_dir: Path) -> None:
    clips = {p.name: read_coefficients(p) for p in sorted(speech_dir.glob("*.openroboexp.txt"))}
    assert clips
    report = validate_tracking(tiny_spec, clips, clip=True)
    assert sum(report.frames) == sum(c.num_frames for c in clips.values())
    assert all(np.isfinite(s.p95_mm) for s in report.regions.values())
