"""`quadsym derive --doc`: the model's equations as a document."""

from __future__ import annotations

import io
from pathlib import Path

import pytest

from quadsym.runtime.cli import main
from quadsym.runtime.progress import Progress


def test_markdown_document_holds_parameters_and_equations(tmp_path: Path) -> None:
    doc = tmp_path / "model.md"
    assert main(["derive", "--doc", str(doc)]) == 0
    text = doc.read_text()
    assert "| `I_xx` | 0.493 | kg·m²" in text and "| `k_F` | 5e-05 | N·s²/rad²" in text
    for heading in (
        "State, inputs and parameters",
        "Mass and inertia",
        "Lagrangian",
        "Equations of motion",
        "Actuators",
        "Hover trim",
    ):
        assert f"## {heading}" in text
    assert "| 1 | 524.10 | 64.57 | 13.040 | 0.5874 |" in text
    assert r"4 \cdot I_{rot} + I_{zz}" in text  # the full variant's rotor share of the yaw inertia


def test_latex_document_for_the_paper_variant(tmp_path: Path) -> None:
    doc = tmp_path / "model.tex"
    assert main(["derive", "--model", "paper", "--doc", str(doc)]) == 0
    text = doc.read_text()
    assert text.startswith(r"\documentclass") and text.rstrip().endswith(r"\end{document}")
    assert r"4 \cdot I_{rot}" not in text  # `paper`: body inertia only


def test_doc_with_another_suffix_is_refused(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["derive", "--doc", str(tmp_path / "model.pdf")]) == 2
    assert "--doc" in capsys.readouterr().err
    assert not (tmp_path / "model.pdf").exists()


def test_progress_is_silent_for_short_runs_and_reports_long_ones() -> None:
    quiet, loud = io.StringIO(), io.StringIO()
    short = Progress(10, "run", after=60.0, stream=quiet)
    for i in range(10):
        short.update(i)
    short.done()
    long = Progress(10, "run", after=0.0, stream=loud)
    for i in range(10):
        long.update(i)
    long.done()
    assert quiet.getvalue() == ""
    assert "run:  50%" in loud.getvalue() and "done in" in loud.getvalue()
