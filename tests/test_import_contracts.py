"""The layering of docs/architecture.md, enforced: import-linter's contracts in pyproject.toml.

Run by ``pytest -q`` (the README's test command, which ``.ci/run`` runs) so that a change that
breaks a layer fails the suite, not only a separate CI step.
"""

from __future__ import annotations

import os
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]


def test_import_contracts_are_kept(capsys: pytest.CaptureFixture[str]) -> None:
    cli = pytest.importorskip("importlinter.cli", reason="import-linter is in the dev extra")
    previous = Path.cwd()
    os.chdir(ROOT)
    try:
        code = cli.lint_imports(config_filename=str(ROOT / "pyproject.toml"), no_cache=True)
    finally:
        os.chdir(previous)
    output = capsys.readouterr().out
    assert code == 0, output
    assert "0 broken" in output
