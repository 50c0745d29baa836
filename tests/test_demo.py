"""facekit.demo: the options and the refusals that come before any work (the full run is
tests/test_cli_demo.py's)."""

from __future__ import annotations

import pytest

from facekit.behaviour import BehaviourConfig
from facekit.demo import EXAMPLE_AUDIO, DemoOptions, run_demo
from facekit.errors import FacekitError, OutputError


def test_defaults() -> None:
    options = DemoOptions()
    assert options.behaviour == BehaviourConfig() and options.emotion is None
    assert EXAMPLE_AUDIO.exists()


def test_refusals_come_before_any_work(tmp_path) -> None:  # type: ignore[no-untyped-def]
    said: list[str] = []
    (tmp_path / "file").write_text("x")
    with pytest.raises(OutputError, match="is not a folder"):
        run_demo(DemoOptions(out=tmp_path / "file"), said.append)
    with pytest.raises(FacekitError, match=r"no\.wav does not exist"):
        run_demo(DemoOptions(out=tmp_path / "out", audio=tmp_path / "no.wav"), said.append)
    assert not (tmp_path / "out").exists() and said == []


def _nan_wav(path):  # type: ignore[no-untyped-def]
    """A float WAV with a valid header whose samples turn NaN half-way."""
    import numpy as np
    import soundfile

    samples = (0.3 * np.sin(np.arange(32000) / 10.0)).astype(np.float32)
    samples[16000:16100] = np.nan
    soundfile.write(str(path), samples, 16000, subtype="FLOAT")
    return path


def test_audio_samples_are_checked_before_the_design(tmp_path, monkeypatch) -> None:  # type: ignore[no-untyped-def]
    """NaN samples failed after the design (6.6 s) and left robot/ and plots in --out."""
    from facekit.design import optimise
    from facekit.errors import SpeechError

    def no_design(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise AssertionError("the design ran before the audio was checked")

    monkeypatch.setattr(optimise, "design_robot", no_design)
    said: list[str] = []
    audio = _nan_wav(tmp_path / "wnan.wav")
    with pytest.raises(SpeechError, match=r"wnan\.wav has NaN or infinite samples"):
        run_demo(DemoOptions(out=tmp_path / "out", quick=True, audio=audio), said.append)
    assert said == [] and sorted(p.name for p in tmp_path.iterdir()) == ["wnan.wav"]


def test_a_failure_midway_leaves_no_half_written_report(  # type: ignore[no-untyped-def]
    tmp_path, monkeypatch, reuse_default_design
) -> None:
    """The report is written beside --out and moved in at the end: a failure after the
    design (here the video) leaves --out as it was, with no robot/ or plots in it."""
    from facekit.errors import RuntimeLayerError
    from facekit.viz import render

    def failing(*args, **kwargs):  # type: ignore[no-untyped-def]
        raise RuntimeLayerError("simulated failure while rendering")

    monkeypatch.setattr(render, "render_video", failing)
    out = tmp_path / "out"
    with pytest.raises(RuntimeLayerError, match="simulated failure while rendering"):
        run_demo(DemoOptions(out=out, quick=True, progress=False), lambda line: None)
    assert reuse_default_design == ["default_face"]  # it got past the design
    assert sorted(p.name for p in tmp_path.iterdir()) == []  # no --out, no temporary folder
    out.mkdir()
    (out / "notes.txt").write_text("mine")
    (out / "speech.csv").write_text("the previous report's")
    with pytest.raises(RuntimeLayerError, match="simulated failure"):
        run_demo(DemoOptions(out=out, quick=True, progress=False), lambda line: None)
    assert sorted(p.name for p in out.iterdir()) == ["notes.txt", "speech.csv"]
    assert (out / "speech.csv").read_text() == "the previous report's"
    assert sorted(p.name for p in tmp_path.iterdir()) == ["out"]
