"""The simulator's mutable world state: areas, humans and blockades.

Contract (kept stable; the engine and the physics modules rely on it):

* Units are RCRS's: coordinates and lengths in millimetres (the map's minimum x/y
  is the origin, as the RCRS GIS makes it), repair cost in m² (an ``int``), HP
  0..10000, time in cycles.
* :class:`World` is the one mutable value a run steps. Its dicts are keyed by
  entity id; ``areas`` holds roads and buildings (refuges and other special
  buildings included, told apart by :attr:`Area.kind`), ``humans`` civilians and
  platoon agents, ``blockades`` the debris now on the roads. A blockade's id is
  also in its road's :attr:`Area.blockades`; :meth:`World.add_blockade` and
  :meth:`World.remove_blockade` keep the two in step.
* Geometry that never changes (an area's polygon) is computed once and cached;
  a blockade's polygon changes only through :meth:`Blockade.set_polygon`, which
  refreshes its centroid, apexes and repair cost.
* Nothing here draws random numbers: the GIS step and the collapse take a
  ``numpy.random.Generator`` (see :mod:`rcrs_adapter.sim.scenario` and
  :mod:`rcrs_adapter.sim.collapse`).

Building codes are RCRS's: 0 wood, 1 steel, 2 concrete.
"""

from __future__ import annotations

import math
from collections.abc import Iterator, Mapping
from dataclasses import dataclass, field
from typing import TYPE_CHECKING, Any

from rcrs_adapter.sim.api import EntityId, Point, StaticArea, StaticEdge, StaticMap

if TYPE_CHECKING:  # shapely is imported lazily: `import rcrs_adapter.sim` stays light
    from shapely.geometry import Polygon

__all__ = [
    "WOOD",
    "STEEL",
    "CONCRETE",
    "BUILDING_CODES",
    "AREA_KINDS",
    "ROAD_KINDS",
    "MAX_HP",
    "Edge",
    "Area",
    "Blockade",
    "Human",
    "World",
    "repair_cost_of",
]

WOOD, STEEL, CONCRETE = 0, 1, 2
#: RCRS's building codes, by name.
BUILDING_CODES = {"wood": WOOD, "steel": STEEL, "concrete": CONCRETE}
#: Area kinds: a road, a plain building, and the special buildings of scenario.xml.
AREA_KINDS = (
    "road",
    "building",
    "refuge",
    "fire_station",
    "ambulance_centre",
    "police_office",
    "gas_station",
    "hydrant",
)
#: Kinds that are roads (RCRS's Hydrant is a Road); every other kind is a building.
ROAD_KINDS = frozenset({"road", "hydrant"})
MAX_HP = 10000


def repair_cost_of(polygon_area_mm2: float) -> int:
    """RCRS's repair cost of a blockade of the given area: m², truncated."""
    return int(polygon_area_mm2 * 1e-6)


@dataclass(slots=True, frozen=True)
class Edge:
    """One side of an area's outline, from ``start`` to ``end`` (mm). ``neighbour``
    is the area on the other side when the edge is passable (RCRS's ``rcr:neighbour``)."""

    start: Point
    end: Point
    neighbour: EntityId | None = None

    @property
    def passable(self) -> bool:
        return self.neighbour is not None

    @property
    def midpoint(self) -> Point:
        return ((self.start[0] + self.end[0]) / 2.0, (self.start[1] + self.end[1]) / 2.0)

    @property
    def length(self) -> float:
        return math.hypot(self.end[0] - self.start[0], self.end[1] - self.start[1])


