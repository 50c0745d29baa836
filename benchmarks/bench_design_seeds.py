"""Design margins on faces like the zoo's: each member designed under several placement seeds.

The design targets (issue 11: every region's median <= 0.2 relative and <= 1.0 mm, overall
relative error <= 0.15, every blink <= 0.2) are measured by the reporter on faces we do not
have, so a zoo member that passes by a hair (``flame_face_no_eyes_cm`` 0.1495, eye 0.198, on
main ded9259) says little about the next face of its kind. Another placement seed
(``DesignOptions(seed=...)``, the k-means seeding of the control points) gives a face of the
same kind a new robot layout at no cost in realism: on ded9259 seeds 1 and 2 of the two
eyeless FLAME members missed the eye goal (0.204-0.206) and three of the four also the
overall one. This designs each member under each seed with the library defaults otherwise
(as ``facekit design`` runs them, in-process) and prints the overall error, each region's
median, the worst blink, the rounds run, the time and which targets are missed, then a
summary: how many (member, seed) designs meet every target, and the least margin to each goal.

Usage: python benchmarks/bench_design_seeds.py [--zoo NAME ...] [--seeds 0 1 2] [--cache DIR]
"""

from __future__ import annotations

import argparse
import os
import time
from pathlib import Path

import zoo

from facekit.design.optimise import DesignOptions, design_robot
from facekit.rig.loading import load_rig

#: The members whose margins were thinnest on ded9259 (the eyeless FLAME faces).
DEFAULT_MEMBERS: tuple[str, ...] = ("flame_face_no_eyes_cm", "flame_static_eyes")


def design_row(rig_path: Path, seed: int) -> dict:
    """One design's figures: overall, region medians (relative, mm), worst blink, rounds, s."""
    rig = load_rig(rig_path)
    started = time.perf_counter()
    result = design_robot(rig, DesignOptions(seed=seed))
    seconds = time.perf_counter() - started
    report = result.report
    blinks = [s.relative for s in report.shapes if s.name.startswith("eyeBlink")]
    rounds = sum(1 for line in result.history if line.startswith("commands ") and ": rel" in line)
    return {
        "overall": report.relative_error,
        "regions": {r: row["median_relative"] for r, row in report.regions.items()},
        "mm": {r: row["median_mm"] for r, row in report.regions.items()},
        "blink": max(blinks) if blinks else float("nan"),
        "rounds": rounds,
        "seconds": seconds,
    }


def missed(row: dict) -> list[str]:
    """The targets a design misses, described."""
    targets = zoo.TARGETS
    out = [f"overall {row['overall']:.4f}"] if row["overall"] > targets.overall else []
    out += [f"{r} {v:.3f}" for r, v in row["regions"].items() if v > targets.region_relative]
    out += [f"{r} {v:.2f} mm" for r, v in row["mm"].items() if v > targets.region_mm]
    if row["blink"] > targets.blink:
        out.append(f"blink {row['blink']:.3f}")
    return out


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--zoo", nargs="+", metavar="NAME", default=list(DEFAULT_MEMBERS))
    parser.add_argument("--seeds", nargs="+", type=int, default=[0, 1, 2])
    parser.add_argument("--cache", type=Path, help="the zoo's build folder (default: zoo.py's)")
    args = parser.parse_args()
    unknown = sorted(set(args.zoo) - set(zoo.MEMBERS))
    if unknown:
        parser.error(f"unknown zoo member(s) {unknown}; valid: {', '.join(zoo.MEMBERS)}")
    if any(seed < 0 for seed in args.seeds):
        parser.error(f"--seeds must be >= 0, got {args.seeds}")
    members = zoo.build_zoo(args.cache or zoo.default_cache(), tuple(args.zoo))
    if not members:
        print("no zoo member could be built (no FLAME rig in ../shared/data?): nothing measured")
        return 0
    order = ("eye", "brow", "nose", "cheek", "mouth", "jaw")
    print(
        "| member | seed | overall | "
        + " | ".join(order)
        + " | worst blink | rounds | s | load | missed |"
    )
    print("|---" * (len(order) + 8) + "|")
    rows = []
    for name, path in members.items():
        for seed in args.seeds:
            load = os.getloadavg()[0]
            row = design_row(path, seed)
            rows.append(row)
            cells = [f"{row['regions'][r]:.3f}" if r in row["regions"] else "-" for r in order]
            print(
                f"| {name} | {seed} | {row['overall']:.4f} | " + " | ".join(cells)
                + f" | {row['blink']:.3f} | {row['rounds']} | {row['seconds']:.0f} | {load:.1f} | "
                + (", ".join(missed(row)) or "none") + " |",
                flush=True,
            )  # fmt: skip
    passed = sum(1 for row in rows if not missed(row))
    worst_region = max(max(row["regions"].values()) for row in rows)
    worst_overall = max(row["overall"] for row in rows)
    print(
        f"{passed} of {len(rows)} designs meet every target; worst overall {worst_overall:.4f} "
        f"(goal {zoo.TARGETS.overall:g}), worst region median {worst_region:.3f} "
        f"(goal {zoo.TARGETS.region_relative:g})"
    )
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
