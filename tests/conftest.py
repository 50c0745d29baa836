"""Shared test fixtures: the reference data beside the checkout, skipped cleanly when absent."""

from __future__ import annotations

from pathlib import Path

import pytest

SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


@pytest.fixture(scope="session")
def shared_data() -> Path:
    """``../shared/data`` (see its README); skips the test where it is absent."""
    if not (SHARED_DATA / "README.md").exists():
        pytest.skip(f"reference data not found at {SHARED_DATA}")
    return SHARED_DATA


@pytest.fixture(scope="session")
def flame_rig_dir(shared_data: Path) -> Path:
    """The FLAME-topology ARKit rig folder (ABase.obj + 51 blendshape OBJs)."""
    path = shared_data / "flame-arkit"
    if not (path / "ABase.obj").exists():
        pytest.skip(f"FLAME ARKit rig not found at {path}")
    return path


@pytest.fixture(scope="session")
def speech_dir(shared_data: Path) -> Path:
    """Real speech clips with the paper model's coefficient output for each."""
    path = shared_data / "speech"
    if not path.is_dir():
        pytest.skip(f"speech clips not found at {path}")
    return path
