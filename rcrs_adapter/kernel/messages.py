"""The messages an agent and the kernel exchange, as small frozen values, and
their ``MessageProto`` form (``research/rcrs.md`` section 3).

A message is a URN and a map of components, each keyed by a component URN and
holding one field of ``MessageComponentProto``. :func:`encode` turns a value of
this module into a ``MessageProto``; :func:`decode` turns a ``MessageProto`` back
into one, checking that every component it needs is there with the right field
(a :class:`~rcrs_adapter.kernel.errors.ProtocolError` names what is wrong).

Handshake: :class:`AKConnect` -> :class:`KAConnectOK` or :class:`KAConnectError`
-> :class:`AKAcknowledge`; then a :class:`KASense` each cycle, answered with
commands (:class:`AKMove`, :class:`AKClear`, ...), until :class:`Shutdown`.

>>> move = AKMove(agent_id=7, time=3, path=(10, 11), x=1500, y=-200)
>>> decode(encode(move)) == move
True
>>> proto = encode(AKRest(agent_id=7, time=3))
>>> hex(proto.urn), sorted(hex(k) for k in proto.components)
('0x1301', ['0x202', '0x20e'])
>>> decode(rcrs_pb2.MessageProto(urn=0x1309))
Traceback (most recent call last):
...
rcrs_adapter.kernel.errors.ProtocolError: Command.AK_CLEAR: missing component ControlComponent.AGENT_ID
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping
from dataclasses import dataclass, field
from typing import Any, ClassVar, Union

from rcrs_adapter.kernel import rcrs_pb2
from rcrs_adapter.kernel.errors import ProtocolError
from rcrs_adapter.kernel.urns import Command, CommandComponent, Control, ControlComponent, Property, urn_name

__all__ = [
    "PROTOCOL_VERSION",
    "EdgeValue",
    "Point2D",
    "PropertyValue",
    "EntityData",
    "ChangeSet",
    "AKConnect",
    "KAConnectOK",
    "KAConnectError",
    "AKAcknowledge",
    "KASense",
    "Shutdown",
    "AKRest",
    "AKMove",
    "AKLoad",
    "AKUnload",
    "AKRescue",
    "AKClear",
    "AKClearArea",
    "AKSubscribe",
    "AKSpeak",
    "AgentCommand",
    "Message",
    "encode",
    "decode",
    "take",
    "encode_entity",
    "decode_entity",
]

#: The AKConnect version the Java and Python agent cores send.
PROTOCOL_VERSION = 2

CC = ControlComponent
MC = CommandComponent


# --- property values ----------------------------------------------------------------------
@dataclass(frozen=True)
class EdgeValue:
    """One edge of an area's ``edges`` property; ``neighbour`` 0 means impassable."""

    start_x: int
    start_y: int
    end_x: int
    end_y: int
    neighbour: int = 0


@dataclass(frozen=True)
class Point2D:
    x: float
    y: float


#: What a property holds: int, bool, float, bytes, a tuple of ints (int lists), a
#: tuple of int tuples (int matrices), a tuple of EdgeValue, a Point2D, or None
#: when the property is undefined.
PropertyValue = Union[int, bool, float, bytes, tuple, Point2D, None]

#: The field each standard property travels in (rescuecore2's property classes:
#: IntProperty and EntityRefProperty -> intValue, IntArrayProperty and
#: EntityRefListProperty -> intList, BooleanProperty -> boolValue, EdgeListProperty
#: -> edgeList). A property not listed here is encoded by its Python type.
PROPERTY_FIELDS: dict[int, str] = {
    **{int(p): "intValue" for p in Property},
    int(Property.APEXES): "intList",
    int(Property.POSITION_HISTORY): "intList",
    int(Property.BLOCKADES): "intList",
    int(Property.IGNITION): "boolValue",
    int(Property.EDGES): "edgeList",
}


