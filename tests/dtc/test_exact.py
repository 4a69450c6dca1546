"""DTC against the exhaustive reference on seeded random structures."""

from __future__ import annotations

import numpy as np
import pytest

from taems.dtc import exact, schedule
from taems.dtc.exact import TooLarge, count_plans
from taems.dtc.problem import compile_problem
from taems.errors import NoFeasibleSchedule
from tests.dtc.gen import random_structure

PLAN_LIMIT = 4000


def instances(count: int, *, windows: bool, max_methods: int, first_seed: int = 0):
    """``count`` seeded structures small enough for the exhaustive reference."""
    out = []
    seed = first_seed
    while len(out) < count:
        rng = np.random.default_rng(seed)
        n = int(rng.integers(3, max_methods + 1))
        s = random_structure(rng, n, n_agents=int(rng.integers(1, 4)), windows=windows)
        if count_plans(compile_problem(s)) <= PLAN_LIMIT:
            out.append((seed, s))
        seed += 1
    return out


def same(a, b, tol=1e-9):
    return all(
        abs(x - y) <= tol * max(1.0, abs(x))
        for x, y in ((a.expected_quality, b.expected_quality), (a.expected_duration, b.expected_duration),
                     (a.expected_cost, b.expected_cost))
    )


def compare(structure, **kw):
    try:
        ref = exact(structure, max_plans=PLAN_LIMIT)
    except NoFeasibleSchedule:
        with pytest.raises(NoFeasibleSchedule):
            schedule(structure, **kw)
        return None
    got = schedule(structure, **kw)
    return ref, got


def check_no_windows(count: int):
    unbounded_equal = focused_equal = total = 0
    for seed, s in instances(count, windows=False, max_methods=14):
        r = compare(s, alternatives=None, node_cap=None)
        if r is None:
            continue
        ref, got = r
        total += 1
        assert same(got[0], ref[0]), (seed, got[0].sequences, ref[0].sequences)
        assert got[0].goodness == pytest.approx(ref[0].goodness, abs=1e-9), seed
        unbounded_equal += 1
        try:
            focused = schedule(s)
        except NoFeasibleSchedule:
            continue
        # the focused top is rated within its own set S; equality means the same plan values
        focused_equal += same(focused[0], ref[0])
    assert total >= count * 0.7
    return unbounded_equal, focused_equal, total


def check_windows(count: int):
    equal = total = 0
    worst = 0.0
    for seed, s in instances(count, windows=True, max_methods=10, first_seed=10_000):
        r = compare(s, alternatives=None, node_cap=None)
        if r is None:
            continue
        ref, got = r
        total += 1
        if same(got[0], ref[0]):
            equal += 1
            continue
        # rate DTC's top inside the reference's set: how much goodness does it lose?
        alt = [x for x in ref if x.sequences == got[0].sequences]
        lost = ref[0].goodness - (alt[0].goodness if alt else got[0].goodness)
        worst = max(worst, lost / ref[0].goodness)
    return equal, total, worst


def test_equals_exact_without_windows_sample():
    u, f, total = check_no_windows(12)
    assert u == total
    assert f >= 0.95 * total - 1  # default focusing: at least 95% (one miss allowed in a small sample)


def test_close_to_exact_with_windows_sample():
    equal, total, worst = check_windows(12)
    assert equal >= 0.9 * total - 1
    assert worst <= 0.02


@pytest.mark.slow
def test_equals_exact_without_windows_full():
    u, f, total = check_no_windows(200)
    assert total >= 200 * 0.7 and u == total
    assert f >= 0.95 * total


@pytest.mark.slow
def test_close_to_exact_with_windows_full():
    equal, total, worst = check_windows(200)
    assert equal >= 0.9 * total
    assert worst <= 0.02


def test_exact_refuses_large_spaces():
    s = random_structure(np.random.default_rng(3), 14, n_agents=1, qafs=("q_sum",))
    with pytest.raises(TooLarge):
        exact(s, max_plans=10)
