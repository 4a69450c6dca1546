"""Alternatives, bottom-up (SPEC section 2, steps 1 and 2).

An alternative of a node is a set of methods that, run, can give the node quality.
A method's one alternative is itself; a task combines its children's by its QAF:

- AND-like (``q_min``, ``q_sum_all``, ``q_seq_*``): one alternative of every child;
- OR-like (``q_max``, ``q_sum``, ``q_last``, ``q_sync_sum``): any non-empty combination;
- ``q_exactly_one``: exactly one child's alternative.

Each alternative carries *estimates* made without an order: expected quality by
the QAF on the children's estimates, expected duration as the largest per-agent sum
of durations, expected cost as the sum. Focusing rates the alternatives of a node
with the criteria, relative to that node's set, and keeps the best ``node_cap``
wherever alternatives multiply (AND-like and OR-like combinations); a
``q_exactly_one`` node only unions its children's sets, so it is not cut. The root
keeps the best ``root_cap`` (the rated set S of SPEC section 7).

Sets are bitmasks over method indexes (Python ints), carried in numpy arrays.
"""

from __future__ import annotations

from collections.abc import Callable

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taems.dtc.criteria import rate
from taems.dtc.problem import Problem
from taems.dtc.types import CriteriaOptions
from taems.model import nle as nles
from taems.model import qaf as qafs

__all__ = ["AlternativeSet", "generate", "method_estimates", "members", "estimate", "enabled_closure"]


@dataclass(frozen=True)
class AlternativeSet:
    """Alternatives of one node: ``masks[i]`` (bitmask of method indexes) with its
    estimated expected quality ``quality[i]``, per-agent duration sums
    ``agent_duration[i]`` and cost ``cost[i]``."""

    masks: tuple[int, ...]
    quality: NDArray[np.float64]
    agent_duration: NDArray[np.float64]  # (n, A)
    cost: NDArray[np.float64]

    def __len__(self) -> int:
        return len(self.masks)

    @property
    def duration(self) -> NDArray[np.float64]:
        if self.agent_duration.shape[1] == 0:
            return np.zeros(len(self.masks))
        return self.agent_duration.max(axis=1)

    def take(self, idx: NDArray[np.int64]) -> "AlternativeSet":
        return AlternativeSet(
            tuple(self.masks[i] for i in idx), self.quality[idx], self.agent_duration[idx], self.cost[idx]
        )

    def scaled(self, weight: float) -> "AlternativeSet":
        if weight == 1.0:
            return self
        return AlternativeSet(self.masks, self.quality * weight, self.agent_duration, self.cost)


def members(mask: int) -> tuple[int, ...]:
    """Method indexes in a bitmask, ascending.

    Examples
    --------
    >>> members(0b1011)
    (0, 1, 3)
    """
    out = []
    i = 0
    while mask:
        if mask & 1:
            out.append(i)
        mask >>= 1
        i += 1
    return tuple(out)


def method_estimates(problem: Problem, k: int) -> tuple[float, float, float]:
    """Expected (quality, duration, cost) of method ``k`` run alone at its earliest
    start: quality counts only outcomes that meet the deadline."""
    m = problem.methods[k]
    q = 0.0
    for w, qd, dd in zip(m.densities, m.quality, m.duration):
        if m.deadline == np.inf:
            meet = 1.0
        else:
            meet = dd.cdf(m.deadline - m.est)
        q += w * qd.expected() * meet
    return q, m.est + m.expected_duration, m.expected_cost


def enabled_closure(problem: Problem, methods: set[int]) -> set[int]:
    """The methods of ``methods`` whose enablers can all get quality from inside the set."""
    keep = set(methods)
    changed = True
    while changed:
        changed = False
        for k in sorted(keep):
            if problem.enabler_missing(k, keep):
                keep.discard(k)
                changed = True
    return keep


