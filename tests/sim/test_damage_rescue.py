"""Rescue, load and unload (SPEC 4 "Rescue")."""

from __future__ import annotations

from rcrs_adapter.sim.api import Load, Rescue, Unload
from rcrs_adapter.sim.damage import admit_to_refuges
from rcrs_adapter.sim.rescue import apply_loads, apply_rescues
from tests.sim.engine_worlds import strip_world

CIV, FB, FB2, AT, PF = 501, 502, 503, 504, 505


def buried_world():
    world = strip_world(2, building_over=[1], humans=[(CIV, "civilian", 101), (FB, "fire", 101),
                                                       (FB2, "fire", 101), (AT, "ambulance", 101),
                                                       (PF, "police", 1)])
    world.humans[CIV].buriedness = 3
    return world


def test_fire_brigades_stack_and_each_lowers_buriedness_by_one():
    world = buried_world()
    out = apply_rescues(world, [(FB, Rescue(CIV)), (FB2, Rescue(CIV))])
    assert world.humans[CIV].buriedness == 1 and not out.unburied
    out = apply_rescues(world, [(FB, Rescue(CIV))])
    assert world.humans[CIV].buriedness == 0 and out.unburied == [CIV]
    out = apply_rescues(world, [(FB, Rescue(CIV))])
    assert out.rejected[FB][0].reason == "rescue: target is not buried"


def test_rescue_rules_refuse_with_reasons():
    world = buried_world()
    world.humans[FB2].position = 1
    out = apply_rescues(world, [(AT, Rescue(CIV)), (FB2, Rescue(CIV)), (FB, Rescue(FB)), (FB, Rescue(9999))])
    assert out.rejected[AT][0].reason == "rescue: only a fire brigade can rescue"
    assert out.rejected[FB2][0].reason == "rescue: target is not in the agent's area"
    assert [r.reason for r in out.rejected[FB]] == ["rescue: an agent cannot rescue itself", "rescue: no human 9999"]
    assert world.humans[CIV].buriedness == 3


def test_load_needs_an_unburied_civilian_in_the_same_area():
    world = buried_world()
    out = apply_loads(world, [(AT, Load(CIV))])
    assert out.rejected[AT][0].reason == "load: target is buried"
    world.humans[CIV].buriedness = 0
    out = apply_loads(world, [(FB, Load(CIV)), (AT, Load(FB)), (AT, Load(CIV)), (AT, Load(CIV))])
    assert "only an ambulance team" in out.rejected[FB][0].reason
    assert [r.reason for r in out.rejected[AT]] == [f"load: {FB} is not a civilian", "load: already carrying a civilian"]
    assert world.humans[CIV].position == AT and world.humans[AT].carrying == CIV


def test_unload_in_a_refuge_takes_a_bed():
    world = strip_world(2, building_over=[1], refuge=True, humans=[(CIV, "civilian", 2), (AT, "ambulance", 2)])
    world.humans[CIV].collapse_damage = 10.0
    apply_loads(world, [(AT, Load(CIV))])
    at = world.humans[AT]
    at.position, at.x, at.y = 101, world.areas[101].x, world.areas[101].y
    out = apply_loads(world, [(AT, Unload()), (AT, Unload())])
    assert out.unloaded == [CIV] and out.rejected[AT][0].reason == "unload: not carrying anyone"
    civilian = world.humans[CIV]
    assert civilian.position == 101 and civilian.carried_by is None and (civilian.x, civilian.y) == (at.x, at.y)
    admit_to_refuges(world)
    assert world.areas[101].occupied_beds == [CIV]
