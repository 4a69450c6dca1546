"""Fixtures of the viewer tests: one real modeled run on a paper scenario, its
log, and the simulator's own state after every cycle (the ground truth the
pictures and the replay are checked against); a headless Chromium."""

from __future__ import annotations

import os
import tempfile
from dataclasses import dataclass
from pathlib import Path

import pytest

from tests.conftest import EXAMPLES, need_program

SCENARIO = EXAMPLES / "scenarios" / "score-3"
CYCLES = 40
SEED = 7

CHROMIUM_FLAGS = (
    "--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    "--window-size=1400,900", "--force-device-scale-factor=1",
)  # fmt: skip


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
    import shutil

    try:
        from selenium import webdriver
    except ImportError:  # selenium is in the dev extra, which CI installs
        if os.environ.get("TAEMS_CI_NO_SKIP"):
            pytest.fail("selenium is required in CI (pip install -e .[dev])")
        pytest.skip("selenium not installed")
    from selenium.webdriver.chrome.service import Service

    options = webdriver.ChromeOptions()
    options.binary_location = shutil.which("chromium")
    for flag in CHROMIUM_FLAGS:
        options.add_argument(flag)
    profile = tempfile.TemporaryDirectory(prefix="chromium-profile-")
    options.add_argument(f"--user-data-dir={profile.name}")
    options.set_capability("goog:loggingPrefs", {"browser": "ALL"})
    driver = webdriver.Chrome(service=Service(shutil.which("chromedriver")), options=options)
    try:
        yield driver
    finally:
        driver.quit()
        profile.cleanup()