def _set_property_value(proto: rcrs_pb2.PropertyProto, value: Any) -> None:
    urn = proto.urn
    kind = PROPERTY_FIELDS.get(urn)
    if kind is None:
        if isinstance(value, bool):
            kind = "boolValue"
        elif isinstance(value, int):
            kind = "intValue"
        elif isinstance(value, float):
            kind = "doubleValue"
        elif isinstance(value, (bytes, bytearray)):
            kind = "byteList"
        elif isinstance(value, Point2D):
            kind = "point2D"
        elif isinstance(value, tuple) and value and isinstance(value[0], EdgeValue):
            kind = "edgeList"
        elif isinstance(value, tuple) and value and isinstance(value[0], tuple):
            kind = "intMatrix"
        else:
            kind = "intList"
    if kind == "intValue":
        proto.intValue = int(value)  # type: ignore[arg-type]
    elif kind == "boolValue":
        proto.boolValue = bool(value)
    elif kind == "doubleValue":
        proto.doubleValue = float(value)  # type: ignore[arg-type]
    elif kind == "byteList":
        proto.byteList = bytes(value)  # type: ignore[arg-type]
    elif kind == "point2D":
        proto.point2D.X, proto.point2D.Y = value.x, value.y  # type: ignore[union-attr]
    elif kind == "intList":
        proto.intList.SetInParent()
        proto.intList.values.extend(int(v) for v in value)  # type: ignore[union-attr]
    elif kind == "intMatrix":
        proto.intMatrix.SetInParent()
        for row in value:  # type: ignore[union-attr]
            proto.intMatrix.values.add().values.extend(int(v) for v in row)
    else:
        proto.edgeList.SetInParent()
        for edge in value:  # type: ignore[union-attr]
            proto.edgeList.edges.add(startX=edge.start_x, startY=edge.start_y, endX=edge.end_x,
                                     endY=edge.end_y, neighbour=edge.neighbour)


def _property_value(proto: rcrs_pb2.PropertyProto) -> PropertyValue:
    if not proto.defined:
        return None
    kind = proto.WhichOneof("value")
    if kind is None:
        return None
    if kind == "intList":
        return tuple(proto.intList.values)
    if kind == "edgeList":
        return tuple(EdgeValue(e.startX, e.startY, e.endX, e.endY, e.neighbour) for e in proto.edgeList.edges)
    if kind == "intMatrix":
        return tuple(tuple(row.values) for row in proto.intMatrix.values)
    if kind == "point2D":
        return Point2D(proto.point2D.X, proto.point2D.Y)
    return getattr(proto, kind)  # type: ignore[no-any-return]


def _encode_properties(target: Any, properties: Mapping[int, PropertyValue]) -> None:
    for urn, value in properties.items():
        prop = target.add(urn=int(urn), defined=value is not None)
        if value is not None:
            _set_property_value(prop, value)


def _decode_properties(protos: Iterable[rcrs_pb2.PropertyProto]) -> dict[int, PropertyValue]:
    return {p.urn: _property_value(p) for p in protos}


@dataclass(frozen=True)
class EntityData:
    """One entity as the kernel describes it: type URN, id and properties by URN
    (in a ChangeSet, only the properties that changed)."""

    urn: int
    id: int
    properties: Mapping[int, PropertyValue] = field(default_factory=dict)


def encode_entity(entity: EntityData) -> rcrs_pb2.EntityProto:
    proto = rcrs_pb2.EntityProto(urn=int(entity.urn), entityID=int(entity.id))
    _encode_properties(proto.properties, entity.properties)
    return proto


def decode_entity(proto: rcrs_pb2.EntityProto) -> EntityData:
    return EntityData(proto.urn, proto.entityID, _decode_properties(proto.properties))


@dataclass(frozen=True)
class ChangeSet:
    """What changed: entities with their changed properties, and deleted ids."""

    changes: tuple[EntityData, ...] = ()
    deletes: tuple[int, ...] = ()

    def to_proto(self) -> rcrs_pb2.ChangeSetProto:
        proto = rcrs_pb2.ChangeSetProto()
        for change in self.changes:
            item = proto.changes.add(entityID=int(change.id), urn=int(change.urn))
            _encode_properties(item.properties, change.properties)
        proto.deletes.extend(int(d) for d in self.deletes)
        return proto

    @classmethod
    def from_proto(cls, proto: rcrs_pb2.ChangeSetProto) -> ChangeSet:
        return cls(
            tuple(EntityData(c.urn, c.entityID, _decode_properties(c.properties)) for c in proto.changes),
            tuple(proto.deletes),
        )


# --- components ---------------------------------------------------------------------------
def _put(proto: rcrs_pb2.MessageProto, key: int, kind: str, value: Any) -> None:
    component = proto.components[int(key)]
    if kind in ("intValue", "entityID"):
        setattr(component, kind, int(value))
    elif kind == "rawData":
        component.rawData = bytes(value)
    elif kind == "stringValue":
        component.stringValue = str(value)
    elif kind in ("intList", "entityIDList"):
        target = getattr(component, kind)
        target.SetInParent()
        target.values.extend(int(v) for v in value)
    elif kind == "config":
        component.config.SetInParent()
        for k in sorted(value):
            component.config.data[str(k)] = str(value[k])
    elif kind == "entityList":
        component.entityList.SetInParent()
        component.entityList.entities.extend(encode_entity(e) for e in value)
    elif kind == "changeSet":
        component.changeSet.CopyFrom(value.to_proto())
    elif kind == "commandList":
        component.commandList.SetInParent()
        component.commandList.commands.extend(encode(m) for m in value)
    else:  # pragma: no cover - every kind used above is listed
        raise AssertionError(kind)


