"""``make demo`` (python -m rcrs_adapter.demo): the score experiment, resumable,
never resuming from rows another checkout wrote."""

import json

import pytest

from rcrs_adapter import demo
from rcrs_adapter.experiments import StaleResults, claim_results, scenarios_dir


def test_demo_writes_the_table_and_resumes_only_its_own_rows(tmp_path, capsys):
    out = tmp_path / "results"
    args = ["--seeds", "1", "--workers", "1", "--cycles", "4", "--out", str(out)]
    assert demo.main(args) == 0
    printed = capsys.readouterr().out
    assert "score-1" in printed and "score-4" in printed
    rows = (out / "rows.jsonl").read_text().splitlines()
    assert len(rows) == 4 * 2 * 2  # configurations x teams x (1 seed + own seed)
    assert {p.name for p in out.iterdir()} >= {"rows.jsonl", "table.csv", "figure.png", "source.json"}

    first = (out / "rows.jsonl").read_bytes()
    assert demo.main(args) == 0  # resumes: nothing to run, nothing rewritten
    assert (out / "rows.jsonl").read_bytes() == first

    stamp = json.loads((out / "source.json").read_text())
    (out / "source.json").write_text(json.dumps({**stamp, "code": "0" * 64}))
    assert demo.main(args) == 0
    assert "moved to rows.previous.jsonl" in capsys.readouterr().out
    assert (out / "rows.previous.jsonl").read_bytes() == first
    assert len((out / "rows.jsonl").read_text().splitlines()) == len(rows)


def test_rows_of_other_scenarios_are_refused(tmp_path):
    out = tmp_path / "r"
    out.mkdir()
    (out / "rows.jsonl").write_text('{"scenario": "score-1"}\n')
    with pytest.raises(StaleResults, match="no record of its source"):
        claim_results(out, scenarios_dir())
    fresh = tmp_path / "fresh"
    fresh.mkdir()
    claim_results(fresh, scenarios_dir())  # no rows yet: only records the source
    stamp = json.loads((fresh / "source.json").read_text())
    (out / "source.json").write_text(json.dumps({**stamp, "scenarios": "x"}))
    with pytest.raises(StaleResults, match="scenarios changed since"):
        claim_results(out, scenarios_dir())
