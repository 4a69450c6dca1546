"""Fixtures for the picture tests: the golden data and a layout engine."""

from __future__ import annotations

import os
import sysconfig
from pathlib import Path
import shutil
import xml.etree.ElementTree as ET

import pytest

from taems.viz import available_renderer

DOT_DATA = Path(__file__).resolve().parent.parent / "data" / "dot"
SVG_NS = "{http://www.w3.org/2000/svg}"
NOT_TAEMS = ("taems-legend", "taems-annotation")


def _must_have(what: str) -> None:
    if os.environ.get("TAEMS_CI_NO_SKIP"):
        pytest.fail(f"{what} is required in CI (the dev extra installs graphviz-pure)")
    pytest.skip(f"{what} not installed")


@pytest.fixture(scope="session")
def renderer() -> str:
    """Whichever engine taems.viz would use (Debian's dot or graphviz-pure)."""
    found = available_renderer()
    if found is None:
        _must_have("a Graphviz layout engine")
    return found  # type: ignore[return-value]


@pytest.fixture(scope="session")
def graphviz_pure() -> str:
    """The graphviz-pure binary of the ``render`` extra, explicitly."""
    found = shutil.which("graphviz-pure") or shutil.which(
        "graphviz-pure", path=sysconfig.get_path("scripts")
    )
    if found is None:
        _must_have("graphviz-pure")
    return found  # type: ignore[return-value]


def svg_groups(svg: bytes) -> tuple[list[ET.Element], list[ET.Element]]:
    """The TAEMS node and edge groups of an SVG drawn by Graphviz (legend aside)."""
    root = ET.fromstring(svg)
    nodes, edges = [], []
    for g in root.iter(f"{SVG_NS}g"):
        classes = (g.get("class") or "").split()
        if any(c in NOT_TAEMS for c in classes):
            continue
        if "node" in classes:
            nodes.append(g)
        elif "edge" in classes:
            edges.append(g)
    return nodes, edges
