"""Civilians' own behaviour (SPEC 4 "Civilians")."""

from __future__ import annotations

import numpy as np

from rcrs_adapter.sim.api import Move, Rest, Speak
from rcrs_adapter.sim.civilians import HELP, OUCH, CivilianParams, civilian_commands
from rcrs_adapter.sim.index import MapIndex
from tests.sim.engine_worlds import strip_world

CIV = 501


def commands_for(world, params=CivilianParams(), seed=0):
    return civilian_commands(world, MapIndex(world), params, np.random.default_rng(seed))


def refuge_world():
    return strip_world(3, building_over=[3], refuge=True, humans=[(CIV, "civilian", 1)])


def test_unhurt_civilian_walks_to_the_nearest_refuge():
    world = refuge_world()
    (command,) = commands_for(world)[CIV]
    assert command == Move((1, 2, 3, 203, 103))


def test_a_civilian_in_the_refuge_rests():
    world = refuge_world()
    world.humans[CIV].position = 103
    assert commands_for(world)[CIV] == [Rest()]


def test_injured_civilians_rest_and_shout_ouch_about_one_cycle_in_ten():
    world = refuge_world()
    world.humans[CIV].collapse_damage = 5.0
    rng = np.random.default_rng(1)
    index = MapIndex(world)
    shouts = 0
    for _ in range(2000):
        cmds = civilian_commands(world, index, CivilianParams(), rng)[CIV]
        assert cmds[-1] == Rest()
        shouts += Speak(0, OUCH) in cmds
    assert 160 < shouts < 240


def test_buried_civilians_shout_help_and_do_not_try_to_act():
    world = refuge_world()
    world.humans[CIV].buriedness = 30
    rng = np.random.default_rng(2)
    index = MapIndex(world)
    seen = [civilian_commands(world, index, CivilianParams(), rng)[CIV] for _ in range(500)]
    assert all(c in ([], [Speak(0, HELP)]) for c in seen)
    assert 25 < sum(c == [Speak(0, HELP)] for c in seen) < 75


def test_unconscious_and_dead_civilians():
    world = refuge_world()
    world.humans[CIV].hp = 2499
    world.humans[CIV].bury_damage = 3.0
    assert commands_for(world)[CIV] == [Rest()]  # below the conscious threshold: not even shouting
    world.humans[CIV].hp = 0
    assert CIV not in commands_for(world)
