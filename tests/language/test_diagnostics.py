"""Rendering of diagnostics: text with carets, notes, JSON, warnings."""

from __future__ import annotations

import json

from taems.diagnostics import MAX_EXCERPT, TaemsWarning, dumps_json, render, render_all, to_json
from taems.errors import Diagnostic, Span


def test_caret_and_tildes_under_the_span() -> None:
    d = Diagnostic("error", "E110", "bad", Span(1, 5, 1, 9, "f.taems"))
    assert render(d, "abc defg hij").splitlines() == [
        "f.taems:1:5: error: bad",
        "    1 | abc defg hij",
        "      |     ^~~~",
    ]


def test_tabs_stay_tabs_so_the_caret_lines_up() -> None:
    d = Diagnostic("error", "E110", "bad", Span(1, 3, 1, 5))
    assert render(d, "\t\t(x)").splitlines()[2] == "      | \t\t^~"


def test_span_over_several_lines_underlines_to_the_end_of_the_first() -> None:
    d = Diagnostic("error", "E101", "open", Span(1, 2, 3, 1))
    assert render(d, "(spec_task\n (label T)\n)").splitlines()[2] == "      |  ^~~~~~~~~"


def test_notes_follow_with_their_own_excerpt() -> None:
    note = Diagnostic("note", "E112", "first given here", Span(1, 1, 1, 3, "f"))
    d = Diagnostic("error", "E112", "twice", Span(2, 1, 2, 3, "f"), (note,))
    lines = render(d, "ab\ncd").splitlines()
    assert lines[0] == "f:2:1: error: twice" and lines[3] == "f:1:1: note: first given here"
    assert lines[4] == "    1 | ab"


def test_without_source_or_span() -> None:
    assert render(Diagnostic("error", "E106", "cannot read"), filename="x") == "x: error: cannot read"
    d = Diagnostic("warning", "W201", "kept", Span(9, 1, 9, 2))
    assert render(d, "only one line") == "<string>:9:1: warning: kept"


def test_long_lines_are_cut_around_the_caret() -> None:
    line = "a" * 500 + "XYZ" + "b" * 500
    d = Diagnostic("error", "E103", "here", Span(1, 501, 1, 504))
    src, caret = render(d, line).splitlines()[1:]
    assert len(src) < MAX_EXCERPT + 20
    assert src[caret.index("^") :].startswith("XYZ")  # same 8-character gutter


def test_control_characters_are_shown_visibly() -> None:
    d = Diagnostic("error", "E103", "nul", Span(1, 2, 1, 3))
    assert render(d, "a\x00b").splitlines()[1] == "    1 | a\ufffdb"


def test_json_objects_and_notes() -> None:
    note = Diagnostic("note", "E112", "first", Span(1, 1, 1, 3, "f"))
    d = Diagnostic("error", "E112", "twice", Span(2, 1, 2, 3, "f"), (note,))
    objs = to_json([d, Diagnostic("warning", "W202", "w")], filename="g")
    assert [o["severity"] for o in objs] == ["error", "note", "warning"]
    assert objs[2]["file"] == "g" and objs[2]["line"] is None
    assert json.loads(dumps_json([d])) == to_json([d])
    assert set(objs[0]) == {"file", "line", "col", "end_line", "end_col", "severity", "code", "message"}


def test_render_all_and_warning_text() -> None:
    ds = [Diagnostic("warning", "W201", "kept", Span(1, 1, 1, 2, "a"))] * 2
    assert render_all(ds, "x").count("a:1:1: warning: kept\n") == 2
    w = TaemsWarning(ds[0])
    assert str(w) == "a:1:1: kept" and w.diagnostic is ds[0]
