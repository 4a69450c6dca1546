"""Where the scheduler's focusing loses against the MIP reference (docs/perf/dtc-reference.md).

Run: ``.venv/bin/python benchmarks/dtc_focusing.py [--count N] [--seeds S ...]
[--time-limit S] [--worst N]``

On the deterministic variant of benchmarks/dtc_reference.py (``points=1``), every
instance whose focused top is more than 1% below the exact optimum over whole root
alternatives, and whose loss is focusing (the scheduler's own ``schedule.order`` of
the optimum's method set R comes within 1%), is put in one of three causes:

1. ``not generated``: no root alternative of ``generate(problem, options, node_cap=50,
   root_cap=None)`` reduces to R once :func:`taems.dtc.schedule.prepare` has dropped
   what cannot earn. The generation is watched through ``generate``'s ``cut`` hook
   (checked to keep what it keeps unwatched) to find the first capped cut after
   which no alternative holds R's part of the node (R's methods under the children combined so far, plus only methods that
   ``prepare`` would drop from R anyway); reported: the node, its QAF, how many
   candidates the cut rated and the part's rank there by the order-free estimate;
2. ``ranked out``: generated, but ranked at or below the root's K = 10 by the
   estimate. Reported: its rank, its estimate against the engine's evaluation of
   its plan, and which single fix of its estimate (quality, duration or cost set to
   the engine's value) would bring it into the first K;
3. ``other``: generated and ranked in the first K, yet not in S (or lost otherwise).

Times are CPU (``time.process_time``).
"""

from __future__ import annotations

import argparse
import sys
import time
from collections import Counter
from dataclasses import dataclass, field, replace
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from dtc_reference import deterministic_structure, ordered_as_well  # noqa: E402

from taems.dtc import schedule  # noqa: E402
from taems.dtc.alternatives import (  # noqa: E402
    AlternativeSet, _focus, dedup, enabled_closure, generate, members, method_estimates, ranking)
from taems.dtc.criteria import resolve_criteria  # noqa: E402
from taems.dtc.problem import compile_problem  # noqa: E402
from taems.dtc.reference import fixed_goodness, normalisers_of, optimum  # noqa: E402
from taems.dtc.schedule import order, prepare  # noqa: E402
from taems.errors import NoFeasibleSchedule  # noqa: E402
from taems.model import qaf as qafs  # noqa: E402

K = 10
NODE_CAP = 50


@dataclass
class Cut:
    node: str
    qaf: str
    stage: int  # children combined so far
    candidates: int
    rank: int  # 0-based, of the best candidate holding the part
    part: tuple[float, float, float]  # its estimate (quality, duration, cost)
    line: tuple[float, float, float]  # estimate of the last one kept (rank cap - 1)
    unenabled: int  # of those kept, how many hold a method not enabled from inside the set
    closure_rank: int  # the part's rank there when quality counts only such enabled methods
    usable: float  # quality the q_min ancestors can pass on (inf: no such bound)
    usable_rank: int  # the part's rank there when quality above ``usable`` is not rewarded
    serial_rank: int  # the part's rank there with durations from :func:`serial_duration`
    feasible_rank: int  # ... and quality only from methods enabled inside the set and on time there
    fixed_rank: int  # the part's rank there by the goodness with S's normalisers (the estimates as they are)
    scale: tuple[float, float, float]  # the candidates' bestQ, maxD, maxC over S's


@dataclass
class Trace:
    cut: Cut | None = None
    cuts: int = 0  # cuts that would drop the part (with rescue: it is kept each time)
    missing: str | None = None  # a node where the part never formed (no cut)
    root: AlternativeSet | None = None
    notes: list = field(default_factory=list)


def serial_run(problem, mask: int) -> tuple[list[float], set[int]]:
    """Each agent's methods of ``mask`` run one after another in order of earliest start
    time, each waiting for its earliest start: per agent its finish (``generate``'s
    vectorised estimate is a lower bound on it), and the methods that meet their
    deadline in that run."""
    finish = [0.0] * max(1, len(problem.agent_names))
    on_time = set()
    for k in sorted(members(mask), key=lambda k: (problem.methods[k].est, k)):
        m = problem.methods[k]
        finish[m.agent] = max(finish[m.agent], m.est) + m.expected_duration
        if finish[m.agent] <= m.deadline + 1e-9:
            on_time.add(k)
    return finish, on_time


def serial_duration(problem, mask: int) -> list[float]:
    """Per agent, its finish in :func:`serial_run`."""
    return serial_run(problem, mask)[0]


