"""Writing a finished design: the spec, ``report.json``, the violin plots and the HTML report.

:func:`save_design` is what ``facekit design`` (and the demo) write into the output folder, in
one atomic transaction with the spec. With ``html=True`` it adds ``report.html``: the design's
notes, its worst shapes explained (:func:`facekit.design.report.explain_design`) and, per
blendshape, a heat map of the error beside the target's and the reached displacement, seen
from the front of the face (the spec's ``forward``, ``up`` up).
"""

from __future__ import annotations

import base64
import html as html_text
import io
import json
from pathlib import Path
from typing import TYPE_CHECKING, Any

import numpy as np

from ..atomic import atomic_write
from .framing import face_basis, to_view

if TYPE_CHECKING:
    from ..design.optimise import DesignResult
    from ..spec.model import RobotSpec

#: The paper's physical motion-space medians per region [mm], drawn for comparison.
PAPER_MEDIANS_MM = {"nose": 1.76, "jaw": 8.63}


def design_files(result: DesignResult, html: bool = False) -> dict[str, Any]:
    """The writers of a design's files besides the spec, by file name.

    ``report.json`` (the validation, the worst shapes explained, the notes), the two violin
    plots and, with ``html``, ``report.html``. Each value is called with the path to write.

    Args:
        result: the finished design.
        html: include ``report.html`` with per-shape heat maps.
    """
    from ..design.report import design_report, explain_design
    from .plots import region_violin_plot

    spec, report = result.spec, result.report
    free = result.free_pose_relative
    if free.shape != (len(spec.blendshape_names),):
        free = np.full(len(spec.blendshape_names), np.nan)
    explanations = explain_design(spec, report, free)
    document = design_report(report, explanations, result.notes, free)

    def write_json(path: Path) -> None:
        with atomic_write(path) as stream:
            stream.write(json.dumps(document, indent=2) + "\n")

    files: dict[str, Any] = {
        "report.json": write_json,
        "motion_space_mm.png": lambda path: region_violin_plot(
            report.errors_by_region(), path, "RMS error per blendshape [mm]",
            f"{spec.name}: motion-space error (simulation)", PAPER_MEDIANS_MM,
        ),
        "motion_space_relative.png": lambda path: region_violin_plot(
            report.errors_by_region(relative=True), path, "relative error per blendshape [-]",
            f"{spec.name}: motion-space relative error",
        ),
    }  # fmt: skip
    if html:
        files["report.html"] = lambda path: _write_html(path, spec, document)
    return files


def save_design(result: DesignResult, out: str | Path, html: bool = False) -> tuple[str, ...]:
    """Write the spec and :func:`design_files` into ``out``, in one atomic transaction.

    Args:
        result: the finished design.
        out: the output folder (created; an existing spec there is replaced).
        html: also write ``report.html`` with per-shape heat maps.

    Returns:
        The names of the files written besides ``robot.yaml`` and ``robot.npz``.
    """
    from ..spec.io import save_spec

    files = design_files(result, html)
    save_spec(result.spec, out, extra_files=files)
    return tuple(files)


def front_view(spec: RobotSpec) -> np.ndarray:
    """(U, 3) the neutral in the face's frame: across (left), up, and toward the viewer."""
    return to_view(spec.neutral, face_basis(spec))


def _heat_maps(spec: RobotSpec, b: int, view: np.ndarray, order: np.ndarray) -> str:
    """Target, reached and error of shape b from the front, as a base64 PNG."""
    from .plots import _agg_pyplot

    plt = _agg_pyplot()
    target = np.linalg.norm(spec.target_blendshapes[b], axis=1) * 1e3
    reached = np.linalg.norm(spec.blendshapes[b], axis=1) * 1e3
    error = np.linalg.norm(spec.blendshapes[b] - spec.target_blendshapes[b], axis=1) * 1e3
    top = max(float(target.max()), float(reached.max()), 1e-6)
    figure, axes = plt.subplots(1, 3, figsize=(9.0, 3.4))
    # left of the subject on the right of the picture, as a viewer facing the face sees it
    x, y = view[order, 0], view[order, 1]  # view x is the subject's left (framing.face_basis)
    panels = (("target mm", target, top), ("reached mm", reached, top), ("error mm", error, None))
    for axis, (title, values, limit) in zip(axes, panels, strict=True):
        dots = axis.scatter(
            x, y, c=values[order], s=2.0, cmap="magma" if limit is None else "viridis",
            vmin=0.0, vmax=limit if limit is not None else max(float(error.max()), 1e-6),
            linewidths=0,
        )  # fmt: skip
        axis.set_title(title, fontsize=9)
        axis.set_aspect("equal")
        axis.axis("off")
        figure.colorbar(dots, ax=axis, shrink=0.7)
    figure.tight_layout()
    buffer = io.BytesIO()
    figure.savefig(buffer, format="png", dpi=80)
    plt.close(figure)
    return base64.b64encode(buffer.getvalue()).decode("ascii")


def _write_html(path: Path, spec: RobotSpec, document: dict[str, Any]) -> None:
    view = front_view(spec)
    order = np.argsort(view[:, 2])  # back to front: the front skin is drawn last
    shapes = document["blendshapes"]
    ranked = sorted(spec.blendshape_names, key=lambda n: -shapes[n]["relative"])
    escape = html_text.escape
    rows = "".join(
        f"<tr><td>{escape(r)}</td><td>{v['count']}</td><td>{v['median_mm']:.3f}</td>"
        f"<td>{v['median_relative']:.3f}</td></tr>"
        for r, v in document["regions"].items()
    )
    notes = "".join(f"<li>{escape(n)}</li>" for n in document["notes"])
    worst = "".join(f"<li>{escape(e['text'])}</li>" for e in document["worst_shapes"])
    figures = []
    for name in ranked:
        b = spec.blendshape_names.index(name)
        row = shapes[name]
        figures.append(
            f"<h3>{escape(name)}: {row['relative']:.3f} relative, {row['rms_mm']:.2f} mm "
            f"(free poses {row.get('free_pose_relative', float('nan')):.3f})</h3>"
            f"<img alt='{escape(name)}' src='data:image/png;base64,{_heat_maps(spec, b, view, order)}'>"
        )
    page = (
        "<!doctype html><html><head><meta charset='utf-8'>"
        f"<title>{escape(spec.name)}: design report</title>"
        "<style>body{font-family:sans-serif;max-width:60em;margin:auto}"
        "td,th{padding:0 1em;text-align:right}</style></head><body>"
        f"<h1>{escape(spec.name)}: design report</h1>"
        f"<p>overall relative error {document['relative_error']:.3f}; "
        f"{document['control_points']} control points, {document['actuators']} actuators; "
        f"{document['seconds']:.1f} s</p>"
        "<table><tr><th>region</th><th>shapes</th><th>median mm</th><th>median rel</th></tr>"
        f"{rows}</table><h2>Notes</h2><ul>{notes}</ul><h2>Worst shapes</h2><ul>{worst}</ul>"
        "<h2>Per shape, worst first: target, reached, error (front view)</h2>"
        + "".join(figures)
        + "</body></html>\n"
    )
    with atomic_write(path) as stream:
        stream.write(page)
