"""Every message against frames built by hand from SPEC section 6: field numbers
and URNs are written out here as numbers, so a wrong field number (or URN) in the
schema cannot pass by agreeing with itself."""

from __future__ import annotations

import pytest

from rcrs_adapter.kernel import messages as m
from rcrs_adapter.kernel.errors import ProtocolError
from rcrs_adapter.kernel.framing import FrameReader, encode_frame
from tests.kernel import wire as w

# URNs, from SPEC 6 / research/rcrs.md section 3 (not from rcrs_adapter.kernel.urns)
AK_CONNECT, AK_ACKNOWLEDGE, KA_CONNECT_OK, KA_CONNECT_ERROR, KA_SENSE, SHUTDOWN = (
    0x0112, 0x0113, 0x0114, 0x0115, 0x0116, 0x0117)
REQUEST_ID, AGENT_ID, VERSION, NAME, REQUESTED_TYPES, REASON = 0x0201, 0x0202, 0x0203, 0x0204, 0x0205, 0x020A
ENTITIES, AGENT_CONFIG, TIME, UPDATES, HEARING = 0x020B, 0x020D, 0x020E, 0x020F, 0x0210
AK_REST, AK_MOVE, AK_LOAD, AK_UNLOAD, AK_RESCUE, AK_CLEAR, AK_CLEAR_AREA, AK_SUBSCRIBE, AK_SPEAK = (
    0x1301, 0x1302, 0x1303, 0x1304, 0x1308, 0x1309, 0x130A, 0x130B, 0x130C)
TARGET, DEST_X, DEST_Y, PATH, MESSAGE, CHANNEL, CHANNELS = 0x1401, 0x1402, 0x1403, 0x1405, 0x1406, 0x1407, 0x1408
ROAD, BLOCKADE, REFUGE, CIVILIAN, POLICE = 0x1102, 0x1103, 0x1105, 0x110B, 0x110E
P_X, P_Y, P_BLOCKADES, P_REPAIR, P_APEXES, P_EDGES, P_POSITION, P_HP, P_BURIED = (
    0x1206, 0x1207, 0x1208, 0x1209, 0x1212, 0x1213, 0x1214, 0x1218, 0x121A)


def agent_time(agent: int, t: int) -> dict[int, bytes]:
    return {AGENT_ID: w.comp_int("entityID", agent), TIME: w.comp_int("intValue", t)}


CASES = [
    (
        m.AKConnect(request_id=1, name="pf", requested_types=(POLICE,)),
        w.message(AK_CONNECT, {
            REQUEST_ID: w.comp_int("intValue", 1),
            VERSION: w.comp_int("intValue", 2),
            NAME: w.comp_bytes("stringValue", b"pf"),
            REQUESTED_TYPES: w.comp_bytes("intList", w.int_list([POLICE])),
        }),
    ),
    (
        m.AKAcknowledge(request_id=1, agent_id=260),
        w.message(AK_ACKNOWLEDGE, {REQUEST_ID: w.comp_int("intValue", 1), AGENT_ID: w.comp_int("entityID", 260)}),
    ),
    (
        m.KAConnectError(request_id=4, reason="No more agents"),
        w.message(KA_CONNECT_ERROR, {REQUEST_ID: w.comp_int("intValue", 4),
                                     REASON: w.comp_bytes("stringValue", b"No more agents")}),
    ),
    (m.Shutdown(), w.message(SHUTDOWN, {})),
    (m.AKRest(7, 3), w.message(AK_REST, agent_time(7, 3))),
    (
        m.AKMove(7, 3, path=(100, 101), x=-1, y=25000),
        w.message(AK_MOVE, {**agent_time(7, 3), PATH: w.comp_bytes("entityIDList", w.int_list([100, 101])),
                            DEST_X: w.comp_int("intValue", -1), DEST_Y: w.comp_int("intValue", 25000)}),
    ),
    (m.AKLoad(7, 4, target=900), w.message(AK_LOAD, {**agent_time(7, 4), TARGET: w.comp_int("entityID", 900)})),
    (m.AKUnload(7, 5), w.message(AK_UNLOAD, agent_time(7, 5))),
    (m.AKRescue(7, 6, target=901), w.message(AK_RESCUE, {**agent_time(7, 6), TARGET: w.comp_int("entityID", 901)})),
    (m.AKClear(7, 8, target=0), w.message(AK_CLEAR, {**agent_time(7, 8), TARGET: w.comp_int("entityID", 0)})),
    (
        m.AKClearArea(7, 9, x=12000, y=-3),
        w.message(AK_CLEAR_AREA, {**agent_time(7, 9), DEST_X: w.comp_int("intValue", 12000),
                                  DEST_Y: w.comp_int("intValue", -3)}),
    ),
    (
        m.AKSubscribe(7, 3, channels=(1, 2)),
        w.message(AK_SUBSCRIBE, {**agent_time(7, 3), CHANNELS: w.comp_bytes("intList", w.int_list([1, 2]))}),
    ),
    (
        m.AKSpeak(7, 3, channel=0, data=b"\x00help"),
        w.message(AK_SPEAK, {**agent_time(7, 3), CHANNEL: w.comp_int("intValue", 0),
                             MESSAGE: w.comp_bytes("rawData", b"\x00help")}),
    ),
]


