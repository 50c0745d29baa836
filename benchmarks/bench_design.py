"""Design targets: `facekit design` end to end on the FLAME rig and on the default face.

Targets (issue: design layer): with <= 21 control points and <= 31 actuators, every region's
median error <= 1.0 mm and median relative error <= 0.2, overall relative error <= 0.15, and
`facekit design` end to end (start-up included) <= 60 s on a 2-core machine. For reference it
also prints a robot that does not move at all (every blendshape's error = its own size) and the
paper's physical medians.

With ``--zoo`` it designs every member of the rig zoo (``benchmarks/zoo.py``: FLAME variants
and default-face variants built into a cache folder) and prints each member's region table,
every blink, the time against the zoo's target (<= 120 s up to 10k vertices, <= 60 s FLAME)
and a summary table at the end.

Usage: python benchmarks/bench_design.py [--rig PATH ...] [--zoo [NAME ...]] [--out DIR]
       [-- extra facekit design args]
"""

from __future__ import annotations

import argparse
import json
import os
import subprocess
import sys
import tempfile
import time
from pathlib import Path

from reference import SHARED_DATA

from facekit.spec import load_spec

ROOT = Path(__file__).resolve().parents[1]
FLAME = SHARED_DATA / "flame-arkit"
DEFAULT_FACE = ROOT / "meshes" / "default_face"
PAPER_PHYSICAL_MEDIAN_MM = "nose 1.76 ... jaw 8.63"


def run_design(rig: Path, out: Path, extra: list[str]) -> tuple[float, dict]:
    started = time.perf_counter()
    command = [
        sys.executable,
        "-m",
        "facekit.cli",
        "design",
        str(rig),
        "--out",
        str(out),
        "--quiet",
        *extra,
    ]
    completed = subprocess.run(
        command, capture_output=True, text=True, env={**os.environ, "PYTHONUNBUFFERED": "1"}
    )
    seconds = time.perf_counter() - started
    if completed.returncode != 0:
        raise SystemExit(f"facekit design failed on {rig}:\n{completed.stderr}")
    print(completed.stdout)
    return seconds, json.loads((out / "report.json").read_text())


def standing_still(report: dict) -> dict[str, float]:
    by_region: dict[str, list[float]] = {}
    for row in report["blendshapes"].values():
        by_region.setdefault(row["region"], []).append(row["target_rms_mm"])
    import numpy as np

    return {region: float(np.median(values)) for region, values in by_region.items()}


def linear_capacity_bound(rig_path: Path, degrees_of_freedom: int) -> dict:
    """The best any robot with this many servos could do to first order.

    Near neutral a robot's skin moves in the span of its servos' fields, so its blendshapes can
    at best be the projection of the targets onto the best subspace of that dimension: a
    weighted PCA of the blendshapes (each weighted as the optimiser weights it). Local servos,
    shared skinning weights and bounds can only do worse.
    """
    import numpy as np

    from facekit.design.loss_weights import blendshape_loss_weights
    from facekit.design.validation import motion_space_report
    from facekit.rig.loading import load_rig

    rig = load_rig(rig_path)
    weights = blendshape_loss_weights(rig)  # the design's default, derived from the rig
    matrix = rig.displacements.reshape(len(weights), -1) * weights[:, None]
    u, singular, vt = np.linalg.svd(matrix, full_matrices=False)
    k = degrees_of_freedom
    best = ((u[:, :k] * singular[:k]) @ vt[:k] / weights[:, None]).reshape(rig.displacements.shape)
    report = motion_space_report(rig.blendshape_names, best, rig.displacements, 0, k, 0.0)
    return {"regions": report.regions, "relative_error": report.relative_error}


