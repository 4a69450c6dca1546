"""Grid cities in RCRS format: a generator of ``map.gml`` + ``scenario.xml`` + ``config/``.

A city of ``rows`` x ``cols`` blocks: streets on a square grid (a square road at
every crossing, a rectangular road between two crossings), and in every block
``buildings_per_block`` buildings set back from the street, each joined to the
street below or above it by a short entrance road. Every passable edge is one
GML edge shared by exactly the two faces that name each other as neighbours
(the generator derives neighbours from shared edges, so this holds by
construction), every face is a closed ring, and ids are unique across nodes,
edges and faces, as in RCRS's own maps; the output loads in the real server.

Roads per city: (rows + 1)(cols + 1) crossings + (rows + 1) cols + rows (cols + 1)
street pieces + one entrance per building. 14 x 14 blocks with 3 buildings each
give 1,233 roads and 588 buildings (RCRS's Sakae has 1,182 and 626).

>>> city = generate_city(2, 3, seed=1)
>>> len(city.roads), len(city.buildings)
(47, 18)
>>> city.gml.problems()
[]
"""

from __future__ import annotations

import math
import shutil
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path
from typing import Any

import numpy as np

from rcrs_adapter.sim.config import default_config, default_config_dir, format_value
from rcrs_adapter.sim.errors import GeneratorError
from rcrs_adapter.sim.gml import GmlDirectedEdge, GmlFace, GmlMap, write_gml
from rcrs_adapter.sim.scenario import Placements, Refuge, write_scenario_xml

__all__ = [
    "CityMap",
    "generate_city",
    "grid_for",
    "city_roads",
    "random_placements",
    "write_scenario",
    "CORNERS",
]

#: Named corners of a city (x grows east, y grows north, as in GML).
CORNERS = ("bottom-left", "bottom-right", "top-left", "top-right")


@dataclass(frozen=True)
class CityMap:
    """A generated city: its GML and where things are.

    ``streets`` are crossings and street pieces, ``entrances`` the short roads
    joining each building to its street (``entrance_of[building]``); ``roads`` is
    both. ``blocks[(col, row)]`` lists a block's buildings; ``crossings[(i, j)]``
    is the crossing of street column ``i`` and street row ``j``. Lengths in metres.
    """

    gml: GmlMap
    rows: int
    cols: int
    block_size_m: float
    road_width_m: float
    streets: tuple[int, ...]
    entrances: tuple[int, ...]
    buildings: tuple[int, ...]
    blocks: dict[tuple[int, int], tuple[int, ...]]
    crossings: dict[tuple[int, int], int]
    entrance_of: dict[int, int]
    centres: dict[int, tuple[float, float]] = field(repr=False)

    @property
    def roads(self) -> tuple[int, ...]:
        return self.streets + self.entrances

    @property
    def size_m(self) -> tuple[float, float]:
        """Width and height of the city (outer street edges included)."""
        return (self.cols * self.block_size_m + self.road_width_m, self.rows * self.block_size_m + self.road_width_m)

    def centre(self, area_id: int) -> tuple[float, float]:
        """An area's centre (metres, GML coordinates)."""
        return self.centres[area_id]

    def nearest(self, x_m: float, y_m: float, *, kind: str = "building", exclude: Sequence[int] = ()) -> int:
        """The building (or ``kind="road"``: street) whose centre is nearest (x, y);
        ties go to the smaller id."""
        pool = self.buildings if kind == "building" else self.streets
        skip = set(exclude)
        return min(
            (a for a in pool if a not in skip),
            key=lambda a: (math.hypot(self.centres[a][0] - x_m, self.centres[a][1] - y_m), a),
        )

    def corner_point(self, corner: str) -> tuple[float, float]:
        if corner not in CORNERS:
            raise GeneratorError(f"unknown corner {corner!r}; known: {', '.join(CORNERS)}")
        width, height = self.size_m
        origin = -self.road_width_m / 2
        x = origin + (width if corner.endswith("right") else 0.0)
        y = origin + (height if corner.startswith("top") else 0.0)
        return x, y

    def corner_building(self, corner: str = "bottom-right") -> int:
        """The building nearest a corner of the city (the paper's refuge is bottom-right)."""
        return self.nearest(*self.corner_point(corner))


