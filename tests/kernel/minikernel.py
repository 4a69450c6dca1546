"""A small RCRS kernel for the tests: real loopback TCP, the same framing and
messages, a fixed set of agent entities and a world to sense from.

The world is the bundled simulator behind the protocol (:class:`SimWorld`): each
cycle every agent gets a KASense with its observation as a ChangeSet and what it
heard as AKSpeak commands; the commands stamped with the cycle that arrive before
the deadline go into ``RescueEnv.step`` (late or wrongly stamped ones are dropped,
as RCRS's ``WrongTimeCommandFilter`` does). Every command received is recorded.

Misbehaviours for the error tests: ``close_at`` closes every connection at that
cycle without a Shutdown; ``inject`` maps a cycle to the raw bytes sent instead of
its KASense (a malformed frame, a header announcing 2 GB, a KASense without Time),
or to None: send nothing and stay silent.
"""

from __future__ import annotations

import queue
import socket
import threading
import time
from collections.abc import Mapping
from dataclasses import dataclass, field
from typing import Any

from rcrs_adapter.kernel import messages as m
from rcrs_adapter.kernel.errors import KernelError
from rcrs_adapter.kernel.framing import FrameReader, encode_frame
from rcrs_adapter.kernel.rcrs_pb2 import MessageProto
from rcrs_adapter.kernel.translate import (
    KIND_ENTITIES,
    change_set_from_observation,
    entities_from_static_map,
    from_kernel_command,
)
from rcrs_adapter.sim.api import Observation
from rcrs_adapter.sim.env import RescueEnv


#: Silence after the last action of a cycle that ends the cycle early.
QUIET_S = 0.1


class SimWorld:
    """The bundled simulator as the world of a kernel."""

    def __init__(self, env: RescueEnv, seed: int = 1) -> None:
        self.env = env
        self.observations: dict[int, Observation] = env.reset(seed=seed)
        #: every observation the kernel sensed from, by (agent, time)
        self.sensed: dict[tuple[int, int], Observation] = {}
        self._entities: tuple[m.EntityData, ...] | None = None

    @property
    def agents(self) -> dict[int, int]:
        """Agent entity id -> entity type URN."""
        return {a: int(KIND_ENTITIES[o.me.kind]) for a, o in sorted(self.observations.items())}

    def entities(self) -> tuple[m.EntityData, ...]:
        """The connect-time world (the state at t = 1; built once)."""
        if self._entities is None:
            self._entities = entities_from_static_map(self.env.static_map,
                                                      [o.me for o in self.observations.values()])
        return self._entities

    def config(self) -> dict[str, str]:
        return dict(self.env.static_map.config)

    def sense(self, agent_id: int, t: int) -> m.KASense:
        observation = self.observations[agent_id]
        assert observation.time == t
        self.sensed[(agent_id, t)] = observation
        hearing = tuple(m.AKSpeak(h.sender, t - 1, h.channel, h.data) for h in observation.heard)
        return m.KASense(agent_id, t, change_set_from_observation(observation), hearing)

    def step(self, commands: Mapping[int, list[m.AgentCommand]]) -> None:
        actions = {a: [from_kernel_command(c) for c in commands.get(a, [])] for a in self.observations}
        self.observations = self.env.step(actions)


@dataclass
class _Connection:
    sock: socket.socket
    agent_id: int | None = None
    request_id: int | None = None
    acknowledged: bool = False
    closed: bool = False


