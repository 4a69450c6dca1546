"""Seeing a run: map pictures (:mod:`~rcrs_adapter.viz.mapplot`), a replay viewer in
one HTML file (:mod:`~rcrs_adapter.viz.replay`) and result plots
(:mod:`~rcrs_adapter.viz.plots`). Built on the simulator's own values (scenarios,
run logs, result rows); it knows nothing of TAEMS. matplotlib is imported only
when a picture is drawn.
"""

from __future__ import annotations

from rcrs_adapter.viz.mapplot import draw_scene, save_scene, scene_figure
from rcrs_adapter.viz.replay import replay_data, replay_html, write_replay
from rcrs_adapter.viz.scene import (
    LogError,
    RunRecord,
    Scene,
    read_run_log,
    scene_after_collapse,
    scene_from_log,
)

__all__ = [
    "LogError",
    "RunRecord",
    "Scene",
    "read_run_log",
    "scene_after_collapse",
    "scene_from_log",
    "draw_scene",
    "scene_figure",
    "save_scene",
    "replay_data",
    "replay_html",
    "write_replay",
]
