"""The fast tokenizer under the LALR parser.

One compiled regular expression walks the text (``re.finditer``), so the cost per
token is a few hundred nanoseconds of C plus one small Python object. The two
commonest shapes are single tokens: a list of atoms such as ``(label M1)`` or
``(quality_distribution 20 0.5 27 0.5)`` is a ``LEAF``, and a list of such lists,
``(o1 (density 1) (quality_distribution 10 1))`` or a whole ``(spec_task ...)``
whose fields are all atoms, is a ``GROUP`` (a ``FORM`` with its fields at the top
level). The parser then sees about a tenth of the tokens there would be for single
parentheses and atoms.

The lexer also does what a context-free grammar cannot say well: it tracks the
open parentheses, so an unclosed form, a stray ``)``, a form starting inside
another form, too deep a nesting, a bad character or an unterminated string are
reported right where they are found, in TAEMS words. Comments (``;`` anywhere,
``%`` at the start of a token) are collected for the formatter.

Examples
--------
>>> src = Source('(spec_agent (label A)) ; the only agent')
>>> [(t.type, t.head or t.value) for t in tokenize(src)]
[('FORM', 'spec_agent'), ('LEAF', 'label'), ('RPAR', None)]
>>> [(t.type, t.head, t.items) for t in tokenize(Source('(spec_agent (label A))'), groups=True)]
[('FORM', 'spec_agent', [Tok(LEAF, 'label', 12)]), ('RPAR', None, None)]
>>> [(t.type, t.head or t.value) for t in tokenize(Source('(spec_version "V2_0")'))]
[('FORM', 'spec_version'), ('STRING', 'V2_0'), ('RPAR', None)]
>>> src.comments
[(1, '; the only agent')]
"""

from __future__ import annotations

import difflib
import re
from bisect import bisect_right
from itertools import accumulate
from collections.abc import Iterator

from lark.lexer import Lexer

from taems.errors import Diagnostic, Span, TaemsSyntaxError

__all__ = [
    "MAX_DEPTH",
    "KNOWN_FORMS",
    "Source",
    "Tok",
    "tokenize",
    "split_atoms",
    "atom_offsets",
    "TaemsLexer",
]

#: Deepest nesting of parentheses accepted (real files stay under 10).
MAX_DEPTH = 100

#: The top-level forms of SPEC section 1.1 (and the aliases real files use). A known
#: form never contains another top-level form, so seeing one inside means the outer
#: form was not closed.
KNOWN_FORMS = frozenset(
    {
        "spec_version",
        "spec_agent",
        "spec_task_group",
        "spec_task",
        "spec_method",
        "spec_enables",
        "spec_disables",
        "spec_facilitates",
        "spec_hinders",
        "spec_limits",
        "spec_consumes",
        "spec_uses",
        "spec_produces",
        "spec_consumable_resource",
        "spec_non_consumable_resource",
        "spec_commitment",
        "spec_evaluation_criteria",
    }
)

_ATOM_START = r'[^\s()";%\x00-\x08\x0e-\x1f\x7f]'
_ATOM_CHAR = r'[^\s()";\x00-\x08\x0e-\x1f\x7f]'
_ATOM = f"{_ATOM_START}{_ATOM_CHAR}*+"

_LEAF_PATTERN = rf"\(\s*+({_ATOM})((?:\s++{_ATOM})*+)\s*+\)"
# Lists of atoms and lists, four deep at most, without capturing groups: a leaf
# ``(density 1)``, a list of leaves ``(o1 (density 1) ...)``, a list of those and
# leaves ``(outcomes (o1 ...) (o2 ...))``. A whole ``(spec_method ...)`` is a list of
# all three: one match of the master expression.
_L = rf"\(\s*+{_ATOM}(?:\s++{_ATOM})*+\s*+\)"
_G = rf"\(\s*+{_ATOM}(?:\s*+{_L})++\s*+\)"
_H = rf"\(\s*+{_ATOM}(?:\s*+(?:{_L}|{_G}))++\s*+\)"
# Group numbers (m.lastindex): 1 whole list of lists (2 head, 3 body), 4 leaf (5 head,
# 6 values), 7 open (8 head), 9 close, 10 atoms, 11 string, 12 comment, 13 whitespace,
# 14 other.
_MASTER = re.compile(
    rf"(\(\s*+({_ATOM})((?:\s*+(?:{_L}|{_G}|{_H}))++)\s*+\))"
    rf"|({_LEAF_PATTERN})"
    rf"|(\(\s*+({_ATOM})?)"
    r"|(\))"
    rf"|({_ATOM}(?:\s++{_ATOM})*+)"
    r'|("(?:[^"\\]++|\\.)*+")'
    r"|([;%][^\n]*+)"
    r"|(\s++)"
    r"|(.)",
    re.S,
)
_LEAF = re.compile(_LEAF_PATTERN)
# The pieces of the body of such a list: a leaf (1 head, 2 values, 3 its ')'), an
# opening parenthesis with its head (1), or a ')'.
_PIECE = re.compile(rf"\(\s*+({_ATOM})(?:((?:\s++{_ATOM})*+)\s*+(\)))?|\)")
_FORM_INSIDE = re.compile(r"\(\s*+spec_")
_ONE_ATOM = re.compile(_ATOM)
_ESCAPE = re.compile(r"\\(.)", re.S)
_CONTROL_NAMES = {"\x00": "NUL byte"}