def city_roads(rows: int, cols: int, buildings_per_block: int) -> int:
    """How many roads a city of this shape has."""
    return (rows + 1) * (cols + 1) + (rows + 1) * cols + rows * (cols + 1) + rows * cols * buildings_per_block


def grid_for(roads: int, *, buildings: int | None = None, buildings_per_block: int = 3) -> tuple[int, int, int]:
    """A square grid (rows, cols, buildings per block) whose road count is nearest
    ``roads`` (and building count nearest ``buildings`` when given).

    >>> grid_for(1200, buildings=600)
    (14, 14, 3)
    """
    if roads < 4:
        raise GeneratorError(f"--roads {roads}: a city needs at least 4 roads")
    best: tuple[float, int, int] | None = None
    per_block_options = range(1, 9) if buildings is not None else (buildings_per_block,)
    for n in range(1, 200):
        for k in per_block_options:
            error = abs(city_roads(n, n, k) - roads) / roads
            if buildings is not None:
                error += abs(n * n * k - buildings) / max(buildings, 1)
            if best is None or error < best[0]:
                best = (error, n, k)
        if city_roads(n, n, min(per_block_options)) > 2 * roads:
            break
    assert best is not None
    return best[1], best[1], best[2]


class _Builder:
    """Collects faces as rings of points (mm); shared segments become shared edges."""

    def __init__(self) -> None:
        self.node_ids: dict[tuple[int, int], int] = {}
        self.faces: list[tuple[str, list[int], int, int]] = []  # kind, ring of node indices, floors, code

    def node(self, x_mm: int, y_mm: int) -> int:
        return self.node_ids.setdefault((x_mm, y_mm), len(self.node_ids))

    def face(self, kind: str, ring_m: Sequence[tuple[float, float]], floors: int = 1, code: int = 0) -> int:
        ring = [self.node(round(x * 1000), round(y * 1000)) for x, y in ring_m]
        self.faces.append((kind, ring, floors, code))
        return len(self.faces) - 1

    def finish(self) -> tuple[GmlMap, list[int]]:
        """The GML and each face's id (in the order the faces were added)."""
        node_count = len(self.node_ids)
        nodes = {i: (x / 1000.0, y / 1000.0) for (x, y), i in self.node_ids.items()}
        segment_faces: dict[frozenset[int], list[int]] = {}
        for index, (_, ring, _, _) in enumerate(self.faces):
            for a, b in zip(ring, ring[1:] + ring[:1]):
                segment_faces.setdefault(frozenset((a, b)), []).append(index)
        edge_ids: dict[frozenset[int], int] = {}
        edges: dict[int, tuple[int, int]] = {}
        for index, (_, ring, _, _) in enumerate(self.faces):
            for a, b in zip(ring, ring[1:] + ring[:1]):
                key = frozenset((a, b))
                if key not in edge_ids:
                    edge_id = node_count + len(edge_ids)
                    edge_ids[key] = edge_id
                    edges[edge_id] = (a, b)
        first_face_id = node_count + len(edges)
        roads = [i for i, f in enumerate(self.faces) if f[0] == "road"]
        buildings = [i for i, f in enumerate(self.faces) if f[0] == "building"]
        face_ids = [0] * len(self.faces)
        for offset, index in enumerate(roads + buildings):
            face_ids[index] = first_face_id + offset
        faces: dict[str, dict[int, GmlFace]] = {"road": {}, "building": {}}
        for index in roads + buildings:
            kind, ring, floors, code = self.faces[index]
            directed = []
            for a, b in zip(ring, ring[1:] + ring[:1]):
                key = frozenset((a, b))
                sharing = segment_faces[key]
                if len(sharing) > 2:
                    raise GeneratorError(f"internal: segment {sorted(key)} shared by {len(sharing)} faces")
                others = [face_ids[i] for i in sharing if i != index]
                directed.append(
                    GmlDirectedEdge(edge_ids[key], forward=edges[edge_ids[key]] == (a, b), neighbour=others[0] if others else None)
                )
            faces[kind][face_ids[index]] = GmlFace(
                face_ids[index], kind, tuple(directed), floors=floors, building_code=code, importance=1
            )
        return GmlMap(nodes, edges, faces["building"], faces["road"]), face_ids


