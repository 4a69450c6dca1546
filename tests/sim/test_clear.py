"""Clear rules (SPEC 4 "Clear") on hand-made roads."""

from __future__ import annotations

import math

import pytest
from shapely.geometry import box

from rcrs_adapter.sim.api import Clear, ClearArea
from rcrs_adapter.sim.clear import ClearParams, apply_clear_areas, apply_clears, clear_rectangle
from tests.sim.engine_worlds import add_box, place, strip_world

PF, PF2, FB = 501, 502, 503


def world_with_blockade(width_m: float, *, police=(PF,)):
    """Road 1 with one blockade 6 m tall and ``width_m`` wide at x = 8 m."""
    world = strip_world(1, humans=[(p, "police", 1) for p in police] + [(FB, "fire", 1)])
    for p in police:
        place(world, p, 7000, 3000)
    add_box(world, 900, 1, 8000, 0, 8000 + width_m * 1000, 6000)
    return world


@pytest.mark.parametrize("cost", [1, 14, 15, 16, 30, 31, 44, 90])
def test_blockade_cleared_in_ceil_cost_over_rate_cycles(cost):
    world = world_with_blockade(cost / 6.0)
    blockade = world.blockades[900]
    blockade.set_polygon(blockade.polygon, repair_cost=cost)
    params = ClearParams()
    cycles = 0
    while 900 in world.blockades:
        out = apply_clears(world, [(PF, Clear(900))], params)
        assert not out.rejected
        cycles += 1
        assert cycles < 100
    assert cycles == math.ceil(cost / params.rate_m2)
    assert world.areas[1].blockades == []


def test_two_police_stack_on_one_blockade():
    world = world_with_blockade(5.0, police=(PF, PF2))  # 30 m²
    assert world.blockades[900].repair_cost == 30
    out = apply_clears(world, [(PF, Clear(900)), (PF2, Clear(900))], ClearParams())
    assert 900 not in world.blockades
    assert out.deleted == {900}


def test_second_clear_of_a_removed_blockade_is_rejected():
    world = world_with_blockade(2.0, police=(PF, PF2))  # 12 m²: the first clear removes it
    out = apply_clears(world, [(PF, Clear(900)), (PF2, Clear(900))], ClearParams())
    assert out.rejected[PF2][0].reason == "clear: blockade already cleared this cycle"


def test_partial_clear_shrinks_toward_centroid_by_cost_ratio():
    world = world_with_blockade(10.0)  # 60 m²
    before = world.blockades[900]
    cx, cy = before.x, before.y
    (x0, y0, x1, y1) = before.polygon.bounds
    apply_clears(world, [(PF, Clear(900))], ClearParams())
    after = world.blockades[900]
    assert after.repair_cost == 45
    factor = 45 / 60
    assert after.polygon.bounds == pytest.approx(
        (cx - (cx - x0) * factor, cy - (cy - y0) * factor, cx + (x1 - cx) * factor, cy + (y1 - cy) * factor))
    assert (after.x, after.y) == pytest.approx((cx, cy))


def test_clear_out_of_range_and_by_wrong_kind_rejected():
    world = world_with_blockade(2.0)
    place(world, PF, 8000 - 10_500, 3000)  # 10.5 m from the outline: out of range
    place(world, FB, 7000, 3000)
    out = apply_clears(world, [(PF, Clear(900)), (FB, Clear(900)), (PF, Clear(12345))], ClearParams())
    reasons = [r.reason for r in out.rejected[PF]]
    assert "away (range 10 m)" in reasons[0]
    assert reasons[1] == "clear: no blockade 12345"
    assert out.rejected[FB][0].reason == "clear: only a police force can clear"
    assert world.blockades[900].repair_cost == 12
    place(world, PF, 8000 - 9_900, 3000)  # 9.9 m: in range
    assert not apply_clears(world, [(PF, Clear(900))], ClearParams()).rejected


def test_clear_rate_follows_config():
    world = world_with_blockade(5.0)  # 30 m²
    apply_clears(world, [(PF, Clear(900))], ClearParams.from_config({"clear.repair.rate": "20"}))
    assert world.blockades[900].repair_cost == 10


