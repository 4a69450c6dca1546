"""RCRS ``map.gml``: reading, writing, checking, and conversion to world areas.

The format (namespace ``urn:roborescue:map:gml``) has four lists: ``gml:Node``
points in metres, ``gml:Edge`` segments between two nodes (``orientation="-"`` is
the start, ``"+"`` the end), and the ``rcr:building`` and ``rcr:road`` faces, each
a ring of ``gml:directedEdge`` references (``"+"``: the edge as written, ``"-"``:
reversed). A directed edge with ``rcr:neighbour`` is passable into that area. A
building face carries ``rcr:floors``, ``rcr:buildingcode`` and ``rcr:importance``.

:func:`read_gml` checks what the simulator relies on (references resolve, rings
close, neighbours are areas) and raises :class:`~rcrs_adapter.sim.errors.MapError`
naming the file and the element. :meth:`GmlMap.to_areas` converts to millimetres
as RCRS's GIS does: relative to the smallest node x/y, times 1000, truncated to
whole millimetres, with each area's x/y at its polygon's centroid.
"""

from __future__ import annotations

import math
import xml.etree.ElementTree as ET
from collections.abc import Iterable
from dataclasses import dataclass, field
from os import PathLike
from pathlib import Path

from rcrs_adapter.sim.errors import MapError, SimError
from rcrs_adapter.sim.world import Area, Edge

__all__ = [
    "GML_NAMESPACE",
    "GmlDirectedEdge",
    "GmlFace",
    "GmlMap",
    "read_gml",
    "parse_gml",
    "write_gml",
    "dumps_gml",
]

GML_NAMESPACE = "urn:roborescue:map:gml"
_GML = "http://www.opengis.net/gml"
_XLINK = "http://www.w3.org/1999/xlink"
_RCR = GML_NAMESPACE

_ID = f"{{{_GML}}}id"
_HREF = f"{{{_XLINK}}}href"
_NEIGHBOUR = f"{{{_RCR}}}neighbour"


@dataclass(frozen=True, slots=True)
class GmlDirectedEdge:
    """One side of a face: edge ``edge`` walked forward (as written) or backward,
    passable into ``neighbour`` when that is set."""

    edge: int
    forward: bool = True
    neighbour: int | None = None


@dataclass(frozen=True, slots=True)
class GmlFace:
    """A building or road outline. ``kind`` is ``"building"`` or ``"road"``."""

    id: int
    kind: str
    edges: tuple[GmlDirectedEdge, ...]
    floors: int = 1
    building_code: int = 0
    importance: int = 1


