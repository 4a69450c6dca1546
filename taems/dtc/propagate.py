"""Analytic evaluation of a plan whose joint outcome space is too large to enumerate.

First :func:`taems.dtc.engine.execute_merged` is tried: the same execution rules on
the joint distribution, with a method's outcome drawn only when it starts and
scenarios with identical futures merged after every step. When that stays within
``merge_limit`` carried scenarios the result is exact (``"exact": True``; the cost
distribution is then that of conditional mean costs, its mean exact).

Otherwise distributions are propagated method by method with :class:`Distribution`
arithmetic, the classic DTC way: start = max(agent free, earliest start, enablers'
activation), finish = start + duration (convolution), P(deadline met) from the
uncompressed finish distribution, the root's quality by
:func:`taems.model.qaf.accumulate_distributions`, the makespan as the max over
agents (product of CDFs), the cost as a sum. Every step treats what it combines as
independent; that is exact for one agent's chain of methods and for independent
branches, and an approximation where two quantities share history (two methods
whose finish times both depend on one earlier method, an enabler feeding a QAF with
its target): ``"exact": False``. The makespan is then typically a few percent high
(E[max] of positively correlated finish times is smaller than under independence).
:mod:`taems.dtc.engine` with enumerated scenarios is the exact reference; the Monte
Carlo tests measure the difference.
"""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np

from taems.dtc import engine
from taems.dtc.problem import Problem
from taems.model import nle as nles
from taems.model import qaf as qafs
from taems.model.distribution import Distribution

__all__ = ["propagate", "TIME_POINTS"]

#: Support kept for time distributions (deadline probabilities use these).
TIME_POINTS = 96
_ZERO = Distribution.point(0.0)
_EPS = 1e-9


def _mix(parts: Sequence[Distribution], weights: Sequence[float]) -> Distribution:
    keep = [(d, w) for d, w in zip(parts, weights) if w > 1e-15]
    if not keep:
        return _ZERO
    if len(keep) == 1:
        return keep[0][0]
    total = sum(w for _, w in keep)
    return Distribution.mixture([d for d, _ in keep], [w / total for _, w in keep])


def _prob_le(x: Distribution, y: Distribution | float) -> float:
    """P(X <= Y) for independent X, Y."""
    if not isinstance(y, Distribution):
        return x.cdf(float(y))
    cum = np.cumsum(x.probs)
    idx = np.searchsorted(x.values, y.values + _EPS, side="right") - 1
    fx = np.where(idx >= 0, cum[np.clip(idx, 0, None)], 0.0)
    return float(np.dot(fx, y.probs))


def _min_of_any(parts: Sequence[tuple[float, Distribution]]) -> tuple[float, Distribution | None]:
    """Activation of an OR: the first of several independent events, each happening
    with probability p at time T."""
    parts = [(p, t) for p, t in parts if p > 0 and t is not None]
    if not parts:
        return 0.0, None
    xs = np.unique(np.concatenate([t.values for _, t in parts]))
    surv = np.ones_like(xs)
    for p, t in parts:
        surv = surv * (1.0 - p * t._cdf_at(xs))
    p_any = 1.0 - float(np.prod([1.0 - p for p, _ in parts]))
    cdf = (1.0 - surv) / p_any if p_any > 0 else surv * 0
    probs = np.diff(np.concatenate(([0.0], cdf)))
    keep = probs > 1e-15
    return p_any, Distribution(xs[keep], probs[keep])


