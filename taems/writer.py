"""The canonical TAEMS writer, shared by :func:`taems.dumps` and ``taems fmt``.

:func:`dumps` turns a :class:`~taems.model.TaskStructure` into its canonical text;
:func:`format_text` re-reads text and writes it canonically with its comments kept.
The rules (``docs/writer.md`` has the full list):

* ``(spec_version "...")`` first, then every form in definition order, one form per
  block, a blank line between forms; two spaces of indent; a field that fits on one
  line is one line, a block's closing parenthesis sits on its own line.
* Fields in a fixed order per form (label, agent, tree links, contents, time window,
  then ``spec_attributes``); defaults are left out (an absent ``cost_distribution``
  reads as cost 0 with certainty, so a point mass at 0 is not written).
* Canonical names: ``q_min`` for ``q_and``, ``q_max`` for ``q_or``, ``q_sum_all`` for
  ``q_sum_and``, ``spec_consumes`` for ``spec_uses`` (SPEC section 7).
* Numbers re-read exactly: a model number (a time, a density, a distribution entry)
  that is integral and below 1e16 in size is written as an integer (``20``, not
  ``20.0``), any other as Python's shortest round-trip ``repr`` (``0.1``, ``1e-07``);
  an attribute value keeps its Python type (``3`` stays ``3``, ``3.0`` stays ``3.0``).
* Labels and symbols are bare when they are valid TAEMS symbols that do not read as
  numbers, quoted (with ``\\"`` and ``\\\\`` escapes) otherwise.

Examples
--------
>>> from taems.model import Method, Outcome, Task, TaskStructure
>>> s = TaskStructure(forms=(
...     Task("T", qaf="q_max", subtasks=("m1",), is_group=True),
...     Method("m1", agent="A", outcomes=(Outcome.certain(quality=10, duration=3),)),
... ))
>>> print(dumps(s), end="")
(spec_task_group
  (label T)
  (subtasks m1)
  (qaf q_max)
)
<BLANKLINE>
(spec_method
  (label m1)
  (agent A)
  (outcomes
    (default
      (density 1)
      (quality_distribution 10 1)
      (duration_distribution 3 1)
    )
  )
)
"""

from __future__ import annotations

import math
import re
from collections.abc import Iterable, Sequence, Set
from dataclasses import dataclass, field

from taems.errors import Span
from taems.model import (
    NLE,
    QAF_ALIASES,
    Agent,
    Attribute,
    Commitment,
    Criteria,
    Distribution,
    Form,
    Method,
    Outcome,
    Resource,
    Symbol,
    Task,
    TaskStructure,
    UnknownForm,
    Value,
)

__all__ = ["dumps", "format_text", "INDENT", "LINE_WIDTH", "INT_TYPES", "FLOAT_TYPES"]

#: Spaces per nesting level.
INDENT = "  "
#: A nested list of an unknown form or attribute is kept on one line up to this width.
LINE_WIDTH = 72
#: Attribute type tags whose numbers the reader stores as ``int`` / ``float``.
INT_TYPES = frozenset({"Integer", "Long", "Short", "Int", "int", "long"})
FLOAT_TYPES = frozenset({"Float", "Double", "float", "double"})

# An atom the reader gives back unchanged (taems/grammar/lexer.py): no whitespace,
# parenthesis, quote, ';' or control character, no '%' first (a comment) and no ','
# last (the comma rule of SPEC 7 would drop it).
_SYMBOL = re.compile(r'[^\s()";%\x00-\x1f\x7f][^\s()";\x00-\x1f\x7f]*(?<!,)\Z')
# Atoms the reader takes for a number rather than a symbol.
_NUMBER = re.compile(r"[-+]?(\d+\.?\d*|\.\d+)([eE][-+]?\d+)?\Z|[-+]?inf\Z")


# -- atoms ---------------------------------------------------------------------------
def quote(text: str) -> str:
    """``text`` as a TAEMS string literal.

    >>> print(quote('say "hi"'))
    "say \\"hi\\""
    """
    return '"' + text.replace("\\", "\\\\").replace('"', '\\"') + '"'