@dataclass(frozen=True)
class GmlMap:
    """The contents of a ``map.gml``: nodes (id -> (x, y) in metres), edges
    (id -> (start node, end node)) and faces by id, in file order."""

    nodes: dict[int, tuple[float, float]]
    edges: dict[int, tuple[int, int]]
    buildings: dict[int, GmlFace]
    roads: dict[int, GmlFace]
    source: str | None = field(default=None, compare=False)

    @property
    def faces(self) -> Iterable[GmlFace]:
        yield from self.buildings.values()
        yield from self.roads.values()

    def face(self, face_id: int) -> GmlFace:
        return self.buildings.get(face_id) or self.roads[face_id]

    def endpoints(self, directed: GmlDirectedEdge) -> tuple[int, int]:
        """The (from, to) node ids of a directed edge."""
        start, end = self.edges[directed.edge]
        return (start, end) if directed.forward else (end, start)

    def face_points(self, face: GmlFace) -> list[tuple[float, float]]:
        """The face's corners in metres, in ring order (each directed edge's start)."""
        return [self.nodes[self.endpoints(d)[0]] for d in face.edges]

    def origin(self) -> tuple[float, float]:
        """The smallest node x and y (metres): the world's (0, 0)."""
        xs = [p[0] for p in self.nodes.values()]
        ys = [p[1] for p in self.nodes.values()]
        return (min(xs), min(ys)) if xs else (0.0, 0.0)

    def problems(self) -> list[str]:
        """Everything that is not a well-formed RCRS map, one sentence each (empty
        when well formed): dangling references, open rings, a neighbour that is no
        area, and passable edges the two areas do not share and name mutually."""
        problems: list[str] = []
        area_ids = set(self.buildings) | set(self.roads)
        shared: dict[frozenset[int], list[tuple[int, int | None]]] = {}
        for face in self.faces:
            where = f"rcr:{face.kind} {face.id}"
            if len(face.edges) < 3:
                problems.append(f"{where}: a face needs at least 3 edges, has {len(face.edges)}")
                continue
            ends: list[tuple[int, int]] = []
            for directed in face.edges:
                if directed.edge not in self.edges:
                    problems.append(f"{where}: directedEdge #{directed.edge}: no such edge")
                    break
                ends.append(self.endpoints(directed))
                if directed.neighbour is not None:
                    if directed.neighbour not in area_ids:
                        problems.append(
                            f"{where}: edge #{directed.edge} names neighbour {directed.neighbour}, "
                            "which is not an area of the map"
                        )
                    elif directed.neighbour == face.id:
                        problems.append(f"{where}: edge #{directed.edge} names the face itself as neighbour")
                key = frozenset(self.edges[directed.edge])
                shared.setdefault(key, []).append((face.id, directed.neighbour))
            else:
                for i, (_, to_node) in enumerate(ends):
                    next_from = ends[(i + 1) % len(ends)][0]
                    if to_node != next_from:
                        edge_id = face.edges[i].edge
                        problems.append(
                            f"{where}: the ring is not closed after edge #{edge_id} "
                            f"(node {to_node} is followed by node {next_from})"
                        )
                        break
        # passability is mutual: the same segment, in both faces, naming each other
        for sides in shared.values():
            for face_id, neighbour in sides:
                if neighbour is None:
                    continue
                back = [n for f, n in sides if f == neighbour]
                if not back:
                    problems.append(
                        f"rcr:{self.face(face_id).kind} {face_id}: passable edge into {neighbour} "
                        f"is not an edge of {neighbour}"
                    )
                elif face_id not in back:
                    problems.append(
                        f"rcr:{self.face(face_id).kind} {face_id}: passable edge into {neighbour}, "
                        f"but {neighbour} does not name {face_id} on that edge"
                    )
        return problems

    def to_areas(self) -> dict[int, Area]:
        """Roads and buildings as world :class:`~rcrs_adapter.sim.world.Area` values
        (kind ``"road"`` or ``"building"``; scenario.xml makes refuges)."""
        origin_x, origin_y = self.origin()
        areas: dict[int, Area] = {}
        for face in self.faces:
            points = [((x - origin_x) * 1000.0, (y - origin_y) * 1000.0) for x, y in self.face_points(face)]
            corners = [(int(x), int(y)) for x, y in points]
            edges = tuple(
                Edge(corners[i], corners[(i + 1) % len(corners)], directed.neighbour)
                for i, directed in enumerate(face.edges)
            )
            area_mm2, cx, cy = _area_centroid(points)
            areas[face.id] = Area(
                id=face.id,
                kind=face.kind,
                edges=edges,
                x=float(int(cx)),
                y=float(int(cy)),
                floors=face.floors,
                building_code=face.building_code,
                importance=face.importance,
                ground_area_m2=int(abs(area_mm2) * 1e-6) if face.kind == "building" else 0,
            )
        return areas


def _area_centroid(points: list[tuple[float, float]]) -> tuple[float, float, float]:
    """Signed area and centroid of a simple polygon (shoelace)."""
    area2 = cx = cy = 0.0
    n = len(points)
    for i in range(n):
        x0, y0 = points[i]
        x1, y1 = points[(i + 1) % n]
        cross = x0 * y1 - x1 * y0
        area2 += cross
        cx += (x0 + x1) * cross
        cy += (y0 + y1) * cross
    if area2 == 0.0:
        xs, ys = zip(*points)
        return 0.0, sum(xs) / n, sum(ys) / n
    return area2 / 2.0, cx / (3.0 * area2), cy / (3.0 * area2)


# --- reading ----------------------------------------------------------------------------
def read_bytes(path: Path, error: type[SimError], what: str) -> bytes:
    """The bytes of ``path``, or ``error`` saying why ``what`` cannot be read."""
    try:
        return path.read_bytes()
    except OSError as err:
        raise error(f"cannot read {what}: {err.strerror or err}", file=path) from None


