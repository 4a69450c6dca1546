"""A thousand roads and 340 humans: the replay builds, opens without script
errors and draws everything (slow: a 60-cycle run of the modeled team)."""

from __future__ import annotations

from pathlib import Path

import pytest

from rcrs_adapter.cli import main
from rcrs_adapter.viz.scene import read_run_log


@pytest.mark.slow
def test_large_map_replay(chromium, tmp_path: Path) -> None:
    from rcrs_adapter.viz.browser import open_replay

    city = tmp_path / "city"
    assert main(["generate", str(city), "--roads", "1000", "--civilians", "300", "--police", "20",
                 "--ambulance", "10", "--fire", "10"]) == 0
    log = tmp_path / "run.jsonl"
    assert main(["run", str(city), "--agents", "modeled", "--cycles", "60", "--log", str(log)]) == 0
    html = tmp_path / "replay.html"
    assert main(["replay", str(log), "--scenario", str(city), "-o", str(html)]) == 0
    record = read_run_log(log)
    open_replay(chromium, html)
    for cycle in (1, 30, 60):
        humans, blockades = record.state_at(cycle)
        drawn = chromium.execute_script("window.replay.seek(arguments[0]); return window.replay.render()", cycle)
        assert drawn["humans"] == len(humans) == 340
        assert drawn["blockades"] == len(blockades) > 500
    assert chromium.execute_script("return window.replay.benchmark(30)") > 0
    assert chromium.execute_script("return window.replay.errors") == []
