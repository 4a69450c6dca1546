"""Generated grid cities: RCRS-format output, round trips, scale."""

from __future__ import annotations

import xml.etree.ElementTree as ET
from pathlib import Path

import pytest

from rcrs_adapter.cli import main
from rcrs_adapter.sim.errors import GeneratorError, ScenarioError, UnknownConfigKey
from rcrs_adapter.sim.generator import city_roads, generate_city, grid_for, random_placements, write_scenario
from rcrs_adapter.sim.gml import GML_NAMESPACE
from rcrs_adapter.sim.scenario import SCENARIO_NAMESPACE, Placements, Refuge, Scenario, load_scenario


def area_state(world):
    return {
        a.id: (a.kind, a.edges, a.x, a.y, a.floors, a.building_code, a.bed_capacity) for a in world.areas.values()
    }


def human_state(world):
    return {h.id: (h.kind, h.position, h.x, h.y) for h in world.humans.values()}


def test_a_small_city_is_a_well_formed_rcrs_map() -> None:
    city = generate_city(3, 4, buildings_per_block=3, seed=2)
    assert len(city.roads) == city_roads(3, 4, 3) == 4 * 5 + 4 * 4 + 3 * 5 + 36
    assert len(city.buildings) == 36
    assert city.gml.problems() == []  # closed rings, shared and mutual passable edges
    ids = [*city.gml.nodes, *city.gml.edges, *city.gml.roads, *city.gml.buildings]
    assert len(ids) == len(set(ids))  # one id space, as in RCRS maps
    for building, entrance in city.entrance_of.items():
        face = city.gml.buildings[building]
        assert [d.neighbour for d in face.edges if d.neighbour is not None] == [entrance]
    world = Scenario(map=city.gml, placements=Placements(), config=load_default()).build_world(0)
    for area in world.areas.values():
        for edge in area.edges:
            if edge.neighbour is not None:
                other = world.areas[edge.neighbour]
                assert any({e.start, e.end} == {edge.start, edge.end} and e.neighbour == area.id for e in other.edges)
    assert world.areas[city.crossings[(0, 0)]].is_road


def load_default():
    from rcrs_adapter.sim.config import default_config

    return default_config()


def test_write_and_load_back_gives_the_same_world(tmp_path: Path) -> None:
    city = generate_city(2, 3, seed=5)
    placements = random_placements(city, civilians=6, police=2, ambulance=1, fire=1, seed=5)
    out = write_scenario(tmp_path / "city", city, placements, {"clear.repair.rate": 20})
    assert sorted(p.name for p in (out / "map").iterdir()) == ["map.gml", "scenario.xml"]
    assert (out / "config" / "kernel.cfg").is_file() and (out / "config" / "comms" / "comms-05-medium.cfg").is_file()
    loaded = load_scenario(out)
    assert loaded.map == city.gml
    assert loaded.placements == placements
    assert loaded.config.get_int("clear.repair.rate") == 20
    direct = Scenario(map=city.gml, placements=placements, config=loaded.config)
    for seed in (0, 1):
        assert area_state(loaded.build_world(seed)) == area_state(direct.build_world(seed))
        assert human_state(loaded.build_world(seed)) == human_state(direct.build_world(seed))


def test_output_uses_the_rcrs_namespaces(tmp_path: Path) -> None:
    city = generate_city(1, 1, seed=0)
    out = write_scenario(tmp_path / "c", city, random_placements(city, civilians=1))
    gml_root = ET.parse(out / "map" / "map.gml").getroot()
    assert gml_root.tag == f"{{{GML_NAMESPACE}}}map"
    assert [child.tag.split("}")[1] for child in gml_root] == ["nodelist", "edgelist", "buildinglist", "roadlist", "spacelist"]
    face = gml_root.find(f"{{{GML_NAMESPACE}}}buildinglist/{{{GML_NAMESPACE}}}building/{{http://www.opengis.net/gml}}Face")
    assert face is not None and {"floors", "buildingcode", "importance"} <= {k.split("}")[1] for k in face.attrib}
    scenario_root = ET.parse(out / "map" / "scenario.xml").getroot()
    assert scenario_root.tag == f"{{{SCENARIO_NAMESPACE}}}scenario"
    assert all(c.get(f"{{{SCENARIO_NAMESPACE}}}location") for c in scenario_root)


