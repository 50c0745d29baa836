"""Matplotlib figures in the style of the paper: per-region violin plots of errors.

Figures are rendered with the Agg backend (no display) and written atomically.
"""

from __future__ import annotations

import os
from collections.abc import Mapping, Sequence
from pathlib import Path
from typing import Any

import numpy as np

from ..errors import OutputError


def save_figure(figure: Any, path: str | os.PathLike[str]) -> Path:
    """Write a matplotlib figure as PNG atomically (temporary file, then rename) and close it."""
    import matplotlib.pyplot as plt

    destination = Path(path)
    folder = destination.parent if str(destination.parent) else Path(".")
    if not folder.is_dir():
        plt.close(figure)
        raise OutputError(f"{destination}: folder {folder} does not exist")
    temporary = folder / f".{destination.name}.part.png"
    try:
        figure.savefig(temporary, format="png")
        os.replace(temporary, destination)
    except OSError as error:
        temporary.unlink(missing_ok=True)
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
        spread = [d if np.ptp(d) > 0 else np.concatenate([d, d * (1 + 1e-9) + 1e-12]) for d in data]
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
