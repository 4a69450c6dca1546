"""``rcrs replay``: one self-contained HTML file that plays a run log.

The file holds the viewer's script and style inline (``replay.js`` and
``replay.html``, package data) and the run as JSON (the
map once; per cycle only the humans that changed and the blockade diff), so it
opens from disk with no network and no server. The viewer draws on canvases: the
static map (roads, buildings, refuges) is rendered once per zoom into an
off-screen layer, each frame draws that image, the blockades, the humans, voice
messages as circles of their range, and each police force's target and planned
path. Clicking a human shows its state and, for modeled police forces, that
cycle's candidates with their Q/D/C, the rated schedules and the chosen one with
its goodness. ``window.replay`` exposes the state for tests (see
``docs/viewer.md``).
"""

from __future__ import annotations

import json
from importlib import resources
from os import PathLike
from pathlib import Path
from typing import Any

from rcrs_adapter.viz.scene import RunRecord, check_log_matches, collapsed_world

__all__ = ["replay_data", "replay_html", "write_replay"]

_HUMAN_FIELDS = ("position", "x", "y", "hp", "damage", "buriedness")


def _mm(value: float) -> int:
    return int(round(float(value)))


def _flat_mm(points) -> list[int]:  # noqa: ANN001
    return [_mm(c) for point in points for c in point]


def _voice_ranges(config: Any) -> dict[str, float]:
    from rcrs_adapter.sim.comms import CommsConfig

    comms = CommsConfig.from_config(config)
    return {str(c.number): float(c.range_mm) for c in comms.channels if c.kind == "voice"}


def _command(command: dict[str, Any]) -> dict[str, Any]:
    if command.get("type") == "Speak":  # the bytes say nothing on screen; their size does
        import base64

        size = len(base64.b64decode(command.get("data", "") or ""))
        return {"type": "Speak", "channel": command.get("channel"), "bytes": size}
    return command


def replay_data(scenario: Any, log: RunRecord) -> dict[str, Any]:
    """The JSON the viewer plays: map, humans, and one compact frame per cycle.

    ``frames[t - 1]["h"]`` lists ``[index, position, x, y, hp, damage,
    buriedness]`` for the humans whose row changed in cycle ``t`` (index into
    ``humans.ids``); ``frames[t - 1]["b"]`` is the blockade diff with outlines
    in whole millimetres.
    """
    world, _ = collapsed_world(scenario, log.seed)
    check_log_matches(world, log)
    areas = sorted(world.areas.values(), key=lambda a: a.id)
    area_kinds = sorted({a.kind for a in areas})
    kinds = log.kinds()
    human_ids = sorted(kinds)
    index = {h: i for i, h in enumerate(human_ids)}
    start = {int(r[0]): [int(r[2]), _mm(r[3]), _mm(r[4]), 10000, 0, 0] for r in log.header.get("humans", [])}
    previous = dict(start)
    frames = []
    for record in log.cycles:
        changed = []
        for row in record.get("humans", []):
            hid = int(row[0])
            now = [int(row[1]), _mm(row[2]), _mm(row[3]), int(row[4]), int(row[5]), int(row[6])]
            if previous.get(hid) != now:
                changed.append([index[hid], *now])
                previous[hid] = now
        diff = record.get("blockades", {})
        frame: dict[str, Any] = {
            "t": int(record["t"]),
            "h": changed,
            "b": {
                "c": [[int(b[0]), int(b[1]), int(b[2]), [_mm(v) for v in b[3]]]
                      for b in (*diff.get("created", ()), *diff.get("changed", ()))],
                "d": [int(b) for b in diff.get("deleted", ())],
            },
            "cmd": {agent: [_command(c) for c in cmds] for agent, cmds in record.get("commands", {}).items()
                    if kinds.get(int(agent)) != "civilian"},
            "msg": [[m["sender"], m["channel"], m["bytes"], m["outcome"], len(m.get("receivers", ()))]
                    for m in record.get("messages", [])],
            "score": record.get("score_paper"),
            "rsl21": record.get("score_rsl21"),
            "alive": record.get("civilians_alive"),
            "ms": list(record.get("milestones", [])),
        }
        if record.get("rejected"):
            frame["rej"] = [[r[0], r[1].get("type"), r[2]] for r in record["rejected"]
                            if kinds.get(int(r[0])) != "civilian"]
        if record.get("traces"):
            frame["tr"] = record["traces"]
        frames.append(frame)
    return {
        "meta": {
            "scenario": str(log.header.get("scenario", scenario.name)),
            "seed": log.seed,
            "cycles": log.last_cycle,
            "timesteps": log.header.get("timesteps"),
            "bounds": [_mm(v) for v in world.bounds],
            "voiceRangeMm": _voice_ranges(scenario.config),
            "result": dict(log.result) if log.result else None,
        },
        "areaKinds": area_kinds,
        "areas": {
            "ids": [a.id for a in areas],
            "kind": [area_kinds.index(a.kind) for a in areas],
            "x": [_mm(a.x) for a in areas],
            "y": [_mm(a.y) for a in areas],
            "collapsed": [1 if a.is_building and a.brokenness > 0 else 0 for a in areas],
            "poly": [_flat_mm(a.points) for a in areas],
        },
        "humans": {"ids": human_ids, "kind": [kinds[h] for h in human_ids],
                   "start": [start[h] for h in human_ids]},
        "frames": frames,
    }


def _asset(name: str) -> str:
    return resources.files("rcrs_adapter.viz").joinpath(name).read_text(encoding="utf-8")


def replay_html(data: dict[str, Any]) -> str:
    """The viewer page for ``data`` (from :func:`replay_data`), one string.

    >>> page = replay_html({"meta": {"scenario": "x</script>"}})
    >>> page.startswith("<!DOCTYPE html>"), "x</script>" in page, "x<\\\\/script>" in page
    (True, False, True)
    """
    payload = json.dumps(data, separators=(",", ":"), sort_keys=True, allow_nan=False)
    # inside <script> only "</" can end the element early; "<\/" is the same JSON string
    payload = payload.replace("</", "<\\/")
    title = str(data.get("meta", {}).get("scenario", "run")).replace("&", "&amp;").replace("<", "&lt;")
    page = _asset("replay.html")
    # each placeholder once, left to right, so no inserted text is searched again
    out = []
    for marker, value in (("__TITLE__", title), ("__DATA__", payload), ("/*__JS__*/", _asset("replay.js"))):
        before, found, page = page.partition(marker)
        if not found:
            raise RuntimeError(f"replay.html lacks {marker}")
        out += [before, value]
    return "".join([*out, page])


def write_replay(scenario: Any, log: RunRecord, out: str | PathLike[str]) -> Path:
    """Write the replay of ``log`` (a run on ``scenario``) to ``out``."""
    out = Path(out)
    page = replay_html(replay_data(scenario, log))
    try:
        out.write_text(page, encoding="utf-8")
    except OSError as err:
        raise OSError(f"cannot write {out}: {err.strerror or err}") from None
    return out
