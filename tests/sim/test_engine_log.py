"""The run log replays: its blockade diffs and human rows rebuild the world."""

from __future__ import annotations

import io
import json

from rcrs_adapter.sim.api import Clear, Rest
from rcrs_adapter.sim.env import RescueEnv
from rcrs_adapter.sim.generator import generate_city, random_placements, write_scenario
from rcrs_adapter.sim.log import blockade_row, human_row
from tests.conftest import RCRS_MAPS
from tests.sim.engine_worlds import wanderer_factory


def test_replaying_the_log_rebuilds_blockades_and_humans():
    buffer = io.StringIO()
    env = RescueEnv(RCRS_MAPS / "test", agents=wanderer_factory, cycles=30, log=buffer)
    env.run(seed=4)
    lines = [json.loads(line) for line in buffer.getvalue().splitlines()]
    blockades: dict[int, list] = {}
    for line in lines[1:-1]:
        for row in line["blockades"]["created"] + line["blockades"]["changed"]:
            blockades[row[0]] = row
        for gone in line["blockades"]["deleted"]:
            del blockades[gone]
    world = env.world
    expected = {b.id: json.loads(json.dumps(blockade_row(b))) for b in world.blockades.values()}
    assert blockades == expected
    assert lines[-2]["humans"] == [json.loads(json.dumps(human_row(h)))
                                   for h in sorted(world.humans.values(), key=lambda h: h.id)]
    assert lines[-1]["type"] == "result" and lines[-1]["cycles"] == 30
    # some police work happened and was logged as accepted commands
    assert any(c["type"] in ("Clear", "ClearArea") for line in lines[1:-1] for cmds in line["commands"].values()
               for c in cmds)


def test_agents_can_put_a_trace_in_the_log():
    class Traced:
        def __init__(self, agent_id):
            self.agent_id, self.count = agent_id, 0

        def act(self, observation):
            self.count += 1
            return [Rest()]

        def trace(self):
            return {"acted": self.count}

    buffer = io.StringIO()
    env = RescueEnv(RCRS_MAPS / "test", agents=lambda agent_id, *_: Traced(agent_id), cycles=3, log=buffer)
    env.run(seed=1)
    cycles = [json.loads(line) for line in buffer.getvalue().splitlines()][1:-1]
    assert [c["traces"][str(env.agent_ids[0])] for c in cycles] == [{"acted": 1}, {"acted": 2}, {"acted": 3}]


def test_seen_blockade_cleared_is_reported_deleted():
    env = RescueEnv(RCRS_MAPS / "test")
    obs = env.reset(seed=1023)
    police = next(a for a in env.agent_ids if env.world.humans[a].kind == "police")
    obs = env.step({})
    obs = env.step({})
    agent = env.world.humans[police]
    from rcrs_adapter.sim.api import BlockadeView

    seen = [v for v in obs[police].changes.values() if isinstance(v, BlockadeView)]
    target = min(seen, key=lambda b: env.world.blockades[b.id].polygon.distance(
        __import__("shapely").Point(agent.x, agent.y)))
    for _ in range(40):
        obs = env.step({police: [Clear(target.id)]})
        if target.id not in env.world.blockades:
            break
    # removed in the cycle just simulated: this observation reports it gone, once
    assert target.id not in env.world.blockades
    assert target.id in obs[police].deleted and target.id not in obs[police].changes
    obs = env.step({})
    assert target.id not in obs[police].deleted


def test_a_generated_city_runs(tmp_path):
    city = generate_city(3, 3, seed=2)
    placements = random_placements(city, civilians=12, police=3, ambulance=2, fire=2, seed=2)
    folder = write_scenario(tmp_path / "city", city, placements)
    env = RescueEnv(folder, agents=wanderer_factory, cycles=12)
    result = env.run(seed=2)
    assert result.cycles == 12 and len(env.agent_ids) == 7
    assert sum(1 for _ in env.world.civilians()) == 12
    assert 0 < result.score_rsl21 <= 12