def usable_quality(problem, node: int) -> float:
    """The most quality of ``node`` its ancestors can use: up a chain of quality-passing
    tasks (q_max, q_min, q_exactly_one, weights 1), a q_min ancestor passes on no more
    than its other children's largest possible quality (inf where no bound applies)."""
    parent = problem.parent
    cap, n = np.inf, node
    while n in parent:
        a = parent[n]
        if problem.qaf[a] not in ("q_max", "q_min", "q_exactly_one") or any(w != 1 for w in problem.child_weights[a]):
            break
        if problem.qaf[a] == "q_min":
            cap = min([cap] + [problem.max_quality[c] for c in problem.children[a] if c != n])
        n = a
    return float(cap)


def node_quality(problem, node: int, keep: set[int]) -> float:
    """Order-free quality estimate of ``node`` when only the methods of ``keep`` earn
    (each its ``method_estimates`` quality; facilitation left out), by the QAFs."""
    if problem.is_method[node]:
        k = problem.method_of_node[node]
        return method_estimates(problem, k)[0] if k in keep else 0.0
    kids = problem.children[node]
    if not kids or not keep.intersection(problem.under[node]):
        return 0.0
    vals = [w * node_quality(problem, c, keep) for c, w in zip(kids, problem.child_weights[node])]
    ran = [bool(keep.intersection(problem.under[c])) for c in kids]
    return float(qafs.accumulate(problem.qaf[node], vals, executed=ran))


def traced_generate(problem, options, r_mask: int, dead: int, normalisers, rescue: bool = False) -> Trace:
    """``generate(problem, options, node_cap=50, root_cap=None)``, watching R's part.

    A candidate at a stage holds the part when its methods in R are exactly R's
    methods under the children combined so far and its other methods are all in
    ``dead`` (methods ``prepare`` drops when added to R). With ``rescue`` a cut keeps
    the candidates holding the part besides its best ``node_cap``, so that the root
    rank R would get were every cut on its path widened for it can be read."""
    trace = Trace()
    under_mask = [sum(1 << k for k in problem.under[n]) for n in range(len(problem.labels))]

    def rank_in(alts: AlternativeSet, idx: list[int]) -> int:
        order_ = ranking(alts, options)
        return min(int(np.flatnonzero(order_ == i)[0]) for i in idx)

    def holds(alts: AlternativeSet, part: int) -> list[int]:
        return [i for i, m in enumerate(alts.masks) if m & r_mask == part and not m & ~r_mask & ~dead]

    def focus(n: int, children: tuple[int, ...], alts: AlternativeSet, cap: int | None) -> AlternativeSet:
        prefix = 0
        for c in children:
            prefix |= under_mask[c]
        part = r_mask & prefix
        alts = dedup(alts)
        if cap is None:  # a task's last step: the part may be gone without a cut (an empty child)
            if part and trace.cut is None and trace.missing is None and not holds(alts, part):
                trace.missing = problem.labels[n]
            return alts
        stage = len(children)
        out = _focus(alts, cap, options)
        if part and holds(alts, part) and not holds(out, part):
            trace.cuts += 1
            if rescue:
                keep = sorted(set(holds(alts, part)) | {alts.masks.index(m) for m in out.masks})
                out = alts.take(np.array(keep))
        if trace.cuts == 1 and trace.cut is None:
            rank_of = {int(i): r for r, i in enumerate(ranking(alts, options))}
            best = min(rank_of[i] for i in holds(alts, part))
            at = {r: i for i, r in rank_of.items()}
            row = (lambda i: (float(alts.quality[i]), float(alts.duration[i]), float(alts.cost[i])))
            closed = [enabled_closure(problem, set(members(m))) for m in alts.masks]
            kept = {alts.masks.index(m) for m in out.masks}
            unenabled = sum(len(closed[i]) < len(members(alts.masks[i])) for i in kept)
            q = np.array([node_quality(problem, n, keep) for keep in closed])
            closure_rank = rank_in(replace(alts, quality=q), holds(alts, part))
            cap = usable_quality(problem, n)
            usable_rank = rank_in(replace(alts, quality=np.minimum(alts.quality, cap)), holds(alts, part))
            serial = np.array([serial_duration(problem, m) for m in alts.masks]).reshape(len(alts), -1)
            serial_rank = rank_in(AlternativeSet.of_finish(alts.masks, alts.quality, serial, alts.cost),
                                  holds(alts, part))
            q = np.array([node_quality(problem, n, serial_run(problem, m)[1] & closed[i])
                          for i, m in enumerate(alts.masks)])
            feasible_rank = rank_in(AlternativeSet.of_finish(alts.masks, q, serial, alts.cost), holds(alts, part))
            g = np.array([fixed_goodness(*row(i), normalisers) for i in range(len(alts))])
            fixed = np.lexsort((np.array([float(m) for m in alts.masks]), -alts.quality, -g))
            fixed_rank = min(int(np.flatnonzero(fixed == i)[0]) for i in holds(alts, part))
            trace.cut = Cut(problem.labels[n], problem.qaf[n], stage, len(alts), best, row(at[best]),
                            row(at[NODE_CAP - 1]), unenabled, closure_rank, cap, usable_rank, serial_rank,
                            feasible_rank, fixed_rank,
                            tuple(float(np.max(v)) / x if x > 0 else np.inf
                                  for v, x in zip((alts.quality, alts.duration, alts.cost), normalisers)))
        return out

    trace.root = generate(problem, options, node_cap=NODE_CAP, root_cap=None, cut=focus)
    return trace


