"""The canonical form: names, order, numbers, labels, and comments under fmt."""

from __future__ import annotations

import math
import warnings
from pathlib import Path

import pytest

import taems
from taems.diagnostics import TaemsWarning
from taems.errors import InvalidStructure
from taems.model import (
    NLE,
    Attribute,
    Distribution,
    Method,
    Outcome,
    Resource,
    Symbol,
    Task,
    TaskStructure,
)
from taems.writer import FLOAT_TYPES, INT_TYPES, dumps, format_text, number, symbol

DATA = Path(__file__).resolve().parents[1] / "data"
VALID = sorted((DATA / "valid").glob("*.taems"))

# Reading warnings (an unknown form kept, ...) are the reader's tests' business.
pytestmark = pytest.mark.filterwarnings("ignore::taems.diagnostics.TaemsWarning")


def quiet(fn, *args, **kw):  # type: ignore[no-untyped-def]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", TaemsWarning)
        return fn(*args, **kw)


# -- golden files -------------------------------------------------------------------------
@pytest.mark.parametrize("path", VALID, ids=lambda p: p.name)
def test_fmt_matches_golden_file(path: Path) -> None:
    """tests/data/formatted/NAME is `taems fmt tests/data/valid/NAME`; to accept a
    change on purpose: taems fmt tests/data/valid/NAME > tests/data/formatted/NAME."""
    golden = (DATA / "formatted" / path.name).read_text()
    text = path.read_text()
    assert quiet(format_text, text) == golden
    assert quiet(format_text, golden) == golden  # idempotent
    assert quiet(taems.loads, golden) == quiet(taems.loads, text)  # same model


def test_every_valid_file_has_a_golden_file() -> None:
    assert VALID
    assert {p.name for p in VALID} == {p.name for p in (DATA / "formatted").glob("*.taems")}


# -- canonical names and defaults ---------------------------------------------------------------
def test_aliases_are_written_by_their_canonical_names() -> None:
    text = """
    (spec_task_group (label G) (subtasks A B C) (qaf q_and))
    (spec_task (label A) (subtasks a) (qaf q_or))
    (spec_task (label B) (subtasks b) (qaf q_sum_and))
    (spec_method (label a) (outcomes (o (density 1) (quality_distribution 1 1) (duration_distribution 1 1))))
    (spec_method (label b) (outcomes (o (density 1) (quality_distribution 1 1) (duration_distribution 1 1))))
    (spec_task (label C) (subtasks) (qaf q_sum))
    (spec_consumable_resource (label R) (state 5))
    (spec_uses (label u) (from a) (to R) (consumes 2 1))
    """
    out = dumps(taems.loads(text))
    assert "(qaf q_min)" in out and "(qaf q_max)" in out and "(qaf q_sum_all)" in out
    assert "q_and" not in out and "q_or" not in out and "q_sum_and" not in out
    assert "(spec_consumes\n  (label u)" in out and "spec_uses" not in out


def test_fields_come_in_canonical_order_whatever_the_source_order() -> None:
    a = "(spec_task_group (qaf q_max) (deadline 9) (subtasks m) (label T))"
    b = "(spec_task_group (label T) (subtasks m) (deadline 9) (qaf q_max))"
    m = "(spec_method (label m) (outcomes (o (duration_distribution 1 1) (quality_distribution 2 1) (density 1))))"
    assert dumps(taems.loads(a + m)) == dumps(taems.loads(b + m))
    assert dumps(taems.loads(a + m)).startswith(
        "(spec_task_group\n  (label T)\n  (subtasks m)\n  (qaf q_max)\n  (deadline 9)\n)\n"
    )


def test_form_order_is_kept() -> None:
    forms = (Method("m", supertasks=("T",)), Task("T"))
    out = dumps(TaskStructure(forms=forms))
    assert out.index("spec_method") < out.index("spec_task")


def test_defaults_are_left_out() -> None:
    s = TaskStructure(forms=(Task("T", subtasks=("m",)), Method("m"), Resource("R")))
    out = dumps(s)
    assert "cost_distribution" not in out and "overloaded_at" not in out
    assert "agent" not in out and "supertasks" not in out
    assert "(state 0)\n  (depleted_at 0)" in out


def test_bare_delay_becomes_a_distribution() -> None:
    text = """(spec_task (label T) (subtasks a b) (qaf q_sum))
    (spec_method (label a) (outcomes (o (density 1) (quality_distribution 1 1) (duration_distribution 1 1))))
    (spec_method (label b) (outcomes (o (density 1) (quality_distribution 1 1) (duration_distribution 1 1))))
    (spec_enables (label e) (from a) (to b) (delay 3))"""
    assert "(delay 3 1)" in dumps(taems.loads(text))


