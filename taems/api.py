"""The json-style entry points; the grammar package does the work."""

from __future__ import annotations

from typing import IO

from taems.model import TaskStructure

__all__ = ["loads", "load", "dumps", "dump", "validate"]


def loads(text: str, *, filename: str | None = None, lenient: bool = False) -> TaskStructure:
    """Parse TAEMS text into a validated :class:`TaskStructure`."""
    raise NotImplementedError("taems.grammar is being written")


def load(path_or_file: "str | IO[str]", *, lenient: bool = False) -> TaskStructure:
    """Read a TAEMS file (a path or an open text file)."""
    raise NotImplementedError


def dumps(structure: TaskStructure) -> str:
    """The canonical text of ``structure``."""
    raise NotImplementedError


def dump(structure: TaskStructure, file: IO[str]) -> None:
    """Write the canonical text of ``structure`` to ``file``."""
    file.write(dumps(structure))


def validate(structure: TaskStructure) -> TaskStructure:
    """Check ``structure``; raise a :class:`~taems.ValidationError` listing every problem."""
    raise NotImplementedError
