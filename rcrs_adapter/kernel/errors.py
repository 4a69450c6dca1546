"""The kernel client's exceptions, under the simulator's root :class:`SimError`
(this package knows nothing of TAEMS). Each message is one line the command line
prints as it is.

>>> isinstance(FrameError("x"), KernelError), isinstance(KernelClosed("x"), ConnectionError)
(True, True)
"""

from __future__ import annotations

from rcrs_adapter.sim.errors import SimError

__all__ = ["KernelError", "FrameError", "ProtocolError", "ConnectRefused", "KernelClosed", "KernelTimeout"]


class KernelError(SimError):
    """Root of the errors talking to an RCRS kernel."""


class FrameError(KernelError, ValueError):
    """A frame that is not a 4-byte length and one MessageProto within the limits."""


class ProtocolError(KernelError, ValueError):
    """A well-formed message the protocol does not allow here (a missing component,
    a component of the wrong type, an unexpected message)."""


class ConnectRefused(KernelError, ConnectionError):
    """No kernel listening, or the kernel refused the agent (KAConnectError)."""


class KernelClosed(KernelError, ConnectionError):
    """The kernel closed the connection without a Shutdown."""


class KernelTimeout(KernelError, TimeoutError):
    """The kernel sent nothing for longer than the timeout."""
