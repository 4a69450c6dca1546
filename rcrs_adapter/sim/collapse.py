"""The earthquake at t = 1: building damage, road debris, and who is hurt inside.

RCRS's collapse simulator (``collapse.CollapseSimulator``; SPEC section 4):

1. Every building (refuges and special buildings too) draws a damage class from
   its building code (``collapse.<code>.p-<class>``); a class other than "none"
   draws its brokenness from N(``collapse.<class>.mean``, ``.sd``), truncated to
   an int and clipped to 0..100.
2. A building with brokenness > 0 spreads debris to distance
   d = floors x ``collapse.floor-height`` x brokenness/100 x U(``collapse.wall-extent.min``,
   ``.max``): each wall is pushed out by d on both sides with discs of radius d
   at its ends (together: the outline buffered by d with round caps).
3. That shape is intersected with each road; every disjoint piece is a blockade
   (its outline truncated to whole millimetres, holes ignored), with repair cost
   = area in m² truncated; pieces of cost 0 are dropped. As in RCRS (whose
   collapse policy is "don't merge"), the debris of one building is not cut by
   the debris other buildings already placed, so pieces may overlap.

Burial and injury (RCRS's misc simulator) happen in the *next* cycle, when the
new brokenness reaches it: :func:`collapse` draws them now and returns them as
:class:`PendingInjury` values; the engine applies them with
:func:`apply_injuries` at t = 2, before that cycle's damage progression, so
agents first see them in the percepts of t = 3 (SPEC section 7). For each human
in a building of brokenness > 0 (brokenness class partial 1-25, half 26-50,
all 51-100): buried with p = ``misc.buriedness.<code>.<class>.rate`` (never in a
refuge), adding ``...value`` buriedness and a bury injury
(``misc.injury.bury.<code>.<class>.<severity>``); then a collapse injury. Injury
amounts are ``misc.injury.<cause>.<severity>``, times
``misc.injury.<cause>.multiplier.<kind>`` (truncated to an int) for agents.
"""

from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass

import numpy as np

from rcrs_adapter.sim.world import Area, Blockade, World, repair_cost_of

__all__ = [
    "DAMAGE_CLASSES",
    "CODE_NAMES",
    "brokenness_class",
    "PendingInjury",
    "CollapseResult",
    "collapse",
    "draw_brokenness",
    "debris_pieces",
    "draw_injuries",
    "apply_injuries",
]

#: Damage classes in RCRS's order of the cumulative draw.
DAMAGE_CLASSES = ("destroyed", "severe", "moderate", "slight")
CODE_NAMES = ("wood", "steel", "concrete")
_SEVERITIES = ("slight", "serious", "critical")
#: Segments per quarter circle for the debris discs: RCRS flattens its Bézier
#: circles to within 100 mm, which is 4 to 8 segments per quarter at these radii.
_QUAD_SEGMENTS = 8


def brokenness_class(brokenness: int) -> str:
    """The misc simulator's class of a brokenness: none, partial, half or all."""
    if brokenness <= 0:
        return "none"
    if brokenness <= 25:
        return "partial"
    if brokenness <= 50:
        return "half"
    return "all"


@dataclass(frozen=True, slots=True)
class PendingInjury:
    """What the collapse does to one human, applied at t = 2: ``buriedness`` to
    add, and damage to add to the bury and collapse parts."""

    human: int
    building: int
    buriedness: int = 0
    bury_damage: int = 0
    collapse_damage: int = 0


@dataclass(frozen=True)
class CollapseResult:
    """The collapse's outcome: every building's new brokenness, the blockades
    placed (already added to the world), and the injuries still to apply."""

    brokenness: dict[int, int]
    blockades: tuple[Blockade, ...]
    injuries: tuple[PendingInjury, ...]

    @property
    def total_repair_cost(self) -> int:
        return sum(b.repair_cost for b in self.blockades)

    @property
    def buried(self) -> tuple[int, ...]:
        """Ids of the humans the pending injuries bury."""
        return tuple(i.human for i in self.injuries if i.buriedness > 0)


def draw_brokenness(area: Area, config, rng: np.random.Generator) -> int:
    """One building's brokenness at the earthquake."""
    if area.building_code not in (0, 1, 2):
        return 0
    code = CODE_NAMES[area.building_code]
    draw = rng.random()
    cumulative = 0.0
    for degree in DAMAGE_CLASSES:
        cumulative += config.get_float(f"collapse.{code}.p-{degree}")
        if draw < cumulative:
            value = rng.normal(config.get_float(f"collapse.{degree}.mean"), config.get_float(f"collapse.{degree}.sd"))
            return min(100, max(0, int(value)))  # Java's intValue() truncates toward 0
    return 0


