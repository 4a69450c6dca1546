"""The paper's two experiments (section 6), seeded: default vs modeled agents.

- **Robustness** (paper Table 1): the ``robustness`` scenario (1 PF, 1 AT, 1 FB, 4
  civilians, AT and FB far from the PF), 500 cycles; per agent set and milestone
  the mean, 95% interval, coefficient of variation, runs and runs that never
  reached it.
- **Scores** (paper Table 2, Fig. 9): the four ``score-1`` .. ``score-4``
  configurations, the scenario's own timesteps; per configuration and agent set
  the paper's score (civilians alive + average health proportion) with mean, 95%
  interval and runs, and the improvement of the modeled mean over the default mean.

Each configuration runs ``seeds`` replicates (seeds derived from scenario and
replicate, the same for both agent sets: the two teams face the same worlds) and
the single run with the scenario's own seed (``random.seed``), reported apart.
By default every run of a scenario has the scenario's own earthquake
(``collapse.seed`` = its ``random.seed``: every civilian's building collapses, as
the scenario was built) and the replicates vary the rest (traffic, damage, voice
loss, the civilians' and agents' seeds), the analogue of the paper's runs, which
differ only by timing; ``fixed_earthquake=False`` varies the earthquake too.
Runs go through :func:`rcrs_adapter.sweep.run_sweep`, so they can be spread over
processes or a Dask cluster and an interrupted experiment resumes from
``rows.jsonl``. ``source.json`` beside it fingerprints the code and the scenario
files the rows came from; rows of other code or scenarios are never reused
(:class:`rcrs_adapter.sweep.StaleResults`).
"""

from __future__ import annotations

import concurrent.futures as cf
import csv
import math
from collections.abc import Callable, Mapping, Sequence
from dataclasses import replace
from pathlib import Path
from typing import Any

from rcrs_adapter.sweep import RunSpec, claim_results, mean_ci95, run_sweep

__all__ = [
    "AGENT_SETS",
    "SCORE_CONFIGURATIONS",
    "ROBUSTNESS_MILESTONES",
    "PAPER_SCORES",
    "PAPER_MILESTONES",
    "scenarios_dir",
    "experiment_runs",
    "run_experiment",
    "summarise_scores",
    "improvement",
    "summarise_robustness",
    "format_scores",
    "format_robustness",
    "write_outputs",
]

AGENT_SETS = ("default", "modeled")
SCORE_CONFIGURATIONS = ("score-1", "score-2", "score-3", "score-4")
ROBUSTNESS_SCENARIO = "robustness"
ROBUSTNESS_CYCLES = 500
#: The paper's four milestones (Table 1) and the two more the simulator records.
ROBUSTNESS_MILESTONES = (
    "first_civilian",
    "first_fire_brigade",
    "first_ambulance",
    "all_rescued",
    "first_rescue",
    "all_delivered",
)
#: Table 2 of the paper: (default, modeled).
PAPER_SCORES = {
    "score-1": (8.889, 9.960),
    "score-2": (8.889, 9.995),
    "score-3": (5.556, 7.644),
    "score-4": (4.356, 6.455),
}
#: Table 1 of the paper: (default, modeled) average cycle.
PAPER_MILESTONES = {
    "first_civilian": (272.7, 202.3),
    "first_fire_brigade": (318.7, 220.7),
    "first_ambulance": (341.0, 258.7),
    "all_rescued": (341.3, 337.0),
}
#: The replicate number of the run with the scenario's own seed.
OWN_SEED = -1


def scenarios_dir() -> Path:
    """``examples/scenarios`` of the checkout (beside the package), else of the
    working directory."""
    here = Path(__file__).resolve().parents[1] / "examples" / "scenarios"
    return here if here.is_dir() else Path.cwd() / "examples" / "scenarios"


def _own_seed(scenario: Path) -> int:
    from rcrs_adapter.sim.scenario import load_scenario

    return load_scenario(scenario).default_seed