class Source:
    """Source text with its file name; turns offsets into lines and columns.

    ``comments`` collects ``(line, text)`` for every comment the lexer passes.

    Examples
    --------
    >>> s = Source("(a\\n  b)", "x.taems")
    >>> s.line_col(5), str(s.span(5, 6))
    ((2, 3), 'x.taems:2:3')
    """

    __slots__ = ("text", "filename", "comments", "_starts")

    def __init__(self, text: str, filename: str | None = None) -> None:
        self.text = text
        self.filename = filename
        self.comments: list[tuple[int, str]] = []
        self._starts: list[int] | None = None

    @property
    def line_starts(self) -> list[int]:
        """Offsets at which each line begins (line 1 at index 0)."""
        if self._starts is None:
            lengths = [len(x) + 1 for x in self.text.split("\n")]
            self._starts = [0, *accumulate(lengths[:-1])]
        return self._starts

    def line_col(self, pos: int) -> tuple[int, int]:
        """1-based line and column of offset ``pos``."""
        starts = self.line_starts
        line = bisect_right(starts, pos)
        return line, pos - starts[line - 1] + 1

    def span(self, start: int, end: int) -> Span:
        """The :class:`~taems.errors.Span` of ``text[start:end]``."""
        starts = self._starts or self.line_starts
        line = bisect_right(starts, start)
        end_line = bisect_right(starts, end, line - 1) if end > start else line
        return Span(
            line,
            start - starts[line - 1] + 1,
            end_line,
            end - starts[end_line - 1] + 1,
            self.filename,
        )

    def where(self, pos: int) -> str:
        """``line:col`` of ``pos``, for messages."""
        line, col = self.line_col(pos)
        return f"{line}:{col}"


class Tok:
    """A token for the LALR parser (lark only reads ``type``).

    ``FORM``/``OPEN``/``LEAF`` carry the list's ``head`` and, once it is closed, its
    ``end_pos``; ``items`` is filled by the builder with the list's contents.
    ``ATOMS``/``LEAF`` carry the raw atom text in ``value``; ``STRING`` the
    unescaped string.
    """

    __slots__ = ("type", "value", "head", "start_pos", "end_pos", "items")
    # lark's $END token borrows these; positions are computed from offsets instead.
    line = column = end_line = end_column = None

    def __init__(self, type: str, value: str | None, head: str | None, start: int, end: int):
        self.type = type
        self.value = value
        self.head = head
        self.start_pos = start
        self.end_pos = end
        self.items: list[Tok] | None = None

    def __repr__(self) -> str:
        return f"Tok({self.type}, {self.head or self.value!r}, {self.start_pos})"


_RPAR = Tok("RPAR", None, None, 0, 0)


def split_atoms(raw: str) -> list[str]:
    """The atoms of a run of bare atoms, with the comma rule of SPEC section 7 applied.

    A comma followed by whitespace or ``)`` separates labels; a comma inside a token
    is part of it.

    >>> split_atoms("A, B ,C 0,128,255,")
    ['A', 'B', ',C', '0,128,255']
    """
    parts = raw.split()
    if "," in raw:
        parts = [p[:-1] if p[-1] == "," else p for p in parts]
        parts = [p for p in parts if p]
    return parts


def atom_offsets(text: str, start: int, end: int) -> list[tuple[int, int]]:
    """``(start, end)`` of every atom of ``text[start:end]`` (before the comma rule),
    for pointing a diagnostic at one value of a field."""
    return [(m.start(), m.end()) for m in _ONE_ATOM.finditer(text, start, end)]


