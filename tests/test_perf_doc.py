"""docs/performance.md is what benchmarks/perf_doc.py makes of docs/perf/*.md."""

import subprocess
import sys

from tests.conftest import ROOT


def test_performance_page_is_current():
    script = ROOT / "benchmarks" / "perf_doc.py"
    done = subprocess.run([sys.executable, str(script), "--check"], capture_output=True, text=True)
    assert done.returncode == 0, "docs/performance.md is stale: run python benchmarks/perf_doc.py"


def test_headings_move_down_outside_code_only():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from perf_doc import demoted
    finally:
        sys.path.pop(0)
    text = "# Title\n## Part\n```sh\n# a shell comment\n```\n### Sub"
    assert demoted(text) == "### Part\n```sh\n# a shell comment\n```\n#### Sub"


def test_every_perf_page_is_listed():
    sys.path.insert(0, str(ROOT / "benchmarks"))
    try:
        from perf_doc import SECTIONS
    finally:
        sys.path.pop(0)
    listed = {name for name, _ in SECTIONS} | {"headline.md"}
    pages = {p.name for p in (ROOT / "docs" / "perf").glob("*.md")}
    assert pages - listed == set(), "a docs/perf page that benchmarks/perf_doc.py leaves out"
