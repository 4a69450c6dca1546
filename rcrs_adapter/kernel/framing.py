"""Frames on the kernel's TCP stream: a 4-byte big-endian length, then that many
bytes of one serialized ``MessageProto`` (SPEC section 6).

Reading is bounded: a length above ``max_bytes`` (or with the sign bit set) is a
:class:`~rcrs_adapter.kernel.errors.FrameError` as soon as its 4 bytes arrive,
bytes that are no MessageProto are one too, and a stream that ends inside a frame
is :class:`~rcrs_adapter.kernel.errors.KernelClosed`. Nothing waits for bytes that
cannot come: the blocking helpers take a timeout, and :class:`FrameReader` never
blocks at all (it is fed what a socket had).

>>> from rcrs_adapter.kernel import rcrs_pb2
>>> message = rcrs_pb2.MessageProto(urn=0x0116)
>>> frame = encode_frame(message)
>>> frame.hex(" ")
'00 00 00 03 08 96 02'
>>> reader = FrameReader()
>>> [m.urn for m in reader.feed(frame + frame[:2])], reader.pending
([278], 2)
>>> FrameReader(max_bytes=2).feed(frame)
Traceback (most recent call last):
...
rcrs_adapter.kernel.errors.FrameError: frame of 3 bytes is larger than the limit of 2 bytes
"""

from __future__ import annotations

import socket
import struct
import time
from collections.abc import Iterator

from google.protobuf.message import DecodeError

from rcrs_adapter.kernel import rcrs_pb2
from rcrs_adapter.kernel.errors import FrameError, KernelClosed, KernelTimeout

__all__ = [
    "MAX_FRAME_BYTES",
    "serialize",
    "encode_frame",
    "decode_payload",
    "FrameReader",
    "read_frame",
    "write_frame",
]

#: Default limit on one frame's payload. The biggest message is KAConnectOK (the
#: whole map); a 10,000-area map takes a few MB.
MAX_FRAME_BYTES = 128 * 1024 * 1024
_HEADER = struct.Struct(">I")


def _varint(value: int) -> bytes:
    if value < 0:  # int32 on the wire: two's complement in 64 bits
        value += 1 << 64
    out = bytearray()
    while value > 0x7F:
        out.append((value & 0x7F) | 0x80)
        value >>= 7
    out.append(value)
    return bytes(out)


def _delimited(tag: int, body: bytes) -> bytes:
    return bytes([tag]) + _varint(len(body)) + body


def _component_bytes(component: rcrs_pb2.MessageComponentProto) -> bytes:
    kind = component.WhichOneof("component")
    if kind == "commandList":  # field 2: MessageListProto {1: repeated MessageProto}
        return _delimited(0x12, b"".join(_delimited(0x0A, serialize(c)) for c in component.commandList.commands))
    if kind == "config":  # field 3: ConfigProto {1: map<string, string>}
        entries = b"".join(
            _delimited(0x0A, _delimited(0x0A, k.encode()) + _delimited(0x12, v.encode()))
            for k, v in sorted(component.config.data.items())
        )
        return _delimited(0x1A, entries)
    return component.SerializeToString(deterministic=True)


def serialize(message: rcrs_pb2.MessageProto) -> bytes:
    """``message``'s bytes with every map in ascending key order (the protobuf
    runtime is free to order map entries as it likes): the same message gives
    the same bytes on every machine and protobuf version.

    >>> m = rcrs_pb2.MessageProto(urn=0x1301)
    >>> m.components[0x020E].intValue = 3
    >>> m.components[0x0202].entityID = 7
    >>> serialize(m).hex(" ")
    '08 81 26 12 07 08 82 04 12 02 28 07 12 07 08 8e 04 12 02 48 03'
    >>> rcrs_pb2.MessageProto.FromString(serialize(m)) == m
    True
    """
    out = bytearray(b"\x08" + _varint(message.urn) if message.urn else b"")
    for key in sorted(message.components):
        body = _component_bytes(message.components[key])
        out += _delimited(0x12, b"\x08" + _varint(key) + _delimited(0x12, body))
    return bytes(out)


