"""The grammar ships as package data: build the wheel, install it apart from the
source tree, and parse a file with the installed copy."""

from __future__ import annotations

import os
import shutil
import subprocess
import sys
from pathlib import Path

from tests.conftest import ROOT

SCRIPT = """
import sys, taems
from importlib.resources import files
from taems.grammar.reader import grammar_text
target = sys.argv[1]
assert taems.__file__.startswith(target), taems.__file__
assert str(files("taems.grammar").joinpath("taems.lark")).startswith(target)
assert "start: forms" in grammar_text()
s = taems.loads("(spec_task_group (label T) (subtasks m) (qaf q_max))"
                "(spec_method (label m) (agent A) (outcomes (o (density 1)"
                " (quality_distribution 10 0.8 30 0.2) (duration_distribution 3 1))))")
print(s.root(), s.method("m").expected_quality())
"""


def test_installed_wheel_parses(tmp_path: Path) -> None:
    src = tmp_path / "src"
    src.mkdir()
    ignore = shutil.ignore_patterns("__pycache__", "*.egg-info", "*.pyc")
    for name in ("taems", "rcrs_adapter"):
        shutil.copytree(ROOT / name, src / name, ignore=ignore)
    for name in ("pyproject.toml", "README.md"):
        shutil.copy2(ROOT / name, src / name)
    dist, target = tmp_path / "dist", tmp_path / "site"
    run = dict(capture_output=True, text=True, timeout=300, check=True)
    subprocess.run([sys.executable, "-m", "build", "--wheel", "--outdir", str(dist), str(src)], **run)
    (wheel,) = dist.glob("taems-*.whl")
    subprocess.run(
        [sys.executable, "-m", "pip", "install", "--quiet", "--no-deps", "--target", str(target), str(wheel)],
        **run,
    )
    env = {k: v for k, v in os.environ.items() if k != "PYTHONPATH"}
    env["PYTHONPATH"] = str(target)
    r = subprocess.run(
        [sys.executable, "-c", SCRIPT, str(target)], cwd=tmp_path, env=env, **run
    )
    assert r.stdout.split() == ["T", "14.0"]
