"""The MIP reference (taems.dtc.optimum) against exhaustive enumeration on small structures.

Two exhaustive references, both through the engine (:func:`taems.dtc.schedule.evaluate`),
both over the plans the model admits (every method of the plan runs and earns: a
plan that runs a method for nothing, to make its agent wait, is left out, as the
scheduler leaves it out):

- ``brute_force``: every set of methods with at most one child of each
  ``q_exactly_one`` holding methods of it, in every per-agent order; the model's
  optimum must equal its best under the fixed objective;
- ``exact_best``: every plan :func:`taems.dtc.exact` enumerates (each root alternative,
  its methods that can earn, every order): part of the model's space, so the model's
  optimum is at least its best; with ``alternatives=True`` (whole root alternatives
  only) the model's optimum must equal it.
"""

from __future__ import annotations

import itertools

import numpy as np
import pytest

from taems.dtc import schedule
from taems.dtc.exact import _orders, all_alternatives
from taems.dtc.problem import compile_problem
from taems.dtc.schedule import evaluate
from taems.errors import NoFeasibleSchedule
from tests.dtc.gen import random_structure

reference = pytest.importorskip("taems.dtc.reference")
pytest.importorskip("highspy", reason="the MIP reference needs the 'reference' extra (highspy)")

FAMILY = ("q_min", "q_max", "q_sum", "q_exactly_one")


def small(seed: int, *, max_methods: int = 7, qafs=FAMILY):
    """A small deterministic structure of the benchmark family's kind (windows, NLEs)."""
    rng = np.random.default_rng(seed)
    n = int(rng.integers(3, max_methods + 1))
    return random_structure(rng, n, n_agents=int(rng.integers(1, 4)), windows=True, nle_rate=0.6, points=1,
                            outcomes=1, qafs=qafs)


def _goodness(ev, normalisers):
    return reference.fixed_goodness(ev.expected_quality, ev.expected_duration, ev.expected_cost, normalisers)


def _every_order(problem, methods):
    per_agent = []
    for a in range(len(problem.agent_names)):
        mine = [k for k in methods if problem.methods[k].agent == a]
        per_agent.append(list(itertools.permutations(mine)))
    return itertools.product(*per_agent)


def admitted(problem, methods) -> bool:
    """At most one child of every q_exactly_one task has methods in the set."""
    ms = set(methods)
    for n, q in enumerate(problem.qaf):
        if q == "q_exactly_one" and sum(1 for c in problem.children[n] if ms & set(problem.under[c])) > 1:
            return False
    return True


def earns(problem, plan, ev) -> bool:
    """Every method of the plan ran and earned (deterministic: one scenario)."""
    return all(ev.run_probability[k] == 1.0 and ev.method_quality[k] > 0 for seq in plan for k in seq)


def brute_force(structure, normalisers) -> float:
    """Best fixed goodness over every admitted method set in every order (the empty plan too)."""
    problem = compile_problem(structure)
    M = len(problem.methods)
    best = reference.fixed_goodness(0.0, 0.0, 0.0, normalisers)
    cache: dict = {}
    for r in range(1, M + 1):
        for methods in itertools.combinations(range(M), r):
            if not admitted(problem, methods):
                continue
            for plan in _every_order(problem, methods):
                ev = evaluate(problem, tuple(plan), cache=cache)
                if earns(problem, plan, ev):
                    best = max(best, _goodness(ev, normalisers))
    return best


def exact_best(structure, normalisers) -> float:
    """Best fixed goodness over the plans taems.dtc.exact enumerates."""
    problem = compile_problem(structure)
    best = -np.inf
    cache: dict = {}
    for alt in all_alternatives(problem):
        for plan in _orders(problem, tuple(sorted(alt))):
            ev = evaluate(problem, plan, cache=cache)
            if earns(problem, plan, ev):
                best = max(best, _goodness(ev, normalisers))
    return best


def cases(count: int, *, first_seed: int = 0, max_methods: int = 7):
    """(seed, structure, normalisers of the scheduler's rated set) for ``count`` feasible ones."""
    out, seed = [], first_seed
    while len(out) < count:
        s = small(seed, max_methods=max_methods)
        try:
            rated = schedule(s)
        except NoFeasibleSchedule:
            seed += 1
            continue
        out.append((seed, s, reference.normalisers_of(rated)))
        seed += 1
    return out


def check(seed, s, normalisers):
    got = reference.optimum(s, normalisers=normalisers, time_limit=None)
    assert got.optimal and got.reproduced, (seed, got)
    want = brute_force(s, normalisers)
    assert got.goodness == pytest.approx(want, abs=1e-6), (seed, got.goodness, want)
    ex = exact_best(s, normalisers)
    assert got.goodness >= ex - 1e-6, (seed, got.goodness, ex)
    whole = reference.optimum(s, normalisers=normalisers, time_limit=None, alternatives=True)
    assert whole.optimal and whole.goodness == pytest.approx(ex, abs=1e-6), (seed, whole.goodness, ex)
    top = schedule(s)[0]
    assert top.goodness <= got.goodness + 1e-9, (seed, top.goodness, got.goodness)  # top is in the model's space
    return got, want, ex


@pytest.mark.parametrize("seed,s,normalisers", cases(16), ids=lambda x: str(x) if isinstance(x, int) else "")
def test_optimum_equals_exhaustive(seed, s, normalisers):
    check(seed, s, normalisers)