@dataclass(slots=True, eq=False)
class Area:
    """A road or a building (refuges and other special buildings included).

    ``x``, ``y`` is the polygon's centroid (RCRS puts an area's x/y there; left
    out, it is computed from the edges). The
    building fields (``floors``, ``building_code``, ``brokenness``, ``importance``)
    are meaningful for buildings only; the refuge fields (``bed_capacity``,
    ``refill_capacity``, ``occupied_beds``, ``waiting_list``) for refuges only;
    ``blockades`` for roads only. ``ground_area_m2`` is RCRS's groundArea.
    """

    id: EntityId
    kind: str
    edges: tuple[Edge, ...]
    x: float = math.nan
    y: float = math.nan
    floors: int = 1
    building_code: int = WOOD
    importance: int = 1
    ground_area_m2: int = 0
    brokenness: int = 0
    bed_capacity: int = 0
    refill_capacity: int = 0
    #: ids of the humans on a bed (refuges): healing, damage falling.
    occupied_beds: list[EntityId] = field(default_factory=list)
    #: ids of the humans waiting for a bed (refuges), in arrival order.
    waiting_list: list[EntityId] = field(default_factory=list)
    #: ids of the blockades on this road.
    blockades: list[EntityId] = field(default_factory=list)
    _polygon: Any = field(default=None, repr=False)
    _neighbours: tuple[EntityId, ...] | None = field(default=None, repr=False)

    def __post_init__(self) -> None:
        if math.isnan(self.x) or math.isnan(self.y):
            centroid = self.polygon.centroid
            self.x, self.y = float(centroid.x), float(centroid.y)

    @property
    def is_road(self) -> bool:
        return self.kind in ROAD_KINDS

    @property
    def is_building(self) -> bool:
        """True for every non-road area (refuges and special buildings included)."""
        return self.kind not in ROAD_KINDS

    @property
    def is_refuge(self) -> bool:
        return self.kind == "refuge"

    @property
    def neighbours(self) -> tuple[EntityId, ...]:
        """The areas across the passable edges, in edge order, without repeats."""
        if self._neighbours is None:
            seen: dict[EntityId, None] = {}
            for edge in self.edges:
                if edge.neighbour is not None:
                    seen.setdefault(edge.neighbour, None)
            self._neighbours = tuple(seen)
        return self._neighbours

    @property
    def apexes(self) -> tuple[float, ...]:
        """The outline as RCRS's flat list x0, y0, x1, y1, ... (edge start points)."""
        return tuple(c for edge in self.edges for c in edge.start)

    @property
    def points(self) -> list[Point]:
        return [edge.start for edge in self.edges]

    @property
    def polygon(self) -> Polygon:
        """The area's outline as a shapely polygon (computed once)."""
        if self._polygon is None:
            from shapely.geometry import Polygon

            polygon = Polygon(self.points)
            if not polygon.is_valid:
                polygon = polygon.buffer(0)
            self._polygon = polygon
        return self._polygon

    def edge_to(self, neighbour: EntityId) -> Edge | None:
        """The first passable edge shared with ``neighbour``, or None."""
        for edge in self.edges:
            if edge.neighbour == neighbour:
                return edge
        return None

    def to_static(self) -> StaticArea:
        return StaticArea(
            id=self.id,
            kind=self.kind,
            x=self.x,
            y=self.y,
            edges=tuple(StaticEdge(e.start, e.end, e.neighbour) for e in self.edges),
            neighbours=self.neighbours,
            floors=self.floors,
            building_code=self.building_code,
            bed_capacity=self.bed_capacity,
        )


@dataclass(slots=True, eq=False)
class Blockade:
    """Debris on a road: a shapely polygon (mm) with RCRS's derived properties.

    ``repair_cost`` is in m²; the clear simulator lowers it by the repair rate and
    shrinks the polygon (:meth:`set_polygon` with ``repair_cost`` given keeps the
    lowered cost instead of recomputing it from the area).
    """

    id: EntityId
    road: EntityId
    polygon: Polygon
    repair_cost: int = 0
    x: float = 0.0
    y: float = 0.0
    apexes: tuple[float, ...] = ()

    def __post_init__(self) -> None:
        self.set_polygon(self.polygon, repair_cost=self.repair_cost or None)

    @property
    def position(self) -> EntityId:
        """RCRS's name for the road the blockade lies on."""
        return self.road

    def set_polygon(self, polygon: Polygon, *, repair_cost: int | None = None) -> None:
        """Replace the outline; centroid and apexes follow, and the repair cost too
        unless given."""
        self.polygon = polygon
        centroid = polygon.centroid
        self.x, self.y = float(centroid.x), float(centroid.y)
        coords = list(polygon.exterior.coords)[:-1]
        self.apexes = tuple(float(c) for point in coords for c in point[:2])
        self.repair_cost = repair_cost_of(polygon.area) if repair_cost is None else int(repair_cost)