def estimate(problem: Problem, methods: set[int]) -> tuple[float, NDArray[np.float64], float]:
    """Order-free estimates of a method set: expected quality by the QAFs on expected
    values (methods that cannot be enabled from inside the set count 0), per-agent
    duration sums, total cost. A facilitates from inside the set is taken as felt
    (the ordering runs facilitators first where it can), at the source's estimated
    quality ratio and the powers' means; a hinders is taken as avoided (hindered
    methods first)."""
    keep = enabled_closure(problem, methods)
    A = len(problem.agent_names)
    dv = np.zeros(A)
    cost = 0.0
    qm: dict[int, float] = {}
    for k in keep:
        qm[k], _, _ = method_estimates(problem, k)
    memo: dict[int, float] = {}

    def visit(n: int) -> float:
        if n in memo:
            return memo[n]
        if problem.is_method[n]:
            v = qm.get(problem.method_of_node[n], 0.0)
        elif not keep.intersection(problem.under[n]):
            v = 0.0
        else:
            kids = problem.children[n]
            vals = [w * visit(c) for c, w in zip(kids, problem.child_weights[n])]
            ran = [bool(set(problem.under[c]) & keep) for c in kids]
            v = float(qafs.accumulate(problem.qaf[n], vals, executed=ran)) if kids else 0.0
        memo[n] = v
        return v

    boosted = dict(qm)
    for k in keep:
        m = problem.methods[k]
        q, d, c = qm[k], m.est + m.expected_duration, m.expected_cost
        for e in m.effects:
            if e.kind != "facilitates" or not (set(problem.under[e.source]) & keep) - {k}:
                continue
            # the source's estimate before any facilitation (no cycles)
            top = problem.max_quality[e.source]
            r = min(1.0, visit(e.source) / top) if top > 0 else 0.0
            fq, fd, fc = nles.factors("facilitates", ratio=r, quality_power=e.quality_power.expected(),
                                      duration_power=e.duration_power.expected(), cost_power=e.cost_power.expected())
            q, d, c = q * fq, m.est + (d - m.est) * fd, c * fc
        boosted[k] = q
        dv[m.agent] += d
        cost += c
    if boosted != qm:
        qm.update(boosted)
        memo.clear()
    return visit(problem.root_index), dv, cost


def _reestimate(problem: Problem, alts: AlternativeSet) -> AlternativeSet:
    rows = [estimate(problem, set(members(m))) for m in alts.masks]
    return AlternativeSet(
        alts.masks,
        np.array([r[0] for r in rows]),
        np.array([r[1] for r in rows]).reshape(len(rows), -1),
        np.array([r[2] for r in rows]),
    )


def _focus(alts: AlternativeSet, cap: int | None, options: CriteriaOptions) -> AlternativeSet:
    """Drop duplicate sets, then keep the best ``cap`` by rating (ties: smaller mask)."""
    n = len(alts)
    if n == 0:
        return alts
    if n > 1:
        masks = np.array(alts.masks, dtype=object)
        _, first = np.unique(masks, return_index=True)
        if first.size < n:
            alts = alts.take(np.sort(first))
            n = len(alts)
    if cap is None or n <= cap:
        return alts
    g = rate(alts.quality, alts.duration, alts.cost, options)
    order = np.lexsort((np.array([float(m) for m in alts.masks]), -alts.quality, -g))
    return alts.take(np.sort(order[:cap]))


def _pair_quality(qaf: str, a: NDArray[np.float64], b: NDArray[np.float64]) -> NDArray[np.float64]:
    if qaf in ("q_min", "q_seq_min"):
        return np.minimum(a, b)
    if qaf in ("q_max", "q_seq_max", "q_last"):
        return np.maximum(a, b)
    if qaf == "q_seq_last":
        return np.broadcast_to(b, np.broadcast(a, b).shape).copy()
    return a + b  # q_sum, q_sum_all, q_seq_sum, q_sync_sum


def _cross(qaf: str, x: AlternativeSet, y: AlternativeSet) -> AlternativeSet:
    na, nb = len(x), len(y)
    q = _pair_quality(qaf, x.quality[:, None], y.quality[None, :]).ravel()
    d = (x.agent_duration[:, None, :] + y.agent_duration[None, :, :]).reshape(na * nb, -1)
    c = (x.cost[:, None] + y.cost[None, :]).ravel()
    masks = tuple(ma | mb for ma in x.masks for mb in y.masks)
    return AlternativeSet(masks, q, d, c)


