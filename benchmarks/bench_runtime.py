"""Runtime benchmarks: IK throughput (batch), streaming worst case, blendshape reach.

Usage::

    python benchmarks/bench_runtime.py [--spec DIR] [--frames 20000]

``--spec`` takes an exported design (``facekit design ... --out DIR``); without it a synthetic
face of the default face's size is built (5023 vertices, 21 control points with a rotating jaw
and eyeballs, 31 face actuators, 3 neck actuators, 51 blendshapes reached by FK).
Coefficients come from the paper model's speech clips in ``../shared/data/speech`` where
present (tiled to ``--frames``), else from a smooth random stream.
"""

from __future__ import annotations

import argparse
import math
import os
import sys
import time
from pathlib import Path

import numpy as np
from reference import SHARED_DATA

from facekit.arkit import BLENDSHAPE_NAMES
from facekit.kinematics import skin_displacements
from facekit.runtime.decoder import RobotDecoder
from facekit.runtime.ik import build_ik
from facekit.runtime.simulator import Simulator
from facekit.spec import RobotSpec, load_spec
from facekit.spec.actuators import Actuator
from facekit.spec.control_points import ControlPoint, normal_aligned_frame
from facekit.spec.servo import ServoChannel

SPEECH = SHARED_DATA / "speech"


