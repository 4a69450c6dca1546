"""Round trips: ``loads(dumps(m)) == m`` and idempotence, over generated structures,
every corpus file that parses, and the examples."""

from __future__ import annotations

import warnings
from pathlib import Path

import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import taems
from taems.diagnostics import TaemsWarning
from taems.model import TaskStructure, UnknownForm
from taems.writer import dumps, format_text
from tests.conftest import EXAMPLES
from tests.writer.models import task_structures

# A corpus file, and the mode it loads in (the README's expectations).
CORPUS_FILES = {
    "GottBott__AISim/trunk/runFiles/cookbook.ctaems": False,
    "GottBott__AISim/tags/1.0/runFiles/TestEnables.ctaems": False,
    "GottBott__AISim/trunk/runFiles/TestDisables.ctaems": False,
    "GottBott__AISim/tags/1.0/runFiles/TestFacilitates.ctaems": False,
    "GottBott__AISim/tags/1.0/runFiles/TestHinders.ctaems": False,
    "GottBott__AISim/tags/1.0/runFiles/newtaemsTest.ctaems": False,
    "mattsap__CTAEMSTaskGeneration/CTAEMSTaskGeneration/Samples/2.output": True,
}

# Reading warnings (an unknown form kept, ...) are the reader's tests' business.
pytestmark = pytest.mark.filterwarnings("ignore::taems.diagnostics.TaemsWarning")


def quiet_loads(text: str, lenient: bool = False) -> TaskStructure:
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TaemsWarning)
        return taems.loads(text, lenient=lenient)


def assert_round_trips(s: TaskStructure, lenient: bool = False) -> str:
    text = dumps(s)
    again = quiet_loads(text, lenient)
    assert again == s
    assert dumps(again) == text
    return text


@settings(max_examples=100, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(task_structures())
def test_generated_structures_round_trip(s: TaskStructure) -> None:
    assert_round_trips(s)


@settings(max_examples=40, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(task_structures())
def test_fmt_of_canonical_text_is_the_identity(s: TaskStructure) -> None:
    text = dumps(s)
    assert format_text(text) == text


@pytest.mark.parametrize("name", sorted(CORPUS_FILES))
def test_corpus_file_round_trips(corpus_dir: Path, name: str) -> None:
    lenient = CORPUS_FILES[name]
    text = (corpus_dir / name).read_text()
    s = quiet_loads(text, lenient)
    assert_round_trips(s, lenient)
    formatted = format_text(text, lenient=lenient)
    assert quiet_loads(formatted, lenient) == s
    assert format_text(formatted, lenient=lenient) == formatted
    # Every comment of the source survives, in order.
    assert [c for _, c in quiet_loads(formatted, lenient).comments] == [c for _, c in s.comments]


def test_every_corpus_file_is_listed(corpus_dir: Path) -> None:
    found = {
        str(p.relative_to(corpus_dir))
        for p in corpus_dir.rglob("*")
        if p.is_file() and p.name != "README.md"
    }
    # Items is the one file that must fail to parse (an unclosed form).
    assert found - set(CORPUS_FILES) == {"GottBott__AISim/tags/0.3/doc/Items"}


def test_unknown_form_survives(corpus_dir: Path) -> None:
    text = (corpus_dir / "GottBott__AISim/tags/1.0/runFiles/newtaemsTest.ctaems").read_text()
    with pytest.warns(TaemsWarning, match="spec_newtaems"):
        s = taems.loads(text)
    (form,) = s.unknown_forms
    out = dumps(s)
    assert "(spec_newtaems\n" in out and "(splice (Window1) (subtasks CTaskNew))" in out
    with pytest.warns(TaemsWarning, match="spec_newtaems"):
        (again,) = taems.loads(out).unknown_forms
    assert isinstance(again, UnknownForm) and again == form


def test_lenient_output_reads_strictly(corpus_dir: Path) -> None:
    """fmt --lenient turns a generator's file into standard TAEMS."""
    path = corpus_dir / "mattsap__CTAEMSTaskGeneration/CTAEMSTaskGeneration/Samples/2.output"
    s = quiet_loads(path.read_text(), lenient=True)
    assert quiet_loads(dumps(s)) == s


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.taems")), ids=lambda p: p.name)
def test_examples_round_trip_and_are_canonical(path: Path) -> None:
    text = path.read_text()
    s = quiet_loads(text)
    assert_round_trips(s)
    assert format_text(text) == text, f"run: taems fmt -i {path.relative_to(EXAMPLES.parent)}"


@st.composite
def messy_texts(draw: st.DrawFn) -> tuple[TaskStructure, str]:
    """A structure's canonical text made messy: lines joined, indents changed, and
    comments on lines of their own and at the ends of lines."""
    s = draw(task_structures(max_nodes=5))
    lines = dumps(s).splitlines()
    joined: list[str] = []
    for line in lines:
        if joined and draw(st.integers(0, 3)) == 0:
            joined[-1] += " " + line.strip()
        else:
            joined.append(" " * draw(st.integers(0, 4)) + line.strip())
    out = []
    for i, line in enumerate(joined):
        if draw(st.integers(0, 4)) == 0:
            out.append(draw(st.sampled_from([";", ";;", "%"])) + f" own {i}")
        if line.strip() and draw(st.integers(0, 4)) == 0:
            line += f" ; end {i}"
        out.append(line)
    return s, "\n".join(out) + "\n"


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(messy_texts())
def test_fmt_is_idempotent_and_keeps_every_comment(case: tuple[TaskStructure, str]) -> None:
    s, text = case
    once = format_text(text)
    assert format_text(once) == once
    assert quiet_loads(once) == s
    assert sorted(c for _, c in quiet_loads(once).comments) == sorted(
        c for _, c in quiet_loads(text).comments
    )
