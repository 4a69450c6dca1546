"""Monte Carlo execution of a schedule, to check the analytic distributions.

:func:`simulate` samples every method's outcome (and random delays and powers) and
executes the schedule as time unfolds, with the same rules as the analytic
evaluation (see :mod:`taems.dtc.engine`): enables wait, disables and missed
deadlines zero a method's quality, facilitates and hinders read the source's
quality when the target starts.

Examples
--------
>>> from taems.model import Distribution, Method, Outcome, Task, TaskStructure
>>> coin = Distribution.from_pairs([(0, 0.5), (10, 0.5)])
>>> s = TaskStructure(forms=(Task("T", qaf="q_min", subtasks=("a", "b")),
...     Method("a", agent="A", outcomes=(Outcome(quality=coin, duration=Distribution.point(1)),)),
...     Method("b", agent="B", outcomes=(Outcome(quality=coin, duration=Distribution.point(2)),))))
>>> from taems.dtc import schedule
>>> best = schedule(s)[0]
>>> best.expected_quality
2.5
>>> r = simulate(best, s, rng=np.random.default_rng(1), runs=4000)
>>> abs(r.expected_quality - 2.5) < 4 * r.se_quality
True
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np
from numpy.typing import NDArray

from taems.dtc import engine
from taems.dtc.problem import VIRTUAL_ROOT, compile_problem
from taems.dtc.types import Schedule
from taems.model.structure import TaskStructure

__all__ = ["simulate", "SimulationResult"]


@dataclass(frozen=True)
class SimulationResult:
    """Per-run root quality, makespan and total cost, with means and standard errors."""

    quality: NDArray[np.float64]
    duration: NDArray[np.float64]
    cost: NDArray[np.float64]
    start: dict[str, float]
    finish: dict[str, float]

    @property
    def runs(self) -> int:
        return int(self.quality.size)

    @property
    def expected_quality(self) -> float:
        return float(self.quality.mean())

    @property
    def expected_duration(self) -> float:
        return float(self.duration.mean())

    @property
    def expected_cost(self) -> float:
        return float(self.cost.mean())

    def _se(self, x: NDArray[np.float64]) -> float:
        return float(x.std(ddof=1) / np.sqrt(x.size)) if x.size > 1 else 0.0

    @property
    def se_quality(self) -> float:
        return self._se(self.quality)

    @property
    def se_duration(self) -> float:
        return self._se(self.duration)

    @property
    def se_cost(self) -> float:
        return self._se(self.cost)


def simulate(
    schedule: Schedule,
    structure: TaskStructure,
    *,
    rng: np.random.Generator,
    runs: int = 20_000,
) -> SimulationResult:
    """Execute ``schedule`` on ``structure`` ``runs`` times with outcomes drawn from ``rng``.

    Parameters
    ----------
    schedule : Schedule
        From :func:`taems.dtc.schedule` or :func:`taems.dtc.exact`.
    structure : TaskStructure
        The structure it was made for.
    rng : numpy.random.Generator
        The only source of randomness (same seed, same result).
    runs : int
        Number of simulated executions.
    """
    root = None if schedule.root in ("", VIRTUAL_ROOT) else schedule.root
    problem = compile_problem(structure, root=root)
    index = problem.method_index
    if schedule.sequences:
        seqs = schedule.sequences
    else:
        by_agent: dict[str | None, list[str]] = {}
        for m, a in zip(schedule.methods, schedule.agents):
            by_agent.setdefault(a, []).append(m)
        seqs = tuple(tuple(v) for v in by_agent.values())
    plan = tuple(tuple(index[m] for m in seq) for seq in seqs)
    ms = sorted(k for seq in plan for k in seq)
    scen = engine.sample_scenarios(problem, ms, rng=rng, runs=runs)
    out = engine.execute(problem, plan, scen)
    labels = problem.method_labels
    return SimulationResult(
        quality=out.quality,
        duration=out.duration,
        cost=out.cost,
        start={labels[k]: float(out.start[out.index[k]].mean()) for k in ms},
        finish={labels[k]: float(out.finish[out.index[k]].mean()) for k in ms},
    )
