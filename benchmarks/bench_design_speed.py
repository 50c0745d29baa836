"""Design speed: `facekit design` timed against another checkout, and checked to be the same design.

A speed-up of the design must not change it (docs/design.md, "One fitter per skinning"): this
runs `python -m facekit.cli design RIG --out DIR --quiet` with this checkout and, with
``--base DIR``, with another one (e.g. ``git -C REPO archive main | tar -x -C DIR``), the runs
alternated (base first every other repeat) so that a shared machine's load falls on both. Each
run prints the optimiser's seconds (report.json), the wall clock end to end and the 1-minute
load average before -> after; then, for each pair, whether the two designs are the same: the
overall relative error, the largest relative difference of the region medians, and of every
array of robot.npz (``max |a - b| / max |a|``; 0 is bit-identical).

With ``--stages`` it also profiles one design of each rig (this checkout, cProfile) and prints
where the time went: reading the rig, placing the control points, the blendshape fits (in
forked workers: the parent's wait), their linearisations, the servo refinement, the weight
QPs (of which Clarabel's own solve) and writing the design.

Rigs: ``--rig PATH ...``, by default FLAME (shared data), the default face and the zoo's
``flame_face_no_eyes_10k_cm`` (9,615 vertices, built by ``benchmarks/zoo.py`` if missing).
Targets (issue 11): <= 120 s end to end up to 10k vertices, <= 60 s for FLAME.

Usage: python benchmarks/bench_design_speed.py [--rig PATH ...] [--base DIR] [--repeat N]
       [--stages] [--out DIR]
"""

from __future__ import annotations

import argparse
import json
import os
import pstats
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parents[1]
#: The zoo's members timed by default (those the design targets name).
DEFAULT_MEMBERS = ("flame", "default_face", "flame_face_no_eyes_10k_cm")
#: (module path, function) -> what --stages calls it; the builtin is Clarabel's solve.
STAGES = (
    ("facekit/cli/design.py", "run", "facekit design (in the CLI)"),
    ("facekit/rig/loading.py", "load_rig", "read the rig"),
    ("facekit/design/optimise.py", "build_design_problem", "place, skin, loss weights"),
    ("facekit/design/shape_fits.py", "fit_shapes", "blendshape fits (parent's wait)"),
    ("facekit/design/shape_fits.py", "linearise_shapes", "linearisations"),
    ("facekit/design/pose_fit.py", "refine_actuation", "servo refinement"),
    ("facekit/design/skinning.py", "solve_weights", "weight QPs"),
    ("~", "<method 'solve' of 'builtins.DefaultSolver' objects>", "  of which Clarabel's solve"),
    ("facekit/viz/design_report.py", "save_design", "write spec, report, plots"),
)


def design_command(rig: Path, out: Path, profile: Path | None = None) -> list[str]:
    """The command line of one design (under cProfile when ``profile`` is given)."""
    prefix = [sys.executable]
    if profile is not None:
        prefix += ["-m", "cProfile", "-o", str(profile)]
    return [*prefix, "-m", "facekit.cli", "design", str(rig), "--out", str(out), "--quiet"]


def run_design(code: Path, rig: Path, out: Path, profile: Path | None = None) -> dict:
    """Design ``rig`` with the checkout ``code``; returns its timing and report."""
    env = {**os.environ, "PYTHONPATH": str(code), "OMP_NUM_THREADS": "1"}
    load_before = os.getloadavg()[0]
    started = time.perf_counter()
    completed = subprocess.run(
        design_command(rig, out, profile), capture_output=True, text=True, env=env, cwd=code
    )
    wall = time.perf_counter() - started
    if completed.returncode != 0:
        raise SystemExit(f"facekit design failed on {rig} with {code}:\n{completed.stderr}")
    report = json.loads((out / "report.json").read_text())
    return {
        "wall": wall,
        "seconds": float(report["seconds"]),
        "load": (load_before, os.getloadavg()[0]),
        "report": report,
        "out": out,
    }


def _relative(x: float, y: float) -> float:
    """|x - y| relative to |x|; 0 for equal values (NaN equal to NaN), inf for one NaN."""
    if x == y or (np.isnan(x) and np.isnan(y)):
        return 0.0
    if np.isnan(x) or np.isnan(y):
        return float("inf")
    return abs(x - y) / max(abs(x), 1e-300)