@dataclass
class MiniKernel:
    """Serve ``world`` for ``cycles`` cycles on a free loopback port.

    The game starts once every agent entity is acknowledged and ``start_after_errors``
    KAConnectErrors were sent (a client asks for each type until it is refused).
    """

    world: SimWorld
    cycles: int = 4
    think_time_s: float = 10.0
    config_overrides: Mapping[str, str] = field(default_factory=dict)
    start_after_errors: int = 0
    close_at: int | None = None
    inject: Mapping[int, bytes | None] = field(default_factory=dict)
    startup_timeout_s: float = 60.0
    #: the agent entities handed out (None: all)
    offer: frozenset[int] | None = None
    #: (agent, time, command) as received, late ones included
    received: list[tuple[int, int, m.AgentCommand]] = field(default_factory=list)
    #: commands that reached the world, by cycle and agent
    accepted: dict[int, dict[int, list[m.AgentCommand]]] = field(default_factory=dict)
    connect_errors: int = 0
    error: BaseException | None = None

    def __post_init__(self) -> None:
        self._server = socket.create_server(("127.0.0.1", 0))
        self.port = self._server.getsockname()[1]
        self._inbox: queue.Queue[tuple[_Connection, Any]] = queue.Queue()
        self._connections: list[_Connection] = []
        self._ok_template: MessageProto | None = None
        self._free = {a: urn for a, urn in self.world.agents.items() if self.offer is None or a in self.offer}
        self._stop = threading.Event()
        self._thread = threading.Thread(target=self._main, name="minikernel", daemon=True)

    # --- life cycle ----------------------------------------------------------------------
    def __enter__(self) -> MiniKernel:
        threading.Thread(target=self._accept, name="minikernel-accept", daemon=True).start()
        self._thread.start()
        return self

    def __exit__(self, *exc: object) -> None:
        self._stop.set()
        self._thread.join(timeout=30)
        self._close_all()
        self._server.close()

    def join(self, timeout: float = 60.0) -> None:
        self._thread.join(timeout)
        assert not self._thread.is_alive(), "the mini kernel did not finish"
        if self.error is not None:
            raise self.error

    def _accept(self) -> None:
        self._server.settimeout(0.2)
        while not self._stop.is_set():
            try:
                sock, _ = self._server.accept()
            except (TimeoutError, OSError):
                continue
            connection = _Connection(sock)
            self._connections.append(connection)
            threading.Thread(target=self._read, args=(connection,), daemon=True).start()

    def _read(self, connection: _Connection) -> None:
        """Queue what arrives, one batch per recv: the commands of an agent's turn
        leave in one write, so they reach the kernel thread together, whatever the
        machine's load does to thread scheduling. None marks the end of the stream."""
        reader = FrameReader()
        while True:
            try:
                data = connection.sock.recv(1 << 20)
                batch = reader.feed(data) if data else None
            except (KernelError, OSError):
                batch = None
            self._inbox.put((connection, batch))
            if batch is None:
                connection.closed = True
                return

    def _close_all(self) -> None:
        for connection in self._connections:
            try:  # shutdown first: close() alone leaves the socket open while a reader thread waits on it
                connection.sock.shutdown(socket.SHUT_RDWR)
            except OSError:
                pass
            connection.sock.close()

    def _send(self, connection: _Connection, message: m.Message) -> None:
        try:
            connection.sock.sendall(encode_frame(m.encode(message)))
        except OSError:
            pass

    # --- the kernel -----------------------------------------------------------------------
    def _main(self) -> None:
        try:
            self._startup()
            for t in range(1, self.cycles + 1):
                if self._stop.is_set():
                    return
                if t == self.close_at:
                    self._close_all()
                    return
                self._cycle(t)
            for connection in self._agents():
                self._send(connection, m.Shutdown())
            # take what is still on its way until every agent has closed its end
            deadline = time.monotonic() + 10.0
            while any(not c.closed for c in self._agents()) and time.monotonic() < deadline:
                try:
                    connection, batch = self._inbox.get(timeout=0.1)
                except queue.Empty:
                    continue
                self._handle(connection, batch, self.cycles + 1)
            self._close_all()
        except BaseException as error:  # surfaced by join()
            self.error = error
            self._close_all()

    def _agents(self) -> list[_Connection]:
        return sorted((c for c in self._connections if c.acknowledged), key=lambda c: c.agent_id or 0)

    def _startup(self) -> None:
        deadline = time.monotonic() + self.startup_timeout_s
        while (self.connect_errors < self.start_after_errors
               or any(not c.acknowledged for c in self._connections if c.agent_id is not None)
               or not self._agents()):
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise TimeoutError("agents did not connect")
            if self._stop.is_set():
                return
            try:
                connection, batch = self._inbox.get(timeout=min(remaining, 0.2))
            except queue.Empty:
                continue
            self._handle(connection, batch, t=0)

    def _handle(self, connection: _Connection, batch: Any, t: int) -> None:
        for proto in batch or ():
            self._handle_one(connection, proto, t)

    def _handle_one(self, connection: _Connection, proto: Any, t: int) -> None:
        message = m.decode(proto)
        if isinstance(message, m.AKConnect):
            wanted = [a for a, urn in self._free.items() if urn in message.requested_types]
            if not wanted:
                self.connect_errors += 1
                self._send(connection, m.KAConnectError(message.request_id, "No more agents"))
                return
            agent_id = wanted[0]
            del self._free[agent_id]
            connection.agent_id, connection.request_id = agent_id, message.request_id
            if self._ok_template is None:  # the world is the same for everyone: encode it once
                config = {**self.world.config(), "kernel.agents.think-time": str(int(self.think_time_s * 1000)),
                          "kernel.timesteps": str(self.cycles), **self.config_overrides}
                self._ok_template = m.encode(m.KAConnectOK(0, 0, self.world.entities(), config))
            reply = MessageProto()
            reply.CopyFrom(self._ok_template)
            reply.components[m.CC.REQUEST_ID].intValue = message.request_id
            reply.components[m.CC.AGENT_ID].entityID = agent_id
            try:
                connection.sock.sendall(encode_frame(reply))
            except OSError:
                pass
        elif isinstance(message, m.AKAcknowledge):
            assert message.agent_id == connection.agent_id and message.request_id == connection.request_id
            connection.acknowledged = True
        else:
            assert connection.acknowledged, f"command before the handshake: {message}"
            self.received.append((connection.agent_id, message.time, message))
            if message.time == t and message.agent_id == connection.agent_id:
                self.accepted.setdefault(t, {}).setdefault(message.agent_id, []).append(message)

    def _cycle(self, t: int) -> None:
        agents = self._agents()
        for connection in agents:
            if t in self.inject:
                raw = self.inject[t]
                if raw is None:  # stall: say nothing until stopped
                    self._stop.wait()
                    return
                connection.sock.sendall(raw)
            else:
                self._send(connection, self.world.sense(connection.agent_id, t))
        deadline = time.monotonic() + self.think_time_s
        actions = (m.AKRest, m.AKMove, m.AKLoad, m.AKUnload, m.AKRescue, m.AKClear, m.AKClearArea)
        # RCRS waits the whole think time; to keep the tests fast this kernel stops
        # once every agent sent an action and nothing more came for QUIET_S (an
        # agent's commands of one turn leave together, so none is cut off)
        while True:
            got = self.accepted.get(t, {})
            everyone = all(any(isinstance(c, actions) for c in got.get(a.agent_id, ())) for a in agents)
            remaining = deadline - time.monotonic()
            if remaining <= 0 or self._stop.is_set():
                break
            try:
                connection, batch = self._inbox.get(timeout=min(remaining, QUIET_S if everyone else 0.2))
            except queue.Empty:
                if everyone:
                    break
                continue
            self._handle(connection, batch, t)
        self.world.step(self.accepted.get(t, {}))
