"""Where the benchmarks find ../shared/data (the reference data beside the checkout)."""

from __future__ import annotations

import argparse
from pathlib import Path

#: ``../shared/data`` relative to the project root (see its README).
SHARED_DATA = Path(__file__).resolve().parents[1].parent / "shared" / "data"


def add_data_argument(parser: argparse.ArgumentParser) -> None:
    """``--data DIR``: the reference data folder (default ``../shared/data``)."""
    parser.add_argument(
        "--data", type=Path, default=SHARED_DATA, help=f"reference data (default {SHARED_DATA})"
    )


def speech_clips(data: Path) -> Path | None:
    """The reference speech clips' folder, or None after saying the benchmark is skipped."""
    speech = data / "speech"
    if not speech.is_dir():
        print(f"skipped: no reference clips at {speech}")
        return None
    return speech
