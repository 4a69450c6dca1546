"""Fixtures of the viewer tests: one real modeled run on a paper scenario, its
log, and the simulator's own state after every cycle (the ground truth the
pictures and the replay are checked against); a headless Chromium."""

from __future__ import annotations

import os
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.conftest import EXAMPLES, need_program

SCENARIO = EXAMPLES / "scenarios" / "score-3"
CYCLES = 40
SEED = 7


@dataclass(frozen=True)
class RecordedRun:
    scenario: object
    log_path: Path
    #: per cycle t (index t): blockade id -> repair cost, from the live world
    blockades: tuple[dict[int, int], ...]
    #: per cycle t: human id -> (position, x, y, hp, buriedness), from the live world
    humans: tuple[dict[int, tuple], ...]


@pytest.fixture(scope="session")
def recorded_run(tmp_path_factory: pytest.TempPathFactory) -> RecordedRun:
    from rcrs_adapter.cli.run import resolve_agent_factory
    from rcrs_adapter.sim.env import RescueEnv
    from rcrs_adapter.sim.scenario import load_scenario

    if not SCENARIO.is_dir():
        pytest.skip("examples/scenarios is missing (python -m rcrs_adapter.scenarios)")
    scenario = load_scenario(SCENARIO)
    log_path = tmp_path_factory.mktemp("run") / "run.jsonl"
    env = RescueEnv(scenario, agents=resolve_agent_factory("modeled"), log=log_path, cycles=CYCLES)
    env.reset(seed=SEED)
    blockades: list[dict[int, int]] = [{}]
    humans: list[dict[int, tuple]] = [{h.id: (h.position, h.x, h.y, h.hp, h.buriedness)
                                       for h in env.world.humans.values()}]
    while not env.done:
        env.step()
        blockades.append({b.id: b.repair_cost for b in env.world.blockades.values()})
        humans.append({h.id: (h.position, h.x, h.y, h.hp, h.buriedness) for h in env.world.humans.values()})
    env.close()
    return RecordedRun(scenario, log_path, tuple(blockades), tuple(humans))


@pytest.fixture(scope="session")
def chromium():
    """A headless Debian Chromium driven by selenium and chromedriver."""
    need_program("chromium", "the replay viewer is tested in a real browser")
    need_program("chromedriver", "selenium drives chromium through chromium-driver")
    try:
        import selenium  # noqa: F401 - in the dev extra, which CI installs
    except ImportError:
        if os.environ.get("TAEMS_CI_NO_SKIP"):
            pytest.fail("selenium is required in CI (pip install -e .[dev])")
        pytest.skip("selenium not installed")
    from rcrs_adapter.viz.browser import chromium as start_chromium

    with start_chromium() as driver:
        yield driver
