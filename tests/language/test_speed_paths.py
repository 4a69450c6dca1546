"""The reader's fast paths give what the slow ones give: distributions built from
sorted lists, and the garbage collector's state around a read."""

from __future__ import annotations

import gc
import math

from hypothesis import given, settings
from hypothesis import strategies as st

from taems.grammar.builder import distribution
from taems.grammar.reader import GCPaused, parse
from taems.model import Distribution

numbers = st.floats(-1e6, 1e6, allow_nan=False, width=64)


@settings(max_examples=200, deadline=None)
@given(st.lists(st.tuples(numbers, st.floats(0, 1)), min_size=1, max_size=6))
def test_distribution_helper_equals_the_constructor(pairs: list[tuple[float, float]]) -> None:
    values = [v for v, _ in pairs]
    probs = [p for _, p in pairs]
    fast, slow = distribution(values, probs), Distribution(values, probs)
    for name in Distribution.__slots__:  # the same state, before any cache is filled
        if name not in ("values", "probs"):
            assert getattr(fast, name) is getattr(slow, name)  # None: nothing cached yet
    assert fast.values.dtype == slow.values.dtype and fast.probs.dtype == slow.probs.dtype
    assert fast == slow and hash(fast) == hash(slow)
    assert fast.pairs() == slow.pairs()
    assert not fast.values.flags.writeable and not fast.probs.flags.writeable
    assert math.isclose(fast.expected(), slow.expected(), rel_tol=1e-12, abs_tol=1e-9)


def test_distribution_helper_merges_and_sorts_like_the_constructor() -> None:
    d = distribution([3.0, 1.0, 3.0], [0.25, 0.5, 0.25])
    assert d.pairs() == ((1.0, 0.5), (3.0, 0.5))
    assert distribution([float("nan"), 1.0], [0.5, 0.5]).values.size == 2


def test_reading_restores_the_collectors_state() -> None:
    text = "(spec_task_group (label G) (qaf q_sum))"
    was = gc.isenabled()
    try:
        gc.enable()
        with GCPaused():
            assert not gc.isenabled()
            with GCPaused():
                parse(text)
            assert not gc.isenabled()  # still inside the outer pause
        assert gc.isenabled()
        parse(text)
        assert gc.isenabled()
        gc.disable()
        parse(text)
        assert not gc.isenabled()
        parse("(spec_task (label")  # an error on the way out restores it too
        assert not gc.isenabled()
    finally:
        (gc.enable if was else gc.disable)()
