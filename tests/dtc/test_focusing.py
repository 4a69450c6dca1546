"""Focusing: estimates that know deadlines, the root-aware second run, S's plans.

The figures these serve (docs/perf/dtc-reference.md): the focused top within 1% of the
MIP optimum on the deterministic 30-method family; a sample of that family is checked
here against the optimum, the full set in benchmarks/dtc_reference.py.
"""

from __future__ import annotations

import pytest

from taems.dtc import schedule
from taems.dtc.alternatives import AlternativeSet, _Context, estimate, generate
from taems.dtc.criteria import rate
from taems.dtc.problem import compile_problem
from taems.dtc.schedule import order
from taems.errors import NoFeasibleSchedule
from taems.model import Method, Outcome, Task, TaskStructure
from tests.dtc.gen import deterministic_structure


def method(label: str, agent: str, q: float, d: float, c: float = 0.0, est: float | None = None,
           deadline: float | None = None, parent: str = "T") -> Method:
    return Method(label, agent=agent, supertasks=(parent,), outcomes=(Outcome.certain(quality=q, duration=d, cost=c),),
                  earliest_start_time=est, deadline=deadline)


def test_rating_against_a_yardstick_uses_its_largest_values() -> None:
    # rated against S = {(10, 4, 2)}: the candidate's own set no longer sets the scale
    g = rate([5.0, 20.0], [2.0, 8.0], [1.0, 4.0], against=([10.0], [4.0], [2.0]))
    assert g.tolist() == pytest.approx([0.6 * 0.5 + 0.3 * 0.5 + 0.1 * 0.5, 0.6 * 2.0 - 0.3 - 0.1])
    # without one, relative to the set itself (the paper)
    assert rate([5.0, 20.0], [2.0, 8.0], [1.0, 4.0]).tolist() == pytest.approx([0.15 + 0.225 + 0.075, 0.6])


def test_the_estimate_waits_for_a_tighter_deadline() -> None:
    # det family seed 43: run first when free, b (due 17) would make a (due 14) miss;
    # by deadline, waiting for a's earliest start, both earn
    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        method("a", "A", 9, 5, c=2, est=4, deadline=14),
        method("b", "A", 14, 8, c=1, est=3, deadline=17),
    ))
    p = compile_problem(s)
    q, finish, cost = estimate(p, set(range(len(p.methods))))
    assert (q, float(finish.max()), cost) == (23.0, 17.0, 3.0)


def test_the_estimate_leaves_out_a_method_that_cannot_make_its_deadline() -> None:
    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        method("a", "A", 5, 6, c=1, deadline=6),
        method("b", "A", 3, 4, c=2, deadline=8),  # after a it would end at 10
    ))
    p = compile_problem(s)
    q, finish, cost = estimate(p, set(range(len(p.methods))))
    assert (q, float(finish.max()), cost) == (5.0, 6.0, 1.0)  # b neither earns nor is paid for


def test_the_vectorised_duration_no_longer_adds_earliest_starts() -> None:
    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        method("a", "A", 1, 2, est=4),
        method("b", "A", 1, 2, est=4),
    ))
    p = compile_problem(s)
    root = generate(p, node_cap=50, root_cap=None)
    both = root.masks.index(0b11)
    assert root.duration[both] == 8.0  # 4 + 2 + 2, not (4 + 2) + (4 + 2)


def test_a_part_is_judged_by_the_root_it_makes() -> None:
    # under a q_min root, A's quality above b's 5 is worth nothing: in the context
    # {a_big, b} every part of A that reaches 5 gives the root 5
    s = TaskStructure(forms=(
        Task("R", qaf="q_min", subtasks=("A", "b")),
        Task("A", qaf="q_sum", subtasks=("a_big", "a_small"), supertasks=("R",)),
        method("a_big", "X", 30, 9, c=8, parent="A"),
        method("a_small", "X", 6, 1, c=1, parent="A"),
        method("b", "Y", 5, 3, c=2, parent="R"),
    ))
    p = compile_problem(s)
    idx = p.method_index
    context = (1 << idx["a_big"]) | (1 << idx["b"])
    ctx = _Context(p, context)
    a_node = p.node_index["A"]
    parts = generate(p, node_cap=None, root_cap=None)  # the root's alternatives, for their parts of A
    seen = {}
    for k in ("a_big", "a_small"):
        q, d, c = ctx.at_root(a_node, p.children[a_node], AlternativeSet.of_method(p, idx[k]))
        seen[k] = (float(q[0]), float(d[0]), float(c[0]))
    assert seen["a_big"] == (5.0, 9.0, 10.0)  # capped at b's 5; b runs beside it on Y
    assert seen["a_small"] == (5.0, 3.0, 3.0)
    assert len(parts) == 3
    # and the scheduler's top is the cheap part with b
    assert set(schedule(s)[0].methods) == {"a_small", "b"}


def test_what_is_left_after_dropping_is_ordered_afresh() -> None:
    # det family seed 177: with m13 in the set the search ordered m7 before m11, then
    # dropped m13; ordered without it, m11 first finishes at 11, not 12
    p = compile_problem(deterministic_structure(177))
    ks = tuple(sorted(p.method_index[m] for m in ("m11", "m13", "m29", "m7")))
    ev, dropped = order(p, ks)
    assert [p.method_labels[k] for k in dropped] == ["m13"]
    assert ev.expected_quality == 10.0 and ev.expected_duration == 11.0


def test_s_is_distinct_plans_even_when_alternatives_repeat_one() -> None:
    # det family seed 28: the first ten root alternatives by estimate ordered to two
    # plans (most add a method the plan then drops); those are ordered last now
    out = schedule(deterministic_structure(28))
    assert len(out) >= 8
    assert len({x.sequences for x in out}) == len(out)


reference = pytest.importorskip("taems.dtc.reference")
pytest.importorskip("highspy", reason="the MIP reference needs the 'reference' extra (highspy)")


def test_focused_top_is_close_to_the_optimum_on_a_sample_of_the_family() -> None:
    # every tenth of the 200 seeds of benchmarks/dtc_reference.py --only det (the full
    # figure: 161 of 168 within 1%): 16 with a schedule, all within; with one focusing
    # run relative to each node's set, 13 of the 16 were
    within, compared = 0, 0
    for seed in range(0, 200, 10):
        s = deterministic_structure(seed)
        try:
            rated = schedule(s)
        except NoFeasibleSchedule:
            continue
        ref = reference.optimum(s, normalisers=reference.normalisers_of(rated), time_limit=None, alternatives=True)
        compared += 1
        within += rated[0].goodness >= 0.99 * ref.goodness - 1e-12
    assert compared >= 15 and within >= compared - 1, (within, compared)
