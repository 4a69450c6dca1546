"""The two implementations of the execution rules agree scenario by scenario."""

from __future__ import annotations

import functools

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taems.dtc import engine, schedule
from taems.dtc.problem import compile_problem
from taems.dtc.propagate import propagate
from taems.errors import NoFeasibleSchedule
from taems.model.distribution import Distribution
from tests.dtc.gen import random_structure


def _top_plan(s):
    """(problem, plan as method indices per agent, its methods sorted) of the
    scheduler's top schedule of ``s``, or None when nothing earns."""
    try:
        best = schedule(s)[0]
    except NoFeasibleSchedule:
        return None
    p = compile_problem(s)
    plan = tuple(tuple(p.method_index[m] for m in seq) for seq in best.sequences)
    return p, plan, sorted(k for seq in plan for k in seq)


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**31 - 1), st.integers(2, 10), st.integers(1, 3), st.booleans())
def test_point_engine_equals_vectorised_engine(seed, n, agents, windows):
    top = _top_plan(random_structure(np.random.default_rng(seed), n, n_agents=agents, windows=windows))
    if top is None:
        return
    p, plan, ms = top
    many = engine.sample_scenarios(p, ms, rng=np.random.default_rng(seed), runs=40)
    vec = engine.execute_vectorised(p, plan, many)
    for i in range(many.size):
        one = engine.Scenarios(
            np.ones(1),
            {k: v[i : i + 1] for k, v in many.quality.items()},
            {k: v[i : i + 1] for k, v in many.duration.items()},
            {k: v[i : i + 1] for k, v in many.cost.items()},
            {k: v[i : i + 1] for k, v in many.random.items()},
        )
        pt = engine.execute_point(p, plan, one)
        assert pt.quality[0] == vec.quality[i]
        assert pt.duration[0] == vec.duration[i]
        assert pt.cost[0] == vec.cost[i]
        assert np.array_equal(pt.ran[:, 0], vec.ran[:, i])
        assert np.allclose(pt.start[:, 0], vec.start[:, i], equal_nan=True)


@functools.lru_cache(maxsize=None)
def _plans(count: int, max_joint: int):
    """Seeded (problem, plan) pairs from the scheduler's top schedules."""
    out = []
    for seed in range(count):
        rng = np.random.default_rng(seed)
        s = random_structure(rng, int(rng.integers(3, 10)), n_agents=int(rng.integers(1, 4)),
                             windows=seed % 2 == 0, points=2 + (seed % 3 == 0))
        top = _top_plan(s)
        if top is None:
            continue
        p, plan, ms = top
        if engine.joint_size(p, ms, with_cost=False) <= max_joint:
            out.append((seed, p, plan, ms))
    return tuple(out)


def test_merged_enumeration_equals_full_enumeration():
    """execute_merged (outcomes drawn when a method starts, equal futures merged) gives
    the expectations and the Q/D distributions of the full enumeration."""
    compared = merged_smaller = 0
    for seed, p, plan, ms in _plans(40, 20_000):
        full = engine.execute(p, plan, engine.enumerate_scenarios(p, ms, with_cost=False))
        got = engine.execute_merged(p, plan, limit=10**6)
        assert got is not None
        w = full.weight
        for a, b in ((full.quality, got.quality), (full.duration, got.duration), (full.cost, got.cost)):
            assert abs(full.mean(a) - got.mean(b)) <= 1e-9 * max(1.0, abs(full.mean(a))), seed
        for a, b in ((full.quality, got.quality), (full.duration, got.duration)):
            da, db = Distribution(np.round(a, 6), w), Distribution(np.round(b, 6), got.weight)
            assert np.allclose(da.values, db.values) and np.allclose(da.probs, db.probs), seed
        for k in ms:
            i = full.index[k]
            assert np.isclose(full.start[i] @ w, got.start[k]), seed
            assert np.isclose(full.finish[i] @ w, got.finish[k]), seed
            assert np.isclose(full.method_quality[i] @ w, got.method_quality[k]), seed
            assert np.isclose(full.ran[i].astype(float) @ w, got.run_probability[k]), seed
        again = engine.execute_merged(p, plan, limit=10**6)
        assert all(np.array_equal(getattr(got, f), getattr(again, f)) for f in ("weight", "quality", "duration", "cost"))
        compared += 1
        merged_smaller += got.peak < full.weight.size
    assert compared >= 25
    assert merged_smaller >= 5  # merging does shrink the spaces it carries


def test_merged_gives_up_beyond_its_limit():
    seed, p, plan, ms = next(x for x in _plans(40, 20_000) if engine.execute_merged(x[1], x[2]).peak > 64)
    assert engine.execute_merged(p, plan, limit=64) is None
    r = propagate(p, plan, merge_limit=64)
    assert r["exact"] is False and r["quality"].expected() >= 0
    assert propagate(p, plan, merge_limit=10**6)["exact"] is True


def _compare_with_enumeration(p, plan, ms) -> None:
    full = engine.execute(p, plan, engine.enumerate_scenarios(p, ms, with_cost=False))
    got = engine.execute_merged(p, plan, limit=10**6)
    assert got is not None
    for a, b in ((full.quality, got.quality), (full.duration, got.duration), (full.cost, got.cost)):
        assert abs(full.mean(a) - got.mean(b)) <= 1e-9 * max(1.0, abs(full.mean(a)))
    for k in ms:
        i = full.index[k]
        assert np.isclose(full.method_quality[i] @ full.weight, got.method_quality[k])
        assert np.isclose(full.finish[i] @ full.weight, got.finish[k])