def synthetic_face_spec(seed: int = 0, num_vertices: int = 5023) -> RobotSpec:
    """A face-sized synthetic robot: half ellipsoid skin, 19 handles, jaw, two eyeballs."""
    rng = np.random.default_rng(seed)
    theta = rng.uniform(-1.2, 1.2, num_vertices)
    phi = rng.uniform(-1.0, 1.0, num_vertices)
    neutral = np.column_stack(
        [0.07 * np.sin(theta) * np.cos(phi), 0.1 * np.sin(phi), 0.08 * np.cos(theta) * np.cos(phi)]
    )
    faces = np.array([[0, 1, 2]])
    groups = ["brow"] * 4 + ["eyelid"] * 4 + ["nose"] * 2 + ["cheek"] * 2 + ["mouth"] * 7
    handles = rng.choice(num_vertices, len(groups), replace=False)
    points: list[ControlPoint] = []
    for k, (group, vertex) in enumerate(zip(groups, handles, strict=True)):
        normal = neutral[vertex] / np.linalg.norm(neutral[vertex])
        points.append(
            ControlPoint(
                f"{group}_{k}",
                group,
                "skin",
                neutral[vertex],
                normal_aligned_frame(normal),
                np.array([[-6.0, 6], [-6, 6], [-3, 3]]),
                np.array([[-5.0, 5], [-5, 5], [-5, 5]]),
                vertex=int(vertex),
            )
        )
    points.append(
        ControlPoint("jaw", "jaw", "joint", np.array([0.0, 0.02, -0.02]), np.eye(3),
                     np.array([[-3.0, 3], [-3, 3], [-3, 3]]), np.array([[-5.0, 30], [-8, 8], [-8, 8]]))
    )  # fmt: skip
    for side, x in (("left", 0.03), ("right", -0.03)):
        points.append(
            ControlPoint(f"eyeball_{side}", "eyeball", "joint", np.array([x, 0.03, 0.05]),
                         np.eye(3), np.zeros((3, 2)), np.array([[-25.0, 25], [-25, 25], [0, 0]]))
        )  # fmt: skip
    pivots = np.stack([p.pivot for p in points])
    weights = np.zeros((num_vertices, len(points)))
    for j, p in enumerate(points[:-3]):
        weights[:, j] = np.exp(-((np.linalg.norm(neutral - p.pivot, axis=1) / 0.012) ** 2))
    lower_face = neutral[:, 1] < -0.02
    weights[lower_face, len(points) - 3] = 1.0
    near_eyes = [np.linalg.norm(neutral - pivots[-2 + s], axis=1) < 0.012 for s in range(2)]
    for s in range(2):
        weights[near_eyes[s], len(points) - 2 + s] = 1.0
    weights /= np.maximum(weights.sum(axis=1, keepdims=True), 1.0)
    weights[weights < 1e-3] = 0.0
    actuators: list[Actuator] = []
    channel = 0

    def add(name, point, pose, lower, transmission="pulley", half=30.0):
        nonlocal channel
        actuators.append(
            Actuator(name, "jaw" if point == "jaw" else "face", point, np.asarray(pose, float),
                     lower, 1.0, transmission, 12.0, half,
                     ServoChannel(channel // 16, channel % 16))
        )  # fmt: skip
        channel += 1

    for p in points[:-3]:
        add(f"{p.name}.a0", p.name, [0, 0, 0, 0.004, 0.002 * rng.normal(), 0.0], -1.0)
        if p.group in ("mouth", "brow", "cheek", "eyelid") and len(actuators) < 25:
            add(f"{p.name}.a1", p.name, [0, 0, 0, 0.0, 0.004, 0.001], 0.0, "rocker", 20.0)
    add("jaw.open", "jaw", [np.radians(25.0), 0, 0, 0, 0, 0], 0.0, "linkage", 25.0)
    add("jaw.side", "jaw", [0, np.radians(6.0), 0, 0, 0, 0], -1.0, "linkage", 20.0)
    add("jaw.forward", "jaw", [0, 0, 0, 0, 0, 0.003], -1.0, "linkage", 20.0)
    for side in ("left", "right"):
        add(f"eyeball_{side}.yaw", f"eyeball_{side}", [0, np.radians(25.0), 0, 0, 0, 0], -1.0,
            "linkage", 30.0)  # fmt: skip
        add(f"eyeball_{side}.pitch", f"eyeball_{side}", [np.radians(20.0), 0, 0, 0, 0, 0], -1.0,
            "linkage", 30.0)  # fmt: skip
    num_face = len(actuators)
    for k, axis in enumerate((1, 0, 2)):
        pose = np.zeros(6)
        pose[axis] = np.radians(30.0)
        actuators.append(
            Actuator(f"neck.{k}", "neck", "", pose, -1.0, 1.0, "linkage", 20.0, 30.0,
                     ServoChannel(3, k))
        )  # fmt: skip
    commands = np.zeros((len(BLENDSHAPE_NAMES), len(actuators)))
    lower = np.array([a.lower for a in actuators])
    for b in range(len(BLENDSHAPE_NAMES)):
        chosen = rng.choice(num_face, 3, replace=False)
        commands[b, chosen] = rng.uniform(lower[chosen], 1.0) * 0.8
    jaw_open = BLENDSHAPE_NAMES.index("jawOpen")
    commands[jaw_open] = 0.0
    commands[jaw_open, [a.name for a in actuators].index("jaw.open")] = 1.0
    index = {p.name: j for j, p in enumerate(points)}
    matrix = np.zeros((6 * len(points), len(actuators)))
    for a, actuator in enumerate(actuators[:num_face]):
        j = index[actuator.control_point]
        matrix[6 * j : 6 * j + 6, a] = actuator.pose_per_unit
    poses = (commands @ matrix.T).reshape(len(commands), len(points), 6)
    frames = np.stack([p.frame for p in points])
    reached = skin_displacements(neutral, weights, pivots, frames, poses)
    moving = np.linalg.norm(reached, axis=2).max(axis=0) > 2e-4
    regions = np.where(moving, np.where(lower_face, "mouth", "brow"), "static")
    regions[lower_face & (neutral[:, 1] < -0.06)] = "jaw"
    return RobotSpec(
        name="synthetic-face", control_points=tuple(points), actuators=tuple(actuators),
        neutral=neutral, faces=faces, blendshape_names=BLENDSHAPE_NAMES, blendshapes=reached,
        target_blendshapes=reached, blendshape_commands=commands, weights=weights,
        vertex_regions=regions,
    )  # fmt: skip


def speech_coefficients(frames: int) -> tuple[np.ndarray, str]:
    """(frames, 51) coefficients: the paper model's clips tiled, or a smooth random stream."""
    clips = sorted(SPEECH.glob("*.openroboexp.txt")) if SPEECH.is_dir() else []
    if clips:
        from facekit.coefficients import read_coefficients

        data = np.concatenate([read_coefficients(p).values for p in clips])
        data = np.clip(data, 0.0, 1.0)
        return np.resize(data, (frames, data.shape[1])), f"{len(clips)} speech clips, tiled"
    rng = np.random.default_rng(1)
    walk = np.cumsum(rng.normal(0, 0.05, (frames, len(BLENDSHAPE_NAMES))), axis=0)
    return (np.sin(walk) + 1) / 2 * 0.6, "smooth random stream"


def main() -> int:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--spec", type=Path, help="exported design folder")
    parser.add_argument("--frames", type=int, default=20000)
    args = parser.parse_args()
    start = time.perf_counter()
    spec = load_spec(args.spec) if args.spec else synthetic_face_spec()
    print(f"load average {os.getloadavg()[0]:.1f} on {os.cpu_count()} cores")
    print(f"spec: {args.spec or 'synthetic face'} ({len(spec.neutral)} vertices, "
          f"{len(spec.control_points)} control points, {len(spec.actuators)} actuators, "
          f"{len(spec.blendshape_names)} blendshapes); loaded in {time.perf_counter() - start:.2f} s")  # fmt: skip
    coefficients, source = speech_coefficients(args.frames)
    print(f"coefficients: {args.frames} frames from {source}")

    start = time.perf_counter()
    ik = build_ik(spec)
    print(f"build_ik: {(time.perf_counter() - start) * 1e3:.0f} ms")

    stream = build_ik(spec)
    times, best = [], []
    for frame in coefficients[:3000]:
        start_state = stream.previous
        repeats = []
        for _ in range(3):  # the same frame from the same state: the minimum drops load noise
            stream.reset(start_state)
            tick = time.process_time()
            stream.solve(frame)
            repeats.append(time.process_time() - tick)
        times.append(repeats[0])
        best.append(min(repeats))
    times_ms, best_ms = np.array(times) * 1e3, np.array(best) * 1e3
    print(
        f"IK streaming (CPU time per frame): median {np.median(times_ms):.3f} ms, "
        f"p99 {np.percentile(times_ms, 99):.3f} ms, p99.9 {np.percentile(times_ms, 99.9):.3f} ms, "
        f"worst {times_ms.max():.3f} ms over {len(times)} frames; best of 3 runs per frame: "
        f"median {np.median(best_ms):.3f} ms, worst {best_ms.max():.3f} ms (target worst < 2 ms)"
    )

    ik.solve_batch(coefficients[:2000])  # warm the active-set cache as a long file would
    ik.reset()
    start, cpu = time.perf_counter(), time.process_time()
    commands = ik.solve_batch(coefficients)
    elapsed, cpu = time.perf_counter() - start, time.process_time() - cpu
    print(f"IK batch: {args.frames / elapsed:,.0f} frames/s wall, {args.frames / cpu:,.0f} frames/s "
          f"per CPU second ({elapsed:.2f} s wall, {cpu:.2f} s CPU; target >= 10,000); "
          f"{ik.statistics}")  # fmt: skip

    decoder = RobotDecoder(spec)
    chunk = coefficients[:2000]
    start = time.perf_counter()
    decoder.decode(chunk, dtype=np.float32)
    elapsed = time.perf_counter() - start
    print(f"decoder: {len(chunk) / elapsed:,.0f} frames/s of (U, 3) skin")

    agreement = np.abs(stream.previous - commands[2999]) if args.frames >= 3000 else np.zeros(1)
    print(f"streaming vs batch at frame 2999: max |du| {agreement.max():.2e}")

    rate = spec.control_rate_hz
    hold = max(1, math.ceil(0.5 * rate))
    worst_rms = 0.0
    worst_name = ""
    for b, name in enumerate(spec.blendshape_names):
        values = np.zeros((hold, len(BLENDSHAPE_NAMES)))
        values[:, BLENDSHAPE_NAMES.index(name)] = 1.0
        ik.reset()
        sim = Simulator(spec, dynamics=True)
        skin = sim.run(ik.solve_batch(values), with_skin=True).skin
        assert skin is not None
        rms = float(np.sqrt(np.mean(np.sum((skin[-1] - spec.blendshapes[b]) ** 2, axis=1)))) * 1e3
        if rms > worst_rms:
            worst_rms, worst_name = rms, name
    print(f"blendshape reach (weight 1 held {hold / rate:.2f} s, IK + dynamic sim + FK): worst RMS "
          f"{worst_rms:.2e} mm ({worst_name or '-'}; target <= 0.1 mm)")  # fmt: skip
    return 0


if __name__ == "__main__":
    sys.exit(main())
