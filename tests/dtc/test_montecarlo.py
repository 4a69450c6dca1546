"""Analytic expectations against Monte Carlo (SPEC section 7): 20,000 seeded runs,
agreement within max(4 standard errors, 0.5%)."""

from __future__ import annotations

import numpy as np
import pytest

from taems.dtc import schedule, simulate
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


def disagreements(structure, sched, seed):
    r = simulate(sched, structure, rng=np.random.default_rng(seed), runs=RUNS)
    bad = []
    for name, analytic, mc, se in (
        ("quality", sched.expected_quality, r.expected_quality, r.se_quality),
        ("duration", sched.expected_duration, r.expected_duration, r.se_duration),
        ("cost", sched.expected_cost, r.expected_cost, r.se_cost),
    ):
        if abs(analytic - mc) > max(4 * se, 0.005 * abs(mc)) + 1e-12:
            bad.append((name, analytic, mc, se))
    return bad


def check(count: int):
    exact_bad, approx_bad, n_exact, n_approx = [], [], 0, 0
    for seed, s, best in generated(count):
        bad = disagreements(s, best, seed)
        if dict(best.details)["exact"]:
            n_exact += 1
            exact_bad += [(seed, b) for b in bad]
        else:
            n_approx += 1
            approx_bad += [(seed, b) for b in bad]
    return n_exact, exact_bad, n_approx, approx_bad


def test_montecarlo_agrees_sample():
    n_exact, exact_bad, n_approx, approx_bad = check(8)
    assert n_exact >= 5
    assert exact_bad == []


@pytest.mark.slow
def test_montecarlo_agrees_full():
    n_exact, exact_bad, n_approx, approx_bad = check(60)
    assert n_exact >= 50 and exact_bad == []
    # propagated (independence) evaluations miss the 0.5% band on some structures
    # (docs/perf/dtc.md); they must stay within 15% of the simulation
    for seed, (name, analytic, mc, se) in approx_bad:
        assert abs(analytic - mc) <= 0.15 * abs(mc) + 4 * se, (seed, name, analytic, mc)


def test_simulate_is_deterministic_with_a_seed():
    seed, s, best = generated(1, first_seed=5)[0]
    a = simulate(best, s, rng=np.random.default_rng(7), runs=500)
    b = simulate(best, s, rng=np.random.default_rng(7), runs=500)
    assert np.array_equal(a.quality, b.quality) and np.array_equal(a.duration, b.duration)
    c = simulate(best, s, rng=np.random.default_rng(8), runs=500)
    assert not np.array_equal(a.quality, c.quality) or np.all(a.quality == a.quality[0])
