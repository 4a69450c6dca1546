"""Hypothesis strategies for TAEMS task structures (work in progress)."""

from __future__ import annotations

__all__: list[str] = []


def _hypothesis_setup_hook() -> None:
    """Called by Hypothesis at import through the ``hypothesis`` entry point."""
