"""benchmarks/bench_design_seeds.py: which targets a design misses, and its option checks."""

from __future__ import annotations

import importlib.util
import sys
from pathlib import Path
from types import ModuleType

import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench() -> ModuleType:
    sys.path.insert(0, str(ROOT / "benchmarks"))  # its sibling modules (zoo, reference)
    try:
        spec = importlib.util.spec_from_file_location(
            "bench_design_seeds", ROOT / "benchmarks" / "bench_design_seeds.py"
        )
        assert spec is not None and spec.loader is not None
        module = importlib.util.module_from_spec(spec)
        spec.loader.exec_module(module)
    finally:
        sys.path.remove(str(ROOT / "benchmarks"))
    return module


def _row(overall: float = 0.14, eye: float = 0.18, eye_mm: float = 0.3, blink: float = 0.1) -> dict:
    return {
        "overall": overall,
        "regions": {"eye": eye, "jaw": 0.1},
        "mm": {"eye": eye_mm, "jaw": 0.5},
        "blink": blink,
    }


def test_missed_names_each_target_a_design_misses(bench: ModuleType) -> None:
    assert bench.missed(_row()) == []
    assert bench.missed(_row(overall=0.1505, eye=0.204)) == ["overall 0.1505", "eye 0.204"]
    assert bench.missed(_row(eye_mm=1.2, blink=0.25)) == ["eye 1.20 mm", "blink 0.250"]
    assert bench.missed(_row(overall=0.15, eye=0.2, eye_mm=1.0, blink=0.2)) == [], "at the goal"


def test_bad_options_are_refused(bench: ModuleType, monkeypatch, capsys) -> None:  # type: ignore[no-untyped-def]
    for argv, message in (
        (["--zoo", "flame_nope"], "unknown zoo member(s) ['flame_nope']; valid: flame"),
        (["--seeds", "-1"], "--seeds must be >= 0, got [-1]"),
    ):
        monkeypatch.setattr(sys, "argv", ["bench_design_seeds.py", *argv])
        with pytest.raises(SystemExit):
            bench.main()
        assert message in capsys.readouterr().err