def test_unnamed_outcome_is_written_back_unnamed() -> None:
    text = "(spec_task (label T) (subtasks m) (qaf q_sum)) (spec_method (label m) (outcome (quality_distribution 4 1)))"
    s = taems.loads(text)
    out = dumps(s)
    assert "  (outcome\n    (density 1)\n    (quality_distribution 4 1)" in out
    assert taems.loads(out) == s
    # A code-built outcome marked unnamed but with another name keeps its name.
    other = TaskStructure(forms=(Method("m", outcomes=(Outcome(name="x", unnamed=True),)),))
    assert "(outcomes\n    (x\n" in dumps(other)


def test_distributions_are_sorted_and_merged() -> None:
    text = "(spec_task (label T) (subtasks m) (qaf q_sum)) (spec_method (label m) (outcomes (o (density 1.0) (quality_distribution 20.0 0.5 27.0 0.25 13.0 0.25) (duration_distribution 2 0.5 1 0.25 2 0.25))))"
    out = dumps(taems.loads(text))
    assert "(quality_distribution 13 0.25 20 0.5 27 0.25)" in out
    assert "(duration_distribution 1 0.25 2 0.75)" in out


# -- numbers and labels --------------------------------------------------------------------
@pytest.mark.parametrize(
    "x, text",
    [(20.0, "20"), (-3.0, "-3"), (0.25, "0.25"), (0.1, "0.1"), (1 / 3, "0.3333333333333333"),
     (1e-7, "1e-07"), (1e20, "1e+20"), (123456789012345.0, "123456789012345"), (-0.0, "0"),
     (math.inf, "inf"), (7, "7")],
)
def test_numbers_are_shortest_exact(x: float, text: str) -> None:
    assert number(x) == text
    assert float(text) == x


@pytest.mark.parametrize(
    "label, text",
    [("Method1A", "Method1A"), ("act#1", "act#1"), ("[x].y-z", "[x].y-z"), ("ünïcode", "ünïcode"),
     ("0,128,255", "0,128,255"), ("two words", '"two words"'), ("12", '"12"'), ("-1.5e3", '"-1.5e3"'),
     ("inf", '"inf"'), ("a,", '"a,"'), ("%x", '"%x"'), ("a;b", '"a;b"'), ('q"t', '"q\\"t"'),
     ("b\\s", "b\\s"), ("", '""')],
)
def test_labels_are_quoted_only_when_needed(label: str, text: str) -> None:
    assert symbol(label) == text
    s = TaskStructure(forms=(Task("T", subtasks=(label,)), Method(label)))
    assert quiet(taems.loads, dumps(s)).task("T").subtasks == (label,)


def test_attribute_values_keep_their_python_type() -> None:
    attrs = (
        Attribute("i", 3),
        Attribute("f", 3.0),
        Attribute("s", "text with \"quotes\" and ; semicolons"),
        Attribute("sym", Symbol("homogeneous")),
        Attribute("lst", (1, 2.5, Symbol("x"), ("nested", ()))),
        Attribute("typed_f", 2, "Float"),
        Attribute("typed_i", 4.0, "Integer"),
        Attribute("color", Symbol("0,128,255"), "Vector"),
    )
    s = TaskStructure(forms=(Task("T", subtasks=("m",), attributes=attrs), Method("m")))
    out = dumps(s)
    again = quiet(taems.loads, out)
    assert again == s and dumps(again) == out
    got = {a.key: a.value for a in again.task("T").attributes}
    assert type(got["i"]) is int and type(got["f"]) is float
    assert isinstance(got["sym"], Symbol)
    assert "(typed_f Float 2.0)" in out and "(typed_i Integer 4)" in out
    assert "(color Vector 0,128,255)" in out


def test_type_tags_are_the_readers() -> None:
    from taems.grammar import builder

    assert INT_TYPES is builder.INT_TYPES and FLOAT_TYPES is builder.FLOAT_TYPES
    assert "Integer" in INT_TYPES and "Double" in FLOAT_TYPES and not INT_TYPES & FLOAT_TYPES


def test_names_that_cannot_be_written_are_an_error_not_bad_text() -> None:
    s = TaskStructure(forms=(Method("m", outcomes=(Outcome(name="two words"),)),))
    with pytest.raises(InvalidStructure, match="outcome name 'two words'") as info:
        dumps(s)
    assert info.value.code == "E217"
    with pytest.raises(InvalidStructure, match="attribute key"):
        dumps(TaskStructure(forms=(Task("T", attributes=(Attribute("a b", 1),)),)))


