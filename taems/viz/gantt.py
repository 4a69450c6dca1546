"""An SVG Gantt chart of a schedule: one lane per agent, methods as bars.

Written directly as SVG (no Graphviz, no matplotlib), deterministic like
:func:`taems.viz.to_dot`.

Examples
--------
>>> from taems.dtc.types import Schedule
>>> from taems.model import Distribution
>>> s = Schedule(methods=("m1", "m2"), agents=("A", "B"), start=(0.0, 3.0), finish=(3.0, 5.0),
...              quality=Distribution.point(10), duration=Distribution.point(5),
...              cost=Distribution.point(1), goodness=1.0)
>>> svg = gantt(s)
>>> svg.count('class="taems-bar"'), svg.count('class="taems-lane"')
(2, 2)
"""

from __future__ import annotations

import math
from collections.abc import Mapping
from typing import TYPE_CHECKING
from xml.sax.saxutils import escape

from taems.viz.style import NO_AGENT_COLOUR, agent_colours, darker, fmt_number

if TYPE_CHECKING:  # pragma: no cover
    from taems.dtc.types import Schedule
    from taems.model import TaskStructure

__all__ = ["gantt"]

_LEFT = 130  # room for lane names
_RIGHT = 30
_TOP = 56
_LANE = 44
_BAR = 26
_AXIS = 34
_KEY_LINE = 17
_FONT = "Helvetica, Arial, sans-serif"
_DEADLINE = "#d73027"


def _nice_step(span: float, max_ticks: int = 10) -> float:
    """A tick step of 1, 2 or 5 times a power of ten giving at most ``max_ticks`` ticks."""
    if span <= 0:
        return 1.0
    raw = span / max_ticks
    power = 10 ** math.floor(math.log10(raw))
    for m in (1, 2, 5, 10):
        if m * power >= raw:
            return m * power
    return 10 * power  # pragma: no cover




def _fit(text: str, width_px: float, fallback: str) -> str:
    """``text``, cut with an ellipsis to fit ``width_px`` at about 6.6 px a character;
    ``fallback`` when even a few characters do not fit."""
    room = int((width_px - 6) / 6.6)
    if len(text) <= room:
        return text
    if room >= len(fallback) + 4:
        return text[: room - 1] + "\u2026"
    return fallback


