"""Agents on one spot stay visible in the replay: police under ambulances under fire
brigades, each smaller than the one below (headless Chromium)."""

from __future__ import annotations

from pathlib import Path

from rcrs_adapter.viz.replay import write_replay
from rcrs_adapter.viz.scene import read_run_log
from tests.viewer.conftest import SCENARIO

POLICE_RGB = (0x1F, 0x4E, 0x9E)
FIRE_RGB = (0xD6, 0x27, 0x28)


def _close(rgba: list[int], rgb: tuple[int, int, int]) -> bool:
    return max(abs(a - b) for a, b in zip(rgba[:3], rgb)) <= 12


def test_agents_on_one_spot_nest(chromium, tmp_path: Path) -> None:
    from rcrs_adapter.cli.run import resolve_agent_factory
    from rcrs_adapter.sim.env import RescueEnv
    from rcrs_adapter.sim.scenario import load_scenario
    from rcrs_adapter.viz.browser import open_replay

    scenario = load_scenario(SCENARIO.parent / "score-1")  # every agent starts in one area
    log_path = tmp_path / "run.jsonl"
    env = RescueEnv(scenario, agents=resolve_agent_factory("null"), log=log_path, cycles=1)
    env.reset(seed=3)
    env.step()
    env.close()
    log = read_run_log(log_path)
    agents = [(int(r[0]), r[1], r[3], r[4]) for r in log.header["humans"] if r[1] != "civilian"]
    assert len({(x, y) for _, _, x, y in agents}) == 1 and len(agents) == 3  # the case this is for
    html = tmp_path / "replay.html"
    write_replay(scenario, log, html)
    open_replay(chromium, html)
    police = next(a for a, kind, _, _ in agents if kind == "police")
    chromium.execute_script("window.replay.seek(0); window.replay.select(null); window.replay.render()")
    x, y = chromium.execute_script("return window.replay.screenOf(arguments[0])", police)
    # zoom in on the spot (markers grow to their largest), as a wheel would
    chromium.execute_script("""
        const c = document.getElementById('map'), r = c.getBoundingClientRect();
        c.dispatchEvent(new WheelEvent('wheel', {deltaY: -1500, clientX: r.left + arguments[0],
                                                 clientY: r.top + arguments[1], cancelable: true}));
        window.replay.render();""", x, y)
    x, y = chromium.execute_script("return window.replay.screenOf(arguments[0])", police)
    # one row of pixels from the spot rightwards, across every marker
    row = chromium.execute_script("""
        const c = document.getElementById('map'), d = window.devicePixelRatio || 1;
        const px = c.getContext('2d').getImageData(Math.round(arguments[0] * d), Math.round(arguments[1] * d),
                                                   Math.round(30 * d), 1).data;
        const out = [];
        for (let i = 0; i < px.length; i += 4) out.push([px[i], px[i + 1], px[i + 2]]);
        return out;""", x, y)
    assert _close(row[0], FIRE_RGB), row[0]  # the smallest, drawn last, at the centre
    first_police = next((i for i, p in enumerate(row) if _close(p, POLICE_RGB)), None)
    assert first_police is not None and first_police > 0, row  # the police square shows around it
    assert chromium.execute_script("return window.replay.errors") == []
