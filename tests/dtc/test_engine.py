"""The two implementations of the execution rules agree scenario by scenario."""

from __future__ import annotations

import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from taems.dtc import engine, schedule
from taems.dtc.problem import compile_problem
from taems.errors import NoFeasibleSchedule
from tests.dtc.gen import random_structure


@settings(max_examples=30, deadline=None, suppress_health_check=[HealthCheck.too_slow])
@given(st.integers(0, 2**31 - 1), st.integers(2, 10), st.integers(1, 3), st.booleans())
def test_point_engine_equals_vectorised_engine(seed, n, agents, windows):
    s = random_structure(np.random.default_rng(seed), n, n_agents=agents, windows=windows)
    try:
        best = schedule(s)[0]
    except NoFeasibleSchedule:
        return
    p = compile_problem(s)
    plan = tuple(tuple(p.method_index[m] for m in seq) for seq in best.sequences)
    ms = sorted(k for seq in plan for k in seq)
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