@pytest.mark.parametrize("value,payload", CASES, ids=[type(c[0]).__name__ for c in CASES])
def test_encode_matches_the_hand_built_frame(value, payload):
    assert encode_frame(m.encode(value)) == w.frame(payload)


@pytest.mark.parametrize("value,payload", CASES, ids=[type(c[0]).__name__ for c in CASES])
def test_decode_of_the_hand_built_frame(value, payload):
    (proto,) = FrameReader().feed(w.frame(payload))
    assert m.decode(proto) == value


def _world_entities() -> tuple[bytes, tuple[m.EntityData, ...]]:
    road = w.entity(ROAD, 10, [
        w.property_int(P_X, 500), w.property_int(P_Y, 250),
        w.property_edges(P_EDGES, [w.edge(0, 0, 1000, 0), w.edge(1000, 0, 1000, 500, 11),
                                   w.edge(1000, 500, 0, 500), w.edge(0, 500, 0, 0)]),
        w.property_int_list(P_BLOCKADES, []),
    ])
    refuge = w.entity(REFUGE, 11, [w.property_int(P_X, 1500), w.property_int(P_Y, 250)])
    police = w.entity(POLICE, 260, [w.property_int(P_POSITION, 10), w.property_int(P_X, 400),
                                    w.property_int(P_Y, 200), w.property_int(P_HP, 10000)])
    payload = b"".join(w.bytes_field(1, e) for e in (road, refuge, police))
    expected = (
        m.EntityData(ROAD, 10, {P_X: 500, P_Y: 250, P_EDGES: (
            m.EdgeValue(0, 0, 1000, 0), m.EdgeValue(1000, 0, 1000, 500, 11), m.EdgeValue(1000, 500, 0, 500),
            m.EdgeValue(0, 500, 0, 0)), P_BLOCKADES: ()}),
        m.EntityData(REFUGE, 11, {P_X: 1500, P_Y: 250}),
        m.EntityData(POLICE, 260, {P_POSITION: 10, P_X: 400, P_Y: 200, P_HP: 10000}),
    )
    return payload, expected


def test_ka_connect_ok_by_hand():
    entities_payload, entities = _world_entities()
    cfg = {"kernel.agents.think-time": "1000", "comms.channels.count": "2"}
    payload = w.message(KA_CONNECT_OK, {
        REQUEST_ID: w.comp_int("intValue", 3),
        AGENT_ID: w.comp_int("entityID", 260),
        ENTITIES: w.comp_bytes("entityList", entities_payload),
        AGENT_CONFIG: w.comp_bytes("config", w.config(cfg)),
    })
    value = m.KAConnectOK(request_id=3, agent_id=260, entities=entities, config=cfg)
    (proto,) = FrameReader().feed(w.frame(payload))
    assert m.decode(proto) == value
    assert encode_frame(m.encode(value)) == w.frame(payload)


