"""The modeled Fire Brigade (paper section 5.3): digs buried civilians out, then
speaks the rescued civilian so an Ambulance Team in voice range comes for it; speaks
the blockade that stops it. Acts on what it hears: a buried civilian announced by
an AT is a digging target like one it saw itself."""

from __future__ import annotations

from rcrs_adapter.modeled.base import ModeledAgent
from rcrs_adapter.modeled.protocol import CivilianMessage
from rcrs_adapter.sim.api import Command, EntityId, HumanView, Rescue

__all__ = ["FireBrigade"]


class FireBrigade(ModeledAgent):
    kind = "fire"

    def __init__(self, *args, **kwargs) -> None:  # noqa: ANN002, ANN003
        super().__init__(*args, **kwargs)
        self.target: EntityId | None = None
        #: civilians this FB dug out, announced until an AT takes them
        self.rescued: set[EntityId] = set()

    def decide(self) -> Command | None:
        self._announce_rescued()
        self._announce_buried()
        target = self._target()
        self.target = None if target is None else target.id
        if target is None:
            return self.search()
        if target.position == self.position:
            self.reset_stuck()
            return Rescue(target.id)
        return self.travel(target.position)

    def _buried(self) -> list[HumanView]:
        areas = self.static_map.areas
        return [
            c for c in self.memory.civilians()
            if c.hp > 0 and c.buriedness > 0 and c.position in areas and c.id not in self.memory.missing
            and not self.unreachable(c.position)
        ]

    def _target(self) -> HumanView | None:
        """The civilian to dig: the current one while valid; else the nearest known
        buried civilian whose way in looks open (by what the FB has seen); else the
        nearest one at all (on the way it speaks what blocks it)."""
        buried = {c.id: c for c in self._buried()}
        if self.target in buried:
            return buried[self.target]
        if not buried:
            return None
        by_area: dict[EntityId, list[HumanView]] = {}
        for c in buried.values():
            by_area.setdefault(c.position, []).append(c)
        dist = self.router.distances(self.position)
        order = sorted((a for a in by_area if a in dist), key=lambda a: (dist[a], a))
        for area in order:
            if self.route_open(area):
                return min(by_area[area], key=lambda c: c.id)
        if order:
            return min(by_area[order[0]], key=lambda c: c.id)
        return None

    def _announce_buried(self) -> None:
        """Buried civilians it sees: for the ATs (they come and wait), the other
        FBs, and the PF (quality x3 near them)."""
        changes = self.observation.changes  # type: ignore[union-attr]
        for view in self._buried():
            if view.id in changes:
                self.announce_civilian(view, priority=2, repeats=self.config.announce_repeats)

    def _announce_rescued(self) -> None:
        changes = self.observation.changes  # type: ignore[union-attr]
        watched = self.rescued | ({self.target} if self.target is not None else set())
        for cid in sorted(watched):
            view = changes.get(cid)
            if not isinstance(view, HumanView):
                continue
            if view.buriedness == 0 and view.hp > 0 and view.position in self.static_map.areas:
                self.rescued.add(cid)
                self.announce_civilian(view, priority=1, repeats=self.config.announce_repeats)
            elif cid in self.rescued:  # carried away, or dead: nothing left to ask for
                self.rescued.discard(cid)
                self.outbox.withdraw(CivilianMessage, cid)
