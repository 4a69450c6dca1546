"""The examples: they load, validate cleanly, show what they claim, and their
networkx view has one edge per subtask link plus one per NLE."""

from __future__ import annotations

from pathlib import Path

import pytest

import taems
from taems.model.validate import check
from tests.conftest import EXAMPLES

PATHS = sorted(EXAMPLES.glob("*.taems"))



def load(name: str) -> taems.TaskStructure:
    return taems.load(EXAMPLES / name)


def test_the_four_examples_exist() -> None:
    assert {p.name for p in PATHS} >= {
        "fig1_enables_chain.taems",
        "pf_template.taems",
        "paper_writing.taems",
        "information_gathering.taems",
    }


@pytest.mark.parametrize("path", PATHS, ids=lambda p: p.name)
def test_example_validates_without_warnings(path: Path) -> None:
    s = taems.load(path)
    assert check(s) == []
    assert len(s.roots()) == 1
    assert s.comments, "examples are commented"


@pytest.mark.parametrize("path", PATHS, ids=lambda p: p.name)
def test_networkx_view_has_tree_and_nle_edges(path: Path) -> None:
    s = taems.load(path)
    g = s.to_networkx()
    subtask_links = sum(len(s.children(t)) for t in s.tasks)
    assert g.number_of_edges() == subtask_links + len(s.nles)
    kinds = [d["kind"] for _, _, d in g.edges(data=True)]
    assert kinds.count("subtask") == subtask_links
    assert sorted(k for k in kinds if k != "subtask") == sorted(n.kind for n in s.nles)
    assert set(g.nodes) == set(s.tasks) | set(s.methods) | set(s.resources)


def test_fig1_is_the_papers_enables_chain() -> None:
    s = load("fig1_enables_chain.taems")
    assert len(s.agents) == 3
    remove = s.method("Remove-Blockade-Road-A")
    assert sorted(remove.quality().pairs()) == [(10.0, 0.8), (30.0, 0.2)]
    chain = [(n.source, n.target) for n in s.nles if n.kind == "enables"]
    assert chain == [
        ("Remove-Blockade-Road-A", "Dig-Civilians-Building-1"),
        ("Dig-Civilians-Building-1", "Rescue-Civilians-Building-1"),
    ]
    agents = [s.method(m).agent for m, _ in chain] + [s.method(chain[-1][1]).agent]
    assert len(set(agents)) == 3


def test_pf_template_has_the_shape_the_adapter_expects() -> None:
    s = load("pf_template.taems")
    root = s.task(s.root())
    assert root.is_group and root.qaf == "q_seq_sum"
    assert s.children(root.label) == ("Path-to-the-Blockade",)
    path = s.task("Path-to-the-Blockade")
    assert path.qaf == "q_exactly_one"
    assert s.children(path.label) == ("Clear-Blockade-1", "Clear-Blockade-2", "Clear-Blockade-3")
    for label in s.children(path.label):
        m = s.method(label)
        assert m.supertasks == (path.label,)
        assert m.expected_quality() > 0 and m.expected_duration() > 0 and m.expected_cost() > 0


def test_paper_writing_uses_what_it_says() -> None:
    s = load("paper_writing.taems")
    kinds = {n.kind for n in s.nles}
    assert {"facilitates", "consumes", "limits"} <= kinds
    assert any(r.consumable for r in s.resources.values())
    assert any(t.deadline is not None for t in s.tasks.values())
    assert any(m.deadline is not None for m in s.methods.values())


def test_information_gathering_uses_what_it_says() -> None:
    s = load("information_gathering.taems")
    assert len(s.agents) == 2
    assert {"enables", "hinders"} <= {n.kind for n in s.nles}
    assert any(not r.consumable for r in s.resources.values())
    (c,) = s.commitments
    assert c.from_agent != c.to_agent and c.task in s
    assert s.criteria is not None and s.criteria.get("goodness_quality_slider") == 0.6
    assert s.method("Search-Library-Catalog").weighting_factor == 1.5
