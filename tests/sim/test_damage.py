"""Damage progression, death and refuges (SPEC 4 "Injury")."""

from __future__ import annotations

import numpy as np
import pytest

from rcrs_adapter.sim.damage import DamageParams, Progression, admit_to_refuges, progress_damage, round_half_up
from tests.sim.engine_worlds import strip_world

CIV, CIV2, PF = 501, 502, 503


@pytest.mark.parametrize("cause,k", [("collapse", 2.5e-4), ("bury", 3.5e-5)])
def test_damage_after_n_cycles_equals_the_recurrence(cause, k):
    world = strip_world(1, humans=[(CIV, "civilian", 1)])
    setattr(world.humans[CIV], f"{cause}_damage", 15.0)
    params = DamageParams.from_config({})
    rng = np.random.default_rng(42)
    mirror = np.random.default_rng(42)  # the same stream, one normal per cycle
    d, hp = 15.0, 10000
    for _ in range(40):
        progress_damage(world, params, rng)
        noise = 0.1 + 0.01 * float(mirror.standard_normal())
        d = d + k * d * d + 0.01 + noise
        hp -= round_half_up(d)
        assert getattr(world.humans[CIV], f"{cause}_damage") == pytest.approx(d, rel=1e-12)
        assert world.humans[CIV].hp == hp


def test_noise_free_recurrence_is_exact():
    world = strip_world(1, humans=[(CIV, "civilian", 1)])
    world.humans[CIV].collapse_damage = 10.0
    params = DamageParams.from_config({"misc.injury.collapse.noise.sd": 0})
    progress_damage(world, params, np.random.default_rng(0))
    assert world.humans[CIV].collapse_damage == pytest.approx(10 + 2.5e-4 * 100 + 0.01 + 0.1)
    assert world.humans[CIV].hp == 10000 - 10


def test_several_causes_add_up_and_death_stops_everything():
    world = strip_world(1, humans=[(CIV, "civilian", 1)])
    human = world.humans[CIV]
    human.collapse_damage, human.bury_damage, human.hp = 2.0, 3.0, 8
    params = DamageParams.from_config({"misc.injury.collapse.noise.sd": 0, "misc.injury.bury.noise.sd": 0})
    assert progress_damage(world, params, np.random.default_rng(0)) == []
    assert human.hp == 8 - round_half_up(2.0 + 0.001 + 0.11 + 3.0 + 3.5e-5 * 9 + 0.11)
    died = progress_damage(world, params, np.random.default_rng(0))
    assert died == [CIV] and human.hp == 0 and not human.alive
    frozen = (human.collapse_damage, human.bury_damage)
    progress_damage(world, params, np.random.default_rng(0))
    assert (human.collapse_damage, human.bury_damage) == frozen and human.hp == 0


def test_undamaged_humans_stay_undamaged():
    world = strip_world(1, humans=[(CIV, "civilian", 1)])
    progress_damage(world, DamageParams.from_config({}), np.random.default_rng(0))
    assert world.humans[CIV].hp == 10000 and world.humans[CIV].damage == 0


def test_refuge_bed_heals_and_the_waiting_list_does_not():
    world = strip_world(1, building_over=[1], refuge=True, humans=[(CIV, "civilian", 101), (CIV2, "civilian", 101)])
    refuge = world.areas[101]
    assert refuge.is_refuge and refuge.bed_capacity == 1
    for human in world.humans.values():
        human.bury_damage = 20.0
    params = DamageParams.from_config({})
    admit_to_refuges(world)
    assert refuge.occupied_beds == [CIV] and refuge.waiting_list == [CIV2]
    progress_damage(world, params, np.random.default_rng(0))
    on_bed, waiting = world.humans[CIV], world.humans[CIV2]
    assert on_bed.hp == 10000 and on_bed.bury_damage < 20.0
    assert waiting.hp < 10000 and waiting.bury_damage > 20.0
    for _ in range(400):
        admit_to_refuges(world)
        progress_damage(world, params, np.random.default_rng(1))
        if CIV not in refuge.occupied_beds:
            break
    # healed to 0, left the bed; the waiting civilian takes it next cycle
    assert on_bed.bury_damage == 0 and CIV not in refuge.occupied_beds
    admit_to_refuges(world)
    assert refuge.occupied_beds == [CIV2]


def test_rescue_agents_in_a_refuge_are_healed_at_once():
    world = strip_world(1, building_over=[1], refuge=True, humans=[(PF, "police", 101)])
    world.humans[PF].collapse_damage = 30.0
    progress_damage(world, DamageParams.from_config({}), np.random.default_rng(0))
    assert world.humans[PF].damage == 0 and world.humans[PF].hp == 10000


def test_heal_step():
    p = Progression(k=0.0, l=1.0)
    assert p.heal(5.0, 0.5) == 3.0 and p.heal(1.0, 0.5) == 0.0 and p.step(0.0, 0.5) == 0.0