def generate_city(
    rows: int,
    cols: int,
    *,
    block_size_m: float = 60.0,
    road_width_m: float = 7.0,
    buildings_per_block: int = 3,
    setback_m: float = 3.0,
    gap_m: float = 2.0,
    entrance_width_m: float = 3.0,
    seed: int = 0,
) -> CityMap:
    """A grid city of ``rows`` x ``cols`` blocks (``block_size_m`` between street
    centre lines, streets ``road_width_m`` wide).

    Buildings get floors 1/2/3 with rates 2:1:1 and codes wood/steel/concrete with
    rates 75/20/5 (RCRS's GIS rates), drawn with ``seed``; the GIS step redraws them
    anyway when the config asks it to.
    """
    if rows < 1 or cols < 1:
        raise GeneratorError(f"a city needs at least one block, got {rows} x {cols}")
    if buildings_per_block < 1:
        raise GeneratorError(f"buildings per block must be at least 1, got {buildings_per_block}")
    half = road_width_m / 2
    lot = block_size_m - road_width_m - 2 * setback_m
    columns = math.ceil(buildings_per_block / 2)
    column_width = (lot - (columns - 1) * gap_m) / columns
    row_height = (lot - gap_m) / 2
    if road_width_m <= 0 or setback_m <= 0 or lot <= 0 or column_width < entrance_width_m + 1 or row_height < 1:
        raise GeneratorError(
            f"blocks of {block_size_m} m with {road_width_m} m streets, {setback_m} m setback and "
            f"{buildings_per_block} buildings leave no room for buildings with {entrance_width_m} m doors"
        )
    rng = np.random.default_rng(seed)
    xs = [i * block_size_m for i in range(cols + 1)]
    ys = [j * block_size_m for j in range(rows + 1)]
    builder = _Builder()

    # buildings and entrances first: the street pieces need the entrance points
    openings_top: dict[tuple[int, int], list[tuple[float, float]]] = {}  # street piece (i, j) -> x ranges
    openings_bottom: dict[tuple[int, int], list[tuple[float, float]]] = {}
    block_faces: dict[tuple[int, int], list[int]] = {}
    entrance_faces: dict[int, int] = {}
    for j in range(rows):
        for i in range(cols):
            x0 = xs[i] + half
            y0, y1 = ys[j] + half, ys[j + 1] - half
            lot_x0, lot_y0, lot_y1 = x0 + setback_m, y0 + setback_m, y1 - setback_m
            full_columns = 2 * columns - buildings_per_block
            faces_here = []
            for c in range(columns):
                bx0 = lot_x0 + c * (column_width + gap_m)
                bx1 = bx0 + column_width
                door0 = (bx0 + bx1) / 2 - entrance_width_m / 2
                door1 = door0 + entrance_width_m
                parts = [("bottom", lot_y0, lot_y1)] if c < full_columns else [
                    ("bottom", lot_y0, lot_y0 + row_height), ("top", lot_y1 - row_height, lot_y1)
                ]  # fmt: skip
                for side, by0, by1 in parts:
                    floors = int(rng.choice([1, 2, 3], p=[0.5, 0.25, 0.25]))
                    code = int(rng.choice([0, 1, 2], p=[0.75, 0.20, 0.05]))
                    if side == "bottom":
                        ring = [(bx0, by0), (door0, by0), (door1, by0), (bx1, by0), (bx1, by1), (bx0, by1)]
                        entrance = [(door0, y0), (door1, y0), (door1, by0), (door0, by0)]
                        openings_top.setdefault((i, j), []).append((door0, door1))
                    else:
                        ring = [(bx0, by0), (bx1, by0), (bx1, by1), (door1, by1), (door0, by1), (bx0, by1)]
                        entrance = [(door0, by1), (door1, by1), (door1, y1), (door0, y1)]
                        openings_bottom.setdefault((i, j + 1), []).append((door0, door1))
                    building = builder.face("building", ring, floors, code)
                    entrance_faces[building] = builder.face("road", entrance)
                    faces_here.append(building)
            block_faces[(i, j)] = faces_here

    crossing_faces: dict[tuple[int, int], int] = {}
    street_faces: list[int] = []
    for j in range(rows + 1):
        for i in range(cols + 1):
            x, y = xs[i], ys[j]
            crossing_faces[(i, j)] = builder.face(
                "road", [(x - half, y - half), (x + half, y - half), (x + half, y + half), (x - half, y + half)]
            )
            street_faces.append(crossing_faces[(i, j)])
    for j in range(rows + 1):
        for i in range(cols):
            xa, xb, yb, yt = xs[i] + half, xs[i + 1] - half, ys[j] - half, ys[j] + half
            bottom = [p for lo, hi in sorted(openings_bottom.get((i, j), [])) for p in ((lo, yb), (hi, yb))]
            top = [p for lo, hi in sorted(openings_top.get((i, j), []), reverse=True) for p in ((hi, yt), (lo, yt))]
            street_faces.append(builder.face("road", [(xa, yb), *bottom, (xb, yb), (xb, yt), *top, (xa, yt)]))
    for j in range(rows):
        for i in range(cols + 1):
            xl, xr, ya, yb = xs[i] - half, xs[i] + half, ys[j] + half, ys[j + 1] - half
            street_faces.append(builder.face("road", [(xl, ya), (xr, ya), (xr, yb), (xl, yb)]))

    gml, ids = builder.finish()
    problems = gml.problems()
    if problems:  # cannot happen by construction; say so loudly if it does
        raise GeneratorError(f"internal: generated map is malformed: {problems[0]}")
    centres = {}
    for face in gml.faces:
        points = gml.face_points(face)
        xs_, ys_ = zip(*points)
        centres[face.id] = ((min(xs_) + max(xs_)) / 2, (min(ys_) + max(ys_)) / 2)
    buildings = tuple(sorted(gml.buildings))
    return CityMap(
        gml=gml,
        rows=rows,
        cols=cols,
        block_size_m=block_size_m,
        road_width_m=road_width_m,
        streets=tuple(ids[f] for f in street_faces),
        entrances=tuple(ids[entrance_faces[b]] for b in sorted(entrance_faces)),
        buildings=buildings,
        blocks={key: tuple(ids[f] for f in faces) for key, faces in block_faces.items()},
        crossings={key: ids[f] for key, f in crossing_faces.items()},
        entrance_of={ids[b]: ids[e] for b, e in entrance_faces.items()},
        centres=centres,
    )