@pytest.mark.slow
def test_optimum_equals_exhaustive_full():
    for seed, s, nz in cases(200, first_seed=1000, max_methods=8):
        check(seed, s, nz)


def test_module_example():
    from taems.model import Method, Outcome, Task, TaskStructure

    s = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=("a", "b")),
        Method("a", agent="A", outcomes=(Outcome.certain(quality=4, duration=2),)),
        Method("b", agent="A", outcomes=(Outcome.certain(quality=6, duration=3),))))
    best = reference.optimum(s, normalisers=(10.0, 5.0, 0.0))
    assert (sorted(best.sequences[0]), round(best.goodness, 3), best.optimal) == (["a", "b"], 0.7, True)


@pytest.mark.parametrize("seed", [3, 11, 20, 31, 47, 58])
def test_q_sum_all(seed):
    s = small(seed, qafs=FAMILY + ("q_sum_all",))
    try:
        rated = schedule(s)
    except NoFeasibleSchedule:
        pytest.skip("no schedule to take normalisers from")
    check(seed, s, reference.normalisers_of(rated))


def test_unsupported():
    from taems.model import Distribution, Method, Outcome, Task, TaskStructure

    seq = TaskStructure(forms=(
        Task("T", qaf="q_seq_sum", subtasks=("a", "b")),
        Method("a", agent="A", outcomes=(Outcome.certain(quality=4, duration=2),)),
        Method("b", agent="A", outcomes=(Outcome.certain(quality=6, duration=3),))))
    with pytest.raises(reference.ReferenceUnsupported, match="q_seq_sum"):
        reference.optimum(seq, normalisers=(1.0, 1.0, 1.0))
    coin = TaskStructure(forms=(
        Task("T", qaf="q_max", subtasks=("a",)),
        Method("a", agent="A", outcomes=(Outcome(quality=Distribution([0.0, 8.0], [0.5, 0.5]),
                                                 duration=Distribution.point(2.0), cost=Distribution.point(0.0)),))))
    with pytest.raises(reference.ReferenceUnsupported, match="point distribution"):
        reference.optimum(coin, normalisers=(1.0, 1.0, 1.0))
    got = reference.optimum(coin, normalisers=(4.0, 2.0, 0.0), proposer="mean")
    assert got.sequences == (("a",),) and not got.optimal
    assert got.expected_quality == pytest.approx(4.0)  # evaluated on the real distribution
    with pytest.raises(reference.ReferenceUnsupported, match="raw goodness"):
        reference.optimum(seq, normalisers=(1.0, 1.0, 1.0), criteria={"normalization": "minmax"})


def test_proposer_on_the_family():
    """On two-point outcomes the proposal is evaluated by the engine and rated with the
    fixed normalisers; the same input gives the same answer."""
    from taems.dtc.schedule import evaluate as engine_evaluate
    from tests.dtc.gen import benchmark_structure

    for seed in range(30_000, 30_100):  # the first with a schedule
        s = benchmark_structure(np.random.default_rng(seed), 12)
        try:
            rated = schedule(s)
            break
        except NoFeasibleSchedule:
            continue
    nz = reference.normalisers_of(rated)
    plain = reference.optimum(s, normalisers=nz, proposer="best", time_limit=None)
    a, b = (reference.optimum(s, normalisers=nz, proposer="best", samples=3, rng=np.random.default_rng(5),
                              time_limit=None) for _ in range(2))
    assert (a.sequences, a.goodness) == (b.sequences, b.goodness)
    assert a.goodness >= plain.goodness  # the same two proposals and three more
    assert a.proposer in ("mean", "safe", "sample") and not a.optimal
    problem = compile_problem(s)
    index = problem.method_index
    plan = tuple(tuple(index[x] for x in seq) for seq in a.sequences)
    full = [()] * len(problem.agent_names)
    for seq in plan:
        full[problem.methods[seq[0]].agent] = seq
    ev = engine_evaluate(problem, tuple(full), enum_limit=1 << 15)
    assert a.goodness == pytest.approx(reference.fixed_goodness(ev.expected_quality, ev.expected_duration,
                                                                ev.expected_cost, nz), abs=1e-9)


def test_continuous_effects(monkeypatch):
    """With the value limit at 1 every facilitates/hinders enters through its ratio
    (the form large NLE sources get): the same optima."""
    monkeypatch.setattr(reference, "VALUE_LIMIT", 1)
    checked = 0
    for seed, s, nz in cases(8):
        try:
            check(seed, s, nz)
        except reference.ReferenceUnsupported:
            continue  # two effects on one method: at most one may be continuous
        checked += 1
    assert checked >= 6


def test_the_solver_prints_nothing():
    # HiGHS writes a banner to C's stdout at its first construction; a fresh process
    # shows whether it reaches the user's terminal
    import subprocess
    import sys
    from pathlib import Path

    code = ("from taems.model import Method, Outcome, Task, TaskStructure\n"
            "from taems.dtc.reference import optimum\n"
            "s = TaskStructure(forms=(Task('T', qaf='q_max', subtasks=('a',)),\n"
            "    Method('a', agent='A', outcomes=(Outcome.certain(quality=2, duration=1),))))\n"
            "print(round(optimum(s, normalisers=(2.0, 1.0, 0.0)).goodness, 3))\n")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True, check=True,
                         cwd=Path(__file__).resolve().parents[2])
    assert out.stdout == "0.7\n", out.stdout  # 0.6 + 0.3 * 0 + 0.1 (a zero normaliser scores 1)
