"""The code of docs/testing-schedulers.md runs, and prints what the page says it prints."""

from __future__ import annotations

import contextlib
import io
import re

from hypothesis import HealthCheck, settings

from tests.conftest import ROOT

PAGE = ROOT / "docs" / "testing-schedulers.md"


def _blocks(text: str, lang: str) -> list[str]:
    return re.findall(rf"^```{lang}\n(.*?)^```", text, re.S | re.M)


def test_testing_schedulers_page_runs(monkeypatch) -> None:  # type: ignore[no-untyped-def]
    monkeypatch.chdir(ROOT)  # the page loads examples/ by relative path
    text = PAGE.read_text(encoding="utf-8")
    code = _blocks(text, "python")
    assert len(code) >= 5
    out = io.StringIO()
    namespace: dict[str, object] = {"__name__": "testing_schedulers_page"}
    # a loaded CI machine must not trip Hypothesis's too-slow health check
    previous = settings.default
    settings.register_profile("docs-page", parent=previous, suppress_health_check=[HealthCheck.too_slow])
    settings.load_profile("docs-page")
    try:
        with contextlib.redirect_stdout(out):
            exec(compile("\n".join(code), str(PAGE), "exec"), namespace)
    finally:
        settings.register_profile("docs-page-restore", parent=previous)
        settings.load_profile("docs-page-restore")
    (shown,) = _blocks(text, "text")
    assert out.getvalue() == shown


def test_viz_page_names_real_functions() -> None:
    import taems.viz

    text = (ROOT / "docs" / "viz.md").read_text(encoding="utf-8")
    for name in re.findall(r"`taems\.viz\.(\w+)", text):
        assert hasattr(taems.viz, name), name
    for figure in re.findall(r"\]\((figures/[^)]+)\)", text):
        assert (ROOT / "docs" / figure).exists(), figure


def test_viz_page_example_runs(monkeypatch, renderer: str) -> None:  # type: ignore[no-untyped-def]
    """The Python block of docs/viz.md makes what its comments say it makes."""
    monkeypatch.chdir(ROOT)  # the page loads examples/ by relative path
    (code,) = _blocks((ROOT / "docs" / "viz.md").read_text(encoding="utf-8"), "python")
    namespace: dict[str, object] = {"__name__": "viz_page"}
    exec(compile(code, "docs/viz.md", "exec"), namespace)
    assert str(namespace["dot"]).startswith('digraph "taems"')
    assert b"<svg" in namespace["svg"][:400]  # type: ignore[index]
    assert namespace["png"][:8] == b"\x89PNG\r\n\x1a\n"  # type: ignore[index]
    assert "<svg" in str(namespace["chart"])[:400]
