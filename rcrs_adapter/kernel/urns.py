"""The integer URNs of the RCRS protocol (SPEC section 6, ``research/rcrs.md``
sections 1.2 and 3).

Every URN is a prefix OR'ed with a small number: entities ``0x1100 | n``,
properties ``0x1200 | n``, commands ``0x1300 | n``, command components
``0x1400 | n``, control messages ``0x0100 | n`` and control components
``0x0200 | n``. The classes below are :class:`enum.IntEnum`, so a member is the
integer that goes on the wire.

>>> hex(Entity.POLICE_FORCE), hex(Property.REPAIR_COST), hex(Command.AK_CLEAR_AREA)
('0x110e', '0x1209', '0x130a')
>>> hex(Control.AK_CONNECT), hex(ControlComponent.AGENT_CONFIG), hex(CommandComponent.CHANNELS)
('0x112', '0x20d', '0x1408')
>>> ENTITY_KINDS[Entity.AMBULANCE_TEAM], AGENT_TYPES["fire"] is Entity.FIRE_BRIGADE
('ambulance', True)
"""

from __future__ import annotations

from enum import IntEnum

__all__ = [
    "ENTITY_PREFIX",
    "PROPERTY_PREFIX",
    "COMMAND_PREFIX",
    "COMMAND_COMPONENT_PREFIX",
    "CONTROL_PREFIX",
    "CONTROL_COMPONENT_PREFIX",
    "Entity",
    "Property",
    "Command",
    "CommandComponent",
    "Control",
    "ControlComponent",
    "ENTITY_KINDS",
    "AREA_ENTITIES",
    "HUMAN_ENTITIES",
    "AGENT_TYPES",
    "urn_name",
]

ENTITY_PREFIX = 0x1100
PROPERTY_PREFIX = 0x1200
COMMAND_PREFIX = 0x1300
COMMAND_COMPONENT_PREFIX = 0x1400
CONTROL_PREFIX = 0x0100
CONTROL_COMPONENT_PREFIX = 0x0200


class Entity(IntEnum):
    """Entity types (``rescuecore2.standard.entities.StandardEntityURN``)."""

    WORLD = ENTITY_PREFIX | 1
    ROAD = ENTITY_PREFIX | 2
    BLOCKADE = ENTITY_PREFIX | 3
    BUILDING = ENTITY_PREFIX | 4
    REFUGE = ENTITY_PREFIX | 5
    HYDRANT = ENTITY_PREFIX | 6
    GAS_STATION = ENTITY_PREFIX | 7
    FIRE_STATION = ENTITY_PREFIX | 8
    AMBULANCE_CENTRE = ENTITY_PREFIX | 9
    POLICE_OFFICE = ENTITY_PREFIX | 10
    CIVILIAN = ENTITY_PREFIX | 11
    FIRE_BRIGADE = ENTITY_PREFIX | 12
    AMBULANCE_TEAM = ENTITY_PREFIX | 13
    POLICE_FORCE = ENTITY_PREFIX | 14


class Property(IntEnum):
    """Entity properties (``StandardPropertyURN``)."""

    START_TIME = PROPERTY_PREFIX | 1
    LONGITUDE = PROPERTY_PREFIX | 2
    LATITUDE = PROPERTY_PREFIX | 3
    WIND_FORCE = PROPERTY_PREFIX | 4
    WIND_DIRECTION = PROPERTY_PREFIX | 5
    X = PROPERTY_PREFIX | 6
    Y = PROPERTY_PREFIX | 7
    BLOCKADES = PROPERTY_PREFIX | 8
    REPAIR_COST = PROPERTY_PREFIX | 9
    FLOORS = PROPERTY_PREFIX | 10
    BUILDING_ATTRIBUTES = PROPERTY_PREFIX | 11
    IGNITION = PROPERTY_PREFIX | 12
    FIERYNESS = PROPERTY_PREFIX | 13
    BROKENNESS = PROPERTY_PREFIX | 14
    BUILDING_CODE = PROPERTY_PREFIX | 15
    BUILDING_AREA_GROUND = PROPERTY_PREFIX | 16
    BUILDING_AREA_TOTAL = PROPERTY_PREFIX | 17
    APEXES = PROPERTY_PREFIX | 18
    EDGES = PROPERTY_PREFIX | 19
    POSITION = PROPERTY_PREFIX | 20
    DIRECTION = PROPERTY_PREFIX | 21
    POSITION_HISTORY = PROPERTY_PREFIX | 22
    STAMINA = PROPERTY_PREFIX | 23
    HP = PROPERTY_PREFIX | 24
    DAMAGE = PROPERTY_PREFIX | 25
    BURIEDNESS = PROPERTY_PREFIX | 26
    TRAVEL_DISTANCE = PROPERTY_PREFIX | 27
    WATER_QUANTITY = PROPERTY_PREFIX | 28
    TEMPERATURE = PROPERTY_PREFIX | 29
    IMPORTANCE = PROPERTY_PREFIX | 30
    CAPACITY = PROPERTY_PREFIX | 31
    BED_CAPACITY = PROPERTY_PREFIX | 32
    OCCUPIED_BEDS = PROPERTY_PREFIX | 33
    REFILL_CAPACITY = PROPERTY_PREFIX | 34
    WAITING_LIST_SIZE = PROPERTY_PREFIX | 35


