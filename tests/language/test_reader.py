"""The reader's machinery: the packaged LALR grammar, spans everywhere, threads."""

from __future__ import annotations

import dataclasses
from concurrent.futures import ThreadPoolExecutor

import taems
from taems.grammar import reader
from taems.grammar.lexer import Source, tokenize
from taems.model import Method, TaskStructure

EVERY_FORM = """
(spec_version "V2_0")
(spec_agent (label A) (spec_attributes (role String "police")))
(spec_task_group (label G) (subtasks T m2) (qaf q_sum))
(spec_task (label T) (supertasks G) (subtasks m1) (qaf q_max) (deadline 30))
(spec_method (label m1) (agent A) (supertasks T)
  (outcomes (o1 (density 0.5) (quality_distribution 10 1.0) (duration_distribution 2 1.0))
            (o2 (density 0.5) (quality_distribution 0 1.0) (duration_distribution 2 1.0))))
(spec_method (label m2) (agent A) (outcome (quality_distribution 5 1.0) (duration_distribution 1 1.0)))
(spec_enables (label e) (from m1) (to m2))
(spec_facilitates (label f) (from m1) (to m2) (quality_power 0.5 1.0))
(spec_consumable_resource (label R) (state 5))
(spec_consumes (label c) (from m2) (to R) (consumes 1 1.0))
(spec_limits (label l) (from R) (to m2) (quality_power 0.5 1.0))
(spec_commitment (label k) (type do) (from_agent A) (to_agent A) (task T))
(spec_evaluation_criteria (goodness_quality_slider 1))
(spec_somethingelse (x 1))
"""


def test_grammar_is_lalr_and_package_data() -> None:
    parser = reader._parser()
    assert parser.options.parser == "lalr"
    assert (parser.source_path.pkg_name, parser.source_path.path) == ("taems.grammar", "taems.lark")
    assert "%declare FORM OPEN RPAR LEAF GROUP ATOMS STRING" in reader.grammar_text()


def test_every_object_has_a_span_inside_its_form() -> None:
    s, diagnostics = reader.parse(EVERY_FORM, filename="all.taems", validate=False)
    assert s is not None and [d.code for d in diagnostics] == ["W201"]
    assert len(s.forms) == 13  # spec_version is not a form of the model
    lines = EVERY_FORM.split("\n")
    for form in s.forms:
        span = form.span
        assert span is not None and span.file == "all.taems"
        assert lines[span.line - 1][span.col - 1 :].startswith("(spec_")
        parts = [*getattr(form, "attributes", ()), *getattr(form, "outcomes", ())]
        for part in parts:
            assert part.span is not None and span.line <= part.span.line <= span.end_line


def test_spans_and_comments_do_not_change_equality() -> None:
    a, _ = reader.parse(EVERY_FORM, validate=False)
    b, _ = reader.parse("; a comment first\n\n" + EVERY_FORM.replace("\n", "\n  "), validate=False)
    assert a == b and a.comments != b.comments
    assert a.forms[0].span != b.forms[0].span


def test_structure_carries_version_comments_filename() -> None:
    s, _ = reader.parse('; hello\n(spec_version "V1_1")\n', filename="v.taems")
    assert isinstance(s, TaskStructure)
    assert (s.version, s.comments, s.filename) == ("V1_1", ((1, "; hello"),), "v.taems")


def test_parallel_threads_read_independently() -> None:
    texts = [EVERY_FORM.replace("m1", f"m{i}x") for i in range(8)]
    with ThreadPoolExecutor(4) as pool:
        results = list(pool.map(lambda t: reader.parse(t, validate=False)[0], texts * 3))
    for i, s in enumerate(results):
        assert isinstance(s.node(f"m{i % 8}x"), Method)


def test_lexer_token_counts() -> None:
    # one FORM token with its fields and one ')' for a form of plain fields
    toks = list(tokenize(Source("(spec_task (label T) (qaf q_sum))"), groups=True))
    assert [t.type for t in toks] == ["FORM", "RPAR"]
    assert [f.head for f in toks[0].items] == ["label", "qaf"]
    grouped = list(tokenize(Source(EVERY_FORM), groups=True))
    assert sum(t.type == "FORM" for t in grouped) == 14
    # every form of lists of atoms, up to four deep (a method with its outcomes), is
    # one FORM token with its fields; only those with a string need more tokens
    whole = [t for t in grouped if t.type == "FORM" and t.items is not None]
    assert [t.head for t in grouped if t.type == "FORM" and t.items is None] == [
        "spec_version", "spec_agent",
    ]
    assert len(grouped) == 2 * len(whole) + 12
    m1 = next(t for t in whole if t.items[0].value.split() == ["m1"])
    outcomes = m1.items[-1]
    assert (outcomes.type, [o.head for o in outcomes.items]) == ("GROUP", ["o1", "o2"])
    assert [f.head for f in outcomes.items[0].items] == [
        "density", "quality_distribution", "duration_distribution",
    ]
    assert EVERY_FORM[outcomes.start_pos : outcomes.end_pos].startswith("(outcomes (o1")
    assert EVERY_FORM[outcomes.start_pos : outcomes.end_pos].endswith("(duration_distribution 2 1.0)))")
    # without groups every list is its own token(s), as tools walking the text want
    flat = list(tokenize(Source(EVERY_FORM)))
    assert not any(t.type == "GROUP" or t.items for t in flat)
    opened = sum(t.type in ("FORM", "OPEN") for t in flat)
    assert opened == sum(t.type == "RPAR" for t in flat)
    assert opened + sum(t.type == "LEAF" for t in flat) == EVERY_FORM.count("(")