def debris_pieces(area: Area, distance_mm: float, roads: Iterable[Area]):
    """The debris polygons ``area`` drops on ``roads`` at spread ``distance_mm``:
    (road, polygon) pairs, one per disjoint piece, outlines truncated to whole mm."""
    from shapely.geometry import LinearRing, Polygon

    debris = LinearRing(area.points).buffer(distance_mm, quad_segs=_QUAD_SEGMENTS)
    pieces = []
    for road in roads:
        if not road.polygon.intersects(debris):
            continue
        overlap = road.polygon.intersection(debris)
        for part in _polygons(overlap):
            coords = np.trunc(np.asarray(part.exterior.coords)[:-1, :2])
            if len(coords) < 3:
                continue
            polygon = Polygon(coords)
            if not polygon.is_valid:
                polygon = part  # truncation folded a sliver; keep the exact outline
            pieces.append((road, polygon))
    return pieces


def _polygons(geometry) -> list:
    if geometry.is_empty:
        return []
    kind = geometry.geom_type
    if kind == "Polygon":
        return [geometry]
    if kind in ("MultiPolygon", "GeometryCollection"):
        return [p for g in geometry.geoms for p in _polygons(g)]
    return []  # lines and points where debris only touches a road


def collapse(world: World, rng: np.random.Generator, *, config=None) -> CollapseResult:
    """The earthquake of t = 1 on ``world``: set every building's brokenness, add
    the blockades to the world, and return them with the pending injuries.

    A run draws ``rng`` as ``random_stream(seed, "collapse")``
    (:func:`rcrs_adapter.sim.scenario.random_stream`); ``rcrs info`` does the same.
    """
    from shapely.strtree import STRtree

    config = world.config if config is None else config
    create_blockades = config.get_bool("collapse.create-road-blockages")
    floor_height_mm = config.get_float("collapse.floor-height") * 1000.0
    extent_min = config.get_float("collapse.wall-extent.min")
    extent_max = config.get_float("collapse.wall-extent.max")
    injury_rng = rng.spawn(1)[0]

    roads = [a for a in world.areas.values() if a.is_road]
    tree = STRtree([r.polygon for r in roads])
    brokenness: dict[int, int] = {}
    blockades: list[Blockade] = []
    for area in world.areas.values():
        if not area.is_building:
            continue
        damage = max(area.brokenness, draw_brokenness(area, config, rng))
        area.brokenness = damage
        brokenness[area.id] = damage
        if damage <= 0:
            continue
        extent = rng.uniform(extent_min, extent_max)
        if not create_blockades:
            continue
        distance = floor_height_mm * area.floors * (damage / 100.0) * extent
        minx, miny, maxx, maxy = area.polygon.bounds
        nearby = sorted(tree.query(_box(minx - distance, miny - distance, maxx + distance, maxy + distance)))
        for road, polygon in debris_pieces(area, distance, (roads[i] for i in nearby)):
            if repair_cost_of(polygon.area) == 0:
                continue
            blockade = Blockade(world.new_entity_id(), road.id, polygon)
            world.add_blockade(blockade)
            blockades.append(blockade)
    injuries = draw_injuries(world, config, injury_rng)
    return CollapseResult(brokenness, tuple(blockades), injuries)


def _box(minx: float, miny: float, maxx: float, maxy: float):
    from shapely.geometry import box

    return box(minx, miny, maxx, maxy)


def draw_injuries(world: World, config, rng: np.random.Generator) -> tuple[PendingInjury, ...]:
    """Burial and injury draws for every human inside a broken building, in id order."""
    injuries = []
    for human in sorted(world.humans.values(), key=lambda h: h.id):
        area = world.areas.get(human.position)
        if area is None or not area.is_building or area.brokenness <= 0:
            continue
        if area.building_code not in (0, 1, 2):
            continue
        code = CODE_NAMES[area.building_code]
        level = brokenness_class(area.brokenness)
        buriedness = bury_damage = 0
        if area.kind != "refuge" and rng.random() < config.get_float(f"misc.buriedness.{code}.{level}.rate"):
            buriedness = config.get_int(f"misc.buriedness.{code}.{level}.value")
            if buriedness:
                bury_damage = _injury(config, rng, "bury", code, level, human.kind)
        collapse_damage = _injury(config, rng, "collapse", code, level, human.kind)
        if buriedness or bury_damage or collapse_damage:
            injuries.append(PendingInjury(human.id, area.id, buriedness, bury_damage, collapse_damage))
    return tuple(injuries)


def _injury(config, rng: np.random.Generator, cause: str, code: str, level: str, kind: str) -> int:
    draw = rng.random()
    cumulative = 0.0
    for severity in _SEVERITIES:
        cumulative += config.get_float(f"misc.injury.{cause}.{code}.{level}.{severity}")
        if draw < cumulative:
            amount = config.get_int(f"misc.injury.{cause}.{severity}")
            if kind != "civilian":
                return int(amount * config.get_float(f"misc.injury.{cause}.multiplier.{kind}"))
            return amount
    return 0


def apply_injuries(world: World, injuries: Iterable[PendingInjury]) -> None:
    """Apply the collapse's burial and injuries (the engine does this at t = 2,
    before the cycle's damage progression)."""
    for injury in injuries:
        human = world.humans.get(injury.human)
        if human is None:
            continue
        human.buriedness += injury.buriedness
        human.bury_damage += injury.bury_damage
        human.collapse_damage += injury.collapse_damage