def _unescape(raw: str) -> str:
    body = raw[1:-1]
    return _ESCAPE.sub(r"\1", body) if "\\" in body else body


def _describe(ch: str) -> str:
    if ch in _CONTROL_NAMES:
        return _CONTROL_NAMES[ch]
    if ord(ch) < 32 or ord(ch) == 127:
        return f"control character U+{ord(ch):04X}"
    return repr(ch)


def tokenize(
    src: Source, *, groups: bool = False, start: int = 0, end: int | None = None
) -> Iterator[Tok]:
    """The tokens of ``src``; raise :class:`TaemsSyntaxError` on a structural error.

    By default every list is ``FORM``/``OPEN`` ... ``RPAR`` or a ``LEAF`` (what tools
    walking the text want); ``groups=True`` (the parser's setting) also gives a list of
    lists as one token, ``GROUP`` inside a form and ``FORM`` with its ``items`` filled
    at the top level. ``start`` and ``end`` tokenize only ``text[start:end]`` (which
    must begin and end between forms), positions staying those of the whole text.
    """
    text = src.text
    comments = src.comments
    stack: list[Tok] = []
    push, pop = stack.append, stack.pop
    for m in _MASTER.finditer(text, start, len(text) if end is None else end):
        kind = m.lastindex
        if kind == 1:  # a list of lists of atoms and lists of those: one token
            head = m.group(2)
            start = m.start()
            items = _items(text, m.start(3), m.end(3))
            if stack:
                tok = Tok("GROUP" if groups else "OPEN", None, head, start, m.end())
                outer = stack[0].head
            else:
                if not head.startswith("spec_"):
                    _not_a_form(src, start, m.end(), f"({head}")
                tok = Tok("FORM", None, head, start, m.end())
                outer = head
            if outer in KNOWN_FORMS:  # a form inside a known form: the outer is unclosed
                if stack and head in KNOWN_FORMS:
                    _unclosed(src, stack, f"before the next form ({head} at {src.where(start)})")
                if _FORM_INSIDE.search(text, m.start(3), m.end(3)):
                    _form_inside(src, [*stack, tok], items)
            if groups:
                tok.items = items
                yield tok
                if not stack:
                    yield _RPAR
            else:
                yield from _flat(tok, items)
        elif kind == 4:  # a list of atoms
            head = m.group(5)
            if stack:
                yield Tok("LEAF", m.group(6), head, m.start(), m.end())
                continue
            if not head.startswith("spec_"):
                _not_a_form(src, m.start(), m.end(), f"({head}")
            yield Tok("FORM", None, head, m.start(), m.end())
            values = m.group(6)
            if values.strip():
                yield Tok("ATOMS", values, None, m.start(6), m.end(6))
            yield _RPAR
        elif kind == 7:  # "(" and maybe a head
            head = m.group(8)
            start = m.start()
            if not stack:
                if not (head and head.startswith("spec_")):
                    _not_a_form(src, start, m.end(), f"({head}" if head else "(")
                tok = Tok("FORM", None, head, start, -1)
            else:
                if len(stack) >= MAX_DEPTH:
                    raise TaemsSyntaxError(
                        f"lists nested more than {MAX_DEPTH} deep",
                        span=src.span(start, start + 1),
                        code="E104",
                    )
                if head in KNOWN_FORMS and stack[0].head in KNOWN_FORMS:
                    _unclosed(src, stack, f"before the next form ({head} at {src.where(start)})")
                tok = Tok("OPEN", None, head, start, -1)
            push(tok)
            yield tok
        elif kind == 9:
            if not stack:
                start = m.start()
                raise TaemsSyntaxError(
                    "unmatched ')': no form is open here",
                    span=src.span(start, start + 1),
                    code="E102",
                )
            pop().end_pos = m.end()
            yield _RPAR
        elif kind == 10:
            if not stack:
                _not_a_form(src, m.start(), m.end(), repr(m.group(10).split()[0]))
            yield Tok("ATOMS", m.group(10), None, m.start(), m.end())
        elif kind == 11:
            if not stack:
                _not_a_form(src, m.start(), m.end(), "a string")
            yield Tok("STRING", _unescape(m.group(11)), None, m.start(), m.end())
        elif kind == 12:
            comments.append((src.line_col(m.start())[0], m.group(12).rstrip("\r")))
        elif kind == 14:
            ch = m.group(14)
            start = m.start()
            if ch == '"':
                raise TaemsSyntaxError(
                    "unterminated string: no closing '\"'",
                    span=src.span(start, start + 1),
                    code="E103",
                )
            raise TaemsSyntaxError(
                f"unexpected {_describe(ch)} in TAEMS text",
                span=src.span(start, start + 1),
                code="E103",
            )
    if stack:
        _unclosed(src, stack, "before the end of the file")