def take(proto: rcrs_pb2.MessageProto, key: int, kind: str, *, optional: bool = False) -> Any:
    """The value of component ``key`` of ``proto``, which must hold the field
    ``kind``; ProtocolError when it is missing (unless ``optional``: None) or holds
    another field."""
    where = urn_name(proto.urn)
    if int(key) not in proto.components:
        if optional:
            return None
        raise ProtocolError(f"{where}: missing component {urn_name(key)}")
    component = proto.components[int(key)]
    found = component.WhichOneof("component")
    if found != kind:
        raise ProtocolError(f"{where}: component {urn_name(key)} holds {found or 'nothing'}, expected {kind}")
    if kind in ("intList", "entityIDList"):
        return tuple(getattr(component, kind).values)
    if kind == "config":
        return dict(sorted(component.config.data.items()))
    if kind == "entityList":
        return tuple(decode_entity(e) for e in component.entityList.entities)
    if kind == "changeSet":
        return ChangeSet.from_proto(component.changeSet)
    if kind == "commandList":
        return tuple(component.commandList.commands)
    return getattr(component, kind)


# --- messages -----------------------------------------------------------------------------
# Each message class lists its URN and its components as (attribute, component URN,
# MessageComponentProto field); encode/decode walk that table, so the layout of
# every message is written down once.
_Layout = tuple[tuple[str, int, str], ...]


@dataclass(frozen=True)
class AKConnect:
    """Agent -> kernel: ask for an entity of one of ``requested_types``."""

    URN: ClassVar[int] = Control.AK_CONNECT
    LAYOUT: ClassVar[_Layout] = (
        ("request_id", CC.REQUEST_ID, "intValue"),
        ("version", CC.VERSION, "intValue"),
        ("name", CC.NAME, "stringValue"),
        ("requested_types", CC.REQUESTED_ENTITY_TYPES, "intList"),
    )
    request_id: int
    name: str
    requested_types: tuple[int, ...]
    version: int = PROTOCOL_VERSION


@dataclass(frozen=True)
class KAConnectOK:
    """Kernel -> agent: the entity granted, the world it knows and its config."""

    URN: ClassVar[int] = Control.KA_CONNECT_OK
    LAYOUT: ClassVar[_Layout] = (
        ("request_id", CC.REQUEST_ID, "intValue"),
        ("agent_id", CC.AGENT_ID, "entityID"),
        ("entities", CC.ENTITIES, "entityList"),
        ("config", CC.AGENT_CONFIG, "config"),
    )
    request_id: int
    agent_id: int
    entities: tuple[EntityData, ...]
    config: Mapping[str, str]


@dataclass(frozen=True)
class KAConnectError:
    """Kernel -> agent: no entity for this request, and why."""

    URN: ClassVar[int] = Control.KA_CONNECT_ERROR
    LAYOUT: ClassVar[_Layout] = (
        ("request_id", CC.REQUEST_ID, "intValue"),
        ("reason", CC.REASON, "stringValue"),
    )
    request_id: int
    reason: str


@dataclass(frozen=True)
class AKAcknowledge:
    """Agent -> kernel: the agent has taken entity ``agent_id``."""

    URN: ClassVar[int] = Control.AK_ACKNOWLEDGE
    LAYOUT: ClassVar[_Layout] = (
        ("request_id", CC.REQUEST_ID, "intValue"),
        ("agent_id", CC.AGENT_ID, "entityID"),
    )
    request_id: int
    agent_id: int


@dataclass(frozen=True)
class KASense:
    """Kernel -> agent, each cycle: what it perceives at ``time`` and what it hears
    (AKSpeak commands of others)."""

    URN: ClassVar[int] = Control.KA_SENSE
    LAYOUT: ClassVar[_Layout] = (
        ("agent_id", CC.AGENT_ID, "entityID"),
        ("time", CC.TIME, "intValue"),
        ("updates", CC.UPDATES, "changeSet"),
        ("hearing", CC.HEARING, "commandList"),
    )
    agent_id: int
    time: int
    updates: ChangeSet = ChangeSet()
    hearing: tuple[AgentCommand, ...] = ()


@dataclass(frozen=True)
class Shutdown:
    """Kernel -> everyone: the game is over."""

    URN: ClassVar[int] = Control.SHUTDOWN
    LAYOUT: ClassVar[_Layout] = ()


_AGENT_TIME: _Layout = (("agent_id", CC.AGENT_ID, "entityID"), ("time", CC.TIME, "intValue"))


@dataclass(frozen=True)
class AKRest:
    URN: ClassVar[int] = Command.AK_REST
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME
    agent_id: int
    time: int


