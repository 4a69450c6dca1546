"""A client for the real RoboCup Rescue (RCRS) kernel: the same agents that run in
the bundled simulator, driven over the kernel's protobuf protocol.

Layers, each handing the next a finished value:

* :mod:`~rcrs_adapter.kernel.rcrs_pb2` (generated from ``rcrs.proto``, written from
  SPEC section 6) and :mod:`~rcrs_adapter.kernel.urns`: the wire schema and numbers;
* :mod:`~rcrs_adapter.kernel.framing`: 4-byte big-endian length + one MessageProto;
* :mod:`~rcrs_adapter.kernel.messages`: the control messages and commands as small
  frozen dataclasses, built from and parsed to MessageProto;
* :mod:`~rcrs_adapter.kernel.translate`: kernel entities and ChangeSets <-> the
  agent API's StaticMap and Observation; our commands -> AK messages;
* :mod:`~rcrs_adapter.kernel.client`: one connection per agent entity, every agent
  run every cycle inside the think time.

Needs the ``protobuf`` package (the ``kernel`` extra). Like the rest of the
simulator side, nothing here imports TAEMS: agent sets are resolved by name.
"""