def largest_difference(a: Path, b: Path) -> tuple[float, float, float]:
    """Between two designs: |overall relative error difference|, the region medians' and
    robot.npz arrays' largest relative differences (0.0: identical; inf: a region or an array
    only one of them has, arrays of other shapes or kinds, a NaN only one of them has)."""
    ra = json.loads((a / "report.json").read_text())
    rb = json.loads((b / "report.json").read_text())
    x, y = float(ra["relative_error"]), float(rb["relative_error"])
    overall = 0.0 if _relative(x, y) == 0.0 else abs(x - y) if np.isfinite(x - y) else np.inf
    medians = 0.0
    if set(ra["regions"]) != set(rb["regions"]):
        medians = float("inf")
    else:
        for region, row in ra["regions"].items():
            for key in ("median_mm", "median_relative"):
                medians = max(medians, _relative(row[key], rb["regions"][region][key]))
    arrays = 0.0
    with np.load(a / "robot.npz") as za, np.load(b / "robot.npz") as zb:
        if set(za.files) != set(zb.files):
            return overall, medians, float("inf")
        for name in za.files:
            x, y = za[name], zb[name]
            if x.shape != y.shape or x.dtype.kind != y.dtype.kind:
                return overall, medians, float("inf")
            if x.dtype.kind not in "fc":
                if not np.array_equal(x, y):
                    return overall, medians, float("inf")
                continue
            if np.array_equal(x, y, equal_nan=True):
                continue
            if not np.array_equal(np.isnan(x), np.isnan(y)):
                return overall, medians, float("inf")
            finite = ~np.isnan(x)
            scale = max(float(np.max(np.abs(x[finite]), initial=0.0)), 1e-300)
            arrays = max(arrays, float(np.max(np.abs(x[finite] - y[finite]))) / scale)
    return overall, medians, arrays


def print_stages(profile: Path) -> None:
    """Cumulative seconds of each of :data:`STAGES` in a cProfile of one design."""
    stats = pstats.Stats(str(profile)).stats  # type: ignore[attr-defined]
    for path, function, label in STAGES:
        total = sum(
            entry[3]
            for (filename, _, name), entry in stats.items()
            if name == function and (filename == path or filename.endswith("/" + path))
        )
        print(f"    {label:<34} {total:7.1f} s")


def default_rigs() -> list[Path]:
    """FLAME, the default face and the zoo's 10k member (built when missing)."""
    sys.path.insert(0, str(ROOT / "benchmarks"))
    import zoo

    return list(zoo.build_zoo(zoo.default_cache(), DEFAULT_MEMBERS).values())


def main() -> int:
    parser = argparse.ArgumentParser(description="facekit design timed and compared")
    parser.add_argument("--rig", type=Path, nargs="+", help="rigs (default: see above)")
    parser.add_argument("--base", type=Path, help="another checkout to time and compare against")
    parser.add_argument("--repeat", type=int, default=1, help="runs of each checkout per rig")
    parser.add_argument("--stages", action="store_true", help="profile one design per rig")
    parser.add_argument("--out", type=Path, help="keep the designs here (default: a temp dir)")
    args = parser.parse_args()
    if args.repeat < 1:
        parser.error(f"--repeat must be >= 1, got {args.repeat}")
    if args.base is not None and not (args.base / "facekit" / "__init__.py").exists():
        parser.error(f"--base {args.base} is not a facekit checkout (no facekit/__init__.py)")
    rigs = [rig.resolve() for rig in (args.rig or default_rigs())]
    codes = [("this", ROOT)] + ([("base", args.base.resolve())] if args.base else [])
    with tempfile.TemporaryDirectory() as scratch:
        out_root = args.out or Path(scratch)
        out_root.mkdir(parents=True, exist_ok=True)
        for rig in rigs:
            print(f"{rig.name}")
            for repeat in range(args.repeat):
                order = codes if repeat % 2 == 0 else codes[::-1]
                runs = {}
                for label, code in order:
                    out = out_root / f"{rig.name}_{label}_{repeat}"
                    run = run_design(code, rig, out)
                    runs[label] = run
                    print(
                        f"  {label:<4} {run['seconds']:6.1f} s optimiser, {run['wall']:6.1f} s "
                        f"end to end (load {run['load'][0]:.1f} -> {run['load'][1]:.1f}), "
                        f"overall {run['report']['relative_error']:.14f}"
                    )
                if "base" in runs:
                    overall, medians, arrays = largest_difference(
                        runs["base"]["out"], runs["this"]["out"]
                    )
                    same = "bit-identical" if overall == medians == arrays == 0.0 else "differ"
                    print(
                        f"  same design? {same}: overall {overall:.3g}, region medians "
                        f"{medians:.3g}, robot.npz {arrays:.3g} (largest relative difference)"
                    )
            if args.stages:
                profile = out_root / f"{rig.name}.prof"
                run = run_design(ROOT, rig, out_root / f"{rig.name}_profiled", profile)
                print(f"  profiled ({run['wall']:.1f} s end to end under cProfile):")
                print_stages(profile)
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
