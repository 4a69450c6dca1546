"""Properties every schedule has, on generated structures (Hypothesis, own generators)."""

from __future__ import annotations

import itertools

import numpy as np
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taems.dtc import engine, schedule
from taems.dtc.problem import compile_problem
from taems.errors import NoFeasibleSchedule
from taems.model import qaf as qafs
from tests.dtc.gen import random_structure

SETTINGS = settings(max_examples=25, deadline=None, suppress_health_check=[HealthCheck.too_slow])


@st.composite
def structures(draw, max_methods: int = 10, windows: bool | None = None):
    seed = draw(st.integers(0, 2**31 - 1))
    n = draw(st.integers(2, max_methods))
    agents = draw(st.integers(1, 3))
    win = draw(st.booleans()) if windows is None else windows
    return random_structure(np.random.default_rng(seed), n, n_agents=agents, windows=win)


class _ByMethod:
    """The engine's per-plan-row arrays, indexed by method index."""

    def __init__(self, o):
        self.o = o
        for name in ("start", "finish", "method_quality", "ran"):
            setattr(self, name, _Index(getattr(o, name), o.index))


class _Index:
    def __init__(self, a, index):
        self.a, self.index = a, index

    def __getitem__(self, key):
        if isinstance(key, tuple):
            return self.a[self.index[key[0]], key[1]]
        return self.a[self.index[key]]


def top(structure):
    try:
        return schedule(structure)[0]
    except NoFeasibleSchedule:
        return None


def run_scenarios(structure, sched, runs=300, seed=0):
    """Per-scenario execution of a schedule's plan (sampled outcomes)."""
    p = compile_problem(structure)
    plan = tuple(tuple(p.method_index[m] for m in seq) for seq in sched.sequences)
    ms = sorted(k for seq in plan for k in seq)
    scen = engine.sample_scenarios(p, ms, rng=np.random.default_rng(seed), runs=runs)
    return p, plan, engine.execute(p, plan, scen)


@SETTINGS
@given(structures())
def test_enables_windows_and_one_at_a_time(structure):
    s = top(structure)
    if s is None:
        return
    p, plan, o = run_scenarios(structure, s)
    out = _ByMethod(o)
    for seq in plan:  # one method at a time per agent, in the plan's order
        for a, b in zip(seq, seq[1:]):
            both = out.ran[a] & out.ran[b]
            assert np.all(out.start[b][both] >= out.finish[a][both] - 1e-9)
    for k in (k for seq in plan for k in seq):
        m = p.methods[k]
        ran = out.ran[k]
        assert np.all(out.start[k][ran] >= m.est - 1e-9)  # never before its window
        late = ran & (out.finish[k] > m.deadline + 1e-9)
        assert np.all(out.method_quality[k][late] == 0)  # late earns nothing
        for g in m.gates:
            if g.kind != "enables":
                continue
            under = [j for j in p.under[g.source] if j in out.o.index] if g.source >= 0 else []
            for sc in np.flatnonzero(ran):
                # some method below the source had quality before the target started
                ok = any(
                    out.ran[j, sc] and out.method_quality[j, sc] > 0 and out.finish[j, sc] <= out.start[k, sc] + 1e-9
                    for j in under
                )
                assert ok, (m.label, sc)


@SETTINGS
@given(structures())
def test_never_two_children_of_exactly_one(structure):
    try:
        scheds = schedule(structure, alternatives=None)
    except NoFeasibleSchedule:
        return
    p = compile_problem(structure)
    for s in scheds:
        chosen = {p.method_index[m] for m in s.alternative}
        for n, name in enumerate(p.qaf):
            if name == "q_exactly_one":
                used = [c for c in p.children[n] if set(p.under[c]) & chosen]
                assert len(used) <= 1, (p.labels[n], s.alternative)


def _tree_quality(p, node, q):
    if p.is_method[node]:
        k = p.method_of_node[node]
        return q.get(k, 0.0)
    kids = p.children[node]
    vals = [w * _tree_quality(p, c, q) for c, w in zip(kids, p.child_weights[node])]
    ran = [any(k in q for k in p.under[c]) for c in kids]
    return qafs.accumulate(p.qaf[node], vals, executed=ran) if kids else 0.0


@SETTINGS
@given(st.integers(0, 2**31 - 1), st.integers(2, 7), st.integers(1, 3))
def test_expected_quality_is_the_qaf_expectation(seed, n, agents):
    """Without NLEs, windows or order-sensitive QAFs, method qualities are independent:
    E[root] must equal the model's QAF evaluated on every joint outcome, weighted."""
    order_free = ("q_min", "q_max", "q_sum", "q_sum_all", "q_exactly_one")
    structure = random_structure(np.random.default_rng(seed), n, n_agents=agents, nle_rate=0.0, qafs=order_free)
    s = top(structure)
    if s is None:
        return
    p = compile_problem(structure)
    ks = [p.method_index[m] for m in s.methods]
    supports = []
    for k in ks:
        m = p.methods[k]
        supports.append(
            [(v, w * pq) for w, qd in zip(m.densities, m.quality) for v, pq in qd.pairs()]
        )
    want = 0.0
    for combo in itertools.product(*supports):
        prob = float(np.prod([pr for _, pr in combo]))
        want += prob * _tree_quality(p, p.root_index, {k: v for k, (v, _) in zip(ks, combo)})
    assert s.expected_quality == pytest.approx(want, rel=1e-9, abs=1e-9)


@SETTINGS
@given(structures(max_methods=8))
def test_deterministic_and_sorted(structure):
    try:
        a = schedule(structure)
    except NoFeasibleSchedule:
        return
    b = schedule(structure)
    assert a == b
    for x, y in zip(a, a[1:]):  # best first: goodness, then E[Q], then E[D] (float noise aside)
        assert x.goodness >= y.goodness - 1e-12
        if abs(x.goodness - y.goodness) <= 1e-12:
            assert x.expected_quality >= y.expected_quality - 1e-9
    assert [x.rank for x in a] == list(range(len(a)))
    for x in a:
        assert list(x.start) == sorted(x.start)
        assert len(x.methods) == len(x.agents) == len(x.start) == len(x.finish)
