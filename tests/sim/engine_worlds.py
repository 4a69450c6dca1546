"""Small hand-made worlds for the engine's rule tests (not a test module)."""

from __future__ import annotations

from collections.abc import Sequence

import numpy as np
from shapely.geometry import Polygon, box

from rcrs_adapter.sim.api import (
    BlockadeView,
    Clear,
    ClearArea,
    EntityId,
    HumanView,
    Load,
    Move,
    Observation,
    Rescue,
    Rest,
    Speak,
    StaticMap,
    Subscribe,
    Unload,
)
from rcrs_adapter.sim.index import MapIndex
from rcrs_adapter.sim.world import Area, Blockade, Edge, Human, World

ROAD_WIDTH = 6000.0
ROAD_LENGTH = 20000.0


def rect_edges(x0: float, y0: float, x1: float, y1: float, *, left=None, right=None, top=None,
               bottom=None) -> tuple[Edge, ...]:
    """A rectangle's four edges (counter-clockwise), with optional neighbours."""
    return (
        Edge((x0, y0), (x1, y0), bottom),
        Edge((x1, y0), (x1, y1), right),
        Edge((x1, y1), (x0, y1), top),
        Edge((x0, y1), (x0, y0), left),
    )


def strip_world(n_roads: int = 3, *, building_over: Sequence[int] = (), refuge: bool = False,
                humans: Sequence[tuple[EntityId, str, EntityId]] = ()) -> World:
    """``n_roads`` roads of 20 m x 6 m in a row (ids 1..n, left to right, along y in
    [0, 6 m]); over each road index in ``building_over`` a 10 m x 10 m building (id
    100 + road id, its door on the road's top edge, gap 2 m above the road). The
    first building is a refuge when ``refuge``. Humans are (id, kind, area) at the
    area's centre, with rescue-agent speed 40 m per cycle (civilians 12 m)."""
    areas: dict[EntityId, Area] = {}
    for k in range(n_roads):
        road_id = k + 1
        x0, x1 = k * ROAD_LENGTH, (k + 1) * ROAD_LENGTH
        edges = list(rect_edges(x0, 0, x1, ROAD_WIDTH, left=road_id - 1 if k > 0 else None,
                                right=road_id + 1 if k < n_roads - 1 else None))
        areas[road_id] = Area(road_id, "road", tuple(edges))
    for n, road_id in enumerate(building_over):
        building_id = 100 + road_id
        x0 = (road_id - 1) * ROAD_LENGTH + 5000
        # building from y = 8 m to 18 m; a 2 m corridor road links its door to the road
        corridor_id = 200 + road_id
        areas[corridor_id] = Area(corridor_id, "road", rect_edges(x0 + 3000, ROAD_WIDTH, x0 + 7000, 8000,
                                                                  bottom=road_id, top=building_id))
        kind = "refuge" if refuge and n == 0 else "building"
        areas[building_id] = Area(building_id, kind, rect_edges(x0, 8000, x0 + 10000, 18000),
                                  bed_capacity=1 if kind == "refuge" else 0)
        # split the building's bottom edge so the door is the middle 4 m
        b = areas[building_id]
        bottom = [Edge((x0, 8000), (x0 + 3000, 8000)), Edge((x0 + 3000, 8000), (x0 + 7000, 8000), corridor_id),
                  Edge((x0 + 7000, 8000), (x0 + 10000, 8000))]
        b.edges = (*bottom, *b.edges[1:])
        b._neighbours = None
        # and the road's top edge so the corridor joins it
        road = areas[road_id]
        rx0, rx1 = (road_id - 1) * ROAD_LENGTH, road_id * ROAD_LENGTH
        top = [Edge((rx1, ROAD_WIDTH), (x0 + 7000, ROAD_WIDTH)),
               Edge((x0 + 7000, ROAD_WIDTH), (x0 + 3000, ROAD_WIDTH), corridor_id),
               Edge((x0 + 3000, ROAD_WIDTH), (rx0, ROAD_WIDTH))]
        road.edges = (road.edges[0], road.edges[1], *top, road.edges[3])
        road._neighbours = None
    world_humans = {}
    for human_id, kind, area_id in humans:
        area = areas[area_id]
        speed = 12000.0 if kind == "civilian" else 40000.0
        world_humans[human_id] = Human(human_id, kind, area_id, area.x, area.y, speed_mm_per_cycle=speed)
    return World(areas, world_humans)


def add_box(world: World, blockade_id: EntityId, road: EntityId, x0: float, y0: float, x1: float,
            y1: float) -> Blockade:
    blockade = Blockade(blockade_id, road, box(x0, y0, x1, y1))
    world.add_blockade(blockade)
    return blockade


def place(world: World, human_id: EntityId, x: float, y: float, area: EntityId | None = None) -> None:
    human = world.humans[human_id]
    human.x, human.y = x, y
    if area is not None:
        human.position = area


def index_of(world: World) -> MapIndex:
    return MapIndex(world)


def rng(seed: int = 0) -> np.random.Generator:
    return np.random.default_rng(seed)


__all__ = ["strip_world", "add_box", "place", "rect_edges", "index_of", "rng", "Polygon"]


# --- a scripted agent set that exercises every command (for engine tests) -------------


class Wanderer:
    """Walks at random, clears what it sees (police), digs (fire), loads and unloads
    (ambulance), talks on voice and radio; decisions from its own seeded generator."""

    def __init__(self, agent_id, kind, static_map: StaticMap, seed: int) -> None:
        self.id, self.kind, self.map = agent_id, kind, static_map
        self.rng = np.random.default_rng(seed)

    def act(self, obs: Observation):
        commands: list = []
        if obs.time == 3:
            commands.append(Subscribe((1 + int(self.rng.integers(3)),)))
        if self.rng.random() < 0.3:
            commands.append(Speak(int(self.rng.integers(4)), bytes(self.rng.integers(0, 255, 20, dtype=np.uint8))))
        me = obs.me
        blockades = [v for v in obs.changes.values() if isinstance(v, BlockadeView)]
        humans = [v for v in obs.changes.values() if isinstance(v, HumanView) and v.position == me.position]
        if self.kind == "police" and blockades and self.rng.random() < 0.6:
            near = min(blockades, key=lambda b: (b.x - me.x) ** 2 + (b.y - me.y) ** 2)
            if self.rng.random() < 0.5:
                commands.append(Clear(near.id))
            else:
                commands.append(ClearArea(near.x, near.y))
            return commands
        if self.kind == "fire":
            buried = [h for h in humans if h.buriedness > 0]
            if buried:
                return commands + [Rescue(buried[0].id)]
        if self.kind == "ambulance":
            if self.rng.random() < 0.2:
                return commands + [Unload()]
            free = [h for h in humans if h.kind == "civilian" and h.buriedness == 0]
            if free:
                return commands + [Load(free[0].id)]
        area = self.map.areas.get(me.position)
        if area is None or not area.neighbours:
            return commands + [Rest()]
        path = [me.position]
        for _ in range(3):
            options = self.map.areas[path[-1]].neighbours
            path.append(int(options[int(self.rng.integers(len(options)))]))
        return commands + [Move(tuple(path))]


def wanderer_factory(agent_id, kind, static_map, seed):
    return Wanderer(agent_id, kind, static_map, seed)
