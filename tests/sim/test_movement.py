"""Movement rules (SPEC 4 "Movement") on hand-made roads."""

from __future__ import annotations

import math

import numpy as np
import pytest

from rcrs_adapter.sim.api import Load, Move
from rcrs_adapter.sim.movement import CYCLE_MS, FreeSpace, MoveParams, apply_moves, draw_speeds, is_frozen
from rcrs_adapter.sim.rescue import apply_loads
from tests.sim.engine_worlds import add_box, place, strip_world

PF, AT, CIV = 501, 502, 503


def move(world, human, command, params=MoveParams()):
    return apply_moves(world, [(human, command)], params, FreeSpace(world))


def test_free_path_goes_through_edge_midpoints_to_the_destination():
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    out = move(world, PF, Move((1, 2), 35000, 2000))
    human = world.humans[PF]
    assert out.moved == [PF] and not out.rejected
    assert human.position == 2 and (human.x, human.y) == pytest.approx((35000, 2000))
    # passed the midpoint of the shared edge (20 m, 3 m)
    history = np.array(human.position_history).reshape(-1, 2)
    assert any(np.allclose(p, (20000, 3000)) for p in history)
    assert human.travel_distance == round(10000 + math.hypot(15000, 1000))


def test_speed_caps_the_distance_and_the_rest_of_the_path_is_dropped():
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    world.humans[PF].speed_mm_per_cycle = 25000
    move(world, PF, Move((1, 2, 3)))
    human = world.humans[PF]
    assert human.position == 2
    assert (human.x, human.y) == pytest.approx((35000, 3000))
    assert human.travel_distance == 25000


def test_blockade_across_the_road_is_a_wall():
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    add_box(world, 900, 2, 30000, 0, 31000, 6000)  # wall to wall
    move(world, PF, Move((1, 2, 3)))
    human = world.humans[PF]
    assert human.position == 2
    assert human.x == pytest.approx(30000 - 500, abs=1)  # stops a radius before it
    assert not is_frozen(world, human)


@pytest.mark.parametrize("gap_mm,passes", [(800, False), (1500, True)])
def test_a_gap_passes_only_if_wider_than_the_agent(gap_mm, passes):
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    add_box(world, 900, 2, 30000, gap_mm, 31000, 6000)  # leaves a gap along the bottom wall
    move(world, PF, Move((1, 2, 3)))
    assert (world.humans[PF].position == 3) is passes


def test_blocked_entry_edge_keeps_the_agent_in_its_area():
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    add_box(world, 900, 2, 20000, 0, 21000, 6000)  # covers road 2's entry edge
    move(world, PF, Move((1, 2, 3)))
    human = world.humans[PF]
    assert human.position == 1 and human.x < 20000