def random_placements(
    city: CityMap,
    *,
    civilians: int = 0,
    police: int = 0,
    ambulance: int = 0,
    fire: int = 0,
    refuges: int = 1,
    refuge_corner: str = "bottom-right",
    bed_capacity: int | None = None,
    seed: int = 0,
) -> Placements:
    """Refuges at the buildings nearest ``refuge_corner`` (the paper's setting:
    one, bottom right), civilians in random other buildings, agents on random
    streets, all drawn with ``seed``. Build :class:`Placements` directly for
    hand-made layouts."""
    for name, value in (("civilians", civilians), ("police", police), ("ambulance", ambulance), ("fire", fire),
                        ("refuges", refuges)):  # fmt: skip
        if value < 0:
            raise GeneratorError(f"{name} must be 0 or more, got {value}")
    if refuges > len(city.buildings):
        raise GeneratorError(f"{refuges} refuges asked for, the city has {len(city.buildings)} buildings")
    rng = np.random.default_rng(seed)
    refuge_ids: list[int] = []
    for _ in range(refuges):
        refuge_ids.append(city.nearest(*city.corner_point(refuge_corner), exclude=refuge_ids))
    homes = [b for b in city.buildings if b not in refuge_ids] or list(city.buildings)

    def pick(pool: Sequence[int], count: int) -> tuple[int, ...]:
        return tuple(int(pool[i]) for i in rng.integers(len(pool), size=count))

    return Placements(
        refuges=tuple(Refuge(r, bed_capacity) for r in refuge_ids),
        civilians=pick(homes, civilians),
        police=pick(city.streets, police),
        ambulance=pick(city.streets, ambulance),
        fire=pick(city.streets, fire),
    )


