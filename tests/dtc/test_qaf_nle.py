"""QAFs and NLEs: the distribution arithmetic agrees with enumerating the joint outcomes."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from taems.model import Distribution
from taems.model import nle as nles
from taems.model import qaf as qafs

ORDER_FREE = ("q_min", "q_max", "q_sum", "q_sum_all", "q_exactly_one", "q_seq_min", "q_seq_max",
              "q_seq_sum", "q_seq_last", "q_last", "q_sync_sum")


@st.composite
def distributions(draw, max_points: int = 3) -> Distribution:
    n = draw(st.integers(1, max_points))
    vals = draw(st.lists(st.integers(0, 9), min_size=n, max_size=n, unique=True))
    weights = draw(st.lists(st.integers(1, 5), min_size=n, max_size=n))
    w = np.array(weights, dtype=float)
    return Distribution(np.array(vals, dtype=float), w / w.sum())


def joint_expectation(qaf: str, ds: list[Distribution]) -> float:
    """E[QAF] by brute-force enumeration of independent children (in order, all ran)."""
    total = 0.0
    for combo in itertools.product(*[d.pairs() for d in ds]):
        vals = [v for v, _ in combo]
        p = float(np.prod([q for _, q in combo]))
        total += p * qafs.accumulate(qaf, vals)
    return total


@settings(max_examples=60, deadline=None)
@given(st.sampled_from(ORDER_FREE), st.lists(distributions(), min_size=1, max_size=4))
def test_distribution_qaf_equals_joint_enumeration(qaf, ds):
    got = qafs.accumulate_distributions(qaf, ds, max_points=10_000)
    assert got.expected() == pytest.approx(joint_expectation(qaf, ds), abs=1e-9)
    assert got.total() == pytest.approx(1.0, abs=1e-9)


def test_expected_of_min_is_not_min_of_expected():
    coin = Distribution.from_pairs([(0, 0.5), (10, 0.5)])
    assert qafs.accumulate_distributions("q_min", [coin, coin]).expected() == pytest.approx(2.5)
    assert qafs.accumulate_distributions("q_max", [coin, coin]).expected() == pytest.approx(7.5)


def test_compression_keeps_means_only_above_k():
    ds = [Distribution(np.arange(5.0), np.full(5, 0.2)) for _ in range(4)]
    s = qafs.accumulate_distributions("q_sum", ds, max_points=16)
    assert len(s) <= 16
    assert s.expected() == pytest.approx(8.0, abs=1e-9)
    small = qafs.accumulate_distributions("q_sum", ds[:1], max_points=16)
    assert small == ds[0]


@pytest.mark.parametrize(
    "qaf,qs,start,finish,ran,expected",
    [
        ("q_seq_sum", [1, 2, 3], [0, 2, 5], [2, 5, 6], None, 6.0),
        ("q_seq_sum", [1, 2, 3], [0, 1, 5], [2, 5, 6], None, 0.0),
        ("q_seq_min", [1, 2, 3], [0, 2, 5], [2, 5, 6], [True, False, True], 0.0),
        ("q_last", [1, 2, 3], [0, 0, 0], [9, 5, 6], None, 1.0),
        ("q_last", [1, 2, 3], [0, 0, 0], [9, 5, 9], None, 3.0),
        ("q_sync_sum", [1, 2, 4], [1, 1, 2], [2, 2, 3], None, 3.0),
        ("q_sync_sum", [1, 2, 4], [1, 1, 0], [2, 2, 3], [True, True, False], 3.0),
        ("q_exactly_one", [0, 2, 3], None, None, None, 0.0),
        ("q_sum_all", [1, 2, 3], None, None, None, 6.0),
    ],
)
def test_order_sensitive_qafs(qaf, qs, start, finish, ran, expected):
    got = qafs.accumulate(qaf, qs, start=start, finish=finish, executed=ran)
    assert got == expected


def test_aliases_and_unknown():
    assert qafs.canonical("q_and") == "q_min"
    assert qafs.combination_kind("q_sum_and") == "and"
    with pytest.raises(ValueError):
        qafs.canonical("q_median")


def test_max_possible_per_qaf():
    assert qafs.max_possible("q_sum", [2, 3]) == 5
    assert qafs.max_possible("q_seq_last", [7, 3]) == 3
    assert qafs.max_possible("q_max", []) == 0


def test_nle_factors_clip_and_mirror():
    fq, fd, fc = nles.factors("facilitates", ratio=1.0, quality_power=1.0, duration_power=2.0, cost_power=0.5)
    assert (fq, fd, fc) == (2.0, 0.0, 0.5)
    hq, hd, hc = nles.factors("hinders", ratio=np.array([0.0, 1.0]), quality_power=2.0, duration_power=1.0)
    assert hq.tolist() == [1.0, 0.0] and hd.tolist() == [1.0, 2.0] and hc.tolist() == [1.0, 1.0]
    assert nles.ratio(5.0, 0.0) == 0.0 and nles.ratio(15.0, 10.0) == 1.0
    with pytest.raises(ValueError):
        nles.factors("enables", ratio=1.0)


def test_nle_expected_factors_match_enumeration():
    p = Distribution.from_pairs([(0.5, 0.25), (1.5, 0.75)])
    got = nles.expected_factors("facilitates", ratio=0.8, duration_power=p)[1]
    want = 0.25 * max(0, 1 - 0.5 * 0.8) + 0.75 * max(0, 1 - 1.5 * 0.8)
    assert got == pytest.approx(want)


def test_scale_distribution_is_product_of_independent():
    x = Distribution.from_pairs([(2, 0.5), (4, 0.5)])
    f = Distribution.from_pairs([(1, 0.5), (2, 0.5)])
    assert nles.scale_distribution(x, f).expected() == pytest.approx(x.expected() * f.expected())
