"""Tracking in simulation (the paper's Fig. 7) on the paper model's speech clips.

Usage::

    facekit design ../shared/data/flame-arkit --out /tmp/specs/flame
    python benchmarks/bench_runtime_tracking.py --spec /tmp/specs/flame [--out /tmp/tracking]

Drives each clip of ``../shared/data/speech`` (OpenRoboExp CSV; the model's overshoot beyond
[0, 1] clipped) through IK and the simulator with servo dynamics and prints, per region, the
median, mean and 95th percentile of the per-frame error between the decoder's reference skin
and the simulated skin (target: every median <= 1.5 mm; paper, physical robot: 1.74-5.03 mm).
Writes ``tracking.json`` and ``tracking.png`` to ``--out``.
"""

from __future__ import annotations

import argparse
import sys
import time
from pathlib import Path

from reference import SHARED_DATA

from facekit.coefficients import read_coefficients
from facekit.runtime import validate_tracking
from facekit.spec import load_spec
from facekit.viz.plots import tracking_violin_plot

SPEECH = SHARED_DATA / "speech"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, required=True, help="exported design folder")
    parser.add_argument("--out", type=Path, default=Path("/tmp/tracking"))
    parser.add_argument("--ideal", action="store_true", help="ideal servos instead of dynamics")
    args = parser.parse_args()
    clips = sorted(SPEECH.glob("*.openroboexp.txt"))
    if not clips:
        print(f"no speech clips in {SPEECH}; nothing to measure")
        return 0
    spec = load_spec(args.spec)
    sequences = {p.name.split(".")[0]: read_coefficients(p) for p in clips}
    start = time.perf_counter()
    report = validate_tracking(spec, sequences, dynamics=not args.ideal, clip=True)
    elapsed = time.perf_counter() - start
    print(
        f"{spec.name}: {len(spec.neutral)} vertices, {len(spec.actuators)} actuators; "
        f"{sum(report.frames)} frames from {', '.join(report.sequences)}; "
        f"{'ideal servos' if args.ideal else 'servo dynamics'} ({spec.servo_model}); {elapsed:.1f} s"
    )
    print(f"{'region':8s} {'vertices':>8s} {'median':>8s} {'mean':>8s} {'p95':>8s}  [mm]")
    for name, stats in report.regions.items():
        print(
            f"{name:8s} {stats.vertices:8d} {stats.median_mm:8.3f} {stats.mean_mm:8.3f} "
            f"{stats.p95_mm:8.3f}"
        )
    worst = max((s.median_mm, n) for n, s in report.regions.items())
    print(f"worst region median: {worst[0]:.3f} mm ({worst[1]}; target <= 1.5 mm)")
    args.out.mkdir(parents=True, exist_ok=True)
    report.to_json(args.out / "tracking.json")
    tracking_violin_plot(report, args.out / "tracking.png")
    print(f"wrote {args.out / 'tracking.json'} and {args.out / 'tracking.png'}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
