"""Ordering alternatives into schedules and evaluating them (SPEC section 2, step 3).

:func:`order` turns a set of methods into one plan covering every agent: per agent,
the order in which it runs its methods. It is a greedy list scheduler on expected
values: enablers before what they enable, earlier children of a ``q_seq_*`` task
first, facilitators before their targets and hindered methods before their
hinderers where possible, earliest start times respected (earliest deadline first
among methods that could start), criteria breaking ties. Methods that cannot earn
quality (an enabler outside the set, a deadline no outcome can meet) are dropped.

The kept plan then passes :func:`taems.testing.schedule_problems` on its expected
times (rules ``window``, ``enables``, ``disables``): a method whose expected start
plus shortest duration is past its deadline, that is expected to start after its
disabler is active, or before its enabler is active plus the delay's mean, is
dropped (and the plan re-evaluated) unless another evaluated order breaks no rule
and does better. One exception: a method the window rule flags that still earns
(expected quality above 0) is kept. It makes its deadline in some outcomes: it
starts earlier than its expected start in them, or a facilitation shortens it
(``duration_power``, which the rule's shortest duration ignores). Nor is a plan
that earns repaired into one that earns nothing: it is kept as it is. The engine itself is exact per outcome (a target waits for its
enabler's finish plus the drawn delay; a disabled method is skipped), so a method
dropped this way may have earned in some outcomes: the checks judge expectations.
Where order can matter and the alternative has at most ``exhaustive_orders`` orders,
all of them are evaluated; otherwise a few priority rules and a local search over
moves of one method are tried, each evaluated exactly. The best by (higher E[Q],
lower E[D], lower E[C]) is kept.

:func:`evaluate` runs a plan through :func:`taems.dtc.engine.execute` on the whole
joint outcome distribution when it has at most ``enum_limit`` scenarios (exact
expectations and distributions); above that it propagates distributions under
independence (:mod:`taems.dtc.propagate`; ``Evaluation.exact`` is then False).
"""

from __future__ import annotations

import itertools
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taems.dtc import engine
from taems.dtc.problem import Problem
from taems.dtc.propagate import propagate
from taems.model.distribution import DEFAULT_MAX_POINTS, Distribution

__all__ = ["Evaluation", "evaluate", "order", "refine", "all_orders", "ENUM_LIMIT", "FINAL_ENUM_LIMIT", "plan_methods", "prepare"]

#: Largest joint outcome space evaluated by full enumeration while searching orders.
ENUM_LIMIT = 4096
#: Largest joint outcome space enumerated for the final evaluation of a kept plan.
FINAL_ENUM_LIMIT = 32768
#: Scenario-method evaluations an order search may spend per start (sets the effort).
SEARCH_WORK = 200_000

Plan = tuple[tuple[int, ...], ...]


@dataclass(frozen=True)
class Evaluation:
    """A plan's evaluation: Q/D/C distributions, expectations, per-method times."""

    plan: Plan
    quality: Distribution
    duration: Distribution
    cost: Distribution
    expected_quality: float
    expected_duration: float
    expected_cost: float
    start: NDArray[np.float64]  # expected, per method index (nan if not in the plan)
    finish: NDArray[np.float64]
    method_quality: NDArray[np.float64]
    run_probability: NDArray[np.float64]
    certainty: tuple[float, float, float]
    exact: bool
    scenarios: int

    @property
    def key(self) -> tuple[float, float, float]:
        """Preference among orders of one alternative (smaller is better)."""
        return (-round(self.expected_quality, 9), round(self.expected_duration, 9), round(self.expected_cost, 9))


def plan_methods(plan: Plan) -> tuple[int, ...]:
    return tuple(sorted(k for seq in plan for k in seq))


def _dist(values: NDArray[np.float64], weight: NDArray[np.float64], max_points: int) -> Distribution:
    return Distribution(values, weight).compress(max_points)


