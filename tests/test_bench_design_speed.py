"""benchmarks/bench_design_speed.py's comparison of two designs (bit-identical or not)."""

from __future__ import annotations

import importlib.util
import json
from pathlib import Path
from types import ModuleType

import numpy as np
import pytest

ROOT = Path(__file__).resolve().parents[1]


@pytest.fixture(scope="module")
def bench() -> ModuleType:
    spec = importlib.util.spec_from_file_location(
        "bench_design_speed", ROOT / "benchmarks" / "bench_design_speed.py"
    )
    assert spec is not None and spec.loader is not None
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


def _design(folder: Path, overall: float, regions: dict[str, float], **arrays: np.ndarray) -> Path:
    folder.mkdir()
    rows = {r: {"median_mm": m, "median_relative": m / 10} for r, m in regions.items()}
    (folder / "report.json").write_text(json.dumps({"relative_error": overall, "regions": rows}))
    np.savez(folder / "robot.npz", **arrays)  # type: ignore[arg-type]
    return folder


def test_identical_designs_differ_by_nothing(bench: ModuleType, tmp_path: Path) -> None:
    w = np.array([[0.5, np.nan], [1.0, 2.0]])
    a = _design(tmp_path / "a", 0.1, {"eye": 1.0}, weights=w, index=np.arange(3))
    b = _design(tmp_path / "b", 0.1, {"eye": 1.0}, weights=w.copy(), index=np.arange(3))
    assert bench.largest_difference(a, b) == (0.0, 0.0, 0.0)


def test_differences_are_relative(bench: ModuleType, tmp_path: Path) -> None:
    a = _design(tmp_path / "a", 0.1, {"eye": 1.0}, weights=np.array([2.0, 4.0]))
    b = _design(tmp_path / "b", 0.1 + 1e-9, {"eye": 1.0 + 1e-6}, weights=np.array([2.0, 4.004]))
    overall, medians, arrays = bench.largest_difference(a, b)
    assert overall == pytest.approx(1e-9, rel=1e-3)
    assert medians == pytest.approx(1e-6, rel=1e-3)
    assert arrays == pytest.approx(1e-3, rel=1e-6)


@pytest.mark.parametrize(
    ("b_regions", "b_arrays", "which"),
    [({"eye": 1.0, "jaw": 1.0}, {"weights": np.ones(2)}, 1),  # a region only b has
     ({"eye": 1.0}, {"weights": np.ones(2), "extra": np.ones(1)}, 2),  # an array only b has
     ({"eye": 1.0}, {}, 2),  # an array b lacks
     ({"eye": 1.0}, {"weights": np.array([1.0, np.nan])}, 2),  # a NaN only b has
     ({"eye": 1.0}, {"weights": np.ones(3)}, 2)],  # another shape
)  # fmt: skip
def test_designs_that_cannot_be_compared_differ_infinitely(
    bench: ModuleType,
    tmp_path: Path,
    b_regions: dict[str, float],
    b_arrays: dict[str, np.ndarray],
    which: int,
) -> None:
    a = _design(tmp_path / "a", 0.1, {"eye": 1.0}, weights=np.ones(2))
    b = _design(tmp_path / "b", 0.1, b_regions, **b_arrays)
    assert bench.largest_difference(a, b)[which] == np.inf