def test_config_overrides_land_in_the_files_that_define_them(tmp_path: Path) -> None:
    city = generate_city(1, 1)
    out = write_scenario(tmp_path / "c", city, Placements(), {"perception.los.max-distance": 100000, "comms.channels.0.range": 50000})
    assert "perception.los.max-distance: 100000\n" in (out / "config" / "perception.cfg").read_text()
    assert "comms.channels.0.range: 50000\n" in (out / "config" / "comms" / "comms-05-medium.cfg").read_text()
    assert "comms.channels.0.range: 30000" in (out / "config" / "comms" / "comms-01-full.cfg").read_text()  # not read
    config = load_scenario(out).config
    assert config.get_int("perception.los.max-distance") == 100000 and config.get_int("comms.channels.0.range") == 50000
    out = write_scenario(tmp_path / "d", city, Placements(), {"gis.map.max-floor": 2})  # in no file: kernel.cfg
    assert load_scenario(out).config.get_int("gis.map.max-floor") == 2
    with pytest.raises(UnknownConfigKey, match="clear.repair.rate"):
        write_scenario(tmp_path / "e", city, Placements(), {"clear.repair.rat": 1})


def test_bad_placements_and_bad_sizes(tmp_path: Path) -> None:
    city = generate_city(1, 1)
    with pytest.raises(ScenarioError, match="civilian at location 123456"):
        write_scenario(tmp_path / "a", city, Placements(civilians=(123456,)))
    with pytest.raises(ScenarioError, match="is a road, not a building"):
        write_scenario(tmp_path / "a", city, Placements(refuges=(Refuge(city.streets[0]),)))
    with pytest.raises(GeneratorError, match="no room"):
        generate_city(1, 1, block_size_m=15)
    with pytest.raises(GeneratorError):
        generate_city(0, 3)
    write_scenario(tmp_path / "b", city, Placements())
    with pytest.raises(GeneratorError, match="not empty"):
        write_scenario(tmp_path / "b", city, Placements())
    write_scenario(tmp_path / "b", city, Placements(), overwrite=True)


def test_random_placements() -> None:
    city = generate_city(4, 4, seed=1)
    placements = random_placements(city, civilians=20, police=2, ambulance=2, fire=2, refuges=2, seed=9)
    assert placements == random_placements(city, civilians=20, police=2, ambulance=2, fire=2, refuges=2, seed=9)
    refuges = [r.location for r in placements.refuges]
    assert refuges[0] == city.corner_building("bottom-right")
    x, y = city.centre(refuges[0])
    width, height = city.size_m
    assert x > width * 0.8 and y < height * 0.2
    assert not set(placements.civilians) & set(refuges)
    assert set(placements.civilians) <= set(city.buildings)
    assert set(placements.police + placements.ambulance + placements.fire) <= set(city.streets)


def test_grid_for() -> None:
    rows, cols, per_block = grid_for(1200, buildings=600)
    assert abs(city_roads(rows, cols, per_block) - 1200) < 60 and abs(rows * cols * per_block - 600) < 30
    assert grid_for(60, buildings_per_block=1)[2] == 1


def test_the_benchmark_city_is_made_and_loads_whole(tmp_path: Path) -> None:
    # its timing is benchmarks/sim.py's business; tests never assert wall times
    city = generate_city(14, 14, buildings_per_block=3, seed=1)
    placements = random_placements(city, civilians=300, police=45, ambulance=45, fire=45, seed=1)
    out = write_scenario(tmp_path / "big", city, placements)
    scenario = load_scenario(out)
    world = scenario.build_world(1)
    assert len(list(world.roads())) == 1233 and len(list(world.buildings())) == 588
    assert len(list(world.civilians())) == 300 and len(list(world.agents())) == 135


def test_cli_generate(tmp_path: Path, capsys) -> None:
    out = tmp_path / "city"
    args = ["generate", str(out), "--roads", "150", "--civilians", "9", "--police", "1", "--ambulance", "1", "--fire", "1"]
    assert main([*args, "--seed", "4", "--set", "kernel.timesteps=500"]) == 0
    assert "roads" in capsys.readouterr().out
    scenario = load_scenario(out)
    assert scenario.config.get_int("kernel.timesteps") == 500
    assert len(scenario.placements.civilians) == 9 and len(scenario.placements.refuges) == 1
    assert main(args) == 1  # not empty
    assert "not empty" in capsys.readouterr().err
    assert main(["generate", str(tmp_path / "x"), "--rows", "1", "--block-size", "10"]) == 1
    assert main(["generate", str(tmp_path / "y")]) == 2
