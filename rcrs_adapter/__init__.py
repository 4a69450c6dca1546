"""Rescue: a bundled RCRS-faithful simulator (:mod:`rcrs_adapter.sim`, which knows
nothing of TAEMS), the RCRS sample team as default agents, and the adapter that
drives Police Force agents with the TAEMS DTC scheduler."""

__all__: list[str] = []
