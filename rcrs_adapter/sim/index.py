"""Static per-map data the physics modules share, computed once per world: area
polygons in an STRtree, every area edge as numpy arrays (for perception's rays),
and the area graph's multi-source breadth-first search to the nearest refuge
(for civilians)."""

from __future__ import annotations

from collections import deque

import numpy as np
import shapely

from rcrs_adapter.sim.api import EntityId
from rcrs_adapter.sim.world import World

__all__ = ["MapIndex"]


class MapIndex:
    """Geometry of a world's areas that never changes during a run.

    Attributes
    ----------
    area_ids : numpy.ndarray
        Area ids, ascending; position k is the area's index in the other arrays.
    bounds : numpy.ndarray
        (A, 4) bounding boxes.
    seg_a, seg_b : numpy.ndarray
        (S, 2) start and end points of every edge of every area.
    seg_area : numpy.ndarray
        (S,) index of the area an edge belongs to.
    seg_blocks_sight : numpy.ndarray
        (S,) True for an impassable building edge (a wall: it blocks rays).
    """

    def __init__(self, world: World) -> None:
        ids = sorted(world.areas)
        self.area_ids = np.array(ids, dtype=np.int64)
        self.index_of = {area_id: k for k, area_id in enumerate(ids)}
        self.polygons = np.array([world.areas[i].polygon for i in ids], dtype=object)
        self.tree = shapely.STRtree(self.polygons)
        self.bounds = shapely.bounds(self.polygons) if ids else np.zeros((0, 4))
        self.is_road = np.array([world.areas[i].is_road for i in ids], dtype=bool)
        starts, ends, owner, blocks = [], [], [], []
        for k, area_id in enumerate(ids):
            area = world.areas[area_id]
            for edge in area.edges:
                starts.append(edge.start)
                ends.append(edge.end)
                owner.append(k)
                blocks.append(area.is_building and edge.neighbour is None)
        self.seg_a = np.array(starts, dtype=float).reshape(-1, 2)
        self.seg_b = np.array(ends, dtype=float).reshape(-1, 2)
        self.seg_area = np.array(owner, dtype=np.int64)
        self.seg_blocks_sight = np.array(blocks, dtype=bool)
        lo = np.minimum(self.seg_a, self.seg_b)
        hi = np.maximum(self.seg_a, self.seg_b)
        self.seg_bounds = np.hstack([lo, hi]) if len(starts) else np.zeros((0, 4))
        self.refuge_next_hop, self.refuge_distance = _refuge_bfs(world)
        self._refuge_paths: dict[EntityId, tuple[EntityId, ...]] = {}

    def areas_touching(self, geometry: shapely.Geometry) -> list[EntityId]:
        """Ids (ascending) of the areas whose polygon intersects ``geometry``."""
        hits = self.tree.query(geometry, predicate="intersects")
        return sorted(int(self.area_ids[k]) for k in hits)

    def area_at(self, x: float, y: float) -> EntityId | None:
        """The area containing the point, or None."""
        hits = self.tree.query(shapely.Point(x, y), predicate="intersects")
        return int(self.area_ids[min(hits)]) if len(hits) else None

    def path_to_refuge(self, start: EntityId) -> tuple[EntityId, ...] | None:
        """The breadth-first path from ``start`` to the nearest refuge (ties: lowest
        id first), ``start`` included; None when no refuge is reachable."""
        if start not in self.refuge_distance:
            return None
        cached = self._refuge_paths.get(start)
        if cached is not None:
            return cached
        # walk to the refuge or to an area whose path is known, then memoise backward
        chain = [start]
        while self.refuge_distance[chain[-1]] > 0 and chain[-1] not in self._refuge_paths:
            chain.append(self.refuge_next_hop[chain[-1]])
        tail = self._refuge_paths.get(chain[-1], (chain[-1],))
        self._refuge_paths[chain[-1]] = tail
        for area_id in reversed(chain[:-1]):
            tail = (area_id, *tail)
            self._refuge_paths[area_id] = tail
        return tail


def _refuge_bfs(world: World) -> tuple[dict[EntityId, EntityId], dict[EntityId, int]]:
    distance: dict[EntityId, int] = {}
    next_hop: dict[EntityId, EntityId] = {}
    queue: deque[EntityId] = deque()
    for refuge in sorted(a.id for a in world.refuges()):
        distance[refuge] = 0
        queue.append(refuge)
    # edges are symmetric in a well-formed map; walk them from the refuges outward
    reverse: dict[EntityId, list[EntityId]] = {}
    for area_id in sorted(world.areas):
        for neighbour in world.areas[area_id].neighbours:
            reverse.setdefault(neighbour, []).append(area_id)
    while queue:
        current = queue.popleft()
        for previous in reverse.get(current, ()):
            if previous not in distance:
                distance[previous] = distance[current] + 1
                next_hop[previous] = current
                queue.append(previous)
    return next_hop, distance
