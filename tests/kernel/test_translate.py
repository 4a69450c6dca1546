"""Kernel entities and ChangeSets -> the agent API, on a small hand-made world."""

from __future__ import annotations

import pytest

from rcrs_adapter.kernel import messages as m
from rcrs_adapter.kernel.translate import Perceiver, static_map_from_entities, to_kernel_command
from rcrs_adapter.kernel.urns import Entity, Property as P
from rcrs_adapter.sim.api import (
    BlockadeView,
    BuildingView,
    Heard,
    HumanView,
    RoadView,
    StaticEdge,
    Subscribe,
)

E = m.EdgeValue
SQUARE = (E(0, 0, 1000, 0), E(1000, 0, 1000, 1000, 11), E(1000, 1000, 0, 1000), E(0, 1000, 0, 0, 12))
ENTITIES = (
    m.EntityData(Entity.WORLD, 1, {}),
    m.EntityData(Entity.ROAD, 10, {P.X: 500, P.Y: 500, P.EDGES: SQUARE, P.BLOCKADES: ()}),
    m.EntityData(Entity.REFUGE, 11, {P.EDGES: (E(1000, 0, 2000, 0), E(2000, 0, 2000, 1000),
                                               E(2000, 1000, 1000, 1000), E(1000, 1000, 1000, 0, 10)),
                                     P.FLOORS: 2, P.BUILDING_CODE: 1, P.BED_CAPACITY: 50}),
    m.EntityData(Entity.HYDRANT, 12, {P.X: -500, P.Y: 500, P.EDGES: ()}),
    m.EntityData(Entity.POLICE_FORCE, 20, {P.POSITION: 10, P.X: 100, P.Y: 200, P.HP: 10000, P.DAMAGE: 0,
                                           P.BURIEDNESS: 0}),
    m.EntityData(Entity.AMBULANCE_TEAM, 21, {P.POSITION: 11, P.X: 1500, P.Y: 500}),
)
CONFIG = {"comms.channels.count": "3", "comms.channels.0.type": "voice", "comms.channels.1.type": "radio",
          "comms.channels.2.type": "radio", "comms.channels.max.platoon": "1"}


def test_static_map_from_the_connect_entities():
    static = static_map_from_entities(reversed(ENTITIES), CONFIG)
    assert list(static.areas) == [10, 11, 12]
    assert static.agents == {20: "police", 21: "ambulance"}
    assert static.agent_positions == {20: (10, 100.0, 200.0), 21: (11, 1500.0, 500.0)}
    road, refuge, hydrant = static.areas[10], static.areas[11], static.areas[12]
    assert (road.kind, refuge.kind, hydrant.kind) == ("road", "refuge", "hydrant")
    assert road.edges[1] == StaticEdge((1000.0, 0.0), (1000.0, 1000.0), 11) and road.edges[0].neighbour is None
    assert road.neighbours == (11, 12)
    assert (refuge.x, refuge.y) == (1500.0, 500.0)  # no x, y sent: the outline's centroid
    assert (refuge.floors, refuge.building_code, refuge.bed_capacity) == (2, 1, 50)
    assert static.refuges() == (11,)
    assert static.config == CONFIG


def test_agent_positions_skip_the_unplaced_and_fall_back_to_the_area():
    road = ENTITIES[1]
    police = m.EntityData(Entity.POLICE_FORCE, 20, {P.POSITION: 10})  # no x, y: the area's point
    fire = m.EntityData(Entity.FIRE_BRIGADE, 22, {P.X: 5, P.Y: 6})  # no position: not placed
    civilian = m.EntityData(Entity.CIVILIAN, 30, {P.POSITION: 10, P.X: 1, P.Y: 2})
    static = static_map_from_entities([civilian, fire, police, road], {})
    assert static.agents == {20: "police", 22: "fire"}
    assert static.agent_positions == {20: (10, 500.0, 500.0)}


def sense(t: int, changes=(), deletes=(), hearing=()):
    return m.KASense(20, t, m.ChangeSet(tuple(changes), tuple(deletes)), tuple(hearing))