def xml_root(data: bytes | str, *, source: str, error: type[SimError], tag: str, expected: str) -> ET.Element:
    """The root element of XML ``data``; ``error`` names the line and column of
    malformed XML, or a root other than ``tag`` (``expected`` is its readable name)."""
    try:
        root = ET.fromstring(data)
    except ET.ParseError as err:
        line, col = err.position
        raise error(f"line {line}, column {col}: malformed XML ({_xml_reason(err)})", file=source) from None
    if root.tag != tag:
        raise error(f"root element is {_pretty(root.tag)}, expected {expected}", file=source)
    return root


def read_gml(path: str | PathLike[str]) -> GmlMap:
    """Read and check a ``map.gml``."""
    path = Path(path)
    return parse_gml(read_bytes(path, MapError, "map"), source=str(path))


def parse_gml(data: bytes | str, *, source: str = "<map.gml>") -> GmlMap:
    """Parse and check ``map.gml`` text."""
    root = xml_root(data, source=source, error=MapError, tag=f"{{{_RCR}}}map", expected=f"rcr:map ({_RCR})")

    nodes: dict[int, tuple[float, float]] = {}
    for element in root.iterfind(f"{{{_RCR}}}nodelist/{{{_GML}}}Node"):
        node_id = _int_attr(element, _ID, "gml:Node", source)
        text = element.findtext(f"{{{_GML}}}pointProperty/{{{_GML}}}Point/{{{_GML}}}coordinates")
        try:
            x_text, y_text = (text or "").strip().split(",")[:2]
            nodes[node_id] = (float(x_text), float(y_text))
        except ValueError:
            raise MapError(f"gml:Node {node_id}: bad coordinates {text!r}, expected 'x,y'", file=source) from None

    edges: dict[int, tuple[int, int]] = {}
    for element in root.iterfind(f"{{{_RCR}}}edgelist/{{{_GML}}}Edge"):
        edge_id = _int_attr(element, _ID, "gml:Edge", source)
        ends: dict[str, int] = {}
        for directed in element.iterfind(f"{{{_GML}}}directedNode"):
            ref = _ref(directed, f"gml:Edge {edge_id}: directedNode", source)
            if ref not in nodes:
                raise MapError(f"gml:Edge {edge_id}: directedNode #{ref}: no such node", file=source)
            ends[directed.get("orientation", "")] = ref
        if set(ends) != {"-", "+"}:
            raise MapError(
                f"gml:Edge {edge_id}: needs one directedNode with orientation '-' and one with '+'",
                file=source,
            )
        edges[edge_id] = (ends["-"], ends["+"])

    faces: dict[str, dict[int, GmlFace]] = {"building": {}, "road": {}}
    for kind in ("building", "road"):
        for element in root.iterfind(f"{{{_RCR}}}{kind}list/{{{_RCR}}}{kind}"):
            face_id = _int_attr(element, _ID, f"rcr:{kind}", source)
            where = f"rcr:{kind} {face_id}"
            if face_id in faces["building"] or face_id in faces["road"]:
                raise MapError(f"{where}: duplicate area id", file=source)
            face = element.find(f"{{{_GML}}}Face")
            if face is None:
                raise MapError(f"{where}: no gml:Face", file=source)
            directed_edges = []
            for directed in face.iterfind(f"{{{_GML}}}directedEdge"):
                ref = _ref(directed, f"{where}: directedEdge", source)
                neighbour = directed.get(_NEIGHBOUR)
                try:
                    neighbour_id = None if neighbour is None else int(neighbour)
                except ValueError:
                    raise MapError(f"{where}: edge #{ref}: bad rcr:neighbour {neighbour!r}", file=source) from None
                directed_edges.append(GmlDirectedEdge(ref, directed.get("orientation", "+") != "-", neighbour_id))
            faces[kind][face_id] = GmlFace(
                id=face_id,
                kind=kind,
                edges=tuple(directed_edges),
                floors=_int_attr(face, f"{{{_RCR}}}floors", where, source, default=1),
                building_code=_int_attr(face, f"{{{_RCR}}}buildingcode", where, source, default=0),
                importance=_int_attr(face, f"{{{_RCR}}}importance", where, source, default=1),
            )

    gml = GmlMap(nodes, edges, faces["building"], faces["road"], source=source)
    if not gml.roads and not gml.buildings:
        raise MapError("the map has no roads and no buildings", file=source)
    # the checks the simulator needs; mutual passability is reported by problems() only,
    # since RCRS itself loads maps whose neighbours are one-sided
    for problem in gml.problems():
        if "does not name" in problem or "is not an edge of" in problem:
            continue
        raise MapError(problem, file=source)
    return gml


