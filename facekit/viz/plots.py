"""Matplotlib figures in the style of the paper: per-region violin plots of errors.

Figures are rendered with the Agg backend (no display) and written atomically.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..atomic import atomic_path
from ..errors import OutputError
from ..tolerances import NONZERO_FLOOR, PLOT_SPREAD_RELATIVE

if TYPE_CHECKING:
    from ..coefficients import CoefficientSequence
    from ..runtime.tracking import TrackingReport
    from ..spec.model import RobotSpec


def save_figure(figure: Any, path: str | os.PathLike[str]) -> Path:
    """Write a matplotlib figure as PNG atomically (:func:`facekit.atomic.atomic_path`), close it."""
    import matplotlib.pyplot as plt

    destination = Path(path)
    try:
        with atomic_path(destination, suffix=".png") as temporary:
            figure.savefig(temporary, format="png")
    except OSError as error:
        raise OutputError(f"{destination}: cannot be written ({error.strerror})") from None
    finally:
        plt.close(figure)
    return destination


def region_violin_plot(
    values: Mapping[str, Sequence[float] | np.ndarray],
    path: str | os.PathLike[str],
    ylabel: str,
    title: str,
    reference: Mapping[str, float] | None = None,
) -> Path:
    """Violin plot of error samples per facial region, medians labelled (Figs. 6-7 style).

    Args:
        values: region -> error samples (e.g. per-blendshape RMS errors [mm]).
        path: PNG to write.
        ylabel: y-axis label with units.
        title: figure title.
        reference: optional region -> a reference value (e.g. the paper's physical median),
            drawn as a short dashed line.
    """
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    names = [name for name, data in values.items() if len(data)]
    data = [np.asarray(values[name], dtype=np.float64) for name in names]
    figure, axes = plt.subplots(figsize=(1.2 * max(len(names), 1) + 2.0, 3.6), dpi=150)
    if names:
        # A violin needs spread; single samples are shown as points.
        spread = [
            d
            if np.ptp(d) > 0
            else np.concatenate([d, d * (1 + PLOT_SPREAD_RELATIVE) + NONZERO_FLOOR])
            for d in data
        ]
        parts = axes.violinplot(spread, showmedians=True, showextrema=False, widths=0.8)
        colours = plt.get_cmap("tab10")
        bodies: list[Any] = parts["bodies"]  # type: ignore[assignment]
        for k, body in enumerate(bodies):
            body.set_facecolor(colours(k % 10))
            body.set_edgecolor("black")
            body.set_alpha(0.6)
        parts["cmedians"].set_color("black")
        for k, samples in enumerate(data, start=1):
            axes.scatter(np.full(len(samples), k), samples, s=6, color="black", alpha=0.5, zorder=3)
            axes.text(
                k,
                float(np.max(samples)),
                f"{np.median(samples):.2f}",
                ha="center",
                va="bottom",
                fontsize=7,
            )
            if reference and names[k - 1] in reference:
                axes.hlines(
                    reference[names[k - 1]],
                    k - 0.35,
                    k + 0.35,
                    colors="red",
                    linestyles="dashed",
                    linewidth=1,
                )
        axes.set_xticks(range(1, len(names) + 1), names)
    axes.set_ylabel(ylabel)
    axes.set_ylim(bottom=0.0)
    axes.set_title(title, fontsize=9)
    axes.grid(axis="y", alpha=0.3)
    figure.tight_layout()
    return save_figure(figure, path)


#: Channels drawn by :func:`coefficient_timeline_plot` when none are named: the most active.
TIMELINE_CHANNELS = 8


def tracking_violin_plot(
    report: TrackingReport, path: str | os.PathLike[str], title: str | None = None
) -> Path:
    """Violin plot of a tracking report's per-frame errors per region (Fig. 7 style) as PNG.

    Args:
        report: :func:`facekit.runtime.tracking.validate_tracking`'s report.
        path: PNG to write.
        title: figure title; default: the robot and whether servo dynamics were on.
    """
    names = [n for n in report.regions if n != "static"] or list(report.regions)
    return region_violin_plot(
        {n: report.errors_mm[n] for n in names},
        path,
        "tracking error [mm]",
        title or f"{report.robot}: {'servo dynamics' if report.dynamics else 'ideal servos'}",
    )


def _agg_pyplot() -> Any:
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def coefficient_timeline_plot(
    sequence: CoefficientSequence,
    path: str | os.PathLike[str],
    waveform: tuple[np.ndarray, float] | None = None,
    names: Sequence[str] | None = None,
    title: str = "ARKit coefficients",
) -> Path:
    """Coefficient curves over time under the speech waveform (the paper's Fig. 1).

    Args:
        sequence: a :class:`facekit.coefficients.CoefficientSequence`.
        path: PNG to write.
        waveform: optional (samples (N,), rate [Hz]) drawn above the curves on the same time
            axis (starting at the sequence's first frame).
        names: blendshapes to draw (any accepted spelling); default: the
            :data:`TIMELINE_CHANNELS` with the largest peak.
        title: figure title.

    Raises:
        InvalidChoiceError: a name is no spelling of an ARKit blendshape.
        CoefficientFileError: a name is ARKit's but not driven by facekit (``tongueOut``).
    """
    from ..arkit import BLENDSHAPE_NAMES, canonical_name

    plt = _agg_pyplot()
    values = np.asarray(sequence.values)
    time = np.asarray(sequence.time) - float(sequence.time[0])
    if names is None:
        peaks = values.max(axis=0)
        order = [int(i) for i in np.argsort(-peaks, kind="stable")[:TIMELINE_CHANNELS]]
        chosen = [BLENDSHAPE_NAMES[i] for i in sorted(order) if peaks[i] > 0] or [
            BLENDSHAPE_NAMES[order[0]]
        ]
    else:
        chosen = list(dict.fromkeys(canonical_name(n) for n in names))
    curves = [np.asarray(sequence.channel(n)) for n in chosen]
    labels = list(chosen)
    if names is None:  # one curve for channels that move identically (left/right pairs)
        kept: list[int] = []
        for k, curve in enumerate(curves):
            twin = next((i for i in kept if np.allclose(curves[i], curve, atol=1e-6)), None)
            if twin is None:
                kept.append(k)
            else:
                labels[twin] += f" = {chosen[k]}"
        chosen, curves, labels = (
            [chosen[k] for k in kept],
            [curves[k] for k in kept],
            [labels[k] for k in kept],
        )
    rows = 2 if waveform is not None else 1
    figure, axes = plt.subplots(
        rows, 1, figsize=(9.0, 2.2 + 2.6 * rows), dpi=150, sharex=True,
        gridspec_kw={"height_ratios": [1, 2.2]} if rows == 2 else None,
    )  # fmt: skip
    axes = np.atleast_1d(axes)
    if waveform is not None:
        samples, rate = np.asarray(waveform[0], dtype=np.float64), float(waveform[1])
        axes[0].plot(np.arange(len(samples)) / rate, samples, color="0.3", linewidth=0.4)
        axes[0].set_ylabel("audio")
        axes[0].set_yticks([])
        axes[0].set_title(title, fontsize=9)
    colours = plt.get_cmap("tab10")
    curve_axes = axes[-1]
    for k, (label, curve) in enumerate(zip(labels, curves, strict=True)):
        curve_axes.plot(time, curve, color=colours(k % 10), linewidth=1.2, label=label)
    curve_axes.set_ylim(-0.02, 1.02)
    curve_axes.set_xlim(0.0, max(float(time[-1]), 1e-3))
    curve_axes.set_xlabel("time [s]")
    curve_axes.set_ylabel("coefficient [-]")
    curve_axes.grid(alpha=0.3)
    curve_axes.legend(fontsize=7, ncol=2, loc="upper right", framealpha=0.8)
    if waveform is None:
        curve_axes.set_title(title, fontsize=9)
    figure.tight_layout()
    return save_figure(figure, path)


def actuator_trace_plot(
    time: np.ndarray,
    commands: np.ndarray,
    spec: RobotSpec,
    path: str | os.PathLike[str],
    servo_commands: np.ndarray | None = None,
    title: str | None = None,
    columns: int = 4,
) -> Path:
    """One small panel per actuator: the commanded trace, where the servo was, and the limits.

    Args:
        time: (T,) seconds.
        commands: (T, A) the IK's actuator commands [-].
        spec: the :class:`facekit.spec.RobotSpec` (names and ``[lower, upper]`` limits).
        path: PNG to write.
        servo_commands: optional (T, A) where the simulated servos actually were.
        title: figure title (default: the spec's name).
        columns: panels per row.

    Raises:
        OutputError: shapes that do not match the spec.
    """
    plt = _agg_pyplot()
    time = np.asarray(time, dtype=np.float64)
    commands = np.asarray(commands, dtype=np.float64)
    count = len(spec.actuators)
    if commands.shape != (len(time), count):
        raise OutputError(
            f"{path}: commands must be (T, A) = ({len(time)}, {count}), got {commands.shape}"
        )
    if servo_commands is not None and np.shape(servo_commands) != commands.shape:
        raise OutputError(
            f"{path}: servo_commands must be {commands.shape} like commands, got "
            f"{np.shape(servo_commands)}"
        )
    rows = -(-count // columns)
    figure, grid = plt.subplots(
        rows, columns, figsize=(3.0 * columns, 1.35 * rows + 0.8), dpi=110, sharex=True,
        squeeze=False,
    )  # fmt: skip
    limits = spec.command_limits
    for a in range(rows * columns):
        axes = grid[a // columns][a % columns]
        if a >= count:
            axes.axis("off")
            continue
        lower, upper = limits[a]
        axes.axhspan(lower, upper, color="tab:green", alpha=0.07, linewidth=0)
        axes.axhline(lower, color="tab:red", linestyle="--", linewidth=0.8)
        axes.axhline(upper, color="tab:red", linestyle="--", linewidth=0.8)
        axes.plot(time, commands[:, a], color="tab:blue", linewidth=0.9, label="command")
        if servo_commands is not None:
            axes.plot(time, np.asarray(servo_commands)[:, a], color="tab:orange",
                      linewidth=0.9, linestyle=":", label="servo")  # fmt: skip
        margin = 0.08 * max(upper - lower, 1e-6)
        axes.set_ylim(lower - margin, upper + margin)
        axes.set_title(spec.actuators[a].name, fontsize=6, pad=2)
        axes.tick_params(labelsize=5, pad=1)
    handles, labels = grid[0][0].get_legend_handles_labels()
    figure.legend([*handles, plt.Line2D([], [], color="tab:red", linestyle="--")],
                  [*labels, "limits"], loc="upper right", fontsize=7, ncol=3)  # fmt: skip
    figure.suptitle(title or f"{spec.name}: actuator commands [-]", fontsize=9, x=0.02, ha="left")
    figure.supxlabel("time [s]", fontsize=8)
    # Fixed margins: tight_layout takes seconds on a figure of 30-odd panels.
    top = 1.0 - 0.55 / figure.get_figheight()
    figure.subplots_adjust(left=0.05, right=0.99, bottom=0.35 / figure.get_figheight() + 0.02,
                           top=top, hspace=0.55, wspace=0.22)  # fmt: skip
    return save_figure(figure, path)