def _union(*sets: AlternativeSet) -> AlternativeSet:
    sets = tuple(s for s in sets if len(s))
    if not sets:
        raise ValueError("empty union")
    return AlternativeSet(
        tuple(m for s in sets for m in s.masks),
        np.concatenate([s.quality for s in sets]),
        np.concatenate([s.agent_duration for s in sets]),
        np.concatenate([s.cost for s in sets]),
    )


def _empty(n_agents: int) -> AlternativeSet:
    return AlternativeSet((), np.zeros(0), np.zeros((0, n_agents)), np.zeros(0))


def generate(
    problem: Problem,
    options: CriteriaOptions | None = None,
    *,
    node_cap: int | None = 50,
    root_cap: int | None = 10,
    cut: Callable[[int, tuple[int, ...], AlternativeSet, int | None], AlternativeSet] | None = None,
) -> AlternativeSet:
    """The focused alternatives of the root, best first by estimated rating.

    Parameters
    ----------
    problem : Problem
    options : CriteriaOptions, optional
        The criteria used to focus (default: the paper's goodness).
    node_cap : int or None
        Alternatives kept at each interior node where they multiply (None: all).
    root_cap : int or None
        Alternatives kept at the root (None: all).
    cut : callable, optional
        ``cut(node, children, candidates, cap)``, in place of every focusing step at
        a task (``children``: the child nodes combined so far; ``cap``: ``node_cap``
        after each fold, None for the task's final de-duplication); by default the
        duplicates are dropped and the best ``cap`` kept. For tools that watch or
        widen the focusing (benchmarks/dtc_focusing.py).

    Returns
    -------
    AlternativeSet
        Sorted best first (rating relative to the root's whole set, ties by mask).
    """
    options = options or CriteriaOptions()
    A = len(problem.agent_names)
    memo: dict[int, AlternativeSet] = {}
    if cut is None:
        def cut(node: int, children: tuple[int, ...], alts: AlternativeSet, cap: int | None) -> AlternativeSet:
            return _focus(alts, cap, options)

    def visit(n: int) -> AlternativeSet:
        got = memo.get(n)
        if got is not None:
            return got
        if problem.is_method[n]:
            k = problem.method_of_node[n]
            if k < 0:
                out = _empty(A)
            else:
                q, d, c = method_estimates(problem, k)
                dv = np.zeros((1, A))
                dv[0, problem.methods[k].agent] = d
                out = AlternativeSet((1 << k,), np.array([q]), dv, np.array([c]))
            memo[n] = out
            return out
        qaf = problem.qaf[n]
        kind = qafs.combination_kind(qaf)
        children = problem.children[n]
        kids = [visit(c).scaled(w) for c, w in zip(children, problem.child_weights[n])]
        if kind == "one":
            nonempty = [s for s in kids if len(s)]
            out = _union(*nonempty) if nonempty else _empty(A)
        elif kind == "and":
            if not kids or any(len(s) == 0 for s in kids):
                out = _empty(A)
            else:
                acc = kids[0]
                for i, s in enumerate(kids[1:], start=2):
                    acc = cut(n, children[:i], _cross(qaf, acc, s), node_cap)
                out = acc
        else:
            pairs = [(c, s) for c, s in zip(children, kids) if len(s)]
            if not pairs:
                out = _empty(A)
            else:
                acc = pairs[0][1]
                for i, (_, s) in enumerate(pairs[1:], start=2):
                    acc = cut(n, tuple(c for c, _ in pairs[:i]), _union(acc, s, _cross(qaf, acc, s)), node_cap)
                out = acc
        out = cut(n, children, out, None)  # dedup only
        memo[n] = out
        return out

    root = visit(problem.root_index)
    if len(root) == 0:
        return root
    if problem.has_nles:
        root = _reestimate(problem, root)
    g = rate(root.quality, root.duration, root.cost, options)
    order = np.lexsort((np.array([float(m) for m in root.masks]), -root.quality, -g))
    if root_cap is not None:
        order = order[:root_cap]
    return root.take(order)