class _Prop:
    def __init__(self, problem: Problem, plan: Sequence[Sequence[int]], max_points: int) -> None:
        self.p = problem
        self.plan = plan
        self.in_plan = {k for seq in plan for k in seq}
        self.max_points = max_points
        self.run: dict[int, float] = {}
        self.act: dict[int, float] = {}
        self.fin: dict[int, Distribution] = {}
        self.done: dict[int, Distribution] = {}  # when each method was finished or skipped
        self.qual: dict[int, Distribution] = {}
        self.cost: dict[int, Distribution] = {}
        self.start_mean: dict[int, float] = {}
        self.finish_mean: dict[int, float] = {}
        self.position = {k: i for seq in plan for i, k in enumerate(seq)}
        # nodes with a method of the plan below them; the rest have quality 0
        self.live = [bool(self.in_plan.intersection(u)) for u in problem.under]

    def latest(self, methods: Sequence[int], agent: int) -> list[int]:
        """Of the processed ``methods``, the last one of each other agent: one agent's
        methods end in order, and this agent's own are behind it already."""
        best: dict[int, int] = {}
        for j in methods:
            if j not in self.done:
                continue
            a = self.p.methods[j].agent
            if a == agent:
                continue
            if a not in best or self.position[j] > self.position[best[a]]:
                best[a] = j
        return sorted(best.values())

    def activation(self, node: int) -> tuple[float, Distribution | None]:
        p = self.p
        if node < 0:
            return 0.0, None
        if p.is_method[node]:
            k = p.method_of_node[node]
            if k not in self.act:
                return 0.0, None
            return self.act[k], self.fin[k]
        kids = [c for c, w in zip(p.children[node], p.child_weights[node]) if w > 0]
        parts = [self.activation(c) for c in kids]
        if not parts:
            return 0.0, None
        if qafs.combination_kind(p.qaf[node]) == "and":
            prob = float(np.prod([q for q, _ in parts]))
            if prob <= 0:
                return 0.0, None
            t = parts[0][1]
            for _, u in parts[1:]:
                t = t.maximum(u)  # type: ignore[union-attr]
            return prob, t
        return _min_of_any(parts)

    def node_quality(self, node: int) -> Distribution:
        p = self.p
        if p.is_method[node]:
            return self.qual.get(p.method_of_node[node], _ZERO)
        if not self.live[node]:
            return _ZERO
        kids = p.children[node]
        if not kids:
            return _ZERO
        ds = [self.node_quality(c).scale(w) if w != 1 else self.node_quality(c) for c, w in zip(kids, p.child_weights[node])]
        name = p.qaf[node]
        ran = [1.0 - float(np.prod([1.0 - self.run.get(k, 0.0) for k in p.under[c] if k in self.in_plan])) for c in kids]
        fins = [max((self.finish_mean.get(k, -np.inf) for k in p.under[c] if k in self.in_plan), default=-np.inf) for c in kids]
        starts = [min((self.start_mean.get(k, np.inf) for k in p.under[c] if k in self.in_plan), default=np.inf) for c in kids]
        last = int(np.argmax(fins)) if kids else None
        first = min(starts) if starts else np.inf
        sync = [i for i, s in enumerate(starts) if s <= first + _EPS and np.isfinite(s)]
        order_p = float(np.prod(ran)) if name.startswith("q_seq_") else 1.0
        return qafs.accumulate_distributions(name, ds, order_probability=order_p, last=last, sync=sync,
                                             max_points=self.max_points)

    def run_method(self, k: int, free: Distribution) -> Distribution:
        p = self.p
        m = p.methods[k]
        start = free.maximum(Distribution.point(m.est)) if m.est > 0 else free
        p_en = 1.0
        resolved = free
        for g in m.gates:
            if g.kind != "enables":
                continue
            prob, t = self.activation(g.source)
            p_en *= prob
            if t is not None:
                start = start.maximum(t + g.delay)
            if prob < 1.0 and g.source >= 0:
                for j in self.latest(p.under[g.source], m.agent):
                    resolved = resolved.maximum(self.done[j]).compress(TIME_POINTS)
        for j in self.latest(m.after, m.agent):
            start = start.maximum(self.done[j]).compress(TIME_POINTS)
            resolved = resolved.maximum(self.done[j]).compress(TIME_POINTS)
        start = start.compress(TIME_POINTS)
        p_dis = 1.0
        for g in m.gates:
            if g.kind != "disables":
                continue
            prob, t = self.activation(g.source)
            if t is not None and prob > 0:
                p_dis *= 1.0 - prob * _prob_le(t + g.delay, start)
        run = p_en * p_dis
        fq = fd = fc = 1.0
        for e in m.effects:
            prob, t = self.activation(e.source)
            if t is None or prob <= 0:
                continue
            w = prob * _prob_le(t + e.delay, start)
            if w <= 0:
                continue
            qs = qafs.positive_part(self.node_quality(e.source))[1]
            if qs is None:
                continue
            r = float(np.dot(nles.ratio(qs.values, p.max_quality[e.source]), qs.probs))
            f = nles.factors(e.kind, ratio=r, quality_power=e.quality_power.expected(),
                             duration_power=e.duration_power.expected(), cost_power=e.cost_power.expected())
            fq *= 1.0 + w * (f[0] - 1.0)
            fd *= 1.0 + w * (f[1] - 1.0)
            fc *= 1.0 + w * (f[2] - 1.0)
        fins, qparts, qweights, cparts = [], [], [], []
        act = 0.0
        for dens, q, d, c in zip(m.densities, m.quality, m.duration, m.cost):
            fin = (start + d.scale(fd)).compress(TIME_POINTS)
            meet = 1.0 if m.deadline == np.inf else fin.cdf(m.deadline)
            fins.append(fin)
            qparts.append(q.scale(fq))
            qweights.append(dens * run * meet)
            cparts.append(c.scale(fc))
            act += dens * run * meet * q.prob_greater(0.0)
        qparts.append(_ZERO)
        qweights.append(max(0.0, 1.0 - sum(qweights)))
        finish = _mix(fins, m.densities).compress(TIME_POINTS)
        self.run[k] = run
        self.act[k] = act
        self.fin[k] = finish
        self.qual[k] = _mix(qparts, qweights).compress(self.max_points)
        self.cost[k] = _mix(cparts + [_ZERO], [dens * run for dens in m.densities] + [1.0 - run]).compress(self.max_points)
        self.start_mean[k] = run * start.expected() + (1 - p_en) * resolved.expected() + (p_en - run) * start.expected()
        self.finish_mean[k] = run * finish.expected() + (1 - p_en) * resolved.expected() + (p_en - run) * start.expected()
        after = _mix([finish, resolved, start], [run, 1.0 - p_en, p_en - run]).compress(TIME_POINTS)
        self.done[k] = after
        return after


