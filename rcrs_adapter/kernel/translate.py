"""Translation between the kernel's world (entities, ChangeSets, AK commands) and
the agent API of :mod:`rcrs_adapter.sim.api` (StaticMap, Observation, commands),
so an agent gets the same kinds of values in both worlds.

Kernel -> agent:

* :func:`static_map_from_entities`: KAConnectOK's entities and config become the
  :class:`~rcrs_adapter.sim.api.StaticMap` (areas by ascending id, the platoon
  agents with their start ``(area, x, y)``, the config exactly as the kernel sent it);
* :class:`Perceiver`: one per agent; it merges each KASense ChangeSet into what
  the agent was told so far (a ChangeSet holds only changed properties) and
  builds the :class:`~rcrs_adapter.sim.api.Observation`: ``me`` (exact),
  ``changes`` (road, blockade, building and human views of the entities in this
  ChangeSet), ``deleted`` (blockades deleted, or gone from a road seen now, as
  the bundled simulator reports them), ``heard`` (the AKSpeak of Hearing) and
  ``subscribed`` (the agent's channels, by the kernel's comms rules).

Agent -> kernel: :func:`to_kernel_command` stamps a command with the agent's id
and the cycle; coordinates become whole millimetres, as on the wire.

The other way round, for kernels built on the bundled simulator (and the tests):
:func:`entities_from_static_map`, :func:`change_set_from_observation` and
:func:`from_kernel_command`.

>>> from rcrs_adapter.sim.api import Move, Rest
>>> to_kernel_command(Move((5, 6), 1200.4, 80.6), agent_id=9, time=4)
AKMove(agent_id=9, time=4, path=(5, 6), x=1200, y=81)
>>> from_kernel_command(to_kernel_command(Rest(), agent_id=9, time=4))
Rest()
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from typing import Any

from rcrs_adapter.kernel import messages as m
from rcrs_adapter.kernel.urns import AREA_ENTITIES, ENTITY_KINDS, HUMAN_ENTITIES, Entity, Property
from rcrs_adapter.sim.api import (
    BlockadeView,
    BuildingView,
    Clear,
    ClearArea,
    Command,
    EntityId,
    EntityView,
    Heard,
    HumanView,
    Load,
    Move,
    Observation,
    Rescue,
    Rest,
    RoadView,
    Speak,
    StaticArea,
    StaticEdge,
    StaticMap,
    Subscribe,
    Unload,
)
from rcrs_adapter.sim.comms import CommsConfig, apply_subscriptions

__all__ = [
    "KIND_ENTITIES",
    "static_map_from_entities",
    "Perceiver",
    "to_kernel_command",
    "from_kernel_command",
    "entities_from_static_map",
    "change_set_from_observation",
]

#: The agent API's kinds -> entity types (the inverse of urns.ENTITY_KINDS).
KIND_ENTITIES: dict[str, Entity] = {kind: urn for urn, kind in ENTITY_KINDS.items()}
_ROAD_TYPES = frozenset({Entity.ROAD, Entity.HYDRANT})
P = Property


def _int(props: Mapping[int, Any], key: int, default: int) -> int:
    value = props.get(key)
    return default if value is None else int(value)


def _centroid(edges: tuple[StaticEdge, ...]) -> tuple[float, float]:
    """Polygon centroid of an outline (for an area whose x, y were not sent)."""
    points = [e.start for e in edges]
    if not points:
        return 0.0, 0.0
    twice_area = cx = cy = 0.0
    for (x0, y0), (x1, y1) in zip(points, points[1:] + points[:1]):
        cross = x0 * y1 - x1 * y0
        twice_area += cross
        cx += (x0 + x1) * cross
        cy += (y0 + y1) * cross
    if abs(twice_area) < 1e-9:
        return sum(p[0] for p in points) / len(points), sum(p[1] for p in points) / len(points)
    return cx / (3.0 * twice_area), cy / (3.0 * twice_area)


def _static_area(entity: m.EntityData) -> StaticArea:
    props = entity.properties
    sent_edges: Any = props.get(P.EDGES) or ()
    edges = tuple(
        StaticEdge((float(e.start_x), float(e.start_y)), (float(e.end_x), float(e.end_y)),
                   e.neighbour if e.neighbour else None)
        for e in sent_edges
    )
    neighbours = tuple(dict.fromkeys(e.neighbour for e in edges if e.neighbour is not None))
    if props.get(P.X) is not None and props.get(P.Y) is not None:
        x, y = float(props[P.X]), float(props[P.Y])  # type: ignore[arg-type]
    else:
        x, y = _centroid(edges)
    return StaticArea(
        id=entity.id,
        kind=ENTITY_KINDS[Entity(entity.urn)],
        x=x,
        y=y,
        edges=edges,
        neighbours=neighbours,
        floors=_int(props, P.FLOORS, 1),
        building_code=_int(props, P.BUILDING_CODE, 0),
        bed_capacity=_int(props, P.BED_CAPACITY, 0),
    )


def static_map_from_entities(entities: Iterable[m.EntityData], config: Mapping[str, str]) -> StaticMap:
    """What an agent knows at connect time, from KAConnectOK: the areas (ascending
    id), the platoon agents (id -> kind) with their start position, x and y (as RCRS's
    ``StandardAgentRegistrar`` sends them; an agent sent without a position is left
    out of ``agent_positions``) and the config as sent. Entities of other types (the
    World, blockades, civilians) are left out, as in the simulator."""
    areas: dict[EntityId, StaticArea] = {}
    agents: dict[EntityId, str] = {}
    placed: dict[EntityId, Mapping[int, Any]] = {}
    for entity in sorted(entities, key=lambda e: e.id):
        if entity.urn in AREA_ENTITIES:
            areas[entity.id] = _static_area(entity)
        elif entity.urn in HUMAN_ENTITIES and entity.urn != Entity.CIVILIAN:
            agents[entity.id] = ENTITY_KINDS[Entity(entity.urn)]
            if entity.properties.get(P.POSITION) is not None:
                placed[entity.id] = entity.properties
    return StaticMap(areas=areas, agents=agents, config=dict(config),
                     agent_positions={a: _start_position(props, areas) for a, props in placed.items()})


def _start_position(props: Mapping[int, Any], areas: Mapping[EntityId, StaticArea]) -> tuple[EntityId, float, float]:
    """An agent's ``(area, x, y)`` at connect time; a point not sent is its area's."""
    area = int(props[P.POSITION])
    if props.get(P.X) is not None and props.get(P.Y) is not None:
        return area, float(props[P.X]), float(props[P.Y])
    known = areas.get(area)
    return (area, known.x, known.y) if known is not None else (area, 0.0, 0.0)


class Perceiver:
    """Builds one agent's observations from its KASense messages.

    Parameters
    ----------
    agent_id
        The entity the kernel granted.
    entities
        KAConnectOK's entities: the humans among them seed the memory (so ``me``
        is known before the first ChangeSet names it).
    config
        The agent config (comms keys decide what a subscription may hold).
    """

    def __init__(self, agent_id: EntityId, entities: Iterable[m.EntityData], config: Mapping[str, str]) -> None:
        self.agent_id = agent_id
        self._memory: dict[EntityId, tuple[int, dict[int, Any]]] = {
            e.id: (e.urn, dict(e.properties)) for e in entities if e.urn in HUMAN_ENTITIES
        }
        if agent_id not in self._memory:
            raise ValueError(f"agent {agent_id} is not among the entities the kernel sent")
        self._comms = CommsConfig.from_config(config)
        self._subscriptions: dict[EntityId, tuple[int, ...]] = {}
        self._known_blockades: dict[EntityId, set[EntityId]] = {}

    @property
    def kind(self) -> str:
        return ENTITY_KINDS[Entity(self._memory[self.agent_id][0])]

    @property
    def subscribed(self) -> tuple[int, ...]:
        return self._subscriptions.get(self.agent_id, ())

    def sent(self, commands: Iterable[Command]) -> None:
        """Record what the agent sent this cycle (subscriptions take effect as the
        kernel's comms model applies them)."""
        requests = [(self.agent_id, c) for c in commands if isinstance(c, Subscribe)]
        if requests:
            apply_subscriptions(self._comms, self._subscriptions, requests)

    def observe(self, sense: m.KASense) -> Observation:
        memory = self._memory
        changed: list[EntityId] = []
        for change in sense.updates.changes:
            urn, props = memory.setdefault(change.id, (change.urn, {}))
            if change.urn and change.urn != urn:  # an entity re-described as another type
                urn, props = memory[change.id] = (change.urn, {})
            for key, value in change.properties.items():
                if value is None:
                    props.pop(key, None)
                else:
                    props[key] = value
            changed.append(change.id)
        deleted: set[EntityId] = set()
        for entity_id in sense.updates.deletes:
            urn, props = memory.pop(entity_id, (Entity.BLOCKADE, {}))
            if urn == Entity.BLOCKADE:
                deleted.add(entity_id)
                # reported now: not again when its road is next seen without it
                self._known_blockades.get(int(props.get(P.POSITION) or 0), set()).discard(entity_id)
        changes: dict[EntityId, EntityView] = {}
        for entity_id in dict.fromkeys(changed):
            if entity_id == self.agent_id or entity_id not in memory:
                continue
            view = self._view(entity_id)
            if view is None:
                continue
            changes[entity_id] = view
            if isinstance(view, RoadView):
                before = self._known_blockades.get(entity_id)
                if before:
                    deleted.update(b for b in before if b not in view.blockades)
                if view.blockades:
                    self._known_blockades[entity_id] = set(view.blockades)
                elif before is not None:
                    del self._known_blockades[entity_id]
        for entity_id in deleted:
            memory.pop(entity_id, None)
        me = self._view(self.agent_id)
        assert isinstance(me, HumanView)
        heard = tuple(Heard(h.agent_id, h.channel, h.data) for h in sense.hearing if isinstance(h, m.AKSpeak))
        return Observation(
            time=sense.time,
            agent_id=self.agent_id,
            me=me,
            changes=changes,
            deleted=tuple(sorted(deleted)),
            heard=heard,
            subscribed=self.subscribed,
        )

    def _view(self, entity_id: EntityId) -> EntityView | None:
        urn, props = self._memory[entity_id]
        if urn in HUMAN_ENTITIES:
            if props.get(P.POSITION) is None:
                return None  # a human nobody placed yet: nothing to show
            return HumanView(
                id=entity_id,
                kind=ENTITY_KINDS[Entity(urn)],
                position=int(props[P.POSITION]),
                x=float(props.get(P.X) or 0),
                y=float(props.get(P.Y) or 0),
                hp=_int(props, P.HP, 10000),
                damage=_int(props, P.DAMAGE, 0),
                buriedness=_int(props, P.BURIEDNESS, 0),
            )
        if urn == Entity.BLOCKADE:
            return BlockadeView(
                id=entity_id,
                position=_int(props, P.POSITION, 0),
                x=float(props.get(P.X) or 0),
                y=float(props.get(P.Y) or 0),
                apexes=tuple(float(v) for v in (props.get(P.APEXES) or ())),
                repair_cost=_int(props, P.REPAIR_COST, 0),
            )
        if urn in _ROAD_TYPES:
            return RoadView(entity_id, tuple(int(b) for b in (props.get(P.BLOCKADES) or ())))
        if urn in AREA_ENTITIES:
            return BuildingView(
                entity_id,
                brokenness=_int(props, P.BROKENNESS, 0),
                fieryness=_int(props, P.FIERYNESS, 0),
                temperature=float(props.get(P.TEMPERATURE) or 0),
            )
        return None


def _mm(value: float | None) -> int:
    return -1 if value is None else int(round(value))


def to_kernel_command(command: Command, *, agent_id: EntityId, time: int) -> m.AgentCommand:
    """The AK message of one of our commands; TypeError for anything else."""
    if isinstance(command, Move):
        return m.AKMove(agent_id, time, tuple(int(a) for a in command.path), _mm(command.x), _mm(command.y))
    if isinstance(command, Clear):
        return m.AKClear(agent_id, time, int(command.target))
    if isinstance(command, ClearArea):
        return m.AKClearArea(agent_id, time, _mm(command.x), _mm(command.y))
    if isinstance(command, Rescue):
        return m.AKRescue(agent_id, time, int(command.target))
    if isinstance(command, Load):
        return m.AKLoad(agent_id, time, int(command.target))
    if isinstance(command, Unload):
        return m.AKUnload(agent_id, time)
    if isinstance(command, Speak):
        return m.AKSpeak(agent_id, time, int(command.channel), bytes(command.data))
    if isinstance(command, Subscribe):
        return m.AKSubscribe(agent_id, time, tuple(int(c) for c in command.channels))
    if isinstance(command, Rest):
        return m.AKRest(agent_id, time)
    raise TypeError(f"not a command of the agent API: {command!r}")


# --- the other way round: the bundled simulator as a kernel -------------------------------------
def from_kernel_command(message: m.AgentCommand) -> Command:
    """One of our commands from an AK message (a kernel's view of what an agent sent)."""
    if isinstance(message, m.AKMove):
        x = None if message.x == -1 and message.y == -1 else float(message.x)
        y = None if x is None else float(message.y)
        return Move(tuple(message.path), x, y)
    if isinstance(message, m.AKClear):
        return Clear(message.target)
    if isinstance(message, m.AKClearArea):
        return ClearArea(float(message.x), float(message.y))
    if isinstance(message, m.AKRescue):
        return Rescue(message.target)
    if isinstance(message, m.AKLoad):
        return Load(message.target)
    if isinstance(message, m.AKUnload):
        return Unload()
    if isinstance(message, m.AKSpeak):
        return Speak(message.channel, message.data)
    if isinstance(message, m.AKSubscribe):
        return Subscribe(tuple(message.channels))
    if isinstance(message, m.AKRest):
        return Rest()
    raise TypeError(f"not an agent command: {message!r}")


def _area_entity(area: StaticArea) -> m.EntityData:
    urn = KIND_ENTITIES.get(area.kind, Entity.BUILDING)
    props: dict[int, Any] = {
        P.X: int(round(area.x)),
        P.Y: int(round(area.y)),
        P.EDGES: tuple(
            m.EdgeValue(int(round(e.start[0])), int(round(e.start[1])), int(round(e.end[0])),
                        int(round(e.end[1])), e.neighbour or 0)
            for e in area.edges
        ),
    }
    if urn in _ROAD_TYPES:
        props[P.BLOCKADES] = ()
    else:
        props[P.FLOORS] = area.floors
        props[P.BUILDING_CODE] = area.building_code
        if urn == Entity.REFUGE:
            props[P.BED_CAPACITY] = area.bed_capacity
    return m.EntityData(urn, area.id, props)


def _human_props(view: HumanView) -> dict[int, Any]:
    return {
        P.POSITION: int(view.position),
        P.X: int(round(view.x)),
        P.Y: int(round(view.y)),
        P.HP: int(view.hp),
        P.DAMAGE: int(view.damage),
        P.BURIEDNESS: int(view.buriedness),
    }


def entities_from_static_map(static_map: StaticMap, humans: Iterable[HumanView] = ()) -> tuple[m.EntityData, ...]:
    """KAConnectOK's entity list for ``static_map``: every area, then the given
    humans (a kernel sends the platoon agents with their state)."""
    out = [_area_entity(static_map.areas[a]) for a in sorted(static_map.areas)]
    for human in sorted(humans, key=lambda h: h.id):
        out.append(m.EntityData(KIND_ENTITIES[human.kind], human.id, _human_props(human)))
    return tuple(out)


def change_set_from_observation(observation: Observation) -> m.ChangeSet:
    """The ChangeSet a kernel sends for ``observation``: the observer itself, then
    every view, with the properties the view holds; ``deleted`` as deletes."""
    changes = [m.EntityData(KIND_ENTITIES[observation.me.kind], observation.agent_id,
                            _human_props(observation.me))]
    for entity_id in sorted(observation.changes):
        view = observation.changes[entity_id]
        if isinstance(view, HumanView):
            changes.append(m.EntityData(KIND_ENTITIES[view.kind], entity_id, _human_props(view)))
        elif isinstance(view, BlockadeView):
            changes.append(m.EntityData(Entity.BLOCKADE, entity_id, {
                P.POSITION: int(view.position),
                P.X: int(round(view.x)),
                P.Y: int(round(view.y)),
                P.APEXES: tuple(int(round(v)) for v in view.apexes),
                P.REPAIR_COST: int(view.repair_cost),
            }))
        elif isinstance(view, RoadView):
            changes.append(m.EntityData(Entity.ROAD, entity_id, {P.BLOCKADES: tuple(view.blockades)}))
        elif isinstance(view, BuildingView):
            changes.append(m.EntityData(Entity.BUILDING, entity_id, {
                P.BROKENNESS: int(view.brokenness),
                P.FIERYNESS: int(view.fieryness),
                P.TEMPERATURE: int(round(view.temperature)),
            }))
    return m.ChangeSet(tuple(changes), tuple(observation.deleted))