def test_clear_area_removes_at_most_rate_m2_along_a_4m_strip():
    world = strip_world(1, humans=[(PF, "police", 1)])
    place(world, PF, 2000, 3000)
    add_box(world, 900, 1, 4000, 0, 16000, 6000)  # 72 m², in front of the agent
    out = apply_clear_areas(world, [(PF, ClearArea(19000, 3000))], ClearParams())
    assert not out.rejected
    left = world.blockades[900]
    removed = 72 - left.polygon.area * 1e-6
    assert 14.0 <= removed <= 15.0 + 1e-6
    assert out.cleared_m2 == pytest.approx(removed)
    # the cut is the 4 m strip around y = 3 m: the debris at y in [1, 5] m begins later
    cut = box(4000, 1000, 4000 + 3500, 5000)
    assert left.polygon.intersection(cut).area < 1e6
    assert left.repair_cost == int(left.polygon.area * 1e-6)


def test_clear_area_splits_blockade_into_new_ids():
    world = strip_world(1, humans=[(PF, "police", 1)])
    place(world, PF, 2000, 3000)
    add_box(world, 900, 1, 4000, 0, 6000, 6000)  # 12 m² across the road
    out = apply_clear_areas(world, [(PF, ClearArea(19000, 3000))], ClearParams())
    assert 900 not in world.blockades and out.deleted == {900}
    assert len(out.created) == 2
    for blockade_id in out.created:
        piece = world.blockades[blockade_id]
        assert piece.road == 1 and piece.repair_cost == 2  # 2 m x 1 m each side of the strip
        assert blockade_id in world.areas[1].blockades


def test_clear_area_drops_pieces_under_one_square_metre():
    world = strip_world(1, humans=[(PF, "police", 1)])
    place(world, PF, 2000, 3000)
    add_box(world, 900, 1, 4000, 800, 5000, 5200)  # 4.4 m tall: the strip leaves 0.2 m² slivers
    out = apply_clear_areas(world, [(PF, ClearArea(19000, 3000))], ClearParams())
    assert world.blockades == {} and out.deleted == {900} and not out.created


def test_clear_rectangle_starts_510mm_behind_and_is_clipped_to_target():
    rect = clear_rectangle(1000, 1000, 1000, 4000, 10000, 2000)
    assert rect.bounds == pytest.approx((-1000, 490, 3000, 4000))
    assert clear_rectangle(5, 5, 5, 5, 10000, 2000) is None


def test_clear_area_toward_own_position_rejected():
    world = strip_world(1, humans=[(PF, "police", 1)])
    agent = world.humans[PF]
    add_box(world, 900, 1, 4000, 0, 6000, 6000)
    out = apply_clear_areas(world, [(PF, ClearArea(agent.x, agent.y))], ClearParams())
    assert "own position" in out.rejected[PF][0].reason


def test_clear_range_is_measured_to_the_outline_even_from_inside():
    # RCRS's ClearSimulator.isValid: the closest point of the outline, wherever the
    # agent stands; deep inside a 30 m blockade the outline is 12 m away: refused
    from shapely.geometry import box

    from rcrs_adapter.sim.api import Clear
    from rcrs_adapter.sim.clear import ClearParams, apply_clears
    from rcrs_adapter.sim.world import Area, Blockade, Edge, Human, World

    square = [((0, 0), (60000, 0)), ((60000, 0), (60000, 60000)), ((60000, 60000), (0, 60000)), ((0, 60000), (0, 0))]
    world = World({1: Area(1, "road", tuple(Edge(a, b) for a, b in square))},
                  {9: Human(9, "police", 1, 30000, 30000)})
    world.add_blockade(Blockade(50, 1, box(18000, 18000, 42000, 42000)))
    out = apply_clears(world, [(9, Clear(50))], ClearParams())
    assert "12.0 m away" in out.rejected[9][0].reason
    world.humans[9].x = 20000  # 2 m from the outline
    out = apply_clears(world, [(9, Clear(50))], ClearParams())
    assert not out.rejected and world.blockades[50].repair_cost == 576 - 15