class Command(IntEnum):
    """Agent commands (``StandardMessageURN``). AKSay and AKTell are legacy."""

    AK_REST = COMMAND_PREFIX | 1
    AK_MOVE = COMMAND_PREFIX | 2
    AK_LOAD = COMMAND_PREFIX | 3
    AK_UNLOAD = COMMAND_PREFIX | 4
    AK_SAY = COMMAND_PREFIX | 5
    AK_TELL = COMMAND_PREFIX | 6
    AK_EXTINGUISH = COMMAND_PREFIX | 7
    AK_RESCUE = COMMAND_PREFIX | 8
    AK_CLEAR = COMMAND_PREFIX | 9
    AK_CLEAR_AREA = COMMAND_PREFIX | 10
    AK_SUBSCRIBE = COMMAND_PREFIX | 11
    AK_SPEAK = COMMAND_PREFIX | 12


class CommandComponent(IntEnum):
    """Components of the commands (``StandardMessageComponentURN``)."""

    TARGET = COMMAND_COMPONENT_PREFIX | 1
    DESTINATION_X = COMMAND_COMPONENT_PREFIX | 2
    DESTINATION_Y = COMMAND_COMPONENT_PREFIX | 3
    WATER = COMMAND_COMPONENT_PREFIX | 4
    PATH = COMMAND_COMPONENT_PREFIX | 5
    MESSAGE = COMMAND_COMPONENT_PREFIX | 6
    CHANNEL = COMMAND_COMPONENT_PREFIX | 7
    CHANNELS = COMMAND_COMPONENT_PREFIX | 8


class Control(IntEnum):
    """Control messages (``ControlMessageURN``); an agent uses 18 to 23."""

    KG_CONNECT = CONTROL_PREFIX | 1
    KG_ACKNOWLEDGE = CONTROL_PREFIX | 2
    GK_CONNECT_OK = CONTROL_PREFIX | 3
    GK_CONNECT_ERROR = CONTROL_PREFIX | 4
    SK_CONNECT = CONTROL_PREFIX | 5
    SK_ACKNOWLEDGE = CONTROL_PREFIX | 6
    SK_UPDATE = CONTROL_PREFIX | 7
    KS_CONNECT_OK = CONTROL_PREFIX | 8
    KS_CONNECT_ERROR = CONTROL_PREFIX | 9
    KS_UPDATE = CONTROL_PREFIX | 10
    KS_COMMANDS = CONTROL_PREFIX | 11
    KS_AFTERSHOCKS_INFO = CONTROL_PREFIX | 12
    VK_CONNECT = CONTROL_PREFIX | 13
    VK_ACKNOWLEDGE = CONTROL_PREFIX | 14
    KV_CONNECT_OK = CONTROL_PREFIX | 15
    KV_CONNECT_ERROR = CONTROL_PREFIX | 16
    KV_TIMESTEP = CONTROL_PREFIX | 17
    AK_CONNECT = CONTROL_PREFIX | 18
    AK_ACKNOWLEDGE = CONTROL_PREFIX | 19
    KA_CONNECT_OK = CONTROL_PREFIX | 20
    KA_CONNECT_ERROR = CONTROL_PREFIX | 21
    KA_SENSE = CONTROL_PREFIX | 22
    SHUTDOWN = CONTROL_PREFIX | 23
    ENTITY_ID_REQUEST = CONTROL_PREFIX | 24
    ENTITY_ID_RESPONSE = CONTROL_PREFIX | 25