@dataclass(frozen=True)
class AKMove:
    """Walk ``path`` (area ids), to the point (x, y) in its last area; -1 for none."""

    URN: ClassVar[int] = Command.AK_MOVE
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (
        ("path", MC.PATH, "entityIDList"),
        ("x", MC.DESTINATION_X, "intValue"),
        ("y", MC.DESTINATION_Y, "intValue"),
    )
    agent_id: int
    time: int
    path: tuple[int, ...]
    x: int = -1
    y: int = -1


@dataclass(frozen=True)
class AKLoad:
    URN: ClassVar[int] = Command.AK_LOAD
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (("target", MC.TARGET, "entityID"),)
    agent_id: int
    time: int
    target: int


@dataclass(frozen=True)
class AKUnload:
    URN: ClassVar[int] = Command.AK_UNLOAD
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME
    agent_id: int
    time: int


@dataclass(frozen=True)
class AKRescue:
    URN: ClassVar[int] = Command.AK_RESCUE
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (("target", MC.TARGET, "entityID"),)
    agent_id: int
    time: int
    target: int


@dataclass(frozen=True)
class AKClear:
    URN: ClassVar[int] = Command.AK_CLEAR
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (("target", MC.TARGET, "entityID"),)
    agent_id: int
    time: int
    target: int


@dataclass(frozen=True)
class AKClearArea:
    URN: ClassVar[int] = Command.AK_CLEAR_AREA
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (
        ("x", MC.DESTINATION_X, "intValue"),
        ("y", MC.DESTINATION_Y, "intValue"),
    )
    agent_id: int
    time: int
    x: int
    y: int


@dataclass(frozen=True)
class AKSubscribe:
    URN: ClassVar[int] = Command.AK_SUBSCRIBE
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (("channels", MC.CHANNELS, "intList"),)
    agent_id: int
    time: int
    channels: tuple[int, ...]


@dataclass(frozen=True)
class AKSpeak:
    URN: ClassVar[int] = Command.AK_SPEAK
    LAYOUT: ClassVar[_Layout] = _AGENT_TIME + (
        ("channel", MC.CHANNEL, "intValue"),
        ("data", MC.MESSAGE, "rawData"),
    )
    agent_id: int
    time: int
    channel: int
    data: bytes


AgentCommand = Union[AKRest, AKMove, AKLoad, AKUnload, AKRescue, AKClear, AKClearArea, AKSubscribe, AKSpeak]
Message = Union[AKConnect, KAConnectOK, KAConnectError, AKAcknowledge, KASense, Shutdown, AgentCommand]

_CLASSES: dict[int, Any] = {
    int(cls.URN): cls
    for cls in (AKConnect, KAConnectOK, KAConnectError, AKAcknowledge, KASense, Shutdown, AKRest, AKMove,
                AKLoad, AKUnload, AKRescue, AKClear, AKClearArea, AKSubscribe, AKSpeak)
}
#: Components the protocol lets a sender leave out (the decoded value is the default).
_OPTIONAL = {(KASense, CC.UPDATES), (KASense, CC.HEARING), (AKMove, MC.DESTINATION_X),
             (AKMove, MC.DESTINATION_Y), (AKConnect, CC.VERSION)}


def encode(message: Message) -> rcrs_pb2.MessageProto:
    """The ``MessageProto`` of ``message``."""
    proto = rcrs_pb2.MessageProto(urn=int(message.URN))
    for attribute, key, kind in message.LAYOUT:
        _put(proto, key, kind, getattr(message, attribute))
    return proto


def decode(proto: rcrs_pb2.MessageProto) -> Message:
    """The message value of ``proto``; ProtocolError for an unknown URN or a
    missing or mistyped component. Components it does not know are ignored."""
    cls = _CLASSES.get(proto.urn)
    if cls is None:
        raise ProtocolError(f"unknown message {urn_name(proto.urn)}")
    values: dict[str, Any] = {}
    for attribute, key, kind in cls.LAYOUT:
        value = take(proto, key, kind, optional=(cls, key) in _OPTIONAL)
        if value is not None:
            values[attribute] = value
    if cls is KASense and "hearing" in values:
        values["hearing"] = tuple(_decode_heard(c) for c in values["hearing"])
        values["hearing"] = tuple(h for h in values["hearing"] if h is not None)
    return cls(**values)  # type: ignore[no-any-return]


def _decode_heard(proto: rcrs_pb2.MessageProto) -> AgentCommand | None:
    """A command in a KASense's Hearing: AKSpeak is decoded; the legacy AKSay and
    AKTell, anything else, and an AKSpeak without its components (noise must not
    stop the listener) are dropped."""
    if proto.urn != Command.AK_SPEAK:
        return None
    try:
        return decode(proto)  # type: ignore[return-value]
    except ProtocolError:
        return None