def write_scenario(
    out_dir: str | PathLike[str],
    city: CityMap | GmlMap,
    placements: Placements,
    config_overrides: Mapping[str, Any] | None = None,
    *,
    overwrite: bool = False,
) -> Path:
    """Write an RCRS scenario folder: ``map/map.gml``, ``map/scenario.xml`` and
    ``config/`` (RCRS's test-map config, with ``config_overrides`` written into
    the file that defines each key, or appended to ``kernel.cfg``). Returns the
    folder."""
    out = Path(out_dir)
    gml = city.gml if isinstance(city, CityMap) else city
    default_config().with_overrides(config_overrides or {}, where="config_overrides")  # checks the keys
    placements.check(gml.to_areas())
    if out.exists() and any(out.iterdir()) and not overwrite:
        raise GeneratorError(f"{out} exists and is not empty (pass overwrite=True / --force)")
    (out / "map").mkdir(parents=True, exist_ok=True)
    write_gml(gml, out / "map" / "map.gml")
    write_scenario_xml(placements, out / "map" / "scenario.xml")
    config_dir = out / "config"
    if config_dir.exists():
        shutil.rmtree(config_dir)
    shutil.copytree(default_config_dir(), config_dir, ignore=shutil.ignore_patterns("README*"))
    for path in config_dir.rglob("*"):
        if path.is_file():
            path.chmod(0o644)
    _write_overrides(config_dir, dict(config_overrides or {}))
    return out


def _included_files(entry: Path) -> list[Path]:
    """``entry`` and every file it includes, in reading order (each once)."""
    seen: list[Path] = []

    def visit(path: Path) -> None:
        if path in seen or not path.is_file():
            return
        seen.append(path)
        for line in path.read_text(encoding="utf-8").splitlines():
            line = line.split("#", 1)[0].strip()
            if line.startswith("!include"):
                visit((path.parent / line[len("!include") :].strip()).resolve())

    visit(entry.resolve())
    return seen


def _write_overrides(config_dir: Path, overrides: dict[str, Any]) -> None:
    """Rewrite each overridden key where the files the kernel reads define it;
    append the keys no file defines to ``kernel.cfg``."""
    if not overrides:
        return
    found: set[str] = set()
    for path in _included_files(config_dir / "kernel.cfg"):
        lines = path.read_text(encoding="utf-8").splitlines(keepends=True)
        changed = False
        for n, line in enumerate(lines):
            content = line.split("#", 1)[0]
            if "+:" in content or line.lstrip().startswith("!"):
                continue
            key = content.split(":", 1)[0].split("=", 1)[0].strip()
            if key in overrides:
                lines[n] = f"{key}: {format_value(overrides[key])}\n"
                found.add(key)
                changed = True
        if changed:
            path.write_text("".join(lines), encoding="utf-8")
    remaining = {k: v for k, v in overrides.items() if k not in found}
    if remaining:
        kernel = config_dir / "kernel.cfg"
        text = kernel.read_text(encoding="utf-8")
        text += ("" if text.endswith("\n") else "\n") + "\n# set by rcrs generate\n"
        text += "".join(f"{k}: {format_value(v)}\n" for k, v in remaining.items())
        kernel.write_text(text, encoding="utf-8")
