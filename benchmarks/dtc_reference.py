"""The scheduler's default focusing against the MIP reference (docs/perf/dtc-reference.md).

Run: ``.venv/bin/python benchmarks/dtc_reference.py [--count N] [--only det family]
[--time-limit S] [--no-unbounded]``

For each 30-method structure the scheduler's default run (``schedule(s)``) gives the
rated set S and its top; :func:`taems.dtc.optimum` then finds the best schedule under
the goodness with S's normalisers held fixed, and ``ratio = goodness(top) /
goodness_S(reference)`` (1.0: the focusing lost nothing).

Sections:

- ``det``: the deterministic variant of the benchmark family (``random_structure`` with
  the family's settings and ``points=1``, seeds 30,000 + i): the reference is the exact
  optimum over whole root alternatives (``alternatives=True``, the space DTC with
  unbounded alternatives searches; proven, or a bound where the solver stopped), and
  also over parts of alternatives (a method may run for its NLEs alone);
- ``family``: the benchmark family itself (``benchmark_structure``, two-point outcomes):
  the model proposes plans (``proposer="best"``: on expected values, on every duration
  at its largest value, and on 8 sampled scenarios), the engine evaluates each exactly
  on the real distributions and the best is kept; a heuristic reference, not an
  optimum.

Both also compare with DTC with unbounded alternatives where the root has at most
2,000 of them (as benchmarks/dtc.py does). Times are CPU (``time.process_time``).
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))
sys.path.insert(0, str(ROOT / "benchmarks"))

from dtc import count_alternatives, rated_within  # noqa: E402

from taems.dtc import schedule  # noqa: E402
from taems.dtc.problem import compile_problem  # noqa: E402
from taems.dtc.reference import fixed_goodness, normalisers_of, optimum  # noqa: E402
from taems.dtc.schedule import order  # noqa: E402
from taems.errors import NoFeasibleSchedule  # noqa: E402
from tests.dtc.gen import benchmark_structure, deterministic_structure  # noqa: E402

UNBOUNDED_LIMIT = 2000
#: Sampled scenarios the family's proposer also solves (besides means and largest durations).
SAMPLES = 8


def family_structure(seed: int, n_methods: int = 30):
    return benchmark_structure(np.random.default_rng(30_000 + seed), n_methods)


def ordered_as_well(structure, ref, normalisers) -> bool:
    """Whether the scheduler, handed the reference's method set, orders it within 1%
    of the reference (``schedule.order``, then rated with the same normalisers)."""
    problem = compile_problem(structure)
    index = problem.method_index
    methods = tuple(sorted(index[m] for seq in ref.sequences for m in seq))
    ev, _ = order(problem, methods)
    got = fixed_goodness(ev.expected_quality, ev.expected_duration, ev.expected_cost, normalisers)
    return got >= 0.99 * ref.goodness - 1e-12


def run(name: str, make, count: int, time_limit: float, unbounded: bool, means: bool, show: int = 0,
        wide: bool = False) -> None:
    kind = "proposer on expected values" if means else "exact optimum"
    print(f"## {name}: {count} instances, reference = {kind} over whole root alternatives, time limit"
          f" {time_limit:g} s per solve")
    wider: list[tuple[float, int]] = []  # ratios against the optimum over parts of alternatives
    ratios, cpu_dtc, cpu_ref, unproven, not_reproduced, strict, above = [], [], [], [], [], 0, []
    no_schedule, model_earns, inexact, unb = [], [], 0, []
    plans: dict = {}
    losses: list[bool] = []
    for seed in range(count):
        s = make(seed)
        c = time.process_time()
        try:
            rated = schedule(s)
        except NoFeasibleSchedule:
            no_schedule.append(seed)
            if not means:  # does any schedule the model admits earn? (weights: quality only)
                got = optimum(s, normalisers=(1.0, 1.0, 1.0), criteria=(1, 0, 0), time_limit=time_limit,
                              alternatives=True)
                if got.expected_quality > 0:
                    model_earns.append(seed)
            continue
        cpu_dtc.append(time.process_time() - c)
        top = rated[0]
        if means:
            ref = optimum(s, normalisers=normalisers_of(rated), time_limit=time_limit, proposer="best",
                          samples=SAMPLES, rng=np.random.default_rng(seed), alternatives=True)
        else:
            ref = optimum(s, normalisers=normalisers_of(rated), time_limit=time_limit, alternatives=True)
            if wide:
                part = optimum(s, normalisers=normalisers_of(rated), time_limit=time_limit)
                wider.append((top.goodness / part.goodness, seed))
        cpu_ref.append(ref.cpu_seconds)
        ratio = top.goodness / ref.goodness
        ratios.append((ratio, seed))
        plans[seed] = (top, ref)
        if not means and not ref.optimal:
            unproven.append((seed, ref.goodness, ref.bound, top.goodness / ref.bound))
        if not ref.reproduced and not means:
            not_reproduced.append(seed)
        strict += ref.strict
        inexact += not ref.evaluation_exact
        if ratio > 1 + 1e-9:
            above.append((ratio, seed))
        if ratio < 0.99 - 1e-12:
            losses.append(ordered_as_well(s, ref, normalisers_of(rated)))
        if unbounded and count_alternatives(s) <= UNBOUNDED_LIMIT:
            r = rated_within(top, schedule(s, alternatives=None, node_cap=None))
            if r is not None:
                unb.append((r, ratio, seed))
    n = len(ratios)
    within = sum(r >= 0.99 - 1e-12 for r, _ in ratios)
    print(f"- compared: {n} (no schedule from the default run: {len(no_schedule)}"
          + ("" if means else f"; the model finds one that earns on {len(model_earns)} of them:"
                               f" seeds {model_earns}") + ")")
    print(f"- focused top within 1% of the reference: {within}/{n} ({100 * within / max(1, n):.1f}%);"
          f" equal (ratio >= 1 - 1e-9): {sum(r >= 1 - 1e-9 for r, _ in ratios)}/{n}")
    worst = sorted(ratios)[:5]
    print("- worst ratios: " + ", ".join(f"{r:.4f} (seed {sd})" for r, sd in worst))
    if ratios:
        values = [r for r, _ in ratios]
        print(f"- median ratio {statistics.median(values):.4f}, mean {statistics.mean(values):.4f}")
    for r, sd in worst[:show]:
        top, ref = plans[sd]
        print(f"  - seed {sd}: top E[Q] {top.expected_quality:.3g} E[D] {top.expected_duration:.3g} E[C]"
              f" {top.expected_cost:.3g} {top.sequences}; reference E[Q] {ref.expected_quality:.3g} E[D]"
              f" {ref.expected_duration:.3g} E[C] {ref.expected_cost:.3g} {ref.sequences}")
    if wider:
        w = sum(r >= 0.99 - 1e-12 for r, _ in wider)
        print(f"- against the optimum over parts of alternatives too (a method may run for its NLEs alone):"
              f" within 1% {w}/{len(wider)}; it beats the whole-alternative optimum by more than 1e-6 on"
              f" {sum(a < b - 1e-9 for (a, _), (b, _) in zip(wider, ratios))}")
    if losses:
        print(f"- of the {len(losses)} more than 1% below: the scheduler's own ordering of the reference's method"
              f" set comes within 1% of the reference on {sum(losses)} (so its focusing never kept that set),"
              f" falls short on {len(losses) - sum(losses)} (its ordering or pruning of the set loses too)")
    if above:
        print(f"- the focused top beats the reference on {len(above)}: "
              + ", ".join(f"{r:.4f} (seed {sd})" for r, sd in sorted(above, reverse=True)[:5]))
    if not means:
        print(f"- optimality proven: {n - len(unproven)}/{n}; solved again with earliest starts enforced:"
              f" {strict}; engine does not reproduce the model's objective: {len(not_reproduced)}"
              f" {not_reproduced[:10]}")
        for seed, g, b, rb in unproven[:10]:
            print(f"  - seed {seed}: not proven, best {g:.4f}, bound {b:.4f} (ratio at least {rb:.4f})")
    else:
        print(f"- proposed plans whose engine evaluation is not exact (propagated): {inexact}")
    if cpu_ref:
        srt = sorted(cpu_ref)
        print(f"- reference CPU per instance: median {1000 * statistics.median(srt):.0f} ms,"
              f" p95 {1000 * srt[int(0.95 * len(srt))]:.0f} ms, worst {1000 * srt[-1]:.0f} ms, total {sum(srt):.1f} s;"
              f" scheduler (default) median {1000 * statistics.median(cpu_dtc):.1f} ms")
    if unb:
        w_u = sum(r >= 0.99 - 1e-12 for r, _, _ in unb)
        w_r = sum(r >= 0.99 - 1e-12 for _, r, _ in unb)
        print(f"- the {len(unb)} with at most {UNBOUNDED_LIMIT} root alternatives: within 1% of unbounded DTC"
              f" {w_u}/{len(unb)}, of the reference {w_r}/{len(unb)}")
    sys.stdout.flush()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--count", type=int, default=200, help="instances per section (seeds 0..N-1)")
    ap.add_argument("--only", nargs="*", choices=("det", "family"), help="sections to run")
    ap.add_argument("--time-limit", type=float, default=120.0, help="seconds (wall) per MIP solve")
    ap.add_argument("--no-unbounded", action="store_true", help="skip the unbounded-DTC comparison")
    ap.add_argument("--show", type=int, default=0, help="print the plans of the N worst ratios")
    args = ap.parse_args()
    started = time.process_time()
    try:  # which scheduler is measured (the figure moves with it)
        rev = subprocess.run(["git", "describe", "--always", "--dirty"], cwd=ROOT, capture_output=True, text=True,
                             check=False).stdout.strip()
        dirty = subprocess.run(["git", "status", "--short", "--", "taems"], cwd=ROOT, capture_output=True,
                               text=True, check=False).stdout.split()[1::2]
    except OSError:
        rev, dirty = "?", []
    print(f"(checkout {rev or '?'}" + (f"; changed under taems/: {', '.join(dirty)}" if dirty else "") + ")")
    for name in args.only or ("det", "family"):
        if name == "det":
            run("deterministic variant (points=1)", deterministic_structure, args.count, args.time_limit,
                not args.no_unbounded, means=False, show=args.show, wide=True)
        else:
            run("benchmark family (benchmark_structure, 2-point outcomes)", family_structure, args.count,
                args.time_limit, not args.no_unbounded, means=True, show=args.show)
    print(f"(total CPU {time.process_time() - started:.0f} s)")


if __name__ == "__main__":
    main()
