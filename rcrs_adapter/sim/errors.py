"""The simulator's exceptions: one root, :class:`SimError`, and a class per kind of
bad input. Each message names the file and the element (or key) at fault, so the
command line can print it as one line.

>>> err = ScenarioError("civilian at location 999: no such area", file="scenario.xml")
>>> str(err)
'scenario.xml: civilian at location 999: no such area'
>>> isinstance(err, ValueError)
True
"""

from __future__ import annotations

from os import PathLike

__all__ = [
    "SimError",
    "MapError",
    "ScenarioError",
    "ConfigError",
    "UnknownConfigKey",
    "GeneratorError",
]


class SimError(Exception):
    """Root of the simulator's errors. ``file`` (when known) prefixes the message."""

    def __init__(self, message: str, *, file: str | PathLike[str] | None = None) -> None:
        self.message = message
        self.file = None if file is None else str(file)
        super().__init__(f"{self.file}: {message}" if self.file else message)


class MapError(SimError, ValueError):
    """A malformed or inconsistent ``map.gml``."""


class ScenarioError(SimError, ValueError):
    """A malformed ``scenario.xml``, one naming a missing area, or a bad scenario folder."""


class ConfigError(SimError, ValueError):
    """A malformed config file, a missing ``!include``, or a value of the wrong type."""


class UnknownConfigKey(ConfigError, KeyError):
    """An override names a key no module of the simulator reads."""

    def __init__(
        self, key: str, closest: str | None, *, file: str | PathLike[str] | None = None
    ) -> None:
        self.key = key
        self.closest = closest
        hint = f" (did you mean {closest!r}?)" if closest else ""
        super().__init__(f"unknown config key {key!r}{hint}", file=file)

    def __str__(self) -> str:  # KeyError would quote the message
        return Exception.__str__(self)


class GeneratorError(SimError, ValueError):
    """Bad arguments to the map generator or the scenario writer."""