def test_the_same_text_gives_the_same_structure_and_spans() -> None:
    a, _ = reader.parse(EVERY_FORM, validate=False)
    b, _ = reader.parse(EVERY_FORM, validate=False)
    assert [f.span for f in a.forms] == [f.span for f in b.forms]
    assert [dataclasses.astuple(f.span) for f in a.forms] == [dataclasses.astuple(f.span) for f in b.forms]


def test_validation_runs_in_loads() -> None:
    try:
        from taems.model.validate import validate  # noqa: F401
    except ModuleNotFoundError:  # pragma: no cover - the validator is another module
        return
    text = "(spec_task_group (label G) (subtasks nowhere) (qaf q_sum))"
    s, diagnostics = reader.parse(text, validate=False)
    assert s is not None and diagnostics == []
    s, diagnostics = reader.parse(text)
    assert s is None and diagnostics and all(d.code.startswith("E2") for d in diagnostics)
    try:
        taems.loads(text)
    except taems.ValidationError as err:
        assert err.diagnostics
    else:  # pragma: no cover
        raise AssertionError("an undefined subtask must fail validation")


def test_a_parser_error_comes_out_in_taems_words(monkeypatch: object) -> None:
    """The lexer reports every structural error itself; should lark ever see a token
    it cannot take, the error still comes out as a positioned TaemsSyntaxError."""
    import pytest

    from taems.grammar.lexer import TaemsLexer, Tok

    def bad_tokens(self: object, data: str) -> object:
        return iter([Tok("RPAR", None, None, 3, 4)])

    monkeypatch.setattr(TaemsLexer, "lex", bad_tokens)  # type: ignore[attr-defined]
    s, diagnostics = reader.parse("abc)", validate=False)
    assert s is None
    (d,) = diagnostics
    assert (d.code, d.span.line, d.span.col) == ("E100", 1, 4)
    with pytest.raises(taems.TaemsSyntaxError):
        taems.loads("abc)")


def test_taems_warning_rebuilds_from_its_message() -> None:
    # pytest-xdist and pickle rebuild a warning as ``cls(*args)``; that must not crash
    import pickle

    from taems.diagnostics import TaemsWarning
    from taems.errors import Diagnostic

    w = TaemsWarning(Diagnostic("warning", "W101", "kept an unknown form"))
    again = pickle.loads(pickle.dumps(w))
    assert str(again) == str(w)
    assert TaemsWarning(*w.args).diagnostic.message == str(w)


def _spans(value: object) -> list[object]:
    """Every span inside a model object, depth first."""
    out: list[object] = []
    if dataclasses.is_dataclass(value):
        for f in dataclasses.fields(value):
            x = getattr(value, f.name)
            out.extend([x] if f.name == "span" else _spans(x))
    elif isinstance(value, tuple):
        for x in value:
            out.extend(_spans(x))
    return out


def test_lists_read_whole_build_what_token_by_token_reading_builds(monkeypatch: object) -> None:
    """The lexer reads a list of lists (up to four deep) in one match; with that
    alternative disabled every list goes through the parser token by token, and the
    structure and every span must be the same."""
    import re

    from taems.grammar import lexer
    from tests.conftest import CORPUS

    whole = (
        rf"(\(\s*+({lexer._ATOM})((?:\s*+(?:{lexer._L}|{lexer._G}|{lexer._H}))++)\s*+\))"
    )
    assert lexer._MASTER.pattern.startswith(whole)
    slow = re.compile("((?!)()())" + lexer._MASTER.pattern[len(whole):], re.S)
    texts = [EVERY_FORM]
    cookbook = CORPUS / "GottBott__AISim/trunk/runFiles/cookbook.ctaems"
    if cookbook.is_file():
        texts.append(cookbook.read_text(encoding="utf-8"))
    fast = [reader.parse(t, validate=False) for t in texts]
    monkeypatch.setattr(lexer, "_MASTER", slow)  # type: ignore[attr-defined]
    assert [t.type for t in tokenize(Source("(spec_task (label T) (qaf q_sum))"), groups=True)] == [
        "FORM", "LEAF", "LEAF", "RPAR",
    ]
    slow_results = [reader.parse(t, validate=False) for t in texts]
    for (a, da), (b, db) in zip(fast, slow_results):
        assert a is not None and a == b and da == db
        assert _spans(a.forms) == _spans(b.forms) and len(_spans(a.forms)) > len(a.forms)