def test_agent_inside_a_blockade_is_frozen():
    world = strip_world(2, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    add_box(world, 900, 1, 9000, 2000, 11000, 4000)
    out = move(world, PF, Move((1, 2)))
    assert out.moved == [] and "inside a blockade" in out.rejected[PF][0].reason
    assert (world.humans[PF].x, world.humans[PF].position) == (10000, 1)


def test_bad_paths_are_rejected_with_a_reason():
    world = strip_world(3, humans=[(PF, "police", 1)])
    cases = {
        Move(()): "empty path",
        Move((1, 3)): "not adjacent",
        Move((1, 77)): "not an area",
        Move((3,)): "must start at the mover's area",
    }
    for command, reason in cases.items():
        out = move(world, PF, command)
        assert reason in out.rejected[PF][0].reason
    assert world.humans[PF].position == 1


def test_path_may_omit_the_own_area():
    world = strip_world(3, humans=[(PF, "police", 1)])
    move(world, PF, Move((2,)))
    assert world.humans[PF].position == 2


def test_a_carried_civilian_moves_with_its_ambulance():
    world = strip_world(3, humans=[(AT, "ambulance", 1), (CIV, "civilian", 1)])
    apply_loads(world, [(AT, Load(CIV))])
    move(world, AT, Move((1, 2)))
    civilian, ambulance = world.humans[CIV], world.humans[AT]
    assert civilian.position == AT and (civilian.x, civilian.y) == (ambulance.x, ambulance.y)
    assert "carried" in move(world, CIV, Move((2,))).rejected[CIV][0].reason


def test_speeds_are_drawn_per_human_around_42m_and_12m():
    world = strip_world(1, humans=[(1000 + k, "police" if k % 2 else "civilian", 1) for k in range(400)])
    draw_speeds(world, MoveParams(), np.random.default_rng(3))
    agents = np.array([h.speed_mm_per_cycle for h in world.humans.values() if h.kind == "police"])
    civilians = np.array([h.speed_mm_per_cycle for h in world.humans.values() if h.kind == "civilian"])
    assert abs(agents.mean() - 0.7 * CYCLE_MS) < 1500 and 4000 < agents.std() < 8000
    assert abs(civilians.mean() - 12000) < 100
    assert len(set(agents)) == len(agents)


def test_free_space_is_cached_until_blockades_change():
    world = strip_world(2, humans=[(PF, "police", 1)])
    add_box(world, 900, 2, 30000, 0, 31000, 6000)
    free = FreeSpace(world)
    first = free.components(2, 500.0)
    assert free.components(2, 500.0) is first and len(first) == 2
    world.remove_blockade(900)
    assert free.components(2, 500.0) is None


def test_a_road_covered_wall_to_wall_has_no_free_space():
    world = strip_world(3, humans=[(PF, "police", 1)])
    add_box(world, 900, 2, 20000, 0, 40000, 6000)  # all of road 2
    place(world, PF, 10000, 3000)
    move(world, PF, Move((1, 2, 3)))
    assert world.humans[PF].position == 1
    # standing at its edge (outside the blockade polygon, not frozen) leads nowhere either
    place(world, PF, 40000, 3000, area=2)  # on the blockade's outline
    before = world.humans[PF].travel_distance
    out = move(world, PF, Move((2, 3)))
    human = world.humans[PF]
    assert out.moved == [PF] and human.position == 2 and human.travel_distance == before and human.x == 40000


def test_a_road_with_no_free_space_at_all_holds_the_mover_without_error():
    # Regression (calib-2, cycle 59): an agent standing between two blockades that
    # together leave no free space on its road, but inside neither of them (so not
    # frozen), crashed the walk with "argmin of an empty sequence".
    world = strip_world(2, humans=[(PF, "police", 1)])
    place(world, PF, 10000, 3000)
    add_box(world, 900, 1, 0, 0, 9800, 6000)
    add_box(world, 901, 1, 10200, 0, 20000, 6000)
    free = FreeSpace(world)
    assert free.components(1, MoveParams().agent_radius_mm) == []
    assert not is_frozen(world, world.humans[PF])
    out = apply_moves(world, [(PF, Move((1, 2), 30000, 3000))], MoveParams(), free)
    human = world.humans[PF]
    assert out.moved == [PF] and not out.rejected
    assert (human.position, human.x, human.y) == (1, 10000, 3000)
    assert human.travel_distance == 0


def test_a_blockade_between_the_agent_and_its_exit_stops_it_even_with_a_way_around():
    # traffic3 pulls the agent straight toward the exit's midpoint; with that point
    # clear it plans no way around the blockade in front (the 2 m gap at the top)
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 3000, 3000)
    add_box(world, 900, 1, 9000, 0, 10000, 4000)
    move(world, PF, Move((1, 2, 3)))
    human = world.humans[PF]
    assert human.position == 1
    assert (human.x, human.y) == pytest.approx((9000 - 500, 3000), abs=1)


def test_an_exit_point_inside_debris_makes_the_agent_go_around_it():
    # traffic3's isOriginalPathOk fails on a blocked exit point: it plans a way
    # through the open part of the road (here the 2.5 m at the top of the edge)
    world = strip_world(3, humans=[(PF, "police", 1)])
    place(world, PF, 3000, 3000)
    add_box(world, 900, 1, 19000, 0, 20000, 3500)
    move(world, PF, Move((1, 2)))
    assert world.humans[PF].position == 2


def test_the_end_point_is_walked_to_in_a_straight_line():
    world = strip_world(2, humans=[(PF, "police", 1)])
    place(world, PF, 3000, 3000)
    add_box(world, 900, 1, 9000, 0, 10000, 4000)
    move(world, PF, Move((1,), 18000, 3000))
    assert (world.humans[PF].x, world.humans[PF].y) == pytest.approx((8500, 3000), abs=1)
    place(world, PF, 3000, 5000)  # along the open top the same point is reached
    move(world, PF, Move((1,), 18000, 5000))
    assert (world.humans[PF].x, world.humans[PF].y) == pytest.approx((18000, 5000), abs=1)
