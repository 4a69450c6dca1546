"""``taems fmt``: stdout, ``-i``, ``--check`` exit codes, errors, comments kept."""

from __future__ import annotations

import subprocess
import sys
from pathlib import Path

import pytest

from taems.cli import main
from tests.conftest import EXAMPLES, ROOT

MESSY = """;; keep me
(spec_task_group (label T) (subtasks m) (qaf q_and)) ; and me
(spec_method (label m) (agent A) (outcomes (o (density 1.0) (quality_distribution 10.0 1.0)
  ;; and me too
  (duration_distribution 3 1.0))))
"""
CANONICAL = """;; keep me
(spec_task_group
  (label T)
  (subtasks m)
  (qaf q_min)
  ; and me
)

(spec_method
  (label m)
  (agent A)
  (outcomes
    (o
      (density 1)
      (quality_distribution 10 1)
      ;; and me too
      (duration_distribution 3 1)
    )
  )
)
"""

# Reading warnings (an unknown form kept, ...) are the reader's tests' business.
pytestmark = pytest.mark.filterwarnings("ignore::taems.diagnostics.TaemsWarning")


@pytest.fixture
def messy(tmp_path: Path) -> Path:
    path = tmp_path / "messy.taems"
    path.write_text(MESSY)
    return path


def test_prints_canonical_text_and_leaves_the_file(messy: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["fmt", str(messy)]) == 0
    assert capsys.readouterr().out == CANONICAL
    assert messy.read_text() == MESSY


def test_check_exits_1_when_a_file_would_change(messy: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["fmt", "--check", str(messy)]) == 1
    captured = capsys.readouterr()
    assert captured.out == "" and f"would reformat {messy}" in captured.err
    assert messy.read_text() == MESSY


def test_in_place_then_check_passes(messy: Path, capsys: pytest.CaptureFixture[str]) -> None:
    assert main(["fmt", "-i", str(messy)]) == 0
    assert messy.read_text() == CANONICAL
    assert main(["fmt", "--check", str(messy)]) == 0
    assert capsys.readouterr().out == ""


def test_check_passes_on_the_examples() -> None:
    assert main(["fmt", "--check", *map(str, sorted(EXAMPLES.glob("*.taems")))]) == 0


def test_a_file_that_does_not_parse_is_reported_and_exits_1(
    tmp_path: Path, messy: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    bad = tmp_path / "bad.taems"
    bad.write_text("(spec_task (label T) (qaf q_sum)\n")
    assert main(["fmt", "-i", str(bad), str(messy)]) == 1
    err = capsys.readouterr().err
    assert f"{bad}:1:1: error: expected ')' to close (spec_task" in err
    assert bad.read_text() == "(spec_task (label T) (qaf q_sum)\n"  # untouched
    assert messy.read_text() == CANONICAL  # the other file is still formatted


def test_a_missing_or_binary_file_exits_1(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    binary = tmp_path / "binary.taems"
    binary.write_bytes(b"\xff\xfe(spec")
    assert main(["fmt", str(tmp_path / "nope.taems"), str(binary)]) == 1
    err = capsys.readouterr().err
    assert "nope.taems" in err and "cannot read" in err
    assert f"{binary}:1:1: error: the file is not UTF-8 text" in err


def test_a_file_that_reads_but_does_not_validate_is_formatted(
    tmp_path: Path, capsys: pytest.CaptureFixture[str]
) -> None:
    """fmt is about the text: `taems check` reports what the structure gets wrong."""
    path = tmp_path / "undefined.taems"
    path.write_text("(spec_task (label T) (subtasks ghost) (qaf q_and))\n")
    assert main(["fmt", str(path)]) == 0
    assert capsys.readouterr().out == "(spec_task\n  (label T)\n  (subtasks ghost)\n  (qaf q_min)\n)\n"
    assert main(["check", str(path)]) == 1


@pytest.mark.parametrize("argv", [["fmt"], ["fmt", "--check", "-i", "x.taems"], ["fmt", "--bogus", "x"]])
def test_usage_errors_exit_2(argv: list[str]) -> None:
    with pytest.raises(SystemExit) as info:
        main(argv)
    assert info.value.code == 2


def test_lenient_reads_generator_keys(tmp_path: Path, capsys: pytest.CaptureFixture[str]) -> None:
    path = tmp_path / "gen.taems"
    path.write_text(
        "(spec_task (label T) (subtasks m) (qaf q_sum))\n"
        "(spec_method (label m) (release_time 2) (reward 3)"
        " (outcomes (o (density 1.0) (duration-distribution 1 1.0))))\n"
    )
    assert main(["fmt", str(path)]) == 1
    assert "did you mean" in capsys.readouterr().err
    assert main(["fmt", "--lenient", str(path)]) == 0
    out = capsys.readouterr().out
    assert "(earliest_start_time 2)" in out and "(duration_distribution 1 1)" in out
    assert "(reward 3)" in out and "release_time" not in out


def test_python_dash_m_taems_fmt_reads_stdin() -> None:
    """The console entry point end to end, in a subprocess."""
    proc = subprocess.run(
        [sys.executable, "-m", "taems", "fmt", "-"],
        input=MESSY,
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=60,
    )
    assert proc.returncode == 0, proc.stderr
    assert proc.stdout == CANONICAL
    check = subprocess.run(
        [sys.executable, "-m", "taems", "fmt", "--check", "-"],
        input=MESSY,
        capture_output=True,
        text=True,
        cwd=ROOT,
        timeout=60,
    )
    assert check.returncode == 1 and "would reformat <stdin>" in check.stderr
