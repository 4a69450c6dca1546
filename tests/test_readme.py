"""The README's Python examples run, and print what their comments say."""

from __future__ import annotations

import contextlib
import io
import os
import re

from tests.conftest import ROOT


def _python_blocks() -> list[str]:
    text = (ROOT / "README.md").read_text(encoding="utf-8")
    return re.findall(r"```python\n(.*?)```", text, flags=re.S)


def test_readme_has_python_examples() -> None:
    assert _python_blocks(), "the README lost its Python example"


def test_readme_python_examples_run() -> None:
    cwd = os.getcwd()
    os.chdir(ROOT)
    try:
        for block in _python_blocks():
            out = io.StringIO()
            with contextlib.redirect_stdout(out):
                exec(compile(block, "README.md", "exec"), {})
            printed = out.getvalue().splitlines()
            # every `print(...)  # expected` comment holding a literal must match the output
            expected = [
                m.group(1).strip()
                for m in re.finditer(r"^print\(.*?\)\s+#\s*(\(.*\))\s*$", block, flags=re.M)
            ]
            for want in expected:
                assert want in printed, (want, printed)
            assert any("broken.taems:1:1" in line for line in printed), printed
    finally:
        os.chdir(cwd)