def evaluate(
    problem: Problem,
    plan: Plan,
    *,
    enum_limit: int = ENUM_LIMIT,
    max_points: int = DEFAULT_MAX_POINTS,
    cache: dict | None = None,
) -> Evaluation:
    """Evaluate ``plan`` (``plan[a]``: agent ``a``'s method indexes in order).

    Expectations are exact when the joint outcome space has at most ``enum_limit``
    scenarios; distributions are compressed to ``max_points`` points (means kept).
    """
    if cache is not None and plan in cache:
        return cache[plan]
    ms = plan_methods(plan)
    if engine.joint_size(problem, ms, with_cost=True) <= enum_limit:
        scen = engine.enumerate_scenarios(problem, ms, with_cost=True)
    elif engine.joint_size(problem, ms, with_cost=False) <= enum_limit:
        scen = engine.enumerate_scenarios(problem, ms, with_cost=False)
    else:
        ev = _propagated(problem, plan, max_points)
        if cache is not None:
            cache[plan] = ev
        return ev
    out = engine.execute(problem, plan, scen)
    w = out.weight
    eq, ed, ec = out.mean(out.quality), out.mean(out.duration), out.mean(out.cost)
    M = len(problem.methods)
    start = np.full(M, np.nan)
    finish = np.full(M, np.nan)
    mq = np.zeros(M)
    runp = np.zeros(M)
    if ms:
        idx = list(ms)
        rows = [out.index[k] for k in ms]
        start[idx] = out.start[rows] @ w
        finish[idx] = out.finish[rows] @ w
        mq[idx] = out.method_quality[rows] @ w
        runp[idx] = out.ran[rows].astype(float) @ w
    tol = 1e-9 * max(1.0, abs(eq), abs(ed), abs(ec))
    certainty = (
        float(w[out.quality >= eq - tol].sum()),
        float(w[out.duration <= ed + tol].sum()),
        float(w[out.cost <= ec + tol].sum()),
    )
    ev = Evaluation(
        plan=plan,
        quality=_dist(out.quality, w, max_points),
        duration=_dist(out.duration, w, max_points),
        cost=_dist(out.cost, w, max_points),
        expected_quality=eq,
        expected_duration=ed,
        expected_cost=ec,
        start=start,
        finish=finish,
        method_quality=mq,
        run_probability=runp,
        certainty=certainty,
        exact=True,
        scenarios=scen.size,
    )
    if cache is not None:
        cache[plan] = ev
    return ev


def _propagated(problem: Problem, plan: Plan, max_points: int) -> Evaluation:
    r = propagate(problem, plan, max_points=max_points)
    q, d, c = r["quality"], r["duration"], r["cost"]
    eq, ed, ec = q.expected(), d.expected(), c.expected()
    M = len(problem.methods)
    start = np.full(M, np.nan)
    finish = np.full(M, np.nan)
    mq = np.zeros(M)
    runp = np.zeros(M)
    for k, v in r["start"].items():
        start[k], finish[k] = v, r["finish"][k]
        mq[k], runp[k] = r["method_quality"][k], r["run_probability"][k]
    tol = 1e-9 * max(1.0, abs(eq), abs(ed), abs(ec))
    certainty = (
        float(q.probs[q.values >= eq - tol].sum()),
        float(d.probs[d.values <= ed + tol].sum()),
        float(c.probs[c.values <= ec + tol].sum()),
    )
    return Evaluation(plan, q, d, c, eq, ed, ec, start, finish, mq, runp, certainty, False, 0)


# -- ordering ------------------------------------------------------------------------------


@dataclass(frozen=True)
class _Prepared:
    methods: tuple[int, ...]
    dropped: tuple[int, ...]
    hard: dict[int, frozenset[int]]  # method -> methods that must come (and finish) first
    soft: dict[int, frozenset[int]]  # method -> methods preferably first
    tail: dict[int, float]
    sensitive: bool