def test_ka_sense_by_hand():
    changes = [
        w.entity_change(260, POLICE, [w.property_int(P_X, 450), w.property_int(P_HP, 9000)]),
        w.entity_change(10, ROAD, [w.property_int_list(P_BLOCKADES, [500])]),
        w.entity_change(500, BLOCKADE, [w.property_int(P_POSITION, 10), w.property_int(P_REPAIR, 12),
                                        w.property_int_list(P_APEXES, [0, 0, 100, 0, 100, 100])]),
        w.entity_change(900, CIVILIAN, [w.property_int(P_BURIED, 30)]),
    ]
    heard = w.message(AK_SPEAK, {**agent_time(261, 4), CHANNEL: w.comp_int("intValue", 1),
                                 MESSAGE: w.comp_bytes("rawData", b"\x01\x02")})
    payload = w.message(KA_SENSE, {
        AGENT_ID: w.comp_int("entityID", 260),
        TIME: w.comp_int("intValue", 5),
        UPDATES: w.comp_bytes("changeSet", w.change_set(changes, [499, 498])),
        HEARING: w.comp_bytes("commandList", w.bytes_field(1, heard)),
    })
    value = m.KASense(
        agent_id=260,
        time=5,
        updates=m.ChangeSet(
            changes=(
                m.EntityData(POLICE, 260, {P_X: 450, P_HP: 9000}),
                m.EntityData(ROAD, 10, {P_BLOCKADES: (500,)}),
                m.EntityData(BLOCKADE, 500, {P_POSITION: 10, P_REPAIR: 12, P_APEXES: (0, 0, 100, 0, 100, 100)}),
                m.EntityData(CIVILIAN, 900, {P_BURIED: 30}),
            ),
            deletes=(499, 498),
        ),
        hearing=(m.AKSpeak(261, 4, channel=1, data=b"\x01\x02"),),
    )
    (proto,) = FrameReader().feed(w.frame(payload))
    assert m.decode(proto) == value
    assert encode_frame(m.encode(value)) == w.frame(payload)


def test_undefined_property_decodes_as_none():
    undefined_hp = w.int_field(1, P_HP)  # defined = false, no value
    payload = w.message(KA_SENSE, {
        AGENT_ID: w.comp_int("entityID", 260), TIME: w.comp_int("intValue", 2),
        UPDATES: w.comp_bytes("changeSet", w.change_set([w.entity_change(260, POLICE, [undefined_hp])], [])),
    })
    (proto,) = FrameReader().feed(w.frame(payload))
    sense = m.decode(proto)
    assert sense.updates.changes[0].properties == {P_HP: None}
    assert sense.hearing == ()


def test_wrong_component_type_names_the_component():
    # Time sent as a string instead of intValue
    payload = w.message(KA_SENSE, {AGENT_ID: w.comp_int("entityID", 260),
                                   TIME: w.comp_bytes("stringValue", b"5")})
    (proto,) = FrameReader().feed(w.frame(payload))
    with pytest.raises(ProtocolError, match="component ControlComponent.TIME holds stringValue, expected intValue"):
        m.decode(proto)


def test_unknown_message_urn_is_a_protocol_error():
    (proto,) = FrameReader().feed(w.frame(w.message(0x0199, {})))
    with pytest.raises(ProtocolError, match="unknown message 0x0199"):
        m.decode(proto)


def test_legacy_and_broken_hearing_commands_are_dropped():
    ak_say = w.message(0x1305, agent_time(261, 4))
    speak_without_channel = w.message(AK_SPEAK, {**agent_time(262, 4), MESSAGE: w.comp_bytes("rawData", b"x")})
    speak = w.message(AK_SPEAK, {**agent_time(263, 4), CHANNEL: w.comp_int("intValue", 0),
                                 MESSAGE: w.comp_bytes("rawData", b"")})
    commands = b"".join(w.bytes_field(1, c) for c in (ak_say, speak_without_channel, speak))
    payload = w.message(KA_SENSE, {AGENT_ID: w.comp_int("entityID", 260), TIME: w.comp_int("intValue", 5),
                                   HEARING: w.comp_bytes("commandList", commands)})
    (proto,) = FrameReader().feed(w.frame(payload))
    assert m.decode(proto).hearing == (m.AKSpeak(263, 4, channel=0, data=b""),)
