"""benchmarks/bench_speech_cue_trust.py's report: quintiles and the gain columns."""

from __future__ import annotations

import importlib.util
import re
import sys
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench() -> ModuleType:
    for folder in ("benchmarks", "scripts"):
        if str(ROOT / folder) not in sys.path:
            sys.path.insert(0, str(ROOT / folder))
    spec = importlib.util.spec_from_file_location(
        "bench_speech_cue_trust", ROOT / "benchmarks" / "bench_speech_cue_trust.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    sys.modules[spec.name] = module  # its dataclasses look their module up
    spec.loader.exec_module(module)
    return module


def _recordings(bench: ModuleType, weights: list[float], n: int = 23) -> list[object]:
    rng = np.random.default_rng(3)
    out = []
    for i in range(n):
        # Few distinct statistic values: many lie on the quintile edges.
        stats = {k: float(rng.integers(0, 4)) + 0.01 * (k == "smear") * i for k in bench.STATISTICS}
        r = {w: float(rng.uniform(0.3, 0.8)) for w in weights}
        out.append(bench.Recording("set", r, stats))
    return out


def test_each_recording_counts_in_one_quintile(
    bench: ModuleType, capsys: pytest.CaptureFixture[str]
) -> None:
    bench.report(_recordings(bench, [0.0, 0.25, 1.0]), [0.0, 0.25, 1.0])
    printed = capsys.readouterr().out
    blocks = printed.split("by quintile of ")[1:]
    assert len(blocks) == 3
    for block in blocks:
        counts = [int(c) for c in re.findall(r"\(\s*(\d+)\):", block)]
        assert len(counts) == 5 and sum(counts) == 23, block
    edges, fifth = bench.quintiles(np.array([0.0, 1.0, 1.0, 1.0, 2.0, 3.0]))
    assert edges[0] == 0.0 and edges[-1] == 3.0 and fifth.shape == (6,)
    assert fifth[0] == 0 and fifth[-1] == 4 and np.all(np.diff(fifth) >= 0)
    assert len(set(fifth[1:4].tolist())) == 1  # equal values, one quintile


def test_the_one_over_quarter_column_is_na_without_weight_one(
    bench: ModuleType, capsys: pytest.CaptureFixture[str]
) -> None:
    weights = [0.0, 0.25, 0.5]
    bench.report(_recordings(bench, weights), weights)
    rows = capsys.readouterr().out.split("1 over 0.25")[1].split("mean gain")[0]
    lines = [line for line in rows.splitlines() if line.strip()]
    assert len(lines) == len(bench.STATISTICS)
    assert all(line.split()[-1] == "n/a" for line in lines)
    bench.report(_recordings(bench, [0.0, 0.25, 1.0]), [0.0, 0.25, 1.0])
    rows = capsys.readouterr().out.split("1 over 0.25")[1].split("mean gain")[0]
    assert "n/a" not in rows
