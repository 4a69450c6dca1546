"""RCRS config files: the syntax of SPEC section 7, the real files, defaults, overrides."""

from __future__ import annotations

import filecmp
from pathlib import Path

import pytest

from rcrs_adapter.sim.config import (
    COMMS_PRESETS,
    KNOWN_KEYS,
    Config,
    _convert,
    comms_preset,
    default_config,
    default_config_dir,
    known_key,
    load_config,
    parse_config_text,
    parse_override,
    register_keys,
)
from rcrs_adapter.sim.errors import ConfigError, SimError, UnknownConfigKey


def test_every_separator_and_comment_style() -> None:
    text = """
# a comment line
a.b: 1
c.d : two words
e.f=3
g.h = yes # trailing comment
i.j:5
k.l +: first
k.l +: second
"""
    data = parse_config_text(text)
    assert data == {"a.b": "1", "c.d": "two words", "e.f": "3", "g.h": "yes", "i.j": "5", "k.l": "first second"}


def test_include_is_relative_to_the_including_file(tmp_path: Path) -> None:
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "inner.cfg").write_text("x: 1\ny: inner\n")
    (tmp_path / "main.cfg").write_text("y: before\n!include sub/inner.cfg\nz: 3\n")
    config = load_config(tmp_path / "main.cfg")
    assert dict(config) == {"y": "inner", "x": "1", "z": "3"}


def test_commented_include_is_ignored(tmp_path: Path) -> None:
    (tmp_path / "main.cfg").write_text("#!include missing.cfg\nx: 1\n")
    assert dict(load_config(tmp_path / "main.cfg")) == {"x": "1"}


@pytest.mark.parametrize(
    ("text", "message"),
    [
        ("no separator here", "main.cfg:1: expected 'key: value'"),
        ("key:", "main.cfg:1: empty value for key 'key'"),
        (": value", "main.cfg:1: empty key"),
        ("ok: 1\n!include nowhere.cfg", "main.cfg:2: no such config file"),
        ("!include main.cfg", "!include cycle"),
    ],
)
def test_bad_files_name_file_and_line(tmp_path: Path, text: str, message: str) -> None:
    (tmp_path / "main.cfg").write_text(text + "\n")
    with pytest.raises(ConfigError) as err:
        load_config(tmp_path / "main.cfg")
    assert message in str(err.value)
    assert isinstance(err.value, SimError)


def test_the_real_config_folder_loads(rcrs_maps_dir: Path) -> None:
    config = load_config(rcrs_maps_dir / "test" / "config")
    assert config.get_int("kernel.timesteps") == 300
    assert config.get_int("kernel.startup.connect-time") == 300000  # "300000 # 5 minute startup time"
    assert config.get_float("clear.repair.rate") == 15
    assert config.get_bool("gis.map.floor-placement.random") is True  # "key=value" syntax
    assert config.get_int("comms.channels.count") == 4  # comms.cfg -> comms-05-medium
    assert config.get_list("kernel.commandfilters")[-1] == "rescuecore2.standard.kernel.SingleCommandFilter"
    assert config.get_str("resq-fire.rays.dir") == "rays"  # "key:value", read by no module
    assert len(config) > 300


def test_every_real_config_file_loads_on_its_own(rcrs_maps_dir: Path) -> None:
    files = sorted((rcrs_maps_dir / "test" / "config").rglob("*.cfg"))
    assert len(files) == 26
    for path in files:
        assert len(load_config(path)) > 0, path


def test_defaults_are_the_real_files_values(rcrs_maps_dir: Path) -> None:
    """SPEC section 4: the registered defaults are RCRS's test-map values."""
    files = load_config(rcrs_maps_dir / "test" / "config")
    checked = 0
    for key in KNOWN_KEYS.values():
        if key.default is None or "{n}" in key.name or key.name not in files:
            continue
        assert _convert(files[key.name], key.type) == _convert(key.default, key.type), key.name
        checked += 1
    assert checked > 200


def test_a_config_without_files_reads_the_defaults() -> None:
    config = Config()
    assert config.get_float("collapse.floor-height") == 7.0
    assert config.get_int("perception.los.max-distance") == 30000
    assert config.get_str("comms.channels.1.type") == "radio"
    with pytest.raises(ConfigError, match="no value for config key 'comms.channels.9.type'"):
        config.get_str("comms.channels.9.type")


def test_bundled_config_is_the_real_one(rcrs_maps_dir: Path) -> None:
    real = rcrs_maps_dir / "test" / "config"
    for path in sorted(real.rglob("*.cfg")):
        bundled = default_config_dir() / path.relative_to(real)
        assert filecmp.cmp(path, bundled, shallow=False), bundled
    assert default_config() == load_config(real)


def test_override_of_an_unknown_key_names_the_closest() -> None:
    with pytest.raises(UnknownConfigKey) as err:
        default_config().with_overrides({"perception.los.max-distanse": 100000})
    assert err.value.closest == "perception.los.max-distance"
    assert "did you mean 'perception.los.max-distance'" in str(err.value)


def test_override_of_a_key_no_module_reads_is_refused() -> None:
    with pytest.raises(UnknownConfigKey):
        default_config().with_overrides({"resq-fire.wind_speed": 3})  # in the files, read by nobody


def test_overrides_are_typed_and_patterns_match() -> None:
    config = default_config().with_overrides({"clear.repair.rate": 20, "comms.channels.7.bandwidth": "64"})
    assert config.get_int("clear.repair.rate") == 20
    assert config.get_int("comms.channels.7.bandwidth") == 64
    with pytest.raises(ConfigError, match="expected an integer"):
        default_config().with_overrides({"clear.repair.rate": "fast"})
    with pytest.raises(ConfigError, match="expected true or false"):
        default_config().with_overrides({"collapse.create-road-blockages": "maybe"})


def test_modules_register_their_keys() -> None:
    register_keys({"test.only.speed": 0.7, "test.only.{n}.name": (None, "str")}, module="tests")
    try:
        config = Config().with_overrides({"test.only.speed": "0.9", "test.only.3.name": "x"})
        assert config.get_float("test.only.speed") == 0.9
        assert Config().get_float("test.only.speed") == 0.7
        assert known_key("test.only.12.name") is not None
    finally:
        KNOWN_KEYS.pop("test.only.speed")
        KNOWN_KEYS.pop("test.only.{n}.name")
        from rcrs_adapter.sim import config as config_module

        config_module._PATTERNS.pop("test.only.{n}.name")


def test_comms_presets() -> None:
    assert len(COMMS_PRESETS) == 7
    full = default_config().with_comms_preset("comms-01-full")
    assert full.get_int("comms.channels.count") == 3
    assert full.get_int("comms.channels.1.bandwidth") == 4000
    assert "comms.channels.3.type" not in full  # the medium preset's third radio channel is gone
    assert comms_preset("comms-06-none")["comms.channels.max.platoon"] == "0"
    with pytest.raises(ConfigError, match="did you mean 'comms-05-medium'"):
        comms_preset("comms-05-medum")


def test_parse_override() -> None:
    assert parse_override("a.b=1") == ("a.b", "1")
    assert parse_override("a.b: x y") == ("a.b", "x y")
    with pytest.raises(ConfigError):
        parse_override("a.b")


def test_as_strings_merges_defaults_and_files() -> None:
    strings = Config({"clear.repair.rate": 9, "other.key": True}).as_strings()
    assert strings["clear.repair.rate"] == "9"
    assert strings["other.key"] == "true"
    assert strings["collapse.floor-height"] == "7.0"
    assert not any("{n}" in key for key in strings)
