"""Tracking validation in simulation (the paper's Fig. 7): how well the robot follows its target.

Each sequence's coefficients go through IK and the simulator (servo dynamics on by default);
per frame and per vertex region the error is the mean distance [mm] between the decoder's
reference skin (what the robot should show) and the simulated skin. The report gives each
region's median, mean and 95th percentile over all frames, as JSON and as a violin plot.
"""

from __future__ import annotations

import json
import math
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import VERTEX_REGIONS
from ..errors import OutputError, RuntimeLayerError
from ..spec.model import RobotSpec
from .decoder import RobotDecoder, as_coefficients
from .ik import build_ik
from .safety import COEFFICIENT_TOLERANCE, check_coefficients
from .simulator import Simulator

FloatArray = NDArray[np.float64]

#: Frames decoded and simulated at once (bounds memory for long sequences).
CHUNK_FRAMES = 256


@dataclass(frozen=True)
class RegionTracking:
    """Error statistics of one region over all frames [mm]."""

    median_mm: float
    mean_mm: float
    p95_mm: float
    max_mm: float
    vertices: int


@dataclass(frozen=True)
class TrackingReport:
    """Per-region tracking errors of a set of sequences.

    Attributes:
        robot: the spec's name.
        dynamics: whether servo dynamics were simulated.
        sequences: the sequences' names, in order.
        frames: frames per sequence.
        regions: region -> statistics, regions in :data:`facekit.arkit.VERTEX_REGIONS` order.
        errors_mm: region -> (frames,) per-frame mean vertex error over all sequences [mm].
        servo_model: the simulated servo model's parameters (empty for ideal servos).
    """

    robot: str
    dynamics: bool
    sequences: tuple[str, ...]
    frames: tuple[int, ...]
    regions: dict[str, RegionTracking]
    errors_mm: dict[str, FloatArray]
    servo_model: dict[str, float] = field(default_factory=dict)

    def summary(self) -> dict[str, Any]:
        """A JSON-ready dict (statistics only, no per-frame arrays)."""
        return {
            "robot": self.robot,
            "dynamics": self.dynamics,
            "servo_model": self.servo_model,
            "sequences": dict(zip(self.sequences, self.frames, strict=True)),
            "regions": {name: vars(stats) for name, stats in self.regions.items()},
        }

    def to_json(self, path: str | os.PathLike[str]) -> Path:
        """Write :meth:`summary` as JSON (atomically)."""
        destination = Path(path)
        text = json.dumps(self.summary(), indent=2) + "\n"
        return _write_atomically(destination, text.encode("utf-8"))

    def plot_violin(self, path: str | os.PathLike[str], title: str | None = None) -> Path:
        """Violin plot of the per-frame errors per region (Fig. 7 style) as PNG."""
        from ..viz.plots import region_violin_plot

        names = [n for n in self.regions if n != "static"] or list(self.regions)
        return region_violin_plot(
            {n: self.errors_mm[n] for n in names},
            path,
            "tracking error [mm]",
            title or f"{self.robot}: {'servo dynamics' if self.dynamics else 'ideal servos'}",
        )


def _write_atomically(destination: Path, data: bytes) -> Path:
    folder = destination.parent if str(destination.parent) else Path(".")
    if not folder.is_dir():
        raise OutputError(f"{destination}: folder {folder} does not exist")
    temporary = folder / f".{destination.name}.part"
    try:
        temporary.write_bytes(data)
        os.replace(temporary, destination)
    except OSError as error:
        temporary.unlink(missing_ok=True)
        raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
    return destination


def _named_sequences(
    sequences: Any, rate_hz: float
) -> list[tuple[str, FloatArray, FloatArray | None]]:
    """(name, (T, 51) coefficients at ``rate_hz``, head pose or None) for each sequence."""
    from ..coefficients import CoefficientSequence, resample

    if isinstance(sequences, Mapping):
        items = list(sequences.items())
    elif isinstance(sequences, (CoefficientSequence, np.ndarray)):
        items = [("sequence 0", sequences)]
    elif isinstance(sequences, Iterable):
        items = [(f"sequence {k}", s) for k, s in enumerate(sequences)]
    else:
        raise RuntimeLayerError(
            "sequences must be CoefficientSequences or (T, 51) arrays (a list, a dict by name, "
            f"or one), got {type(sequences).__name__}"
        )
    out = []
    for name, sequence in items:
        if isinstance(sequence, CoefficientSequence):
            if abs(sequence.rate_hz - rate_hz) > 1e-9:
                sequence = resample(sequence, rate_hz)
            out.append((str(name), sequence.values, sequence.head_pose))
        else:
            values = as_coefficients(sequence, what=f"sequence {name!r}")
            out.append((str(name), np.atleast_2d(values), None))
    if not out:
        raise RuntimeLayerError("validate_tracking needs at least one sequence")
    return out


def validate_tracking(
    spec: RobotSpec,
    sequences: Any,
    dynamics: bool = True,
    *,
    region_weights: dict[str, float] | None = None,
    clip: bool = False,
) -> TrackingReport:
    """Run sequences through IK and the simulator and measure the tracking error per region.

    Args:
        spec: the robot.
        sequences: a :class:`facekit.coefficients.CoefficientSequence` or a (T, 51) array at
            the control rate, or a list of them, or a dict name -> one of them. Sequences at
            other rates are resampled to ``spec.control_rate_hz``.
        dynamics: simulate servo dynamics (else ideal servos).
        region_weights: passed to :func:`facekit.runtime.ik.build_ik`.
        clip: clip out-of-range coefficients (a model's overshoot) instead of refusing them.

    Returns:
        The report; each sequence starts from the neutral pose.

    Raises:
        SafetyError: out-of-range coefficients without ``clip``.
    """
    named = _named_sequences(sequences, spec.control_rate_hz)
    decoder = RobotDecoder(spec)
    ik = build_ik(spec, region_weights=region_weights)
    simulator = Simulator(spec, dynamics=dynamics)
    present = [r for r in VERTEX_REGIONS if np.any(spec.vertex_regions == r)]
    masks = {r: spec.vertex_regions == r for r in present}
    errors: dict[str, list[FloatArray]] = {r: [] for r in present}
    tolerance = math.inf if clip else COEFFICIENT_TOLERANCE
    for _, values, head in named:
        coefficients = check_coefficients(values, tolerance=tolerance)
        ik.reset()
        simulator.reset()
        for start in range(0, len(coefficients), CHUNK_FRAMES):
            part = slice(start, start + CHUNK_FRAMES)
            commands = ik.solve_batch(coefficients[part], None if head is None else head[part])
            skin = simulator.run(commands, with_skin=True).skin
            assert skin is not None
            distance = np.linalg.norm(skin - decoder.decode(coefficients[part]), axis=2) * 1e3
            for region, mask in masks.items():
                errors[region].append(distance[:, mask].mean(axis=1))
    per_frame = {r: np.concatenate(errors[r]) for r in present}
    regions = {
        r: RegionTracking(
            median_mm=float(np.median(e)),
            mean_mm=float(np.mean(e)),
            p95_mm=float(np.percentile(e, 95)),
            max_mm=float(np.max(e)),
            vertices=int(masks[r].sum()),
        )
        for r, e in per_frame.items()
    }
    return TrackingReport(
        robot=spec.name,
        dynamics=bool(dynamics),
        sequences=tuple(n for n, _, _ in named),
        frames=tuple(len(v) for _, v, _ in named),
        regions=regions,
        errors_mm=per_frame,
        servo_model=dict(vars(spec.servo_model)) if dynamics else {},
    )
