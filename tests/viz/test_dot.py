"""DOT output: golden files, determinism, colours, classes, schedule highlighting."""

from __future__ import annotations

import os
import re
from pathlib import Path

import pytest

import taems
from taems.dtc.types import Schedule
from taems.model import Distribution, Method, Outcome, Task, TaskStructure
from taems.viz import to_dot

from tests.conftest import CORPUS, EXAMPLES
from tests.viz.conftest import DOT_DATA

UPDATE = bool(os.environ.get("TAEMS_UPDATE_GOLDEN"))


def choice_schedule() -> Schedule:
    """A hand-made schedule of tests/data/dot/choice.taems: the second option."""
    return Schedule(
        methods=("Option-2",), agents=("A",), start=(0.0,), finish=(5.0,),
        quality=Distribution.point(20), duration=Distribution.point(5),
        cost=Distribution.point(6), goodness=0.75,
    )


# name of the golden file -> (input file, to_dot keyword arguments)
GOLDEN = {
    "enables_chain.dot": ("enables_chain.taems", {}),
    "enables_chain_distributions.dot": ("enables_chain.taems", {"distributions": True}),
    "choice.dot": ("choice.taems", {}),
    "choice_scheduled.dot": ("choice.taems", {"schedule": choice_schedule()}),
    "every_relation.dot": ("every_relation.taems", {}),
    "every_relation_agent_X.dot": ("every_relation.taems", {"agent": "X", "legend": False}),
}


@pytest.mark.parametrize("golden", sorted(GOLDEN))
def test_dot_matches_the_golden_file(golden: str) -> None:
    source, options = GOLDEN[golden]
    dot = to_dot(taems.load(DOT_DATA / source), **options)
    path = DOT_DATA / golden
    if UPDATE:
        path.write_text(dot, encoding="utf-8")
    assert dot == path.read_text(encoding="utf-8"), (
        f"{golden} changed; if the change is meant, rerun with TAEMS_UPDATE_GOLDEN=1 and look at the picture"
    )


def _all_inputs() -> list[Path]:
    files = sorted(EXAMPLES.glob("*.taems")) + sorted(DOT_DATA.glob("*.taems"))
    cookbook = CORPUS / "GottBott__AISim/trunk/runFiles/cookbook.ctaems"
    return files + ([cookbook] if cookbook.exists() else [])


@pytest.mark.parametrize("path", _all_inputs(), ids=lambda p: p.name)
def test_dot_is_deterministic_and_uses_six_digit_colours(path: Path) -> None:
    structure = taems.load(path)
    dot = to_dot(structure)
    assert dot == to_dot(taems.load(path))  # a fresh parse gives the same bytes
    colours = re.findall(r'\b(?:fill|font|bg)?color="([^"]*)"', dot)
    # every colour is 6-digit lower-case hex (Debian's Graphviz 2.43 misreads #abc)
    assert colours and all(re.fullmatch(r"#[0-9a-f]{6}", c) for c in colours), set(colours)
    # every line with attributes has them sorted
    for line in dot.splitlines():
        m = re.search(r" \[(.*)\];$", line)
        if m:
            keys = re.findall(r'(?:^|, )([a-z]+)=', m.group(1))
            assert keys == sorted(keys), line


def test_every_node_and_relation_is_in_the_dot_once() -> None:
    s = taems.load(DOT_DATA / "every_relation.taems")
    dot = to_dot(s)
    for label in [*s.tasks, *s.methods, *s.resources]:
        assert len(re.findall(rf'^\s*"{re.escape(label)}" \[', dot, re.M)) == 1, label
    assert dot.count('class="taems-subtask"') == sum(len(s.children(t)) for t in s.tasks)
    for kind in taems.model.NLE_KINDS:
        assert dot.count(f'class="taems-nle taems-{kind}"') == 1, kind
    assert dot.count('class="taems-legend"') == 1


def test_a_schedule_marks_its_methods_with_order_and_times() -> None:
    s = taems.load(DOT_DATA / "choice.taems")
    dot = to_dot(s, schedule=choice_schedule())
    assert dot.count("taems-scheduled") == 1
    line = next(x for x in dot.splitlines() if x.strip().startswith('"Option-2" ['))
    assert "1. Option-2" in line and "start 0  finish 5" in line and 'penwidth="3"' in line
    others = [x for x in dot.splitlines() if x.strip().startswith(('"Option-1" [', '"Option-3" ['))]
    assert all("not scheduled" in x and "dashed" in x for x in others)
    assert "goodness 0.75" in dot


