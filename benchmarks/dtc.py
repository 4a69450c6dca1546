"""Figures of the Design-to-Criteria scheduler (docs/perf/dtc.md).

Run: ``.venv/bin/python benchmarks/dtc.py [--quick] [--only NAME ...]``

Sections: ``pf`` (PF template, 100/1,000/10,000 candidates), ``random30`` (30-method
structures: time and goodness against unbounded alternatives), ``big`` (a 200-method
structure), ``exact`` (DTC against the exhaustive reference, with and without
windows), ``montecarlo`` (analytic against 20,000 simulated runs).
"""

from __future__ import annotations

import argparse
import statistics
import sys
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from taems.dtc import schedule  # noqa: E402
from taems.dtc.alternatives import generate  # noqa: E402
from taems.dtc.problem import compile_problem  # noqa: E402
from taems.errors import NoFeasibleSchedule  # noqa: E402
from tests.dtc.gen import benchmark_structure, pf_template  # noqa: E402


def median_ms(fn, repeats: int) -> tuple[float, float]:
    times = []
    for _ in range(repeats):
        t = time.perf_counter()
        fn()
        times.append((time.perf_counter() - t) * 1000)
    times.sort()
    return statistics.median(times), times[-1]


def bench_pf(quick: bool) -> None:
    print("## PF template (q_seq_sum root over q_exactly_one, 3-point Q and D)")
    for n, reps in ((100, 50), (1000, 30), (10000, 7 if quick else 15)):
        # a fresh structure per run (built untimed), so no cached means help
        structures = iter([pf_template(np.random.default_rng(n + i), n) for i in range(reps)])
        med, worst = median_ms(lambda: schedule(next(structures)), reps)
        print(f"- N={n}: built structure -> top-10 rated schedules: median {med:.2f} ms, worst {worst:.2f} ms ({reps} runs)")
    rng = np.random.default_rng(7)
    med, _ = median_ms(lambda: schedule(pf_template(rng, 100)), 50)
    print(f"- N=100 including building the structure: median {med:.2f} ms")


def rated_within(focused, unbounded) -> float | None:
    """Goodness of the focused top, re-rated inside the unbounded set, relative to
    that set's best (1.0 = as good)."""
    for x in unbounded:
        if x.sequences == focused.sequences:
            return x.goodness / unbounded[0].goodness
    return None


def bench_random30(quick: bool) -> None:
    count = 20 if quick else 200
    limit = 150 if quick else 400
    print(f"## 30-method random structures ({count} seeded instances, benchmark_structure)")
    times, ratios, skipped, infeasible, missing = [], [], 0, 0, 0
    for seed in range(count):
        s = benchmark_structure(np.random.default_rng(30_000 + seed), 30)
        t = time.perf_counter()
        try:
            focused = schedule(s)
        except NoFeasibleSchedule:
            infeasible += 1
            times.append((time.perf_counter() - t) * 1000)
            continue
        times.append((time.perf_counter() - t) * 1000)
        n_alt = len(generate(compile_problem(s), node_cap=None, root_cap=None))
        if n_alt > limit:
            skipped += 1
            continue
        unbounded = schedule(s, alternatives=None, node_cap=None)
        r = rated_within(focused[0], unbounded)
        if r is None:
            missing += 1
            continue
        ratios.append(r)
    times.sort()
    within = sum(r >= 0.99 - 1e-12 for r in ratios)
    print(f"- time, default focusing: median {statistics.median(times):.1f} ms, p95 {times[int(0.95 * len(times))]:.1f} ms")
    print(f"- goodness within 1% of unbounded DTC: {within}/{len(ratios)} compared"
          f" (skipped {skipped} with > {limit} root alternatives, {missing} whose plan the unbounded set"
          f" lacks, {infeasible} with no schedule found)")
    if ratios:
        print(f"- worst ratio {min(ratios):.4f}")


def bench_big(quick: bool) -> None:
    print("## 200-method structure")
    for seed in range(1 if quick else 3):
        s = benchmark_structure(np.random.default_rng(200_000 + seed), 200, n_agents=5)
        t = time.perf_counter()
        try:
            out = schedule(s)
            note = f"{len(out)} schedules, top E[Q] {out[0].expected_quality:.2f}"
        except NoFeasibleSchedule as err:
            note = f"no schedule: {err}"
        print(f"- seed {seed}: {(time.perf_counter() - t) * 1000:.0f} ms ({note})")


def bench_exact(quick: bool) -> None:
    from tests.dtc.test_exact import check_no_windows, check_windows

    n = 40 if quick else 200
    t = time.perf_counter()
    u, f, total, diffs = check_no_windows(n)
    print(f"## DTC vs exhaustive reference, no windows ({total} instances compared)")
    for seed, got, ref in diffs:
        print(f"  - seed {seed}: unbounded DTC E[Q] {got.expected_quality:.3f} E[D] {got.expected_duration:.3f},"
              f" exact E[Q] {ref.expected_quality:.3f} E[D] {ref.expected_duration:.3f}")
    print(f"- unbounded alternatives equal: {u}/{total}; default focusing equal: {f}/{total}"
          f" ({time.perf_counter() - t:.0f} s)")
    t = time.perf_counter()
    equal, total, worst = check_windows(n)
    print(f"## with windows and deadlines (up to 10 methods, {total} instances)")
    print(f"- equal: {equal}/{total}; worst goodness loss {100 * worst:.2f}% ({time.perf_counter() - t:.0f} s)")


def bench_montecarlo(quick: bool) -> None:
    import taems
    from tests.conftest import CORPUS, EXAMPLES
    from tests.dtc.test_montecarlo import disagreements, generated

    n = 20 if quick else 60
    rows = []
    for seed, s, best in generated(n):
        rows.append((f"generated {seed}", s, best, seed))
    for path in sorted(EXAMPLES.glob("*.taems")) + [CORPUS / "GottBott__AISim/trunk/runFiles/cookbook.ctaems"]:
        s = taems.load(path)
        rows.append((path.name, s, schedule(s)[0], 2026))
    print(f"## Monte Carlo agreement (20,000 runs, max(4 SE, 0.5%)), {len(rows)} structures")
    exact_ok = exact_n = prop_ok = prop_n = 0
    for name, s, best, seed in rows:
        bad = disagreements(s, best, seed)
        is_exact = bool(dict(best.details)["exact"])
        if is_exact:
            exact_n += 1
            exact_ok += not bad
        else:
            prop_n += 1
            prop_ok += not bad
        if bad:
            desc = ", ".join(f"{k} {a:.4f} vs {m:.4f} (SE {se:.4f})" for k, a, m, se in bad)
            print(f"  - {name} ({'exact' if is_exact else 'propagated'}): {desc}")
    print(f"- exact (enumerated) evaluations agreeing: {exact_ok}/{exact_n}")
    print(f"- propagated evaluations agreeing: {prop_ok}/{prop_n}")


SECTIONS = {"pf": bench_pf, "random30": bench_random30, "big": bench_big, "exact": bench_exact,
            "montecarlo": bench_montecarlo}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="fewer instances and repeats")
    ap.add_argument("--only", nargs="*", choices=sorted(SECTIONS), help="sections to run")
    args = ap.parse_args()
    for name in args.only or SECTIONS:
        SECTIONS[name](args.quick)
        sys.stdout.flush()


if __name__ == "__main__":
    main()