class ControlComponent(IntEnum):
    """Components of the control messages (``ControlMessageComponentURN``)."""

    REQUEST_ID = CONTROL_COMPONENT_PREFIX | 1
    AGENT_ID = CONTROL_COMPONENT_PREFIX | 2
    VERSION = CONTROL_COMPONENT_PREFIX | 3
    NAME = CONTROL_COMPONENT_PREFIX | 4
    REQUESTED_ENTITY_TYPES = CONTROL_COMPONENT_PREFIX | 5
    SIMULATOR_ID = CONTROL_COMPONENT_PREFIX | 6
    REQUEST_NUMBER = CONTROL_COMPONENT_PREFIX | 7
    NUMBER_OF_IDS = CONTROL_COMPONENT_PREFIX | 8
    NEW_ENTITY_IDS = CONTROL_COMPONENT_PREFIX | 9
    REASON = CONTROL_COMPONENT_PREFIX | 10
    ENTITIES = CONTROL_COMPONENT_PREFIX | 11
    VIEWER_ID = CONTROL_COMPONENT_PREFIX | 12
    AGENT_CONFIG = CONTROL_COMPONENT_PREFIX | 13
    TIME = CONTROL_COMPONENT_PREFIX | 14
    UPDATES = CONTROL_COMPONENT_PREFIX | 15
    HEARING = CONTROL_COMPONENT_PREFIX | 16
    INTENSITIES = CONTROL_COMPONENT_PREFIX | 17
    TIMES = CONTROL_COMPONENT_PREFIX | 18
    ID = CONTROL_COMPONENT_PREFIX | 19
    COMMANDS = CONTROL_COMPONENT_PREFIX | 20
    SIMULATOR_CONFIG = CONTROL_COMPONENT_PREFIX | 21
    CHANGES = CONTROL_COMPONENT_PREFIX | 22


#: Entity type -> the kind the agent API uses (StaticArea.kind, HumanView.kind).
ENTITY_KINDS: dict[Entity, str] = {
    Entity.ROAD: "road",
    Entity.HYDRANT: "hydrant",
    Entity.BUILDING: "building",
    Entity.REFUGE: "refuge",
    Entity.GAS_STATION: "gas_station",
    Entity.FIRE_STATION: "fire_station",
    Entity.AMBULANCE_CENTRE: "ambulance_centre",
    Entity.POLICE_OFFICE: "police_office",
    Entity.CIVILIAN: "civilian",
    Entity.FIRE_BRIGADE: "fire",
    Entity.AMBULANCE_TEAM: "ambulance",
    Entity.POLICE_FORCE: "police",
}
#: Entity types that are areas (roads and buildings of every kind).
AREA_ENTITIES = frozenset(
    {
        Entity.ROAD,
        Entity.HYDRANT,
        Entity.BUILDING,
        Entity.REFUGE,
        Entity.GAS_STATION,
        Entity.FIRE_STATION,
        Entity.AMBULANCE_CENTRE,
        Entity.POLICE_OFFICE,
    }
)
#: Entity types that are humans.
HUMAN_ENTITIES = frozenset({Entity.CIVILIAN, Entity.FIRE_BRIGADE, Entity.AMBULANCE_TEAM, Entity.POLICE_FORCE})
#: ``rcrs connect --types`` names -> the platoon entity type requested.
AGENT_TYPES: dict[str, Entity] = {
    "police": Entity.POLICE_FORCE,
    "ambulance": Entity.AMBULANCE_TEAM,
    "fire": Entity.FIRE_BRIGADE,
}

_ALL: dict[int, str] = {}
for _enum in (Entity, Property, Command, CommandComponent, Control, ControlComponent):
    for _member in _enum:
        _ALL[int(_member)] = f"{_enum.__name__}.{_member.name}"


def urn_name(urn: int) -> str:
    """A readable name for ``urn`` (for messages), or its hex value.

    >>> urn_name(0x0116), urn_name(0x7777)
    ('Control.KA_SENSE', '0x7777')
    """
    return _ALL.get(int(urn), f"0x{int(urn):04x}")