def experiment_runs(
    experiment: str,
    *,
    seeds: int,
    scenarios: Path | None = None,
    cycles: int | None = None,
    agent_sets: Sequence[str] = AGENT_SETS,
    own_seed: bool = True,
    fixed_earthquake: bool = True,
    overrides: Mapping[str, str] | None = None,
) -> list[RunSpec]:
    """Every run of ``experiment`` (``robustness`` or ``scores``). With
    ``fixed_earthquake`` (the default), every run of a scenario has its own
    earthquake (``collapse.seed`` = its ``random.seed``) and the replicates vary the
    rest; without it the replicate seed draws the earthquake too. ``overrides``
    (config keys, e.g. a ``modeled.*`` option) go into every run, which keeps the
    seed it has without them: the same worlds, so a variant compares run by run
    with the plain experiment (its rows are told apart by their configuration)."""
    base = scenarios or scenarios_dir()
    if experiment == "robustness":
        names: Sequence[str] = (ROBUSTNESS_SCENARIO,)
        cycles = ROBUSTNESS_CYCLES if cycles is None else cycles
    elif experiment == "scores":
        names = SCORE_CONFIGURATIONS
    else:
        raise ValueError(f"unknown experiment {experiment!r} (robustness or scores)")
    runs = []
    for name in names:
        path = base / name
        if not path.is_dir():
            raise FileNotFoundError(f"no scenario folder {path} (regenerate with python -m rcrs_adapter.scenarios)")
        scenario_seed = _own_seed(path)
        own = scenario_seed if own_seed else None
        fixed = (("collapse.seed", str(scenario_seed)),) if fixed_earthquake else ()
        extra = tuple(sorted((overrides or {}).items()))
        for agents in agent_sets:
            tags = (("experiment", experiment), ("fixed_earthquake", fixed_earthquake))
            for rep in range(seeds):
                plain = RunSpec(str(path), agents, rep, fixed, cycles, name=name, tags=tags)
                runs.append(replace(plain, overrides=fixed + extra, seed=plain.run_seed) if extra else plain)
            if own is not None:
                runs.append(RunSpec(str(path), agents, OWN_SEED, fixed + extra, cycles, name=name, seed=own, tags=tags))
    return runs


def run_experiment(
    experiment: str,
    *,
    seeds: int = 10,
    out: Path | None = None,
    executor: cf.Executor | None = None,
    scenarios: Path | None = None,
    cycles: int | None = None,
    progress: bool = False,
    on_result: Callable[[dict[str, Any]], None] | None = None,
    fixed_earthquake: bool = True,
    overrides: Mapping[str, str] | None = None,
) -> dict[str, Any]:
    """Run (or resume) ``experiment`` and return its summary; with ``out``, write
    ``rows.jsonl``, ``table.csv`` and ``figure.png`` there. ``fixed_earthquake`` and
    ``overrides``: see :func:`experiment_runs`."""
    runs = experiment_runs(experiment, seeds=seeds, scenarios=scenarios, cycles=cycles,
                           fixed_earthquake=fixed_earthquake, overrides=overrides)
    rows_path = None
    if out is not None:
        out.mkdir(parents=True, exist_ok=True)
        rows_path = out / "rows.jsonl"
        claim_results(rows_path, [scenarios or scenarios_dir()])
    wanted = {r.key for r in runs}
    rows = [
        r
        for r in run_sweep(runs, executor=executor, out=rows_path, progress=progress, on_result=on_result)
        if (r["scenario"], r["agents"], r["configuration"], r["replicate"]) in wanted
    ]
    summary = summarise_robustness(rows) if experiment == "robustness" else summarise_scores(rows)
    summary["seeds"] = seeds
    summary["fixed_earthquake"] = fixed_earthquake
    summary["overrides"] = dict(sorted((overrides or {}).items()))
    if out is not None:
        write_outputs(summary, out, rows)
    return summary


# --- summaries ----------------------------------------------------------------------------
def _stats(values: Sequence[float]) -> dict[str, Any]:
    mean, (low, high) = mean_ci95(values)
    return {"mean": _round(mean), "ci95": [_round(low), _round(high)], "runs": len(values)}


def _round(x: float, digits: int = 4) -> float | None:
    return None if x is None or (isinstance(x, float) and math.isnan(x)) else round(float(x), digits)