def test_merged_equals_enumeration_on_order_sensitive_structures():
    """The shortcuts of the merged evaluation (a q_last child a sibling always
    outlasts is forgotten, outcomes are merged on what is read of them, simultaneous
    events are reordered, done children of q_sum_all tasks combined) keep it exact. Plans: every method of a seeded
    structure, each agent's in the order of their q_seq predecessors' count (ties at
    random), so that the shortcuts fire often."""
    qafs_mix = ("q_last", "q_seq_last", "q_seq_sum", "q_sum", "q_sum_all", "q_last")
    compared = outran = merged_support = sum_all = 0
    for seed in range(60):
        rng = np.random.default_rng(1000 + seed)
        s = random_structure(rng, int(rng.integers(4, 9)), n_agents=int(rng.integers(1, 4)), windows=seed % 2 == 0,
                             qafs=qafs_mix)
        p = compile_problem(s)
        plan = tuple(tuple(sorted((k for k, m in enumerate(p.methods) if m.agent == a),
                                  key=lambda k: (len(p.methods[k].after), rng.random())))
                     for a in sorted({m.agent for m in p.methods}))
        ms = sorted(k for seq in plan for k in seq)
        if engine.joint_size(p, ms, with_cost=False) > 20_000 or engine.execute_merged(p, plan, limit=10**6) is None:
            continue  # too large to enumerate, or a plan that waits forever
        _compare_with_enumeration(p, plan, ms)
        mp = engine._merge_plan(p, plan, engine._never_instant(p, ms))
        outran += bool(mp.outran)
        merged_support += any(mp.supports[k][0].size < engine._merged_support(p, k)[0].size for k in ms)
        sum_all += any(p.qaf[n] == "q_sum_all" for n in mp.combines)
        compared += 1
    assert compared >= 40 and outran >= 15 and merged_support >= 15 and sum_all >= 10


def _instant_structure():
    """Two agents start at 0: ``a`` (duration 0 or 2) disables ``b``. Whether ``b``
    sees ``a`` depends on which of the two simultaneous starts goes first."""
    from taems.model import NLE, Agent, Method, Outcome, Task, TaskStructure

    a = Method("a", agent="A0", supertasks=("T",), outcomes=(
        Outcome(quality=Distribution.point(5.0), duration=Distribution([0.0, 2.0], [0.5, 0.5]),
                cost=Distribution.point(1.0)),))
    b = Method("b", agent="A1", supertasks=("T",), outcomes=(
        Outcome(quality=Distribution.point(3.0), duration=Distribution.point(4.0), cost=Distribution.point(1.0)),))
    return TaskStructure(forms=(Agent("A0"), Agent("A1"), Task("T", qaf="q_sum", subtasks=("a", "b"), is_group=True),
                                a, b, NLE("disables", "n0", "a", "b")))


def test_simultaneous_events_keep_their_order_when_a_method_can_be_instant(monkeypatch):
    p = compile_problem(_instant_structure())
    plan = ((p.method_index["a"],), (p.method_index["b"],))
    ms = sorted(k for seq in plan for k in seq)
    assert engine._never_instant(p, ms) is False
    _compare_with_enumeration(p, plan, ms)  # E[Q] = 0.5 * 5 + 0.5 * (5 + 3)
    full = engine.execute(p, plan, engine.enumerate_scenarios(p, ms, with_cost=False))
    assert np.isclose(full.mean(full.quality), 6.5)
    # were the order free here, b (one outcome) would go first and never be disabled
    monkeypatch.setattr(engine, "_never_instant", lambda problem, methods: True)
    wrong = engine.execute_merged(p, plan, limit=10**6)
    assert not np.isclose(wrong.mean(wrong.quality), 6.5)


def test_independent_plans_run_as_the_event_loop_runs_them(monkeypatch):
    """A plan with no NLE, ``after`` or infinite earliest start inside it skips the
    event loop (each agent's methods run one after another): the outcome is the
    loop's, bit for bit, windows and deadlines included."""
    checked = 0
    for seed in range(60):
        rng = np.random.default_rng(seed)
        s = random_structure(rng, int(rng.integers(3, 10)), n_agents=int(rng.integers(1, 4)),
                             windows=seed % 2 == 0, nle_rate=0.0 if seed % 3 else 0.35)
        top = _top_plan(s)
        if top is None:
            continue
        p, plan, ms = top
        # every order of each agent's methods, reversed too, so that waiting and missed deadlines occur
        for order in (plan, tuple(tuple(reversed(seq)) for seq in plan)):
            independent = engine._independent(p, set(ms))
            scen = engine.sample_scenarios(p, ms, rng=np.random.default_rng(seed), runs=25)
            fast = engine.execute_vectorised(p, order, scen)
            with monkeypatch.context() as m:
                m.setattr(engine, "_independent", lambda problem, plan: False)
                loop = engine.execute_vectorised(p, order, scen)
            for name in ("quality", "duration", "cost", "start", "finish", "method_quality", "ran"):
                assert np.array_equal(getattr(fast, name), getattr(loop, name), equal_nan=True), (seed, name)
            checked += independent
    assert checked >= 40  # most plans here take the fast path
