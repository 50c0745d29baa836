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
