"""Analytic expectations against Monte Carlo (SPEC section 7): 20,000 seeded runs,
agreement within max(4 standard errors, 0.5%)."""

from __future__ import annotations

import numpy as np
import pytest

from taems.dtc import engine, schedule, simulate
from taems.dtc.problem import VIRTUAL_ROOT, compile_problem
from taems.errors import NoFeasibleSchedule
from tests.dtc.gen import random_structure

RUNS = 20_000


def generated(count: int, first_seed: int = 0):
    out = []
    seed = first_seed
    while len(out) < count:
        rng = np.random.default_rng(seed)
        n = int(rng.integers(3, 13))
        s = random_structure(rng, n, n_agents=int(rng.integers(1, 4)), windows=seed % 2 == 0,
                             points=3 if seed % 3 == 0 else 2)
        try:
            best = schedule(s)[0]
        except NoFeasibleSchedule:
            seed += 1
            continue
        out.append((seed, s, best))
        seed += 1
    return out


def off_band(analytic, r) -> list[tuple[str, float, float, float]]:
    """The expected (Q, D, C) of ``analytic`` that miss simulation ``r``'s band
    max(4 SE, 0.5%), as (name, analytic, simulated, SE)."""
    bad = []
    for name, a, mc, se in zip(
        ("quality", "duration", "cost"),
        analytic,
        (r.expected_quality, r.expected_duration, r.expected_cost),
        (r.se_quality, r.se_duration, r.se_cost),
    ):
        if abs(a - mc) > max(4 * se, 0.005 * abs(mc)) + 1e-12:
            bad.append((name, a, mc, se))
    return bad


def disagreements(structure, sched, seed):
    r = simulate(sched, structure, rng=np.random.default_rng(seed), runs=RUNS)
    return off_band((sched.expected_quality, sched.expected_duration, sched.expected_cost), r)


def merged_evaluation(structure, sched, limit: int):
    """The engine's merged exact evaluation of ``sched``'s plan (None beyond ``limit``)."""
    root = None if sched.root in ("", VIRTUAL_ROOT) else sched.root
    p = compile_problem(structure, root=root)
    plan = tuple(tuple(p.method_index[m] for m in seq) for seq in sched.sequences)
    return engine.execute_merged(p, plan, limit=limit)


def check(count: int, limit: int = engine.FINAL_MERGE_LIMIT):
    """Enumerated schedules and merged evaluations (exact: the scheduler's own, or a
    re-evaluation of an approximated plan) that disagree with the simulation, and the
    approximated ones left that the merged evaluation cannot reach."""
    exact_bad, n_exact, merged_bad, n_merged, approx = [], 0, [], 0, []
    for seed, s, best in generated(count):
        details = dict(best.details)
        if details["exact"] and details["scenarios"] > 0:  # the outcome space enumerated
            n_exact += 1
            exact_bad += [(seed, b) for b in disagreements(s, best, seed)]
            continue
        if details["exact"]:  # the scheduler's own final evaluation was the merged one
            analytic = (best.expected_quality, best.expected_duration, best.expected_cost)
        else:
            m = merged_evaluation(s, best, limit)
            if m is None:
                approx.append(seed)
                continue
            analytic = (m.mean(m.quality), m.mean(m.duration), m.mean(m.cost))
        n_merged += 1
        r = simulate(best, s, rng=np.random.default_rng(seed), runs=RUNS)
        merged_bad += [(seed, b) for b in off_band(analytic, r)]
    return n_exact, exact_bad, n_merged, merged_bad, approx


def test_montecarlo_agrees_sample():
    # 20 structures, among them seed 21, whose outcome space is too large to
    # enumerate but which the merged evaluation reaches
    n_exact, exact_bad, n_merged, merged_bad, approx = check(20)
    assert n_exact >= 12
    assert exact_bad == []
    assert n_merged >= 1 and merged_bad == []


def test_generated_15_is_evaluated_exactly_and_agrees():
    # a q_last task over a q_seq_sum subtree with NLEs across three agents: the
    # independence-based propagation read E[D] +3.4% here; the merged evaluation
    # reaches it since simultaneous starts are reordered and a q_last child that a
    # sibling always outlasts is forgotten (docs/perf/dtc-montecarlo.md)
    seed, s, best = generated(1, first_seed=15)[0]
    assert seed == 15
    m = merged_evaluation(s, best, engine.FINAL_MERGE_LIMIT)
    assert m is not None and m.peak <= engine.FINAL_MERGE_LIMIT
    r = simulate(best, s, rng=np.random.default_rng(seed), runs=RUNS)
    assert off_band((m.mean(m.quality), m.mean(m.duration), m.mean(m.cost)), r) == []
    # the scheduler's own report (its final evaluation uses the same limit)
    assert dict(best.details)["exact"]
    assert disagreements(s, best, seed) == []


@pytest.mark.slow
def test_montecarlo_agrees_full():
    n_exact, exact_bad, n_merged, merged_bad, approx = check(60)
    # every one is evaluated exactly (docs/perf/dtc-montecarlo.md)
    assert n_exact + n_merged == 60 and approx == [] and exact_bad == []
    assert n_merged >= 6 and merged_bad == []


def test_simulate_is_deterministic_with_a_seed():
    seed, s, best = generated(1, first_seed=5)[0]
    a = simulate(best, s, rng=np.random.default_rng(7), runs=500)
    b = simulate(best, s, rng=np.random.default_rng(7), runs=500)
    assert np.array_equal(a.quality, b.quality) and np.array_equal(a.duration, b.duration)
    c = simulate(best, s, rng=np.random.default_rng(8), runs=500)
    assert not np.array_equal(a.quality, c.quality) or np.all(a.quality == a.quality[0])
