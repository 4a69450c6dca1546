"""The order search: estimates screen orders, the exact evaluation decides."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from taems.dtc import exact, schedule
from taems.dtc.pipeline import focused
from taems.dtc.problem import compile_problem
from taems.dtc.types import CriteriaOptions
from taems.errors import NoFeasibleSchedule
from taems.model import NLE, Distribution, Method, Outcome, Task, TaskStructure
from tests.dtc.gen import benchmark_structure, random_structure

search = sys.modules["taems.dtc.schedule"]


def test_a_sequence_whose_earlier_children_earn_nothing_is_searched() -> None:
    # q_seq_last earns the last child's quality; the first must only have run
    s = TaskStructure(forms=(
        Task("T", qaf="q_seq_last", subtasks=("a", "b")),
        Method("a", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=0, duration=1),)),
        Method("b", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=5, duration=2),)),
    ))
    p = compile_problem(s)
    assert search.may_earn(p, (0, 1))
    assert schedule(s)[0].expected_quality == 5


def test_an_and_task_missing_an_earning_child_is_not_searched() -> None:
    s = TaskStructure(forms=(
        Task("T", qaf="q_min", subtasks=("a", "b")),
        Method("a", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=0, duration=1),)),
        Method("b", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=5, duration=2),)),
    ))
    assert not search.may_earn(compile_problem(s), (0, 1))


@pytest.mark.parametrize("seed", range(6))
def test_the_search_finds_the_best_of_every_order_on_small_alternatives(seed: int) -> None:
    # with the exact budget cut to one evaluation, the estimates alone pick the plan; it
    # must still be as good as the best of all orders on these small two-agent sets
    s = random_structure(np.random.default_rng(500 + seed), 6, n_agents=2, qafs=("q_sum", "q_max"))
    p = compile_problem(s)
    methods = tuple(range(len(p.methods)))
    prep = search.prepare(p, methods)
    every = search.all_orders(p, prep)
    best = min(search.evaluate(p, plan, enum_limit=search.FINAL_ENUM_LIMIT).key for plan in every)
    got, _ = search.order(p, methods)
    assert got.key[0] <= best[0] + 1e-9  # no less expected quality than the best order
    cheap, _ = search.order(p, methods, effort=1e-9)
    assert cheap.key[0] <= best[0] * 0.95 + 1e-9  # the estimate-chosen plan keeps 95% of it


def test_same_input_same_output() -> None:
    s = benchmark_structure(np.random.default_rng(30_002), 30)
    a, b = schedule(s), schedule(s)
    assert [(x.sequences, x.start, x.goodness) for x in a] == [(x.sequences, x.start, x.goodness) for x in b]


# -- the earn bound (schedule.may_earn / earliest_quality) ---------------------------------


def _window_pair(deadline: float) -> TaskStructure:
    # q_min over two 3-unit methods of one agent, both due by ``deadline``
    return TaskStructure(forms=(
        Task("T", qaf="q_min", subtasks=("a", "b"), deadline=deadline),
        Method("a", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=1, duration=3),)),
        Method("b", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=2, duration=3),)),
    ))


def test_the_earn_bound_follows_deadlines_and_enables() -> None:
    p = compile_problem(_window_pair(2.0))
    assert search.earliest_quality(p, (0, 1))[p.root_index] == np.inf
    assert not search.may_earn(p, (0, 1))  # neither method fits before its deadline
    p = compile_problem(_window_pair(4.0))
    t = search.earliest_quality(p, (0, 1))
    assert t[p.root_index] == 3.0  # the relaxation runs both at once: a bound, not a schedule
    # an enables chain: b may start once a has quality (t = 3) plus the delay
    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        Method("a", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=0, duration=3),)),
        Method("b", agent="B", supertasks=("T",), outcomes=(Outcome.certain(quality=4, duration=2),),
               deadline=6.0),
        NLE("enables", "e", "a", "b", delay=Distribution.point(2.0)),
    ))
    p = compile_problem(s)
    assert not search.may_earn(p, (0, 1))  # a never earns, so b is never enabled
    with pytest.raises(NoFeasibleSchedule):
        schedule(s)


@pytest.mark.parametrize("seed", [61, 183])
def test_random30_seeds_without_a_schedule_are_proven_so(seed: int) -> None:
    # 61 (49 root alternatives) and 183 (86): unbounded DTC finds no schedule either;
    # the bound proves it from the whole method set without ordering anything
    s = benchmark_structure(np.random.default_rng(30_000 + seed), 30)
    p = compile_problem(s)
    assert not search.may_earn(p, range(len(p.methods)))
    with pytest.raises(NoFeasibleSchedule):
        schedule(s, alternatives=None, node_cap=None)


@pytest.mark.parametrize("windows", [False, True])
def test_the_earn_bound_never_rules_out_a_schedule_that_earns(windows: bool) -> None:
    # soundness: every alternative whose best order earns (by the exhaustive
    # reference) passes may_earn, and so does the whole method set
    from taems.dtc.exact import count_plans
    from tests.dtc.test_exact import instances

    checked = 0
    for _, s in instances(10, windows=windows, max_methods=10, first_seed=10_000 if windows else 0):
        p = compile_problem(s)
        if count_plans(p) > 100:
            continue  # keep the default run quick
        try:
            ref = exact(s, max_plans=100)
        except NoFeasibleSchedule:
            continue
        assert search.may_earn(p, range(len(p.methods)))
        for x in ref:
            if x.expected_quality > 0:
                assert search.may_earn(p, tuple(p.method_index[m] for m in x.methods)), x.methods
                checked += 1
    assert checked >= 6


def test_focused_schedules_are_distinct_plans() -> None:
    s = benchmark_structure(np.random.default_rng(30_152), 30)
    got = schedule(s)
    assert len({x.sequences for x in got}) == len(got) >= 2


def test_the_order_free_estimate_counts_facilitation_from_inside_the_set() -> None:
    # random30 seed 56: its best plan owes a quarter of its quality to a facilitates
    # the estimate used to ignore, so it ranked 22nd of 50 root alternatives, outside S
    from taems.dtc.alternatives import estimate

    half = Distribution.point(0.5)
    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        Method("a", agent="A", supertasks=("T",), outcomes=(Outcome.certain(quality=4, duration=4, cost=2),)),
        Method("b", agent="B", supertasks=("T",), outcomes=(Outcome.certain(quality=2, duration=1),)),
        NLE("facilitates", "f", "b", "a", quality_power=half, duration_power=half, cost_power=half),
    ))
    p = compile_problem(s)
    a, b = p.method_index["a"], p.method_index["b"]
    q, per_agent, cost = estimate(p, {a, b})
    assert q == 4 * 1.5 + 2 and cost == 1.0  # b at its full quality: ratio 1
    assert per_agent[p.methods[a].agent] == 2.0 and per_agent[p.methods[b].agent] == 1.0
    assert estimate(p, {a})[0] == 4.0  # no source in the set, no facilitation
    # unbounded DTC's top plan of seed 56 (16 s CPU, so not rerun here) earns E[Q] 3.75
    # by a facilitation; the search used to see no root alternative above 3.0
    s56 = compile_problem(benchmark_structure(np.random.default_rng(30_056), 30))
    best = focused(s56, CriteriaOptions(), 10, 50)
    assert best.quality[0] >= 3.75 - 1e-9


def test_generate_cut_hook_sees_every_focusing_step_and_can_widen_it():
    from taems.dtc.alternatives import _focus, generate
    from taems.dtc.types import CriteriaOptions

    p = compile_problem(random_structure(np.random.default_rng(5), 14, qafs=("q_sum", "q_max", "q_min")))
    calls: list[tuple[int, tuple[int, ...], int, int | None]] = []

    def watch(node, children, alts, cap):
        calls.append((node, children, len(alts), cap))
        return _focus(alts, cap, CriteriaOptions())

    plain = generate(p, node_cap=5, root_cap=None)
    watched = generate(p, node_cap=5, root_cap=None, cut=watch)
    assert watched.masks == plain.masks
    tasks = [n for n in range(len(p.labels)) if not p.is_method[n]]
    # every task ends in one de-duplication step over all its children
    assert sorted(n for n, kids, _, cap in calls if cap is None) == sorted(tasks)
    assert all(kids == p.children[n] for n, kids, _, cap in calls if cap is None)
    capped = [(n, kids, size) for n, kids, size, cap in calls if cap == 5]
    assert capped and any(size > 5 for _, _, size in capped)  # this structure is focused somewhere
    assert all(set(kids) <= set(p.children[n]) and len(kids) >= 2 for n, kids, _ in capped)

    assert len(calls) == len(tasks) + len(capped)
    wide = generate(p, node_cap=5, root_cap=None, cut=lambda n, kids, alts, cap: _focus(alts, None, CriteriaOptions()))
    assert set(wide.masks) == set(generate(p, node_cap=None, root_cap=None).masks) > set(plain.masks)