def prepare(problem: Problem, methods: Sequence[int]) -> _Prepared:
    """Precedences of a method set, after dropping methods that cannot earn quality."""
    keep = set(methods)
    under = problem.under
    changed = True
    while changed:
        changed = False
        for k in sorted(keep):
            m = problem.methods[k]
            bad = False
            for g in m.gates:
                if g.kind == "enables" and (g.source < 0 or not (set(under[g.source]) & keep) - {k}):
                    bad = True
            if not m.effects and m.est + m.min_duration > m.deadline + 1e-9:
                bad = True
            if m.max_quality <= 0 and not any(k in problem.methods[j].after for j in keep):
                bad = True
            if bad:
                keep.discard(k)
                changed = True
    kept = tuple(sorted(keep))
    hard: dict[int, set[int]] = {k: set() for k in kept}
    soft: dict[int, set[int]] = {k: set() for k in kept}
    sensitive = False
    agents = {problem.methods[k].agent for k in kept}
    for k in kept:
        m = problem.methods[k]
        for g in m.gates:
            src = set(under[g.source]) & keep - {k}
            if g.kind == "enables":
                hard[k] |= src
                if g.delay.max_value() > 0 or len(agents) > 1:
                    sensitive = True
            elif src:
                sensitive = True
        hard[k] |= set(m.after) & keep
        if m.after:
            sensitive = True
        for e in m.effects:
            src = set(under[e.source]) & keep - {k}
            if not src:
                continue
            sensitive = True
            if e.kind == "facilitates":
                soft[k] |= src
            else:
                for s in src:
                    soft[s].add(k)
        if m.est > 0 or m.deadline < np.inf:
            sensitive = True
    if problem.order_sensitive and len(kept) > 1:
        sensitive = True
    for k in kept:  # a disabled method should run before its disabler
        for g in problem.methods[k].gates:
            if g.kind == "disables":
                for s in set(under[g.source]) & keep - {k}:
                    soft[s].add(k)
    for k in kept:  # soft wishes that contradict hard precedence are dropped
        soft[k] -= {j for j in soft[k] if k in _descendants(hard, j)}
    tail: dict[int, float] = {}
    succ: dict[int, set[int]] = {k: set() for k in kept}
    for k, ps in hard.items():
        for p in ps:
            succ[p].add(k)

    def tail_of(k: int, seen: frozenset[int] = frozenset()) -> float:
        if k in tail:
            return tail[k]
        if k in seen:
            return 0.0
        d = problem.methods[k].expected_duration
        t = d + max((tail_of(s, seen | {k}) for s in succ[k]), default=0.0)
        tail[k] = t
        return t

    for k in kept:
        tail_of(k)
    dropped = tuple(sorted(set(methods) - keep))
    return _Prepared(
        kept,
        dropped,
        {k: frozenset(v) for k, v in hard.items()},
        {k: frozenset(v) for k, v in soft.items()},
        tail,
        sensitive and len(kept) > 1,
    )


def _descendants(edges: dict[int, set[int]] | dict[int, frozenset[int]], k: int) -> set[int]:
    """Methods reachable backwards from ``k`` through ``edges`` (its transitive preds)."""
    out: set[int] = set()
    stack = list(edges.get(k, ()))
    while stack:
        x = stack.pop()
        if x in out:
            continue
        out.add(x)
        stack.extend(edges.get(x, ()))
    return out