def test_changes_merge_into_full_views():
    perceiver = Perceiver(20, ENTITIES, CONFIG)
    first = perceiver.observe(sense(1, [
        m.EntityData(Entity.POLICE_FORCE, 20, {P.X: 150}),  # only x moved
        m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: (30,)}),
        m.EntityData(Entity.BLOCKADE, 30, {P.POSITION: 10, P.X: 400, P.Y: 450, P.REPAIR_COST: 12,
                                           P.APEXES: (300, 400, 500, 400, 500, 500)}),
        m.EntityData(Entity.CIVILIAN, 40, {P.POSITION: 11, P.X: 1200, P.Y: 300, P.HP: 7000, P.DAMAGE: 50,
                                           P.BURIEDNESS: 20}),
        m.EntityData(Entity.REFUGE, 11, {P.BROKENNESS: 0, P.TEMPERATURE: 20}),
    ], hearing=[m.AKSpeak(21, 0, 1, b"\x01")]))
    assert first.me == HumanView(20, "police", 10, 150.0, 200.0, 10000, 0, 0)
    assert first.changes == {
        10: RoadView(10, (30,)),
        11: BuildingView(11, brokenness=0, fieryness=0, temperature=20.0),
        30: BlockadeView(30, 10, 400.0, 450.0, (300.0, 400.0, 500.0, 400.0, 500.0, 500.0), 12),
        40: HumanView(40, "civilian", 11, 1200.0, 300.0, 7000, 50, 20),
    }
    assert first.heard == (Heard(21, 1, b"\x01"),) and first.deleted == ()
    # the next ChangeSet names only what changed: the rest is remembered
    second = perceiver.observe(sense(2, [
        m.EntityData(Entity.BLOCKADE, 30, {P.REPAIR_COST: 5}),
        m.EntityData(Entity.CIVILIAN, 40, {P.BURIEDNESS: 19}),
    ]))
    assert second.changes[30] == BlockadeView(30, 10, 400.0, 450.0, (300.0, 400.0, 500.0, 400.0, 500.0, 500.0), 5)
    assert second.changes[40].buriedness == 19 and second.changes[40].hp == 7000
    assert 10 not in second.changes and second.me.x == 150.0


def test_blockades_gone_from_a_seen_road_or_deleted_are_reported():
    perceiver = Perceiver(20, ENTITIES, CONFIG)
    perceiver.observe(sense(1, [m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: (30, 31, 32)}),
                                m.EntityData(Entity.BLOCKADE, 30, {P.POSITION: 10}),
                                m.EntityData(Entity.BLOCKADE, 31, {P.POSITION: 10}),
                                m.EntityData(Entity.BLOCKADE, 32, {P.POSITION: 10})]))
    observation = perceiver.observe(sense(2, [m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: (31,)})],
                                          deletes=[32]))
    assert observation.deleted == (30, 32)
    assert observation.changes == {10: RoadView(10, (31,))}
    again = perceiver.observe(sense(3, [m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: ()})]))
    assert again.deleted == (31,)  # 30 and 32 were reported already


def test_a_deleted_blockade_is_reported_once():
    perceiver = Perceiver(20, ENTITIES, CONFIG)
    perceiver.observe(sense(1, [m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: (30, 31)}),
                                m.EntityData(Entity.BLOCKADE, 30, {P.POSITION: 10}),
                                m.EntityData(Entity.BLOCKADE, 31, {P.POSITION: 10})]))
    assert perceiver.observe(sense(2, deletes=[30])).deleted == (30,)  # the road is not in sight
    later = perceiver.observe(sense(3, [m.EntityData(Entity.ROAD, 10, {P.BLOCKADES: (31,)})]))
    assert later.deleted == () and later.changes == {10: RoadView(10, (31,))}


def test_undefined_property_falls_back_and_unplaced_humans_are_not_shown():
    perceiver = Perceiver(20, ENTITIES, CONFIG)
    observation = perceiver.observe(sense(1, [
        m.EntityData(Entity.POLICE_FORCE, 20, {P.HP: None}),  # undefined: HP unknown -> full
        m.EntityData(Entity.CIVILIAN, 41, {P.HP: 9000}),  # no position: nothing to show yet
    ]))
    assert observation.me.hp == 10000
    assert 41 not in observation.changes


def test_subscriptions_follow_the_comms_config():
    perceiver = Perceiver(20, ENTITIES, CONFIG)
    perceiver.sent([Subscribe((1, 2))])  # more than comms.channels.max.platoon: refused
    assert perceiver.observe(sense(1)).subscribed == ()
    perceiver.sent([Subscribe((2,))])
    assert perceiver.observe(sense(2)).subscribed == (2,)
    perceiver.sent([Subscribe((0,))])  # voice is no radio channel: refused, (2,) kept
    assert perceiver.observe(sense(3)).subscribed == (2,)


def test_unknown_agent_and_unknown_command():
    with pytest.raises(ValueError, match="agent 99 is not among the entities"):
        Perceiver(99, ENTITIES, CONFIG)
    with pytest.raises(TypeError, match="not a command of the agent API"):
        to_kernel_command("extinguish", agent_id=20, time=3)