def run_zoo(args: argparse.Namespace) -> int:
    """Design every zoo member; print its region table, blinks and time, then a summary."""
    import numpy as np
    import zoo

    targets = zoo.TARGETS
    names = tuple(args.zoo) or zoo.MEMBERS
    members = zoo.build_zoo(args.cache or zoo.default_cache(), names)
    summary = []
    failures = 0
    with tempfile.TemporaryDirectory() as scratch:
        base = args.out or Path(scratch)
        for name, rig in members.items():
            out = base / name
            load_before = os.getloadavg()[0]
            seconds, report = run_design(rig, out, args.extra)
            load = (load_before + os.getloadavg()[0]) / 2
            vertices = len(np.load(out / "robot.npz")["neutral"])
            limit = targets.time_limit(name, vertices)
            regions = report["regions"]
            blinks = {
                n: row["relative"]
                for n, row in report["blendshapes"].items()
                if n.startswith("eyeBlink")
            }
            checks = [
                all(
                    targets.region_met(r["median_mm"], r["median_relative"])
                    for r in regions.values()
                ),
                report["relative_error"] <= targets.overall,
                all(v <= targets.blink for v in blinks.values()),
                limit is None or seconds <= limit,
            ]
            failures += checks.count(False)
            print(
                f"== {name}: {vertices} vertices; overall {report['relative_error']:.3f}; "
                + ", ".join(f"{n} {v:.3f}" for n, v in blinks.items())
                + f"; {seconds:.1f} s at load {load:.1f} (limit {limit or 'none'} s); "
                + ("PASS" if all(checks) else "FAIL")
            )
            summary.append(
                (
                    name,
                    vertices,
                    regions,
                    report["relative_error"],
                    blinks,
                    seconds,
                    load,
                    all(checks),
                )
            )
    print()
    order = ("eye", "brow", "nose", "cheek", "mouth", "jaw")
    print("| member | vertices | " + " | ".join(f"{r} mm / rel" for r in order)
          + " | overall | worst blink | s | load | pass |")  # fmt: skip
    print("|---" * (len(order) + 7) + "|")
    for name, vertices, regions, overall, blinks, seconds, load, ok in summary:
        cells = [
            f"{regions[r]['median_mm']:.2f} / {regions[r]['median_relative']:.3f}"
            if r in regions
            else "-"
            for r in order
        ]
        worst = max(blinks.values()) if blinks else float("nan")
        print(f"| {name} | {vertices} | " + " | ".join(cells)
              + f" | {overall:.3f} | {worst:.3f} | {seconds:.0f} | {load:.1f} | {'yes' if ok else 'no'} |")  # fmt: skip
    print(
        f"load average now: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores (timings inflate under load)"
    )
    print(f"{failures} target(s) missed")
    return 0


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument(
        "--rig",
        action="append",
        type=Path,
        help="rig(s) to design (default: FLAME if present, default face)",
    )
    parser.add_argument(
        "--out", type=Path, help="keep the designs here (default: a temporary folder)"
    )
    parser.add_argument(
        "--zoo", nargs="*", metavar="NAME",
        help="design the rig zoo's members (all, or the ones named); see benchmarks/zoo.py",
    )  # fmt: skip
    parser.add_argument("--cache", type=Path, help="the zoo's build folder (default: zoo.py's)")
    parser.add_argument("extra", nargs="*", help="extra arguments for facekit design (after --)")
    args = parser.parse_args()
    if args.zoo is not None:
        return run_zoo(args)
    import zoo

    targets = zoo.TARGETS

    rigs = args.rig or ([FLAME] if (FLAME / "ABase.obj").exists() else []) + [DEFAULT_FACE]
    if not (FLAME / "ABase.obj").exists() and not args.rig:
        print(f"note: {FLAME} not found; FLAME figures skipped")
    failures = 0
    with tempfile.TemporaryDirectory() as scratch:
        base = args.out or Path(scratch)
        for rig in rigs:
            out = base / rig.name
            seconds, report = run_design(rig, out, args.extra)
            still = standing_still(report)
            print(
                f"== {rig.name}: {report['control_points']} control points, {report['actuators']} actuators"
            )
            print(
                f"{'region':<8}{'median mm':>10}{'rel':>7}{'still mm':>10}  target <= {targets.region_mm:g} mm and <= {targets.region_relative:g}"
            )
            for region, row in report["regions"].items():
                ok = targets.region_met(row["median_mm"], row["median_relative"])
                failures += not ok
                print(
                    f"{region:<8}{row['median_mm']:>10.3f}{row['median_relative']:>7.3f}{still[region]:>10.3f}  {'PASS' if ok else 'FAIL'}"
                )
            ok = report["relative_error"] <= targets.overall
            failures += not ok
            print(
                f"overall relative error {report['relative_error']:.3f} (target <= {targets.overall:g}): {'PASS' if ok else 'FAIL'}"
            )
            limit = targets.flame_s
            ok = seconds <= limit
            failures += not ok
            print(
                f"end to end {seconds:.1f} s incl. start-up (optimiser {report['seconds']:.1f} s; target <= {limit:g} s): {'PASS' if ok else 'FAIL'}"
            )
            print(
                f"load average now: {os.getloadavg()[0]:.2f} on {os.cpu_count()} cores (timings inflate under load)"
            )
            face_servos = sum(1 for a in load_spec(out).actuators if a.module != "neck")
            bound = linear_capacity_bound(rig, face_servos)
            medians = ", ".join(
                f"{r} {v['median_relative']:.2f}" for r, v in bound["regions"].items()
            )
            print(
                f"first-order bound for any robot with {face_servos} face servos (weighted PCA): "
                f"median relative {medians}; overall {bound['relative_error']:.3f}"
            )
            print()
    print(f"paper, physical robot: motion-space medians {PAPER_PHYSICAL_MEDIAN_MM} mm")
    print(f"{failures} target(s) missed")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
