"""A deterministic, RCRS-faithful rescue simulator. Knows nothing of TAEMS."""

from rcrs_adapter.sim.api import *  # noqa: F401,F403
from rcrs_adapter.sim.api import __all__ as _api_all

__all__ = list(_api_all)
