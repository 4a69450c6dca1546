"""The default agents (the ADF sample team port): calibration runs and speed.

1. Calibration: ``../shared/rcrs-maps/calibration/calib-1`` and ``calib-2`` on the real
   test map and config, 300 cycles, seed 1023, with the figures the README there
   gives for the real server and sample team (blockades, repair cost, civilians
   alive and buried, HP sum at the same cycles; where the agents were).
2. Speed of ``act``: per agent per cycle on the test map (300 cycles) and on a
   generated city of about 1,200 roads, 600 buildings, 300 civilians and 135 agents
   (``AGENTS_BENCH_CYCLES`` cycles, default 30).

Run: ``.venv/bin/python benchmarks/agents.py`` (``--no-big`` skips the big city;
``--means 1023:1033`` prints instead the calibration figures averaged over those seeds).
Figures are recorded in ``docs/perf/agents.md``.
"""

from __future__ import annotations

import collections
import os
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

ROOT = Path(__file__).resolve().parent.parent
sys.path.insert(0, str(ROOT))

from rcrs_adapter.sim.agents.default import factory  # noqa: E402
from rcrs_adapter.sim.api import Speak, Subscribe  # noqa: E402
from rcrs_adapter.sim.env import RescueEnv  # noqa: E402

MAPS = ROOT.parent / "shared" / "rcrs-maps"
CHECKPOINTS = (1, 3, 10, 25, 50, 75, 100, 150, 200, 250, 300)
WHERE_AT = (3, 50, 100, 300)
#: the real server + ADF sample team, from calibration/README.md:
#: cycle -> (blockades, repair cost m², civilians alive, buried, HP sum)
REAL = {
    "calib-1": {1: (89, 2591, 9, 0, 90000), 3: (89, 2576, 9, 2, 89916), 10: (90, 2490, 9, 2, 89601),
                25: (88, 2357, 9, 2, 88847), 50: (81, 2146, 9, 2, 87330), 75: (81, 2146, 9, 2, 85463),
                100: (81, 2146, 9, 2, 83190), 150: (81, 2146, 9, 2, 77040), 200: (81, 2146, 8, 2, 70965),
                250: (81, 2146, 7, 2, 70000), 300: (81, 2146, 7, 2, 70000)},
    "calib-2": {1: (89, 2591, 9, 0, 90000), 3: (89, 2576, 9, 2, 89923), 10: (90, 2490, 9, 2, 89636),
                25: (90, 2358, 9, 2, 88935), 50: (84, 2114, 9, 2, 87488), 75: (84, 2083, 9, 2, 85655),
                100: (84, 2083, 9, 2, 83357), 150: (84, 2083, 9, 2, 76733), 200: (84, 2083, 7, 2, 70000),
                250: (84, 2083, 7, 2, 70000), 300: (84, 2083, 7, 2, 70000)},
}  # fmt: skip


def _state(world):
    civilians = [h for h in world.humans.values() if h.kind == "civilian"]
    return (
        len(world.blockades),
        world.total_repair_cost(),
        sum(h.hp > 0 for h in civilians),
        sum(h.buriedness > 0 for h in civilians),
        sum(h.hp for h in civilians),
    )


def calibrate(name: str) -> None:
    env = RescueEnv(
        MAPS / "calibration" / name,
        agents=factory,
        cycles=300,
        map_dir=MAPS / "test" / "map",
        config_dir=MAPS / "test" / "config",
    )
    observations = env.reset(seed=1023)
    states = {}
    where = collections.defaultdict(list)
    commands = collections.Counter()
    rejected = collections.Counter()
    while not env.done:
        cycle = env.time
        actions = {}
        for agent_id, observation in observations.items():
            kind = env.world.humans[agent_id].kind
            chosen = env.agents[agent_id].act(observation)
            actions[agent_id] = chosen
            for command in chosen:
                if not isinstance(command, (Speak, Subscribe)):
                    commands[(kind, type(command).__name__)] += 1
            for refusal in observation.rejected:
                if not isinstance(refusal.command, Speak):
                    rejected[(kind, refusal.reason.split(":")[0])] += 1
        observations = env.step(actions)
        if cycle in CHECKPOINTS:
            states[cycle] = _state(env.world)
        if cycle in WHERE_AT:
            for human in sorted(env.world.humans.values(), key=lambda h: (h.kind, h.id)):
                if human.kind != "civilian":
                    where[f"{human.kind} {human.id}"].append(human.position)
    print(f"\n## {name} (seed 1023, 300 cycles): ours | real")
    print("| cycle | blockades | repair cost (m²) | civilians alive | buried | sum of civilian HP |")
    print("|---|---|---|---|---|---|")
    for cycle in CHECKPOINTS:
        ours, real = states[cycle], REAL[name][cycle]
        print(f"| {cycle} | " + " | ".join(f"{o} / {r}" for o, r in zip(ours, real)) + " |")
    cleared = states[1][1] - states[300][1]
    real_cleared = REAL[name][1][1] - REAL[name][300][1]
    final = env.scores[-1]
    print(f"cleared by the police: ours {cleared} m² of {states[1][1]}, real {real_cleared} m² of 2591")
    print(f"final scores: RSL21 {final.rsl21:.3f}, paper {final.paper:.3f} (real: 2.304, 7.778)")
    print("where the agents were at cycles", WHERE_AT, ":")
    for agent, areas in where.items():
        print(f"  {agent}: {' -> '.join(map(str, areas))}")
    print("actions:", dict(sorted(commands.items())))
    print("refused:", dict(sorted(rejected.items())))