def symbol(text: str) -> str:
    """A label or symbol: bare when the reader gives it back unchanged, else quoted.

    >>> symbol("Method-1A"), symbol("two words"), symbol("12"), symbol("0,128,255")
    ('Method-1A', '"two words"', '"12"', '0,128,255')
    """
    if _SYMBOL.match(text) and not _NUMBER.match(text):
        return text
    return quote(text)


def number(x: float) -> str:
    """A model number in its shortest form that re-reads to the same float.

    >>> number(20.0), number(0.25), number(-3), number(1e-7), number(1e20)
    ('20', '0.25', '-3', '1e-07', '1e+20')
    """
    if isinstance(x, bool):  # bool is an int; TAEMS has no booleans
        return "1" if x else "0"
    if isinstance(x, int):
        return str(x)
    x = float(x)
    if math.isfinite(x) and x.is_integer() and abs(x) < 1e16:
        return str(int(x))
    return repr(x)


def value(v: Value) -> str:
    """An attribute or unknown-field value on one line, its Python type kept.

    >>> value((Symbol("a"), 1, 2.0, "s"))
    '(a 1 2.0 "s")'
    """
    if isinstance(v, tuple):
        return "(" + " ".join(value(x) for x in v) + ")"
    if isinstance(v, Symbol):
        return symbol(v)
    if isinstance(v, str):
        return quote(v)
    if isinstance(v, bool):
        return "1" if v else "0"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        return repr(v)
    return quote(str(v))


def distribution(d: Distribution) -> str:
    """A distribution's flat ``v1 p1 v2 p2 ...`` list, values in increasing order."""
    return " ".join(f"{number(v)} {number(p)}" for v, p in d.pairs())


# -- a tiny layout tree ----------------------------------------------------------------
# ``key`` is the field's name (an outcome's or attribute's name), by which ``fmt``
# finds where the field was in the source; ``span`` is where it was, when known.
@dataclass
class _Line:
    """A field written on one line."""

    text: str
    key: str | None = None
    span: Span | None = None


@dataclass
class _Block:
    """A form or nested field: ``(head`` then children one per line, then ``)``."""

    head: str
    key: str | None = None
    children: list["_Line | _Block"] = field(default_factory=list)
    span: Span | None = None

    def line(self, name: str, *parts: str) -> None:
        self.children.append(_Line(f"({' '.join((name, *parts))})", name))

    def maybe(self, name: str, x: float | None) -> None:
        if x is not None:
            self.line(name, number(x))

    def labels(self, name: str, labels: Sequence[str]) -> None:
        if labels:
            self.line(name, *(symbol(x) for x in labels))


def _attributes(block: _Block, attrs: Sequence[Attribute]) -> None:
    if not attrs:
        return
    sub = _Block("spec_attributes", "spec_attributes")
    for a in attrs:
        parts = [symbol(a.key)]
        v = a.value
        if a.type is not None:
            parts.append(symbol(a.type))
            # The reader converts a typed number to its type; write what it will hold,
            # so writing again gives the same text.
            if a.type in FLOAT_TYPES and isinstance(v, int) and not isinstance(v, bool):
                v = float(v)
            elif a.type in INT_TYPES and isinstance(v, float) and v.is_integer():
                v = int(v)
        parts.append(value(v))
        sub.children.append(_Line("(" + " ".join(parts) + ")", a.key, a.span))
    block.children.append(sub)


def _window(block: _Block, node: Task | Method | Commitment) -> None:
    block.maybe("earliest_start_time", node.earliest_start_time)
    block.maybe("deadline", node.deadline)
    if not isinstance(node, Commitment):
        block.maybe("arrival_time", node.arrival_time)


def _unnamed(m: Method) -> bool:
    """Write GEM's single ``(outcome ...)``? Only when it reads back the same: the
    reader names such an outcome ``default``."""
    return len(m.outcomes) == 1 and m.outcomes[0].unnamed and m.outcomes[0].name == "default"