def _processing_order(problem: Problem, plan: Sequence[Sequence[int]]) -> list[tuple[int, int]]:
    """(agent, method) in an order where every method comes after what it waits for."""
    in_plan = {k for seq in plan for k in seq}
    pos = [0] * len(plan)
    done: set[int] = set()
    ready_time = [0.0] * len(plan)
    out = []
    while len(out) < len(in_plan):
        best = None
        for a, seq in enumerate(plan):
            if pos[a] >= len(seq):
                continue
            k = seq[pos[a]]
            m = problem.methods[k]
            later = set(seq[pos[a] + 1 :])
            need = {j for j in m.after if j in in_plan}
            for g in m.gates:
                if g.kind == "enables" and g.source >= 0:
                    need |= {j for j in problem.under[g.source] if j in in_plan and j not in later and j != k}
            ok = need <= done
            cand = (not ok, ready_time[a], a)
            if best is None or cand < best:
                best = cand
        assert best is not None
        a = best[2]
        k = plan[a][pos[a]]
        out.append((a, k))
        done.add(k)
        pos[a] += 1
        ready_time[a] += problem.methods[k].expected_duration
    return out


def propagate(problem: Problem, plan: Sequence[Sequence[int]], *, max_points: int = 16,
              merge_limit: int | None = None) -> dict:
    """Distributions and expectations of ``plan`` (see module doc).

    ``merge_limit`` bounds the merged exact evaluation tried first (None:
    :data:`taems.dtc.engine.MERGE_LIMIT`; 0: skip it; the final evaluation of a kept
    plan can afford :data:`taems.dtc.engine.FINAL_MERGE_LIMIT`).
    Returns a dict with ``quality``, ``duration``, ``cost`` (Distributions), per
    method ``start``, ``finish`` (expected), ``method_quality``, ``run_probability``,
    and ``exact`` (True when the merged evaluation succeeded).
    """
    limit = engine.MERGE_LIMIT if merge_limit is None else merge_limit
    merged = None
    if limit > 0:
        # one failed attempt per method set and limit: other orders of the same methods
        # would most likely fail as well, after costing as much
        failed = problem.memo.setdefault("merge-failed", {})
        methods = frozenset(k for seq in plan for k in seq)
        if failed.get(methods, 0) < limit:
            merged = engine.execute_merged(problem, plan, limit=limit)
            if merged is None:
                failed[methods] = limit
    if merged is not None:
        w = merged.weight
        return {
            "quality": Distribution(merged.quality, w).compress(max_points),
            "duration": Distribution(merged.duration, w).compress(max_points),
            "cost": Distribution(merged.cost, w).compress(max_points),
            "start": merged.start,
            "finish": merged.finish,
            "method_quality": merged.method_quality,
            "run_probability": merged.run_probability,
            "exact": True,
        }
    st = _Prop(problem, plan, max_points)
    free = [_ZERO] * len(plan)
    for a, k in _processing_order(problem, plan):
        free[a] = st.run_method(k, free[a])
    quality = st.node_quality(problem.root_index)
    used = [f for f, seq in zip(free, plan) if seq]
    duration = used[0] if used else _ZERO
    for f in used[1:]:
        duration = duration.maximum(f)
    cost = _ZERO
    for k in sorted(st.in_plan):
        cost = (cost + st.cost[k]).compress(max_points)
    return {
        "quality": quality,
        "duration": duration,
        "cost": cost,
        "start": st.start_mean,
        "finish": st.finish_mean,
        "method_quality": {k: st.qual[k].expected() for k in st.in_plan},
        "run_probability": dict(st.run),
        "exact": False,
    }