@dataclass
class Loss:
    seed: int
    ratio: float
    cause: str
    detail: str
    fix: str = ""
    scale: tuple[float, float, float] | None = None


def why(c: Cut) -> str:
    """Which order-free misjudgement alone would have kept the part through its cut."""
    got = [name for name, r in (("enables", c.closure_rank), ("q_min cap", c.usable_rank),
                                ("duration", c.serial_rank), ("feasibility", c.feasible_rank),
                                ("S's normalisers", c.fixed_rank)) if r < NODE_CAP]
    return " + ".join(got) if got else "neither"


def holding(problem, root: AlternativeSet, R: tuple[int, ...]) -> list[int]:
    """Positions of the root alternatives that reduce to R under ``prepare``."""
    r_mask = sum(1 << k for k in R)
    return [i for i, m in enumerate(root.masks) if m & r_mask == r_mask and prepare(problem, members(m)).methods == R]


def path(problem, label: str) -> str:
    """The QAFs from the root down to node ``label``."""
    parent = problem.parent
    n, out = problem.node_index[label], []
    while n in parent:
        n = parent[n]
        out.append(f"{problem.labels[n]}:{problem.qaf[n]}")
    return " < ".join(out) or "root"


def classify(seed: int, s, rated, ref) -> Loss:
    problem = compile_problem(s)
    options = resolve_criteria(None, s)
    index = problem.method_index
    R = tuple(sorted(index[m] for seq in ref.sequences for m in seq))
    r_mask = sum(1 << k for k in R)
    dead = sum(1 << k for k in range(len(problem.methods))
               if k not in R and prepare(problem, R + (k,)).methods == R)
    trace = traced_generate(problem, options, r_mask, dead, normalisers_of(rated))
    check = generate(problem, options, node_cap=NODE_CAP, root_cap=None)
    assert check.masks == trace.root.masks, "watching the cuts changed what generate() keeps"
    root = trace.root
    ratio = rated[0].goodness / ref.goodness
    hits = holding(problem, root, R)
    if not hits:
        if trace.cut is not None:
            c = trace.cut
            fmt = (lambda t: f"Q {t[0]:.3g} D {t[1]:.3g} C {t[2]:.3g}")
            wide = traced_generate(problem, options, r_mask, dead, normalisers_of(rated), rescue=True)
            got = holding(problem, wide.root, R)
            then = (f"kept through its {wide.cuts} cut(s), root rank {got[0] + 1} of {len(wide.root)}" if got
                    else f"kept through its {wide.cuts} cut(s), still not at the root")
            return Loss(seed, ratio, "not generated",
                        f"cut at {c.node} ({c.qaf}, after child {c.stage}; path {path(problem, c.node)}): part"
                        f" ranked {c.rank + 1} of {c.candidates} (cap {NODE_CAP}); part {fmt(c.part)}, 50th kept"
                        f" {fmt(c.line)}; why: {why(c)}; {c.unenabled} of the kept hold a method not enabled"
                        f" inside the set; rank {c.closure_rank + 1} counting only enabled methods' quality; rank"
                        f" {c.usable_rank + 1} with quality capped at {c.usable:.3g} (q_min ancestors); rank"
                        f" {c.serial_rank + 1} with serial durations, {c.feasible_rank + 1} also counting only"
                        f" on-time enabled methods, {c.fixed_rank + 1} rated with S's normalisers; the candidates'"
                        f" bestQ, maxD, maxC are {', '.join(f'{x:.2g}' for x in c.scale)} x S's; {then}",
                        fix="top K" if got and got[0] < K else "no", scale=c.scale)
        return Loss(seed, ratio, "not generated", f"part never formed at {trace.missing} (no cut)")
    rank = hits[0]
    ev, _ = order(problem, R)
    est = (float(root.quality[rank]), float(root.duration[rank]), float(root.cost[rank]))
    true = (ev.expected_quality, ev.expected_duration, ev.expected_cost)
    detail = (f"rank {rank + 1} of {len(root)}; estimate Q {est[0]:.3g} D {est[1]:.3g} C {est[2]:.3g},"
              f" engine Q {true[0]:.3g} D {true[1]:.3g} C {true[2]:.3g}")
    if rank < K:
        in_s = any(tuple(sorted(index[m] for m in x.alternative)) == members(root.masks[rank]) for x in rated)
        return Loss(seed, ratio, "other", detail + f"; in S: {in_s}")
    fixes = []
    for name, which in (("quality", (0,)), ("duration", (1,)), ("cost", (2,)), ("all three", (0, 1, 2))):
        q, d, c = root.quality.copy(), root.duration.copy(), root.cost.copy()
        if 0 in which:
            q[rank] = true[0]
        if 1 in which:
            d[rank] = true[1]
        if 2 in which:
            c[rank] = true[2]
        new = AlternativeSet.of_finish(root.masks, q, d[:, None], c)
        r = int(np.flatnonzero(ranking(new, options) == rank)[0])
        if r < K:
            fixes.append(f"{name} (rank {r + 1})")
            break
    return Loss(seed, ratio, "ranked out", detail, fixes[0] if fixes else "none of its own estimates")


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=200, help="seeds 0..N-1 of the det section")
    ap.add_argument("--seeds", type=int, nargs="*", help="only these seeds")
    ap.add_argument("--time-limit", type=float, default=120.0, help="seconds (wall) per MIP solve")
    ap.add_argument("--worst", type=int, default=10, help="losses listed, worst first")
    args = ap.parse_args()
    started = time.process_time()
    seeds = args.seeds if args.seeds is not None else range(args.count)
    losses: list[Loss] = []
    compared = ordering_losses = 0
    for seed in seeds:
        s = deterministic_structure(seed)
        try:
            rated = schedule(s)
        except NoFeasibleSchedule:
            continue
        compared += 1
        normalisers = normalisers_of(rated)
        ref = optimum(s, normalisers=normalisers, time_limit=args.time_limit, alternatives=True)
        if rated[0].goodness >= 0.99 * ref.goodness - 1e-12:
            continue
        if not ordered_as_well(s, ref, normalisers):
            ordering_losses += 1
            continue
        losses.append(classify(seed, s, rated, ref))
    print(f"## deterministic variant: {compared} compared, {len(losses) + ordering_losses} more than 1% below the"
          f" optimum; {len(losses)} lost in focusing, {ordering_losses} in ordering")
    counts = Counter(x.cause for x in losses)
    for cause in ("not generated", "ranked out", "other"):
        print(f"- {cause}: {counts[cause]}")
    cut_qafs = Counter(x.detail.split("(")[1].split(",")[0] for x in losses if x.detail.startswith("cut"))
    if cut_qafs:
        print("  - cuts by QAF of the node: " + ", ".join(f"{q} {n}" for q, n in cut_qafs.most_common()))
    whys = Counter(x.detail.split("why: ")[1].split(";")[0] for x in losses if "why: " in x.detail)
    if whys:
        single = Counter(w for combo in whys.elements() for w in combo.split(" + "))
        print("  - at the cut, the change of the node's rating that alone keeps the part in its 50 (enables:"
              " quality only from methods enabled inside the set; q_min cap: no reward for quality above what the"
              " q_min ancestors pass on; duration: per-agent serial finish in order of earliest start instead of"
              " generate's lower bound; feasibility: that, with quality only from methods enabled"
              " inside the set and on time in that run; S's normalisers: the estimates rated with S's bestQ, maxD,"
              " maxC instead of the node's candidates'): "
              + ", ".join(f"{w} {n}" for w, n in single.most_common()))
        print("    combinations: " + ", ".join(f"{w} {n}" for w, n in whys.most_common()))
    scales = [x.scale for x in losses if x.scale]
    if scales:
        med = np.median(np.array(scales), axis=0)
        print("  - at the cut, the candidates' bestQ, maxD, maxC over S's (median): "
              + ", ".join(f"{x:.2f}" for x in med))
    rescued = Counter(x.fix for x in losses if x.cause == "not generated")
    if rescued:
        print(f"  - kept through every cut on its path, it ranks in the root's first K on {rescued['top K']}")
    fixes = Counter(x.fix.split(" (")[0] for x in losses if x.cause == "ranked out")
    if fixes:
        print("  - ranked out, the single estimate fix that brings it into the first K: "
              + ", ".join(f"{f} {n}" for f, n in fixes.most_common()))
    print(f"- the {min(args.worst, len(losses))} worst:")
    for x in sorted(losses, key=lambda x: (x.ratio, x.seed))[: args.worst]:
        print(f"  - seed {x.seed} (ratio {x.ratio:.4f}), {x.cause}: {x.detail}" + (f"; fix: {x.fix}" if x.fix else ""))
    print(f"(total CPU {time.process_time() - started:.0f} s)")


if __name__ == "__main__":
    main()