def _outcome(o: Outcome, unnamed: bool) -> _Block:
    name = "outcome" if unnamed else o.name
    block = _Block(symbol(name), name, span=o.span)
    block.line("density", number(o.density))
    block.line("quality_distribution", distribution(o.quality))
    block.line("duration_distribution", distribution(o.duration))
    if o.cost != _ZERO:
        block.line("cost_distribution", distribution(o.cost))
    return block


_ZERO = Distribution.point(0.0)


def _task(t: Task) -> _Block:
    b = _Block("spec_task_group" if t.is_group else "spec_task", span=t.span)
    b.line("label", symbol(t.label))
    if t.agent is not None:
        b.line("agent", symbol(t.agent))
    b.labels("supertasks", t.supertasks)
    b.labels("subtasks", t.subtasks)
    b.line("qaf", QAF_ALIASES.get(t.qaf, t.qaf))
    _window(b, t)
    _attributes(b, t.attributes)
    return b


def _method(m: Method) -> _Block:
    b = _Block("spec_method", span=m.span)
    b.line("label", symbol(m.label))
    if m.agent is not None:
        b.line("agent", symbol(m.agent))
    b.labels("supertasks", m.supertasks)
    if _unnamed(m):
        b.children.append(_outcome(m.outcomes[0], True))
    else:
        outs = _Block("outcomes", "outcomes")
        outs.children.extend(_outcome(o, False) for o in m.outcomes)
        b.children.append(outs)
    _window(b, m)
    _attributes(b, m.attributes)
    return b


def _nle(n: NLE) -> _Block:
    b = _Block(f"spec_{n.kind}", span=n.span)
    b.line("label", symbol(n.label))
    if n.agent is not None:
        b.line("agent", symbol(n.agent))
    b.line("from", symbol(n.source))
    b.line("to", symbol(n.target))
    for name in ("delay", "quality_power", "duration_power", "cost_power"):
        d = getattr(n, name)
        if d is not None:
            b.line(name, distribution(d))
    if n.amount is not None:
        # ``consumes``/``produces`` carry their amount under the kind's own name.
        b.line(n.kind if n.kind in ("consumes", "produces") else "amount", distribution(n.amount))
    if n.model is not None:
        b.line("model", symbol(n.model))
    _attributes(b, n.attributes)
    return b


def _resource(r: Resource) -> _Block:
    kind = "spec_consumable_resource" if r.consumable else "spec_non_consumable_resource"
    b = _Block(kind, span=r.span)
    b.line("label", symbol(r.label))
    if r.agent is not None:
        b.line("agent", symbol(r.agent))
    b.line("state", number(r.state))
    b.line("depleted_at", number(r.depleted_at))
    if r.overloaded_at != math.inf:
        b.line("overloaded_at", number(r.overloaded_at))
    _attributes(b, r.attributes)
    return b


def _commitment(c: Commitment) -> _Block:
    b = _Block("spec_commitment", span=c.span)
    b.line("label", symbol(c.label))
    b.line("type", symbol(c.type))
    for name in ("from_agent", "to_agent", "task"):
        x = getattr(c, name)
        if x is not None:
            b.line(name, symbol(x))
    b.maybe("importance", c.importance)
    b.maybe("minimum_quality", c.minimum_quality)
    _window(b, c)
    b.maybe("dont_interval_start", c.dont_interval_start)
    b.maybe("dont_interval_end", c.dont_interval_end)
    _attributes(b, c.attributes)
    return b


def _criteria(c: Criteria) -> _Block:
    b = _Block("spec_evaluation_criteria", span=c.span)
    if c.label is not None:
        b.line("label", symbol(c.label))
    # Sliders keep their stored order: it is part of the model's value.
    for name, x in c.sliders:
        b.line(name, number(x))
    return b


def _agent(a: Agent) -> _Block:
    b = _Block("spec_agent", span=a.span)
    b.line("label", symbol(a.label))
    _attributes(b, a.attributes)
    return b