def summarise_scores(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    configurations = []
    names = sorted({r["scenario"] for r in rows})
    for name in names:
        entry: dict[str, Any] = {"name": name}
        own: dict[str, Any] = {}
        for agents in AGENT_SETS:
            mine = [r for r in rows if r["scenario"] == name and r["agents"] == agents]
            seeded = [r for r in mine if r["replicate"] != OWN_SEED]
            entry[agents] = _stats([r["score_paper"] for r in seeded])
            entry[agents]["rsl21"] = _stats([r["score_rsl21"] for r in seeded])["mean"]
            entry[agents]["civilians_alive"] = _stats([r["civilians_alive"] for r in seeded])["mean"]
            entry[agents]["buried_civilians"] = _stats([r.get("buried_civilians", math.nan) for r in seeded])["mean"]
            single = [r for r in mine if r["replicate"] == OWN_SEED]
            if single:
                own[agents] = {"score_paper": single[0]["score_paper"], "seed": single[0]["seed"]}
        d, m = entry["default"]["mean"], entry["modeled"]["mean"]
        entry["improvement"], entry["improvement_note"] = improvement(d, m)
        entry["difference"] = _round(m - d) if d is not None and m is not None else None
        entry["paired_difference"] = _paired(rows, name)
        entry["intervals_overlap"] = _overlap(entry["default"]["ci95"], entry["modeled"]["ci95"])
        entry["max_score"] = _max_score(rows, name)
        entry["own_seed"] = own
        if name in PAPER_SCORES:
            pd, pm = PAPER_SCORES[name]
            entry["paper"] = {"default": pd, "modeled": pm, "improvement": round(pm / pd - 1, 4)}
        configurations.append(entry)
    return {"experiment": "scores", "configurations": configurations}


def improvement(default: float | None, modeled: float | None) -> tuple[float | None, str]:
    """``(modeled / default - 1, note)``; the ratio is None, never inf or NaN, when
    it is undefined, and the note says why.

    >>> improvement(4.0, 5.0)
    (0.25, 'modeled mean / default mean - 1')
    >>> improvement(0.0, 1.7)
    (None, 'undefined: the default mean is 0 (modeled 1.700)')
    >>> improvement(0.0, 0.0)
    (None, 'undefined: both means are 0')
    """
    if default is None or modeled is None:
        return None, "undefined: no runs"
    if default == 0:
        if modeled == 0:
            return None, "undefined: both means are 0"
        return None, f"undefined: the default mean is 0 (modeled {modeled:.3f})"
    return _round(modeled / default - 1), "modeled mean / default mean - 1"


def _paired(rows: Sequence[Mapping[str, Any]], name: str) -> dict[str, Any]:
    """Modeled minus default score, seed by seed (both teams face the same world in
    a replicate): mean, 95% interval, and how many pairs are better/equal/worse."""
    by_rep: dict[int, dict[str, float]] = {}
    for r in rows:
        if r["scenario"] == name and r["replicate"] != OWN_SEED:
            by_rep.setdefault(r["replicate"], {})[r["agents"]] = r["score_paper"]
    diffs = [v["modeled"] - v["default"] for v in by_rep.values() if "modeled" in v and "default" in v]
    out = _stats(diffs)
    out["better"] = sum(d > 1e-9 for d in diffs)
    out["equal"] = sum(abs(d) <= 1e-9 for d in diffs)
    out["worse"] = sum(d < -1e-9 for d in diffs)
    return out


def _max_score(rows: Sequence[Mapping[str, Any]], name: str) -> float | None:
    for r in rows:
        if r["scenario"] == name and "civilians" in r:
            return float(r["civilians"]) + 1.0
    return None


def _overlap(a: Sequence[float | None], b: Sequence[float | None]) -> bool | None:
    if None in a or None in b:
        return None
    return not (a[1] < b[0] or b[1] < a[0])


def summarise_robustness(rows: Sequence[Mapping[str, Any]]) -> dict[str, Any]:
    sets: dict[str, Any] = {}
    for agents in AGENT_SETS:
        mine = [r for r in rows if r["agents"] == agents and r["replicate"] != OWN_SEED]
        single = [r for r in rows if r["agents"] == agents and r["replicate"] == OWN_SEED]
        per: dict[str, Any] = {}
        for key in ROBUSTNESS_MILESTONES:
            values = [r["milestones"].get(key) for r in mine]
            reached = [float(v) for v in values if v is not None]
            stats = _stats(reached)
            mean = stats["mean"]
            sd = _sd(reached)
            stats["cv"] = _round(sd / mean) if mean else None
            stats["never_reached"] = sum(v is None for v in values)
            if single:
                stats["own_seed"] = single[0]["milestones"].get(key)
            per[key] = stats
        sets[agents] = per
    return {"experiment": "robustness", "scenario": ROBUSTNESS_SCENARIO, "agents": sets, "paper": PAPER_MILESTONES}


def _sd(values: Sequence[float]) -> float:
    if len(values) < 2:
        return 0.0
    m = sum(values) / len(values)
    return math.sqrt(sum((v - m) ** 2 for v in values) / (len(values) - 1))


# --- text -----------------------------------------------------------------------------------
def _fmt_interval(stats: Mapping[str, Any], digits: int = 3) -> str:
    mean, (lo, hi) = stats["mean"], stats["ci95"]
    if mean is None:
        return "n/a"
    return f"{mean:.{digits}f} [{lo:.{digits}f}, {hi:.{digits}f}]"


def _fmt_improvement(c: Mapping[str, Any]) -> str:
    imp = c["improvement"]
    if imp is not None:
        return f"{imp:+.1%}"
    return "undef.*" if c["modeled"]["mean"] is not None else "n/a"


def format_scores(summary: Mapping[str, Any]) -> str:
    quake = ("each scenario's own earthquake in every run" if summary.get("fixed_earthquake", True)
             else "the earthquake varies with the seed")
    lines = [
        f"Score comparison (paper Table 2): score = civilians alive + average health; "
        f"mean [95% interval] over {summary.get('seeds', '?')} seeds ({quake})",
        "",
        f"{'configuration':<14} {'default':>26} {'modeled':>26} {'improvement':>12} {'paper':>22} {'overlap':>8}",
    ]
    for c in summary["configurations"]:
        paper = c.get("paper")
        paper_txt = f"{paper['default']:.3f}->{paper['modeled']:.3f} ({paper['improvement']:+.0%})" if paper else ""
        lines.append(
            f"{c['name']:<14} {_fmt_interval(c['default']):>26} {_fmt_interval(c['modeled']):>26} "
            f"{_fmt_improvement(c):>12} {paper_txt:>22} "
            f"{('yes' if c['intervals_overlap'] else 'no'):>8}"
        )
    for c in summary["configurations"]:
        if c["improvement"] is None:
            diff = f"{c['difference']:.3f}" if c["difference"] is not None else "n/a"
            lines.append(f"  * {c['name']}: improvement {c['improvement_note']}; modeled - default = {diff} "
                         "(see the absolute scores and the paired differences)")
    lines.append("")
    lines.append("Paired by seed (both teams face the same world): modeled minus default")
    for c in summary["configurations"]:
        p = c["paired_difference"]
        lines.append(f"  {c['name']:<12} {_fmt_interval(p)}  better {p['better']}, equal {p['equal']}, worse {p['worse']}")
    lines.append("")
    lines.append("Absolute scores out of the maximum (civilians + 1), and the run with each scenario's own seed:")
    for c in summary["configurations"]:
        mx = c.get("max_score")
        own = c.get("own_seed", {})
        own_txt = ", ".join(f"{k} {v['score_paper']:.3f}" for k, v in own.items())
        d, m = c["default"]["mean"], c["modeled"]["mean"]
        frac = f"modeled {m:.3f}/{mx:.0f} ({m / mx:.0%}), default {d:.3f}/{mx:.0f} ({d / mx:.0%})" if mx and m is not None and d is not None else ""
        lines.append(f"  {c['name']:<12} {frac}; own seed: {own_txt}")
    return "\n".join(lines)


def format_robustness(summary: Mapping[str, Any]) -> str:
    lines = [
        f"Robustness (paper Table 1): cycle each milestone is first reached; mean [95% interval] "
        f"over {summary.get('seeds', '?')} seeds (CV, never reached, own seed)",
        "",
        f"{'milestone':<20} {'default':>40} {'modeled':>40} {'paper':>16}",
    ]
    for key in ROBUSTNESS_MILESTONES:
        cells = []
        for agents in AGENT_SETS:
            s = summary["agents"][agents][key]
            cv = f"{s['cv']:.1%}" if s.get("cv") is not None else "-"
            cells.append(f"{_fmt_interval(s, 1)} cv {cv} n/r {s['never_reached']} own {s.get('own_seed')}")
        paper = summary["paper"].get(key)
        paper_txt = f"{paper[0]:.1f} vs {paper[1]:.1f}" if paper else ""
        lines.append(f"{key:<20} {cells[0]:>40} {cells[1]:>40} {paper_txt:>16}")
    return "\n".join(lines)


# --- files ------------------------------------------------------------------------------------
def write_outputs(summary: Mapping[str, Any], out: Path, rows: Sequence[Mapping[str, Any]]) -> None:
    """``table.csv`` and ``figure.png`` (of ``rows``; rows.jsonl is written as runs
    finish)."""
    from rcrs_adapter.viz.mapplot import save_figure

    with open(out / "table.csv", "w", newline="", encoding="utf-8") as fh:
        w = csv.writer(fh)
        if summary["experiment"] == "scores":
            w.writerow(["configuration", "agents", "mean", "ci95_low", "ci95_high", "runs", "improvement",
                        "paper", "own_seed", "improvement_note"])
            for c in summary["configurations"]:
                for agents in AGENT_SETS:
                    s = c[agents]
                    paper = c.get("paper", {}).get(agents)
                    own = c.get("own_seed", {}).get(agents, {}).get("score_paper")
                    w.writerow([c["name"], agents, s["mean"], s["ci95"][0], s["ci95"][1], s["runs"],
                                c["improvement"] if agents == "modeled" else "", paper, own,
                                c["improvement_note"] if agents == "modeled" else ""])
        else:
            w.writerow(["milestone", "agents", "mean", "ci95_low", "ci95_high", "cv", "runs", "never_reached",
                        "own_seed", "paper"])
            for key in ROBUSTNESS_MILESTONES:
                for i, agents in enumerate(AGENT_SETS):
                    s = summary["agents"][agents][key]
                    paper = summary["paper"].get(key)
                    w.writerow([key, agents, s["mean"], s["ci95"][0], s["ci95"][1], s["cv"], s["runs"],
                                s["never_reached"], s.get("own_seed"), paper[i] if paper else ""])
    save_figure(figure(summary, rows), out / "figure.png", dpi=120)


def figure(summary: Mapping[str, Any], rows: Sequence[Mapping[str, Any]]):  # noqa: ANN201 - matplotlib is optional
    """The analogue of the paper's Fig. 9 (scores: the paper's values as reference
    ticks) or a milestone chart (robustness), drawn by
    :func:`rcrs_adapter.viz.plots.metric_figure` from the replicate rows (the run
    with the scenario's own seed is reported apart, not drawn)."""
    from rcrs_adapter.viz.plots import metric_figure

    replicates = [r for r in rows if int(r["replicate"]) != OWN_SEED]
    seeds = summary.get("seeds", "?")
    if summary["experiment"] == "scores":
        plotted = [{"scenario": r["scenario"], "agents": r["agents"], "score_paper": r.get("score_paper")}
                   for r in replicates]
        reference = {(name, agents): value for name, pair in PAPER_SCORES.items()
                     for agents, value in zip(AGENT_SETS, pair)}
        return metric_figure(plotted, "score_paper", reference=reference,
                             title=f"Score comparison, mean and 95% interval over {seeds} seeds")
    plotted = [{"scenario": key, "agents": r["agents"], "cycle": (r.get("milestones") or {}).get(key)}
               for key in ROBUSTNESS_MILESTONES for r in replicates]
    reference = {(key, agents): value for key, pair in PAPER_MILESTONES.items()
                 for agents, value in zip(AGENT_SETS, pair)}
    return metric_figure(plotted, "cycle", reference=reference,
                         title=f"Robustness milestones, mean and 95% interval over {seeds} seeds")