def test_resource_nle_amounts_use_the_kinds_field_name() -> None:
    forms = (
        Task("T", subtasks=("m",)),
        Method("m"),
        Resource("R", state=10, overloaded_at=20),
        NLE("consumes", "c", "m", "R", amount=Distribution.point(2), model="per_time_unit"),
        NLE("produces", "p", "m", "R", amount=Distribution.point(1)),
        NLE("limits", "l", "R", "m", quality_power=Distribution.point(0.5)),
    )
    s = TaskStructure(forms=forms)
    out = dumps(s)
    assert "(consumes 2 1)\n  (model per_time_unit)" in out and "(produces 1 1)" in out
    assert quiet(taems.loads, out) == s


# -- comments under fmt ----------------------------------------------------------------------
def test_comments_go_back_before_what_followed_them() -> None:
    text = """;; top
(spec_task_group
  (label T)
  ;; before qaf
  (qaf q_max)
  ;; before subtasks
  (subtasks m) ; trailing subtasks
)
(spec_method (label m)
  (outcomes (o (density 1) (quality_distribution 1 1)
    ;; before duration
    (duration_distribution 1 1)))) ; after the method
;; bottom
"""
    out = format_text(text)
    assert out == """;; top
(spec_task_group
  (label T)
  ;; before subtasks
  (subtasks m)
  ; trailing subtasks
  ;; before qaf
  (qaf q_max)
)

(spec_method
  (label m)
  (outcomes
    (o
      (density 1)
      (quality_distribution 1 1)
      ;; before duration
      (duration_distribution 1 1)
    )
  )
  ; after the method
)

;; bottom
"""
    assert format_text(out) == out


def test_dumps_writes_no_comments_but_fmt_keeps_every_one(corpus_dir: Path) -> None:
    text = (corpus_dir / "GottBott__AISim/trunk/runFiles/cookbook.ctaems").read_text()
    s = taems.loads(text)
    assert ";" not in dumps(s)
    out = format_text(text)
    assert [c for _, c in taems.loads(out).comments] == [c for _, c in s.comments]
    assert out.count(";;(cost_distribution 10.0 1.0)") == text.count(";;(cost_distribution 10.0 1.0)")


def test_comments_before_the_version_stay_on_top() -> None:
    text = ";; header\n(spec_version \"V2_0\")\n;; agent\n(spec_agent (label A))\n"
    assert format_text(text) == ';; header\n(spec_version "V2_0")\n\n;; agent\n(spec_agent\n  (label A)\n)\n'


def test_empty_structure_is_empty_text() -> None:
    assert dumps(TaskStructure()) == ""
    assert dumps(TaskStructure(version="V2_0")) == '(spec_version "V2_0")\n'


def test_outcome_and_criteria_attributes_are_written_in_place() -> None:
    text = """(spec_method (label m) (agent A)
  (outcomes (o (density 1) (quality_distribution 1 1)
    ; why the bonus
    (bonus 3))))
(spec_evaluation_criteria (goodness_quality_slider 0.6) (mode fast))
"""
    s = quiet(taems.loads, text)
    out = dumps(s)
    assert quiet(taems.loads, out) == s
    outcome_block = out[out.index("    (o\n") : out.index("\n  )\n)")]
    assert "(spec_attributes\n        (bonus 3)\n      )" in outcome_block
    criteria_block = out[out.index("(spec_evaluation_criteria") :]
    assert "(spec_attributes\n    (mode fast)\n  )" in criteria_block
    formatted = quiet(format_text, text)
    assert "      (spec_attributes\n        ; why the bonus\n        (bonus 3)\n" in formatted
    assert quiet(format_text, formatted) == formatted
    # the canonical text re-reads without a warning: the fields are spec_attributes now
    with warnings.catch_warnings():
        warnings.simplefilter("error", TaemsWarning)
        assert taems.loads(out) == s


def test_comments_between_atoms_of_an_unknown_form_stay_put() -> None:
    """A comment before a bare atom of an unknown form's list goes before that atom,
    so formatting twice gives the same text (found by the messy-text property)."""
    text = """(spec_newtaems
   (
 ("t1" ("rxrs")) ; end 97
    "two words, and enough of them to break the line" ("-3" (O) (-1 "" -19))
   )
) ; end 101
"""
    once = quiet(format_text, text)
    assert quiet(format_text, once) == once
    lines = [x.strip() for x in once.splitlines()]
    assert lines.index("; end 97") == lines.index('("t1" ("rxrs"))') + 1
    words = '"two words, and enough of them to break the line"'
    assert lines.index(words) == lines.index("; end 97") + 1