def _sexpr(v: Value) -> "_Line | _Block":
    """A nested list: one line when it fits, else its leading atoms as the head and
    each later element on a line of its own (how ``spec_newtaems`` reads best)."""
    flat = value(v)
    key = v[0] if isinstance(v, tuple) and v and isinstance(v[0], str) else None
    if not isinstance(v, tuple) or len(flat) <= LINE_WIDTH or not v:
        return _Line(flat, key)
    n_head = 0
    while n_head < len(v) and not isinstance(v[n_head], tuple):
        n_head += 1
    n_head = max(n_head, 1)
    head = " ".join(value(x) for x in v[:n_head])
    rest = v[n_head:]
    return _Block(head, key, [_sexpr(x) for x in rest])


def _unknown(u: UnknownForm) -> _Block:
    return _Block(symbol(u.kind), u.kind, [_sexpr(x) for x in u.body], span=u.span)


def _form(f: Form) -> _Block:
    if isinstance(f, Task):
        return _task(f)
    if isinstance(f, Method):
        return _method(f)
    if isinstance(f, NLE):
        return _nle(f)
    if isinstance(f, Resource):
        return _resource(f)
    if isinstance(f, Commitment):
        return _commitment(f)
    if isinstance(f, Criteria):
        return _criteria(f)
    if isinstance(f, Agent):
        return _agent(f)
    if isinstance(f, UnknownForm):
        return _unknown(f)
    raise TypeError(f"not a TAEMS form: {f!r}")


# -- rendering, with comments put back ------------------------------------------------------
class _Comments:
    """The source's comments in line order, handed out as the layout passes them.

    ``blank_after`` holds the lines of comments that a blank line followed in the
    source; the blank line is kept, so separate comment paragraphs stay separate.
    """

    def __init__(self, comments: Iterable[tuple[int, str]], blank_after: Set[int] = frozenset()):
        self._items = sorted(comments, key=lambda c: c[0])
        self._next = 0
        self._blank_after = blank_after

    def before(self, line: float) -> list[str]:
        """Every comment not yet written that starts on a line before ``line``."""
        out: list[str] = []
        while self._next < len(self._items) and self._items[self._next][0] < line:
            at, text = self._items[self._next]
            out.append(text.rstrip())
            if at in self._blank_after:
                out.append("")
            self._next += 1
        return out

    def rest(self) -> list[str]:
        return self.before(math.inf)


def _indented(pad: str, lines: list[str]) -> list[str]:
    return [pad + x if x else "" for x in lines]


def _render(node: "_Line | _Block", depth: int, out: list[str], comments: _Comments) -> None:
    pad = INDENT * depth
    if node.span is not None:
        out.extend(_indented(pad, comments.before(node.span.line)))
    if isinstance(node, _Line):
        out.append(pad + node.text)
        return
    out.append(f"{pad}({node.head}")
    for child in node.children:
        _render(child, depth + 1, out, comments)
    if node.span is not None:
        # Comments inside the block after its last part stay inside it.
        inside = comments.before(node.span.end_line + 1)
        while inside and not inside[-1]:
            inside.pop()
        out.extend(_indented(pad + INDENT, inside))
    out.append(pad + ")")


def _write(
    structure: TaskStructure,
    comments: _Comments,
    outline: "_Outline | None" = None,
) -> str:
    chunks: list[list[str]] = []
    if structure.version is not None:
        lines: list[str] = []
        if outline is not None and outline.version_line is not None:
            lines.extend(comments.before(outline.version_line))
        lines.append(f"(spec_version {quote(structure.version)})")
        chunks.append(lines)
    for f in structure.forms:
        block = _form(f)
        if outline is not None:
            outline.anchor(block)
        lines = []
        _render(block, 0, lines, comments)
        chunks.append(lines)
    chunks.append(comments.rest())
    for lines in chunks:  # a blank line after a comment is never a form's last line
        while lines and not lines[-1]:
            lines.pop()
    return "".join("\n".join(lines) + "\n\n" for lines in chunks if lines)[:-1]


