"""The order search: estimates screen orders, the exact evaluation decides."""

from __future__ import annotations

import sys

import numpy as np
import pytest

from taems.dtc import schedule
from taems.dtc.problem import compile_problem
from taems.model import Method, Outcome, Task, TaskStructure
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
