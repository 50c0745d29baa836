"""Tracking validation in simulation (the paper's Fig. 7): how well the robot follows its target.

Each sequence goes through the one offline pipeline
(:func:`facekit.runtime.pipeline.simulate_sequence`, the same as ``facekit simulate`` and the
viewer; servo dynamics on by default); per frame and per vertex region the error is the mean distance [mm] between the decoder's
reference skin (what the robot should show) and the simulated skin. The report gives each
region's median, mean and 95th percentile over all frames, as JSON (its violin plot is
:func:`facekit.viz.plots.tracking_violin_plot`: the runtime draws nothing).
"""

from __future__ import annotations

import json
import os
from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
from numpy.typing import NDArray

from ..arkit import VERTEX_REGIONS
from ..atomic import atomic_write
from ..coefficients import CoefficientSequence
from ..errors import OutputError, RuntimeLayerError
from ..spec.model import RobotSpec
from .decoder import RobotDecoder
from .ik import build_ik
from .pipeline import PipelineOptions, SimulationResult, simulate_sequence, skin_chunks

FloatArray = NDArray[np.float64]

#: One sequence as :func:`validate_tracking` takes it: a sequence (any rate) or a (T, 51)
#: array at the control rate.
SequenceInput = CoefficientSequence | FloatArray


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
        """Write :meth:`summary` as JSON (:func:`facekit.atomic.atomic_write`)."""
        destination = Path(path)
        text = json.dumps(self.summary(), indent=2) + "\n"
        try:
            with atomic_write(destination) as stream:
                stream.write(text)
        except OSError as error:
            raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
        return destination


def _named_sequences(
    sequences: SequenceInput | Mapping[str, SequenceInput] | Iterable[SequenceInput],
) -> list[tuple[str, SequenceInput]]:
    """(name, sequence) for each of the sequences given."""
    if isinstance(sequences, Mapping):
        items = [(str(name), s) for name, s in sequences.items()]
    elif isinstance(sequences, (CoefficientSequence, np.ndarray)):
        items = [("sequence 0", sequences)]
    elif isinstance(sequences, Iterable):
        items = [(f"sequence {k}", s) for k, s in enumerate(sequences)]
    else:
        raise RuntimeLayerError(
            "sequences must be CoefficientSequences or (T, 51) arrays (a list, a dict by name, "
            f"or one), got {type(sequences).__name__}"
        )
    if not items:
        raise RuntimeLayerError("validate_tracking needs at least one sequence")
    return [
        (name, s if isinstance(s, CoefficientSequence) else np.atleast_2d(np.asarray(s, float)))
        for name, s in items
    ]


def tracking_from_results(
    spec: RobotSpec, results: Mapping[str, SimulationResult]
) -> TrackingReport:
    """The tracking report of sequences already run through the offline pipeline.

    Args:
        spec: the robot they were simulated on.
        results: name -> :func:`facekit.runtime.pipeline.simulate_sequence`'s result, all with
            the same ``dynamics``.

    Raises:
        RuntimeLayerError: no results, or results with and without servo dynamics.
    """
    if not results:
        raise RuntimeLayerError("a tracking report needs at least one simulated sequence")
    dynamics = {r.dynamics for r in results.values()}
    if len(dynamics) != 1:
        raise RuntimeLayerError("the sequences were simulated with and without servo dynamics")
    decoder = RobotDecoder(spec)
    present = [r for r in VERTEX_REGIONS if np.any(spec.vertex_regions == r)]
    masks = {r: spec.vertex_regions == r for r in present}
    errors: dict[str, list[FloatArray]] = {r: [] for r in present}
    for result in results.values():
        values = result.sequence.values
        for part, skin in skin_chunks(spec, result):
            distance = np.linalg.norm(skin - decoder.decode(values[part]), axis=2) * 1e3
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
    with_dynamics = dynamics.pop()
    return TrackingReport(
        robot=spec.name,
        dynamics=with_dynamics,
        sequences=tuple(results),
        frames=tuple(r.num_frames for r in results.values()),
        regions=regions,
        errors_mm=per_frame,
        servo_model=dict(vars(spec.servo_model)) if with_dynamics else {},
    )


def validate_tracking(
    spec: RobotSpec,
    sequences: SequenceInput | Mapping[str, SequenceInput] | Iterable[SequenceInput],
    dynamics: bool = True,
    *,
    region_weights: dict[str, float] | None = None,
    clip: bool = False,
    strict: bool = False,
) -> TrackingReport:
    """Run sequences through the offline pipeline and measure the tracking error per region.

    Args:
        spec: the robot.
        sequences: a :class:`facekit.coefficients.CoefficientSequence` (any rate) or a
            (T, 51) array at the control rate, or a list of them, or a dict name -> one of them.
        dynamics: simulate servo dynamics (else ideal servos).
        region_weights: passed to :func:`facekit.runtime.ik.build_ik`.
        clip: clip every out-of-range coefficient (the value rule's ``--clip``).
        strict: refuse any coefficient outside [0, 1].

    Returns:
        The report; each sequence starts from the neutral pose.

    Raises:
        SafetyError: coefficients the value rule refuses.
    """
    named = _named_sequences(sequences)
    options = PipelineOptions(
        dynamics=dynamics, clip=clip, strict=strict, region_weights=region_weights
    )
    ik = build_ik(spec, region_weights=region_weights)
    results = {
        name: simulate_sequence(spec, sequence, options, source=name, ik=ik)
        for name, sequence in named
    }
    return tracking_from_results(spec, results)