def dumps(structure: TaskStructure) -> str:
    """The canonical text of ``structure``.

    ``taems.loads(dumps(s)) == s`` for every structure ``s``, and writing is
    idempotent: ``dumps(loads(dumps(s))) == dumps(s)``. Comments are not written
    (they are not part of the model); :func:`format_text` keeps them.
    """
    return _write(structure, _Comments(()))


# Field names the source may have used for a field the writer writes under ``key``:
# the lenient generator keys (SPEC 7) and the amount's two spellings.
_SOURCE_NAMES = {
    "duration_distribution": ("duration_distribution", "duration-distribution"),
    "earliest_start_time": ("earliest_start_time", "release_time"),
    "arrival_time": ("arrival_time", "arival_time"),
    "consumes": ("consumes", "amount"),
    "produces": ("produces", "amount"),
    "amount": ("amount", "consumes", "produces"),
}


@dataclass
class _Source:
    """A parenthesised list of the source: its head, span and nested lists."""

    head: str | None
    span: Span
    children: list["_Source"] = field(default_factory=list)


class _Outline:
    """Where every field of the source text was, from the reader's own tokenizer.

    The model keeps spans of forms, outcomes and attributes only; the outline gives
    ``fmt`` the line of every field too, so a comment goes back before the field that
    followed it.
    """

    def __init__(self, text: str, filename: str | None) -> None:
        from taems.grammar.lexer import Source, tokenize

        src = Source(text, filename)
        top: list[_Source] = []
        stack: list[_Source] = []
        opened = []
        for tok in tokenize(src):
            if tok.type in ("FORM", "OPEN"):
                node = _Source(tok.head, Span(0, 0, 0, 0))
                (stack[-1].children if stack else top).append(node)
                stack.append(node)
                opened.append((tok, node))
            elif tok.type == "LEAF":
                stack[-1].children.append(_Source(tok.head, src.span(tok.start_pos, tok.end_pos)))
            elif tok.type == "RPAR":
                stack.pop()
        for tok, node in opened:  # a list's end is known once it is closed
            node.span = src.span(tok.start_pos, tok.end_pos)
        self.forms = {(n.span.line, n.span.col): n for n in top}
        version = next((n for n in top if n.head == "spec_version"), None)
        first = min((n.span.line for n in top if n.head != "spec_version"), default=None)
        # Comments before spec_version stay above it, unless it comes after a form.
        self.version_line = (
            version.span.line if version and (first is None or version.span.line < first) else None
        )

    def anchor(self, block: _Block) -> None:
        if block.span is None:
            return
        source = self.forms.get((block.span.line, block.span.col))
        if source is not None:
            _anchor(block, source)


def _anchor(block: _Block, source: _Source) -> None:
    """Give each part of ``block`` the span of the list it came from in ``source``."""
    unused = list(source.children)
    for child in block.children:
        if child.key is None:
            continue
        names = _SOURCE_NAMES.get(child.key, (child.key,))
        match = next((s for s in unused if s.head in names), None)
        if match is None:
            continue
        unused.remove(match)
        if child.span is None:
            child.span = match.span
        if isinstance(child, _Block):
            _anchor(child, match)


def format_text(text: str, *, filename: str | None = None, lenient: bool = False) -> str:
    """``text`` in canonical form with its comments kept (what ``taems fmt`` prints).

    A comment goes back before the field, outcome, attribute or form that followed it
    in the source; one after the last part of a form stays at the end of that form;
    the rest go to the end of the file. A blank line after a comment is kept.
    Canonical names replace aliases (``q_and`` becomes ``q_min``, ``spec_uses``
    becomes ``spec_consumes``), and with ``lenient=True`` a generator's keys become
    the standard fields.

    Raises
    ------
    TaemsSyntaxError, ValidationError
        As :func:`taems.loads` does for the same text.
    """
    from taems.api import loads

    structure = loads(text, filename=filename, lenient=lenient)
    lines = text.splitlines()
    blank_after = {
        line for line, _ in structure.comments if line < len(lines) and not lines[line].strip()
    }
    outline = _Outline(text, filename)
    return _write(structure, _Comments(structure.comments, blank_after), outline)