def speed(scenario, cycles: int, label: str, **kwargs) -> None:
    start = time.perf_counter()
    env = RescueEnv(scenario, agents=factory, cycles=cycles, **kwargs)
    observations = env.reset(seed=1)
    setup = time.perf_counter() - start
    per_act: list[float] = []
    agent_cycle: list[float] = []
    step_cycle: list[float] = []
    while not env.done:
        t0 = time.perf_counter()
        actions = {}
        for agent_id, observation in observations.items():
            a0 = time.perf_counter()
            actions[agent_id] = env.agents[agent_id].act(observation)
            per_act.append(time.perf_counter() - a0)
        t1 = time.perf_counter()
        observations = env.step(actions)
        agent_cycle.append(t1 - t0)
        step_cycle.append(time.perf_counter() - t1)
    acts = np.array(per_act) * 1e3
    print(f"\n## {label}: {len(env.agents)} agents, {cycles} cycles")
    print(f"load + reset (agents built): {setup:.2f} s")
    print(
        f"act per agent per cycle: mean {acts.mean():.3f} ms, median {np.median(acts):.3f} ms, "
        f"p90 {np.percentile(acts, 90):.3f} ms, p99 {np.percentile(acts, 99):.3f} ms"
    )
    print(
        f"per cycle: all agents {np.mean(agent_cycle) * 1e3:.1f} ms (max {np.max(agent_cycle) * 1e3:.1f}), "
        f"simulator step {np.mean(step_cycle) * 1e3:.1f} ms"
    )


def calibration_means(name: str, seeds: range) -> None:
    """Mean figures of ``name`` over ``seeds`` (docs/perf/sim.md's calibration table)."""
    from rcrs_adapter.sim.scenario import load_scenario

    scenario = load_scenario(MAPS / "calibration" / name, map_dir=MAPS / "test" / "map",
                             config_dir=MAPS / "test" / "config")
    rows = collections.defaultdict(list)
    for seed in seeds:
        env = RescueEnv(scenario, agents=factory, cycles=300)
        observations = env.reset(seed=seed)
        last_clear = 0
        while not env.done:
            cycle = env.time
            actions = {a: env.agents[a].act(o) for a, o in observations.items()}
            before = env.world.total_repair_cost()
            observations = env.step(actions)
            after = env.world.total_repair_cost()
            if cycle == 1:
                rows["repair cost at t = 1"].append(after)
            elif after < before:
                last_clear = cycle
            if cycle == 3:
                rows["buried at t = 3"].append(sum(h.buriedness > 0 for h in env.world.humans.values()
                                                   if h.kind == "civilian"))
            if cycle == 50:
                rows["repair cost at t = 50"].append(after)
        civilians = [h for h in env.world.humans.values() if h.kind == "civilian"]
        rows["cleared in 300 cycles"].append(rows["repair cost at t = 1"][-1] - env.world.total_repair_cost())
        rows["last cycle anything was cleared"].append(last_clear)
        rows["alive at t = 300"].append(sum(h.hp > 0 for h in civilians))
        rows["RSL21 at t = 300"].append(env.scores[-1].rsl21)
        rows["paper score at t = 300"].append(env.scores[-1].paper)
    print(f"\n## {name}: mean of seeds {seeds.start}..{seeds.stop - 1}")
    for key, values in rows.items():
        print(f"- {key}: {np.mean(values):.3f}")


def main(argv: list[str]) -> None:
    if "--means" in argv:  # --means A:B : calibration means over seeds A..B-1
        first, stop = map(int, argv[argv.index("--means") + 1].split(":"))
        for name in ("calib-1", "calib-2"):
            calibration_means(name, range(first, stop))
        return
    for name in ("calib-1", "calib-2"):
        calibrate(name)
    speed(MAPS / "test", 300, "test map")
    if "--no-big" not in argv:
        from rcrs_adapter.sim.generator import generate_city, random_placements, write_scenario

        cycles = int(os.environ.get("AGENTS_BENCH_CYCLES", "30"))
        with tempfile.TemporaryDirectory() as tmp:
            city = generate_city(14, 14, seed=1)
            placements = random_placements(city, civilians=300, police=45, ambulance=45, fire=45, seed=2)
            folder = write_scenario(Path(tmp) / "city", city, placements)
            speed(folder, cycles, f"generated city ({len(city.roads)} roads, {len(city.buildings)} buildings)")


if __name__ == "__main__":
    main(sys.argv[1:])