def _items(text: str, start: int, end: int) -> list[Tok]:
    """The ``LEAF`` and ``GROUP`` tokens of the body ``text[start:end]`` of a list the
    master expression matched whole; each ``GROUP`` comes with its ``items``."""
    items: list[Tok] = []
    cur = items
    stack: list[tuple[Tok, list[Tok]]] = []
    for pm in _PIECE.finditer(text, start, end):
        kind = pm.lastindex
        if kind == 3:
            cur.append(Tok("LEAF", pm.group(2), pm.group(1), pm.start(), pm.end()))
        elif kind == 1:
            group = Tok("GROUP", None, pm.group(1), pm.start(), -1)
            cur.append(group)
            stack.append((group, cur))
            cur = group.items = []
        else:
            group, cur = stack.pop()
            group.end_pos = pm.end()
    return items


def _flat(tok: Tok, items: list[Tok]) -> Iterator[Tok]:
    """A list matched whole as ``tokenize(groups=False)`` gives it: its opening token,
    its leaves and nested lists (``OPEN`` ... ``RPAR``), its ``RPAR``."""
    yield tok
    for it in items:
        if it.items is None:
            yield it
        else:
            inner, it.items = it.items, None
            it.type = "OPEN"
            yield from _flat(it, inner)
    yield _RPAR


def _form_inside(src: Source, stack: list[Tok], items: list[Tok]) -> None:
    """Report a list with a known form's head inside a known form (matched whole), as
    the token-by-token path would: the list around it was left open."""
    for it in items:
        if it.items is not None:
            if it.head in KNOWN_FORMS:
                _unclosed(src, stack, f"before the next form ({it.head} at {src.where(it.start_pos)})")
            _form_inside(src, [*stack, it], it.items)


def _not_a_form(src: Source, start: int, end: int, found: str) -> None:
    more = ""
    if found.startswith("(") and len(found) > 1:
        close = difflib.get_close_matches(found[1:].lower(), sorted(KNOWN_FORMS), n=1, cutoff=0.7)
        if close:
            more = f"; did you mean ({close[0]} ...)?"
    raise TaemsSyntaxError(
        f"expected a form such as (spec_task ...), found {found}{more}",
        span=src.span(start, end),
        code="E100",
    )


def _opened(src: Source, tok: Tok) -> str:
    """``(spec_method opened at 12:1)``, or ``'(' opened at 3:4`` for a list without head."""
    if tok.head:
        return f"({tok.head} opened at {src.where(tok.start_pos)})"
    return f"'(' opened at {src.where(tok.start_pos)}"


def _head_span(src: Source, tok: Tok) -> Span:
    return src.span(tok.start_pos, tok.start_pos + 1 + len(tok.head or ""))


def _unclosed(src: Source, stack: list[Tok], where: str) -> None:
    inner = stack[-1]
    notes: list[Diagnostic] = []
    if len(stack) > 1:
        notes.append(
            Diagnostic(
                "note",
                "E101",
                f"inside {_opened(src, stack[0])}, which is not closed either",
                _head_span(src, stack[0]),
            )
        )
    span = _head_span(src, inner)
    message = f"expected ')' to close {_opened(src, inner)} {where}"
    raise TaemsSyntaxError(
        message,
        span=span,
        code="E101",
        diagnostics=(Diagnostic("error", "E101", message, span, tuple(notes)),),
    )


class TaemsLexer(Lexer):
    """The lark adapter: ``Lark(..., lexer=TaemsLexer)``.

    lark hands over the text; the :class:`Source` for positions and comments is set
    by the reader in ``TaemsLexer.source`` just before it calls ``parse`` (under the
    reader's lock).
    """

    source: Source | None = None

    def __init__(self, lexer_conf: object) -> None:  # lark's signature
        pass

    def lex(self, data: str) -> Iterator[Tok]:  # type: ignore[override]
        src = TaemsLexer.source
        if src is None or (src.text is not data and src.text != data):
            src = Source(data)
        return tokenize(src, groups=True)