def gantt(
    schedule: "Schedule",
    structure: "TaskStructure | None" = None,
    *,
    width: int = 900,
    agent_colors: Mapping[str, str] | None = None,
    title: str | None = None,
) -> str:
    """An SVG Gantt chart of ``schedule``.

    Parameters
    ----------
    schedule : Schedule
        What to draw: each method a bar from its start to its finish, in its agent's lane.
    structure : TaskStructure, optional
        The structure scheduled: gives lane order and colours matching
        :func:`~taems.viz.to_dot`, and the windows and deadlines to mark (each bar's
        effective window as a bracket under it, each task deadline as a dashed line,
        and in red a bar expected to finish after its deadline).
    width : int
        Width of the picture in pixels.
    agent_colors : mapping, optional
        ``#rrggbb`` fills by agent label.
    title : str, optional
        A caption; the schedule's expected Q/D/C and goodness follow it.

    Returns
    -------
    str
        An SVG document.
    """
    methods = list(schedule.methods)
    lanes: list[str | None] = []
    if structure is not None:
        lanes = [a for a in structure.agents if a in schedule.agents]
    for a in schedule.agents:
        if a not in lanes:
            lanes.append(a)
    colours = agent_colours(
        (structure.agents if structure is not None else [a for a in lanes if a is not None]),
        agent_colors,
    )

    deadlines: list[tuple[float, str]] = []
    windows: dict[str, tuple[float, float]] = {}
    if structure is not None:
        for t in structure.tasks.values():
            if t.deadline is not None and not math.isinf(t.deadline):
                deadlines.append((float(t.deadline), t.label))
        roots = structure.roots()
        everyone = structure.window(roots[0]) if len(roots) == 1 else (0.0, math.inf)
        for m in methods:
            if m in structure:
                window = structure.window(m)
                # the root's window holds for every bar: its deadline line says it once
                if window != everyone and (window[0] > 0 or not math.isinf(window[1])):
                    windows[m] = window
    horizon = max([0.0, *schedule.finish, *(d for d, _ in deadlines),
                   *(w[0] for w in windows.values())])
    # a little room past the last event, so a deadline there is not on the edge
    horizon = (horizon or 1.0) * 1.04
    plot_w = width - _LEFT - _RIGHT
    scale = plot_w / horizon

    def x(t: float) -> float:
        return round(_LEFT + min(t, horizon) * scale, 2)

    lanes_h = max(1, len(lanes)) * _LANE
    key_top = _TOP + lanes_h + _AXIS + 10
    height = key_top + _KEY_LINE * (len(methods) + 1) + 10

    caption = [title] if title else []
    caption.append(
        f"E[Q] {fmt_number(schedule.expected_quality)}, E[D] {fmt_number(schedule.expected_duration)}, "
        f"E[C] {fmt_number(schedule.expected_cost)}, goodness {fmt_number(schedule.goodness)}"
    )
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>',
        f'<svg xmlns="http://www.w3.org/2000/svg" width="{width}" height="{height}" '
        f'viewBox="0 0 {width} {height}" font-family="{_FONT}" font-size="12">',
        f'<rect class="taems-background" x="0" y="0" width="{width}" height="{height}" fill="#ffffff"/>',
    ]
    for i, line in enumerate(caption):
        weight = ' font-weight="bold"' if i == 0 and title else ""
        out.append(f'<text class="taems-title" x="{_LEFT}" y="{18 + 16 * i}"{weight}>{escape(line)}</text>')

    # lanes
    for i, a in enumerate(lanes):
        y = _TOP + i * _LANE
        shade = "#f7f7f7" if i % 2 == 0 else "#ffffff"
        out.append(f'<rect class="taems-lane" x="{_LEFT}" y="{y}" width="{plot_w}" '
                   f'height="{_LANE}" fill="{shade}"/>')
        name = a if a is not None else "(no agent)"
        out.append(f'<text class="taems-lane-label" x="{_LEFT - 8}" y="{y + _LANE / 2 + 4}" '
                   f'text-anchor="end" font-weight="bold">{escape(name)}</text>')

    # time axis
    axis_y = _TOP + lanes_h
    out.append(f'<line class="taems-axis" x1="{_LEFT}" y1="{axis_y}" x2="{_LEFT + plot_w}" '
               f'y2="{axis_y}" stroke="#404040"/>')
    step = _nice_step(horizon)
    k = 0
    while k * step <= horizon + 1e-9:
        tx = x(k * step)
        out.append(f'<line class="taems-tick" x1="{tx}" y1="{_TOP}" x2="{tx}" y2="{axis_y + 4}" '
                   f'stroke="#dddddd"/>')
        out.append(f'<text class="taems-tick-label" x="{tx}" y="{axis_y + 18}" '
                   f'text-anchor="middle" font-size="11">{fmt_number(k * step)}</text>')
        k += 1
    out.append(f'<text class="taems-axis-label" x="{_LEFT + plot_w}" y="{axis_y + 31}" '
               'text-anchor="end" font-size="11">time</text>')

    # task deadlines across all lanes
    by_time: dict[float, list[str]] = {}
    for d, label in deadlines:
        by_time.setdefault(d, []).append(label)
    for d in sorted(by_time):
        label = ", ".join(by_time[d])  # one line and one caption per distinct deadline
        dx = x(d)
        out.append(f'<line class="taems-deadline" x1="{dx}" y1="{_TOP - 6}" x2="{dx}" y2="{axis_y}" '
                   f'stroke="{_DEADLINE}" stroke-dasharray="5,3"/>')
        anchor = "end" if dx > width - _RIGHT - 60 else "middle"
        out.append(f'<text class="taems-deadline-label" x="{dx}" y="{_TOP - 9}" text-anchor="{anchor}" '
                   f'font-size="10" fill="{_DEADLINE}">{escape(label)} {fmt_number(d)}</text>')

    # bars, their windows, and the key below
    for i, (m, a, s, f) in enumerate(zip(methods, schedule.agents, schedule.start, schedule.finish)):
        lane = lanes.index(a)
        y = _TOP + lane * _LANE + (_LANE - _BAR) / 2
        fill = colours.get(a, NO_AGENT_COLOUR) if a is not None else NO_AGENT_COLOUR
        x0, x1 = x(s), x(f)
        w = max(1.0, round(x1 - x0, 2))
        if m in windows:
            est, dl = windows[m]
            wy = y + _BAR + 4
            out.append(f'<line class="taems-window" x1="{x(est)}" y1="{wy}" x2="{x(dl)}" y2="{wy}" '
                       f'stroke="{darker(fill)}" stroke-width="2"/>')
            if not math.isinf(dl):
                out.append(f'<line class="taems-window-deadline" x1="{x(dl)}" y1="{wy - 4}" '
                           f'x2="{x(dl)}" y2="{wy + 3}" stroke="{_DEADLINE}" stroke-width="2"/>')
        deadline = structure.window(m)[1] if structure is not None and m in structure else math.inf
        late = f > deadline + 1e-9  # on average: its duration is uncertain
        stroke = f'stroke="{_DEADLINE}" stroke-width="2.5"' if late else f'stroke="{darker(fill)}"'
        out.append(f'<rect class="taems-bar" x="{x0}" y="{y}" width="{w}" height="{_BAR}" rx="4" '
                   f'fill="{fill}" {stroke}><title>{escape(m)}: '
                   f'{fmt_number(s)} to {fmt_number(f)}</title></rect>')
        text = _fit(f"{i + 1}. {m}", w, str(i + 1))
        if text:
            out.append(f'<text class="taems-bar-label" x="{round(x0 + w / 2, 2)}" y="{y + _BAR / 2 + 4}" '
                       f'text-anchor="middle">{escape(text)}</text>')
        ky = key_top + _KEY_LINE * (i + 1)
        who = a if a is not None else "no agent"
        note = f", expected after its deadline {fmt_number(deadline)}" if late else ""
        colour = f' fill="{_DEADLINE}"' if late else ""
        out.append(f'<text class="taems-key" x="{_LEFT}" y="{ky}"{colour}>{i + 1}. {escape(m)} ({escape(who)}): '
                   f'{fmt_number(s)} to {fmt_number(f)}{note}</text>')
    if not methods:
        out.append(f'<text class="taems-key" x="{_LEFT}" y="{key_top + _KEY_LINE}">'
                   "empty schedule: nothing to run</text>")
    else:
        out.append(f'<text class="taems-key-title" x="{_LEFT}" y="{key_top}" font-weight="bold">'
                   "order, method (agent): start to finish</text>")
    out.append("</svg>")
    return "\n".join(out) + "\n"