def _xml_reason(err: ET.ParseError) -> str:
    message = str(err)
    return message.split(":")[0] if ":" in message else message


def _pretty(tag: str) -> str:
    """A namespaced XML name with the usual prefixes."""
    return tag.replace(f"{{{_RCR}}}", "rcr:").replace(f"{{{_GML}}}", "gml:").replace(f"{{{_XLINK}}}", "xlink:")


def _int_attr(element: ET.Element, name: str, where: str, source: str, *, default: int | None = None) -> int:
    value = element.get(name)
    if value is None:
        if default is not None:
            return default
        raise MapError(f"{where}: missing attribute {_pretty(name)}", file=source)
    try:
        return int(value)
    except ValueError:
        try:
            as_float = float(value)
        except ValueError:
            as_float = math.nan
        if as_float.is_integer():
            return int(as_float)
        raise MapError(f"{where}: attribute {_pretty(name)} = {value!r} is not an integer", file=source) from None


def _ref(element: ET.Element, where: str, source: str) -> int:
    href = element.get(_HREF)
    if not href or not href.startswith("#"):
        raise MapError(f"{where}: missing or bad xlink:href {href!r}", file=source)
    try:
        return int(href[1:])
    except ValueError:
        raise MapError(f"{where}: bad xlink:href {href!r}", file=source) from None


# --- writing ----------------------------------------------------------------------------
def dumps_gml(gml: GmlMap) -> str:
    """The map as RCRS writes it (coordinates to the millimetre)."""
    out = [
        '<?xml version="1.0" encoding="UTF-8"?>\n\n',
        f'<rcr:map xmlns:rcr="{_RCR}" xmlns:xlink="{_XLINK}" xmlns:gml="{_GML}">\n',
        "  <rcr:nodelist>\n",
    ]
    for node_id, (x, y) in gml.nodes.items():
        out.append(
            f'    <gml:Node gml:id="{node_id}">\n      <gml:pointProperty>\n        <gml:Point>\n'
            f"          <gml:coordinates>{x:.3f},{y:.3f}</gml:coordinates>\n"
            "        </gml:Point>\n      </gml:pointProperty>\n    </gml:Node>\n"
        )
    out.append("  </rcr:nodelist>\n  <rcr:edgelist>\n")
    for edge_id, (start, end) in gml.edges.items():
        out.append(
            f'    <gml:Edge gml:id="{edge_id}">\n'
            f'      <gml:directedNode orientation="-" xlink:href="#{start}"/>\n'
            f'      <gml:directedNode orientation="+" xlink:href="#{end}"/>\n'
            "    </gml:Edge>\n"
        )
    out.append("  </rcr:edgelist>\n")
    for kind, faces in (("building", gml.buildings), ("road", gml.roads)):
        out.append(f"  <rcr:{kind}list>\n")
        for face in faces.values():
            attributes = (
                f' rcr:floors="{face.floors}" rcr:buildingcode="{face.building_code}"'
                f' rcr:importance="{face.importance}"'
                if kind == "building"
                else ""
            )
            out.append(f'    <rcr:{kind} gml:id="{face.id}">\n      <gml:Face{attributes}>\n')
            for directed in face.edges:
                neighbour = "" if directed.neighbour is None else f' rcr:neighbour="{directed.neighbour}"'
                orientation = "+" if directed.forward else "-"
                out.append(
                    f'        <gml:directedEdge orientation="{orientation}" '
                    f'xlink:href="#{directed.edge}"{neighbour}/>\n'
                )
            out.append(f"      </gml:Face>\n    </rcr:{kind}>\n")
        out.append(f"  </rcr:{kind}list>\n")
    out.append("  <rcr:spacelist/>\n</rcr:map>\n")
    return "".join(out)


def write_gml(gml: GmlMap, path: str | PathLike[str]) -> None:
    Path(path).write_text(dumps_gml(gml), encoding="utf-8")