def _greedy(problem: Problem, prep: _Prepared, rule: str) -> Plan:
    A = len(problem.agent_names)
    free = [0.0] * A
    fin: dict[int, float] = {}
    seqs: list[list[int]] = [[] for _ in range(A)]
    left = set(prep.methods)
    while left:
        best = None
        for a in range(A):
            cands = [k for k in left if problem.methods[k].agent == a and prep.hard[k] <= fin.keys()]
            if not cands:
                continue
            pick_key = None
            pick = -1
            for k in cands:
                m = problem.methods[k]
                ready = max([free[a], m.est] + [fin[p] for p in prep.hard[k]])
                blocked = 0 if rule == "plain" else len(prep.soft[k] & left)
                if rule == "tail":
                    key = (blocked, -prep.tail[k], m.deadline, ready, k)
                elif rule == "edf":
                    key = (blocked, m.deadline, ready, -prep.tail[k], k)
                else:
                    key = (blocked, ready > free[a] + 1e-9, ready, m.deadline, -prep.tail[k], k)
                if pick_key is None or key < pick_key:
                    pick_key, pick = key, k
            ready = max([free[a], problem.methods[pick].est] + [fin[p] for p in prep.hard[pick]])
            cand = (ready, a, pick)
            if best is None or cand < best:
                best = cand
        if best is None:  # a precedence cycle: take the lowest index regardless
            k = min(left)
            a = problem.methods[k].agent
            best = (free[a], a, k)
        ready, a, k = best
        seqs[a].append(k)
        f = ready + problem.methods[k].expected_duration
        fin[k] = f
        free[a] = f
        left.discard(k)
    return tuple(tuple(s) for s in seqs)


def _respects(prep: _Prepared, problem: Problem, plan: Plan) -> bool:
    """Same-agent hard precedence kept (cross-agent waits are the engine's job)."""
    for seq in plan:
        pos = {k: i for i, k in enumerate(seq)}
        for k in seq:
            for p in prep.hard[k]:
                if p in pos and pos[p] > pos[k]:
                    return False
    return True


def all_orders(problem: Problem, prep: _Prepared, *, limit: int | None = None) -> list[Plan] | None:
    """Every plan of ``prep``'s methods: per agent, each order keeping same-agent hard
    precedence. None when there are more than ``limit``."""
    per_agent: list[list[tuple[int, ...]]] = []
    total = 1
    for a in range(len(problem.agent_names)):
        mine = [k for k in prep.methods if problem.methods[k].agent == a]
        if limit is not None and _factorial(len(mine)) * total > limit * 50:
            return None
        good = []
        for perm in itertools.permutations(mine):
            pos = {k: i for i, k in enumerate(perm)}
            if all(pos[p] < pos[k] for k in perm for p in prep.hard[k] if p in pos):
                good.append(perm)
        per_agent.append(good or [tuple(mine)])
        total *= len(per_agent[-1])
        if limit is not None and total > limit:
            return None
    return [tuple(p) for p in itertools.product(*per_agent)]


def _factorial(n: int) -> int:
    out = 1
    for i in range(2, n + 1):
        out *= i
    return out


def _local_search(
    problem: Problem, prep: _Prepared, best: Evaluation, *, budget: int, enum_limit: int, cache: dict
) -> Evaluation:
    """First-improvement search over moves of one method to another place in its
    agent's order (adjacent swaps first), each move evaluated exactly."""
    improved = True
    while improved and budget > 0:
        improved = False
        # adjacent swaps, then one adjacent swap on each of two agents at once, then
        # longer moves of one method
        moves: list[tuple[int, ...]] = []
        for a, seq in enumerate(best.plan):
            for i in range(len(seq) - 1):
                moves.append((a, i, i + 1))
        for a in range(len(best.plan)):
            for b in range(a + 1, len(best.plan)):
                for i in range(len(best.plan[a]) - 1):
                    for j in range(len(best.plan[b]) - 1):
                        moves.append((a, i, i + 1, b, j, j + 1))
        for a, seq in enumerate(best.plan):
            n = len(seq)
            for dist in range(1, n):
                for i in range(n):
                    for j in (i - dist, i + dist):
                        if 0 <= j < n and not (dist == 1 and j == i + 1):
                            moves.append((a, i, j))
        for move in moves:
            if budget <= 0:
                break
            plan = list(best.plan)
            for a, i, j in (move[:3], move[3:]) if len(move) == 6 else (move,):
                s = list(plan[a])
                s.insert(j, s.pop(i))
                plan[a] = tuple(s)
            cand = tuple(plan)
            if not _respects(prep, problem, cand):
                continue
            if cand not in cache:
                budget -= 1
            ev = evaluate(problem, cand, enum_limit=enum_limit, cache=cache)
            if ev.key < best.key:
                best, improved = ev, True
                break
    return best


