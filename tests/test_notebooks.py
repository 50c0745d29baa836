"""The notebooks run top to bottom (nbclient) on the default face, offline, so they never rot.

They share one output folder, in order: notebook 01 designs and exports the spec that 02 and 03
load (each designs one itself when run alone).
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

NOTEBOOKS = Path(__file__).resolve().parents[1] / "notebooks"
ORDER = ("01_design_a_face", "02_validate_a_design", "03_speech_playback")

#: Files each notebook must leave in the shared output folder.
PRODUCES = {
    "01_design_a_face": (
        "default_face/robot.yaml",
        "default_face/report.json",
        "motion_space_mm.png",
    ),
    "02_validate_a_design": ("motion_space.png", "tracking.json", "tracking.png", "actuators.png"),
    "03_speech_playback": ("coefficients.png", "speech.html", "speech.mp4"),
}


@pytest.fixture(scope="module")
def notebook_out(tmp_path_factory):  # type: ignore[no-untyped-def]
    return tmp_path_factory.mktemp("notebooks")


def test_every_notebook_is_listed():
    assert sorted(p.stem for p in NOTEBOOKS.glob("*.ipynb")) == sorted(ORDER)


def test_notebooks_are_committed_without_outputs():
    import nbformat

    for name in ORDER:
        notebook = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
        code = [c for c in notebook.cells if c.cell_type == "code"]
        assert code and not any(c.outputs for c in code), f"{name} has stored outputs"


@pytest.mark.slow
@pytest.mark.parametrize("name", ORDER)
def test_notebook_runs_top_to_bottom(name, notebook_out):
    import nbformat
    from nbclient import NotebookClient

    notebook = nbformat.read(NOTEBOOKS / f"{name}.ipynb", as_version=4)
    with pytest.MonkeyPatch.context() as patch:
        patch.setenv("FACEKIT_NOTEBOOK_OUT", str(notebook_out))
        patch.setenv("MPLBACKEND", "Agg")
        client = NotebookClient(
            notebook, timeout=600, kernel_name="python3",
            resources={"metadata": {"path": str(NOTEBOOKS)}},
        )  # fmt: skip
        client.execute()  # raises CellExecutionError naming the failing cell
    errors = [
        output
        for cell in notebook.cells if cell.cell_type == "code"
        for output in cell.outputs if output.get("output_type") == "error"
    ]  # fmt: skip
    assert not errors
    for relative in PRODUCES[name]:
        assert (notebook_out / relative).is_file(), f"{name} did not write {relative}"
    assert os.environ.get("FACEKIT_NOTEBOOK_OUT") != str(notebook_out)
