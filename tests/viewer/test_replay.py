"""The replay file: self-contained, and its data replays the log exactly."""

from __future__ import annotations

import json
import re
from pathlib import Path

import pytest

from rcrs_adapter.cli import main
from rcrs_adapter.viz.replay import replay_data, replay_html
from rcrs_adapter.viz.scene import read_run_log
from tests.viewer.conftest import CYCLES, SCENARIO


@pytest.fixture(scope="module")
def data(recorded_run):
    return replay_data(recorded_run.scenario, read_run_log(recorded_run.log_path))


def embedded(page: str) -> dict:
    match = re.search(r'<script id="replay-data" type="application/json">(.*?)</script>', page, re.S)
    assert match is not None
    return json.loads(match.group(1))


def test_frames_rebuild_every_humans_row(recorded_run, data) -> None:
    ids = data["humans"]["ids"]
    rows = [list(r) for r in data["humans"]["start"]]
    assert len(data["frames"]) == CYCLES
    for t, frame in enumerate(data["frames"], 1):
        assert frame["t"] == t
        for index, *row in frame["h"]:
            rows[index] = row
        truth = recorded_run.humans[t]
        for hid, (position, x, y, hp, damage, buriedness) in zip(ids, rows):
            assert (position, hp, buriedness) == (truth[hid][0], truth[hid][3], truth[hid][4])
            assert abs(x - truth[hid][1]) <= 0.6 and abs(y - truth[hid][2]) <= 0.6  # whole millimetres


def test_frames_rebuild_the_blockades(recorded_run, data) -> None:
    live: dict[int, int] = {}
    for t, frame in enumerate(data["frames"], 1):
        for bid, _road, cost, apexes in frame["b"]["c"]:
            live[bid] = cost
            assert len(apexes) >= 6 and len(apexes) % 2 == 0
        for bid in frame["b"]["d"]:
            del live[bid]
        assert live == recorded_run.blockades[t]


def test_the_modeled_police_traces_are_kept(data) -> None:
    traced = [f for f in data["frames"] if f.get("tr")]
    assert traced, "the modeled PF left no trace"
    chosen = [tr for f in traced for tr in f["tr"].values() if tr.get("chosen")]
    assert chosen and all({"quality", "duration", "cost", "goodness"} <= set(tr["chosen"]) for tr in chosen)
    assert any(m[1] in map(int, data["meta"]["voiceRangeMm"]) for f in data["frames"] for m in f["msg"])
    assert data["meta"]["voiceRangeMm"] == {"0": 30000.0}


def test_the_page_is_self_contained(data) -> None:
    page = replay_html(data)
    assert embedded(page) == json.loads(json.dumps(data))
    # nothing fetched from anywhere: no src/href attributes, no url(), no fetch or XHR
    assert not re.search(r"""\b(src|href)\s*=|url\(|\bfetch\(|XMLHttpRequest|@import""", page)
    assert page.count("<script") == 2 and "<link" not in page


def test_script_end_in_data_cannot_end_the_element(data) -> None:
    meta = dict(data["meta"], scenario="evil</script><script>alert(1)</script>")
    page = replay_html({**data, "meta": meta})
    assert embedded(page)["meta"]["scenario"] == meta["scenario"]
    assert "<title>replay: evil&lt;/script>&lt;script>" in page


def test_cli_finds_the_scenario_by_name(recorded_run, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    out = tmp_path / "replay.html"
    monkeypatch.chdir(SCENARIO.parent)  # the log names "score-3", a folder here
    assert main(["replay", str(recorded_run.log_path), "-o", str(out)]) == 0
    assert embedded(out.read_text())["meta"]["cycles"] == CYCLES


def test_cli_errors(recorded_run, tmp_path: Path, monkeypatch: pytest.MonkeyPatch,
                    capsys: pytest.CaptureFixture[str]) -> None:
    monkeypatch.chdir(tmp_path)
    log = tmp_path / "run.jsonl"
    log.write_text(recorded_run.log_path.read_text().replace('"scenario":"score-3"', '"scenario":"nowhere"'))
    assert main(["replay", str(log), "-o", str(tmp_path / "r.html")]) == 1
    err = capsys.readouterr().err
    assert err.count("\n") == 1 and "give it with --scenario" in err
    assert main(["replay", str(tmp_path / "missing.jsonl"), "-o", str(tmp_path / "r.html")]) == 1
    assert "No such file" in capsys.readouterr().err
    with pytest.raises(SystemExit) as exit_:
        main(["replay", str(log)])
    assert exit_.value.code == 2


def test_cli_screenshot_choices_and_unwritable_output(recorded_run, tmp_path: Path,
                                                     capsys: pytest.CaptureFixture[str]) -> None:
    """A screenshot's cycle and human are checked against the log before any browser
    starts; an output that cannot be written is one line naming it."""
    log, out = str(recorded_run.log_path), str(tmp_path / "r.html")
    shot = ["--scenario", str(SCENARIO), "-o", out, "--screenshot", str(tmp_path / "s.png")]
    assert main(["replay", log, *shot, "--cycle", str(CYCLES + 1)]) == 1
    assert f"no cycle {CYCLES + 1} (the log holds 0..{CYCLES})" in capsys.readouterr().err
    assert main(["replay", log, *shot, "--select", "987654"]) == 1
    assert "--select 987654: the log has no human with that id" in capsys.readouterr().err
    assert not (tmp_path / "s.png").exists() and not (tmp_path / "r.html").exists()
    assert main(["replay", log, "--scenario", str(SCENARIO), "-o", out, "--cycle", "3"]) == 2
    assert "give --screenshot PNG" in capsys.readouterr().err
    blocked = tmp_path / "missing-dir" / "r.html"
    assert main(["replay", log, "--scenario", str(SCENARIO), "-o", str(blocked)]) == 1
    err = capsys.readouterr().err
    assert err == f"rcrs replay: error: cannot write {blocked}: No such file or directory\n"


def test_the_viewer_assets_are_package_data() -> None:
    """replay.html and replay.js must ship in the wheel: every file of the viz
    package that is not Python matches one of pyproject's package-data globs."""
    import tomllib

    from tests.conftest import ROOT

    package = ROOT / "rcrs_adapter"
    patterns = tomllib.loads((ROOT / "pyproject.toml").read_text())["tool"]["setuptools"]["package-data"]
    shipped = {p for pattern in patterns["rcrs_adapter"] for p in package.glob(pattern)}
    assets = [p for p in (package / "viz").iterdir() if p.is_file() and p.suffix not in (".py", ".pyc")]
    assert {p.name for p in assets} >= {"replay.html", "replay.js"}
    assert [p.name for p in assets if p not in shipped] == []