def test_a_schedule_naming_an_unknown_method_is_refused() -> None:
    s = taems.load(DOT_DATA / "choice.taems")
    bad = Schedule(methods=("Nope",), agents=("A",), start=(0.0,), finish=(1.0,),
                   quality=Distribution.point(0), duration=Distribution.point(1),
                   cost=Distribution.point(0), goodness=0.0)
    with pytest.raises(ValueError, match="Nope"):
        to_dot(s, schedule=bad)


def test_agent_view_keeps_the_agent_its_partners_and_their_ancestors() -> None:
    s = taems.load(DOT_DATA / "every_relation.taems")
    dot = to_dot(s, agent="X")
    drawn = set(re.findall(r'^\s*"([^"]+)" \[class="taems-(?:task|method|resource)', dot, re.M))
    # X runs a and b; c disables b, d is facilitated by a; Fuel and Crane relate
    # to what is drawn (a consumes Fuel, Crane limits c)
    assert drawn == {"Root", "Left", "Right", "a", "b", "c", "d", "Fuel", "Crane"}


def test_layout_direction_follows_the_size() -> None:
    small = taems.load(DOT_DATA / "choice.taems")
    assert 'rankdir="TB"' in to_dot(small)
    assert 'rankdir="LR"' in to_dot(small, rankdir="LR")
    many = TaskStructure(forms=(
        Task("T", qaf="q_sum", subtasks=tuple(f"m{i}" for i in range(13))),
        *(Method(f"m{i}", supertasks=("T",), outcomes=(Outcome.certain(quality=1, duration=1),))
          for i in range(13)),
    ))
    assert 'rankdir="LR"' in to_dot(many)
    with pytest.raises(ValueError):
        to_dot(small, rankdir="sideways")


def test_colour_overrides_must_be_six_digit() -> None:
    s = taems.load(DOT_DATA / "choice.taems")
    assert 'fillcolor="#112233"' in to_dot(s, agent_colors={"A": "#112233"})
    with pytest.raises(ValueError, match="6-digit"):
        to_dot(s, agent_colors={"A": "#123"})


def test_labels_that_need_quoting_are_escaped() -> None:
    s = TaskStructure(forms=(
        Task("T[1]#x", qaf="q_max", subtasks=("m.1",)),
        Method("m.1", agent="A&B", supertasks=("T[1]#x",), outcomes=(Outcome.certain(quality=1, duration=1),)),
    ))
    dot = to_dot(s)
    assert '"T[1]#x" -> "m.1"' in dot
    assert "agent A&amp;B" in dot


def test_a_scheduled_method_expected_past_its_deadline_says_so() -> None:
    s = taems.load(DOT_DATA / "every_relation.taems")  # b: deadline 30
    late = Schedule(methods=("b",), agents=("X",), start=(28.0,), finish=(32.0,),
                    quality=Distribution.point(7), duration=Distribution.point(32),
                    cost=Distribution.point(0), goodness=0.1)
    line = next(x for x in to_dot(s, schedule=late).splitlines() if x.strip().startswith('"b" ['))
    assert "start 28  finish 32, after deadline 30" in line


def test_commitments_and_criteria_are_drawn() -> None:
    """A commitment is a line on its node and a row of the legend; the evaluation
    criteria are a row of the legend; neither adds a node or an edge."""
    s = taems.load(EXAMPLES / "information_gathering.taems")
    dot = to_dot(s)
    node = next(line for line in dot.splitlines() if line.lstrip().startswith('"Cross-Check-Archives" ['))
    assert "commits deadline to Web-Agent: Q &gt;= 10 by 40" in node
    legend = next(line for line in dot.splitlines() if 'class="taems-legend"' in line)
    assert "commitment archives-checked-by-40: Library-Agent -&gt; Web-Agent<br align=\"left\"/>  deadline Cross-Check-Archives" in legend
    assert "criteria answer-well-and-soon: quality 0.6, duration 0.3, cost 0.1" in legend
    bare = s.__class__(forms=tuple(f for f in s.forms
                                   if not isinstance(f, (taems.Commitment, taems.Criteria))), version=s.version)
    plain = to_dot(bare)
    assert "commit" not in plain and "criteria" not in plain
    assert [line.split(" [")[0] for line in dot.splitlines()] == [line.split(" [")[0] for line in plain.splitlines()]