def order(
    problem: Problem,
    methods: Sequence[int],
    *,
    search: bool = True,
    max_swaps: int = 150,
    exhaustive_orders: int = 120,
    search_size: int = 12,
    enum_limit: int = ENUM_LIMIT,
    cache: dict | None = None,
) -> tuple[Evaluation, tuple[int, ...]]:
    """The best plan found for a method set, evaluated, and the methods dropped.

    Parameters
    ----------
    problem : Problem
    methods : sequence of int
        The alternative (method indexes).
    search : bool
        Try several priority rules and adjacent swaps where order can matter.
    max_swaps : int
        Bound on the evaluations of the local search.
    exhaustive_orders : int
        When the alternative has at most this many orders (per-agent permutations
        keeping same-agent precedence), all are evaluated instead of searching.
    search_size : int
        The local search runs only on alternatives of at most this many methods;
        larger ones keep the best of the priority rules.
    """
    cache = {} if cache is None else cache
    prep = prepare(problem, methods)
    plans = [_greedy(problem, prep, "slack")]
    if search and prep.sensitive:
        for rule in ("edf", "tail", "plain"):
            p = _greedy(problem, prep, rule)
            if p not in plans:
                plans.append(p)
    small = len(prep.methods) <= search_size
    few = None
    # the effort follows the cost of one evaluation: scenarios x methods
    size = engine.joint_size(problem, prep.methods, with_cost=False)
    work = (size if size <= enum_limit else 64) * max(1, len(prep.methods))
    if not small:
        plans = plans[:2]  # large alternatives: the two main rules only, no search
    elif search and prep.sensitive:
        few = all_orders(problem, prep, limit=min(exhaustive_orders, max(4, SEARCH_WORK // work)))
        if few is not None:
            plans = few
    evals = [evaluate(problem, p, enum_limit=enum_limit, cache=cache) for p in plans]
    best = min(evals, key=lambda e: e.key)
    if search and prep.sensitive and small and few is None:
        # local search from each rule's plan (multi-start), best result kept; plans
        # evaluated by propagation (large outcome spaces) get a short search
        starts = sorted(evals, key=lambda e: e.key)[: 4 if work <= 5_000 else 1]
        for ev in starts:
            budget = int(min(max_swaps, max(12, SEARCH_WORK // work)))
            got = _local_search(problem, prep, ev, budget=budget, enum_limit=enum_limit, cache=cache)
            if got.key < best.key:
                best = got
    dropped = list(prep.dropped)
    best = refine(problem, best, cache=cache)
    # a method that can never run (or earn) and is no source is dropped as well
    weak = [k for k in plan_methods(best.plan) if best.run_probability[k] == 0]
    if weak:
        reduced = tuple(tuple(k for k in seq if k not in weak) for seq in best.plan)
        ev = refine(problem, evaluate(problem, reduced, enum_limit=enum_limit, cache=cache), cache=cache)
        if ev.key <= best.key:
            best = ev
            dropped.extend(weak)
    repaired, gone = _repair(problem, best, enum_limit=enum_limit, cache=cache)
    if gone:
        # before giving methods up, another evaluated order that breaks no rule may do
        # better (a disabled method run before its disabler keeps its quality)
        for ev in sorted(evals, key=lambda e: e.key)[:_CLEAN_TRIES]:
            if ev.key >= repaired.key:
                break
            ev = refine(problem, ev, cache=cache)
            if ev.key < repaired.key and not _broken(problem, ev):
                return ev, tuple(sorted(prep.dropped))
    dropped.extend(gone)
    return repaired, tuple(sorted(dropped))


#: Evaluated orders tried, best first, for one that breaks no rule before dropping methods.
_CLEAN_TRIES = 20


def _timed_rows(problem: Problem, ev: Evaluation) -> tuple[tuple[str, ...], tuple, tuple, tuple]:
    ms = [k for seq in ev.plan for k in seq]
    ms.sort(key=lambda k: (ev.start[k], problem.methods[k].agent, problem.methods[k].label))
    return (
        tuple(problem.methods[k].label for k in ms),
        tuple(problem.agent_names[problem.methods[k].agent] for k in ms),
        tuple(float(ev.start[k]) for k in ms),
        tuple(float(ev.finish[k]) for k in ms),
    )


def _broken(problem: Problem, ev: Evaluation, rules: tuple[str, ...] = ("window", "disables", "enables")) -> set[int]:
    """Methods of ``ev``'s plan that :func:`taems.testing.schedule_problems` finds
    against ``rules`` (window, disables, enables), as indexes."""
    from taems.testing import schedule_problems  # the checker and the scheduler agree by construction

    index = {m.label: k for k, m in enumerate(problem.methods)}
    row = _Rows(*_timed_rows(problem, ev))
    out = set()
    for p in schedule_problems(problem.structure, row):
        if p.rule not in rules or p.method not in index:
            continue
        k = index[p.method]
        # the window rule judges the expected start and the outcomes' shortest duration;
        # a method that still earns makes its deadline in some outcomes (it starts
        # earlier in them, or a facilitation shortens it): kept
        if p.rule == "window" and ev.method_quality[k] > 1e-12:
            continue
        out.add(k)
    return out


def _repair(problem: Problem, ev: Evaluation, *, enum_limit: int, cache: dict) -> tuple[Evaluation, list[int]]:
    """Drop the methods the plan runs against their windows or NLEs, as
    :func:`taems.testing.schedule_problems` judges them on expected times: one that
    cannot make its deadline (it earns nothing), one started after its disabler is
    active, one started before its enabler is active plus the delay's mean. Repeats
    on the re-evaluated plan until none is left."""
    if not any(m.gates or m.deadline < np.inf for m in problem.methods):
        return ev, []
    gone: list[int] = []
    first = ev
    for _ in range(len(problem.methods) + 1):
        bad = _broken(problem, ev)
        if not bad:
            break
        gone.extend(sorted(bad))
        plan = tuple(tuple(k for k in seq if k not in bad) for seq in ev.plan)
        ev = refine(problem, evaluate(problem, plan, enum_limit=enum_limit, cache=cache), cache=cache)
    if ev.expected_quality <= 0 < first.expected_quality:
        # a plan that earns in some outcomes is not given up for the checks: only the
        # methods it runs past their deadlines for nothing go
        late = sorted(k for k in _broken(problem, first, rules=("window",)) if first.method_quality[k] <= 1e-12)
        if late:
            plan = tuple(tuple(k for k in seq if k not in late) for seq in first.plan)
            cut = refine(problem, evaluate(problem, plan, enum_limit=enum_limit, cache=cache), cache=cache)
            if cut.expected_quality >= first.expected_quality - 1e-9 * max(1.0, first.expected_quality):
                return cut, late
        return first, []
    return ev, gone


@dataclass(frozen=True)
class _Rows:
    methods: tuple[str, ...]
    agents: tuple
    start: tuple
    finish: tuple


def refine(problem: Problem, ev: Evaluation, *, cache: dict | None = None) -> Evaluation:
    """Re-evaluate a chosen plan exactly when its outcome space allows
    (:data:`FINAL_ENUM_LIMIT`), else keep the propagated evaluation."""
    if ev.exact:
        return ev
    key = ("final", ev.plan)
    if cache is not None and key in cache:
        return cache[key]
    out = evaluate(problem, ev.plan, enum_limit=FINAL_ENUM_LIMIT)
    if cache is not None:
        cache[key] = out
    return out