def encode_frame(message: rcrs_pb2.MessageProto) -> bytes:
    """The frame carrying ``message``: its length (4 bytes, big-endian) and bytes."""
    payload = serialize(message)
    return _HEADER.pack(len(payload)) + payload


def decode_payload(payload: bytes) -> rcrs_pb2.MessageProto:
    """Parse one frame's payload; raise FrameError when it is no MessageProto.

    >>> decode_payload(bytes([0x08, 0x96, 0x02])).urn
    278
    >>> decode_payload(b"\\xff\\xff")
    Traceback (most recent call last):
    ...
    rcrs_adapter.kernel.errors.FrameError: malformed frame: 2 bytes that are no MessageProto (...)
    """
    message = rcrs_pb2.MessageProto()
    try:
        message.ParseFromString(payload)
    except DecodeError as error:
        raise FrameError(f"malformed frame: {len(payload)} bytes that are no MessageProto ({error})") from None
    return message


def _check_length(length: int, max_bytes: int) -> None:
    if length & 0x80000000:
        raise FrameError(f"malformed frame: negative length {length - (1 << 32)}")
    if length > max_bytes:
        raise FrameError(f"frame of {length} bytes is larger than the limit of {max_bytes} bytes")


class FrameReader:
    """Cuts a byte stream into messages; feed it whatever the socket returned."""

    def __init__(self, max_bytes: int = MAX_FRAME_BYTES) -> None:
        self.max_bytes = max_bytes
        self._buffer = bytearray()

    @property
    def pending(self) -> int:
        """Bytes received that do not yet make a whole frame."""
        return len(self._buffer)

    def feed(self, data: bytes) -> list[rcrs_pb2.MessageProto]:
        """Add ``data`` and return the messages now complete, in order."""
        self._buffer.extend(data)
        return list(self._frames())

    def _frames(self) -> Iterator[rcrs_pb2.MessageProto]:
        buffer = self._buffer
        while len(buffer) >= _HEADER.size:
            (length,) = _HEADER.unpack_from(buffer)
            _check_length(length, self.max_bytes)
            end = _HEADER.size + length
            if len(buffer) < end:
                return
            payload = bytes(buffer[_HEADER.size:end])
            del buffer[:end]
            yield decode_payload(payload)


def _read_exactly(sock: socket.socket, count: int, deadline: float | None, what: str) -> bytes:
    chunks = bytearray()
    while len(chunks) < count:
        if deadline is not None:
            remaining = deadline - time.monotonic()
            if remaining <= 0:
                raise KernelTimeout(f"timed out waiting for {what}")
            sock.settimeout(remaining)
        try:
            chunk = sock.recv(min(count - len(chunks), 1 << 20))
        except TimeoutError:
            raise KernelTimeout(f"timed out waiting for {what}") from None
        except OSError as error:
            raise KernelClosed(f"connection lost while reading {what}: {error.strerror or error}") from None
        if not chunk:
            if chunks:
                raise KernelClosed(f"connection closed in the middle of {what} ({len(chunks)} of {count} bytes)")
            raise KernelClosed(f"connection closed while waiting for {what}")
        chunks.extend(chunk)
    return bytes(chunks)


def read_frame(
    sock: socket.socket, *, timeout: float | None = None, max_bytes: int = MAX_FRAME_BYTES
) -> rcrs_pb2.MessageProto:
    """Read one whole frame from a blocking socket, waiting at most ``timeout``
    seconds for all of it (None: no limit)."""
    deadline = None if timeout is None else time.monotonic() + timeout
    (length,) = _HEADER.unpack(_read_exactly(sock, _HEADER.size, deadline, "a frame"))
    _check_length(length, max_bytes)
    return decode_payload(_read_exactly(sock, length, deadline, "a frame"))


def write_frame(sock: socket.socket, message: rcrs_pb2.MessageProto) -> None:
    """Send ``message`` as one frame."""
    try:
        sock.sendall(encode_frame(message))
    except OSError as error:
        raise KernelClosed(f"connection lost while sending: {error.strerror or error}") from None