@dataclass(slots=True, eq=False)
class Human:
    """A civilian or a platoon agent.

    ``position`` is an area id, or the carrying ambulance's id while carried (then
    ``carried_by`` is that id too, and ``x``, ``y`` are the ambulance's). Damage is
    kept per cause as floats (RCRS's misc simulator); :attr:`damage` is the rounded
    total that perception reports and HP loses each cycle.
    """

    id: EntityId
    kind: str  # one of rcrs_adapter.sim.api.HUMAN_KINDS
    position: EntityId
    x: float
    y: float
    hp: int = MAX_HP
    stamina: int = MAX_HP
    collapse_damage: float = 0.0
    bury_damage: float = 0.0
    fire_damage: float = 0.0
    buriedness: int = 0
    #: the most this human can move in one cycle (mm); drawn per human by the engine.
    speed_mm_per_cycle: float = 0.0
    direction: int = 0
    travel_distance: int = 0
    #: the points passed during the last cycle (flat x0, y0, x1, y1, ...).
    position_history: tuple[float, ...] = ()
    carried_by: EntityId | None = None
    carrying: EntityId | None = None

    @property
    def alive(self) -> bool:
        return self.hp > 0

    @property
    def is_civilian(self) -> bool:
        return self.kind == "civilian"

    @property
    def is_platoon(self) -> bool:
        return self.kind != "civilian"

    @property
    def damage(self) -> int:
        return int(round(self.collapse_damage + self.bury_damage + self.fire_damage))

    @property
    def point(self) -> Point:
        return (self.x, self.y)


@dataclass(slots=True, eq=False)
class World:
    """Everything a run steps: the map's areas, the humans, the blockades, the
    configuration (a :class:`rcrs_adapter.sim.config.Config`), the current cycle
    and the next free entity id (for blockades the collapse and AKClearArea create)."""

    areas: dict[EntityId, Area]
    humans: dict[EntityId, Human]
    blockades: dict[EntityId, Blockade] = field(default_factory=dict)
    config: Any = None
    time: int = 0
    next_entity_id: int = 1
    #: the map's bounding box (mm): min x, min y, max x, max y.
    bounds: tuple[float, float, float, float] = (0.0, 0.0, 0.0, 0.0)

    def __post_init__(self) -> None:
        used = max([*self.areas, *self.humans, *self.blockades], default=0)
        self.next_entity_id = max(self.next_entity_id, used + 1)
        if self.bounds == (0.0, 0.0, 0.0, 0.0) and self.areas:
            xs = [p[0] for a in self.areas.values() for p in a.points]
            ys = [p[1] for a in self.areas.values() for p in a.points]
            self.bounds = (min(xs), min(ys), max(xs), max(ys))

    # --- selections -----------------------------------------------------------------
    def roads(self) -> Iterator[Area]:
        """Every road (hydrants included)."""
        return (a for a in self.areas.values() if a.kind in ROAD_KINDS)

    def buildings(self) -> Iterator[Area]:
        """Every non-road area: plain buildings, refuges and special buildings."""
        return (a for a in self.areas.values() if a.kind not in ROAD_KINDS)

    def refuges(self) -> Iterator[Area]:
        return (a for a in self.areas.values() if a.kind == "refuge")

    def civilians(self) -> Iterator[Human]:
        return (h for h in self.humans.values() if h.kind == "civilian")

    def agents(self) -> Iterator[Human]:
        """The platoon agents (police, ambulance, fire)."""
        return (h for h in self.humans.values() if h.kind != "civilian")

    def humans_in(self, area_id: EntityId) -> list[Human]:
        return [h for h in self.humans.values() if h.position == area_id]

    # --- mutation ---------------------------------------------------------------------
    def new_entity_id(self) -> EntityId:
        entity_id = self.next_entity_id
        self.next_entity_id += 1
        return entity_id

    def add_blockade(self, blockade: Blockade) -> None:
        self.blockades[blockade.id] = blockade
        self.areas[blockade.road].blockades.append(blockade.id)
        self.next_entity_id = max(self.next_entity_id, blockade.id + 1)

    def remove_blockade(self, blockade_id: EntityId) -> Blockade:
        blockade = self.blockades.pop(blockade_id)
        self.areas[blockade.road].blockades.remove(blockade_id)
        return blockade

    # --- views ------------------------------------------------------------------------
    def total_repair_cost(self) -> int:
        return sum(b.repair_cost for b in self.blockades.values())

    def static_map(self, config: Mapping[str, str] | None = None) -> StaticMap:
        """What agents know at connect time: every area's geometry, the platoon
        agents with their positions (area, x, y), and the configuration (``config``
        if given, else the world's as strings)."""
        if config is None:
            config = dict(self.config.as_strings()) if self.config is not None else {}
        platoon = sorted((h for h in self.humans.values() if h.kind != "civilian"), key=lambda h: h.id)
        return StaticMap(
            areas={a.id: a.to_static() for a in self.areas.values()},
            agents={h.id: h.kind for h in platoon},
            config=config,
            agent_positions={h.id: (h.position, float(h.x), float(h.y)) for h in platoon},
        )
