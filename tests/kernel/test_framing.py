"""Frames: 4-byte big-endian length + one MessageProto; limits and broken streams."""

from __future__ import annotations

import socket
import struct
import threading

import pytest

from rcrs_adapter.kernel.errors import FrameError, KernelClosed, KernelTimeout
from rcrs_adapter.kernel.framing import FrameReader, encode_frame, read_frame, write_frame
from rcrs_adapter.kernel.rcrs_pb2 import MessageProto
from tests.kernel import wire as w


def _frames(count: int) -> bytes:
    out = b""
    for n in range(count):
        out += w.frame(w.message(0x1301, {0x0202: w.comp_int("entityID", 100 + n),
                                          0x020E: w.comp_int("intValue", n)}))
    return out


def test_reader_cuts_a_stream_fed_one_byte_at_a_time():
    stream = _frames(3)
    reader = FrameReader()
    got = []
    for byte in stream:
        got.extend(reader.feed(bytes([byte])))
    assert [m.components[0x0202].entityID for m in got] == [100, 101, 102]
    assert reader.pending == 0


def test_reader_keeps_a_partial_frame():
    stream = _frames(2)
    reader = FrameReader()
    assert len(reader.feed(stream[:-1])) == 1
    assert reader.pending == len(stream) // 2 - 1
    assert len(reader.feed(stream[-1:])) == 1


@pytest.mark.parametrize("header,message", [
    (struct.pack(">I", 1025), "frame of 1025 bytes is larger than the limit of 1024 bytes"),
    (struct.pack(">I", 0xFFFFFFFF), "malformed frame: negative length -1"),
])
def test_reader_refuses_a_bad_length_as_soon_as_it_arrives(header, message):
    with pytest.raises(FrameError, match=message):
        FrameReader(max_bytes=1024).feed(header)  # no payload needed to decide


def test_reader_refuses_bytes_that_are_no_message():
    with pytest.raises(FrameError, match="malformed frame: 2 bytes that are no MessageProto"):
        FrameReader().feed(struct.pack(">I", 2) + b"\x0a\x05")  # a field that claims 5 bytes, has 0


def test_empty_frame_is_an_empty_message():
    (message,) = FrameReader().feed(struct.pack(">I", 0))
    assert message == MessageProto()


@pytest.fixture
def pair():
    a, b = socket.socketpair()
    yield a, b
    a.close()
    b.close()


def test_read_frame_over_a_socket(pair):
    a, b = pair
    message = MessageProto(urn=0x0117)
    write_frame(a, message)
    assert read_frame(b, timeout=5) == message
    assert encode_frame(message) == w.frame(w.message(0x0117, {}))


def test_read_frame_reports_a_stream_cut_inside_a_frame(pair):
    a, b = pair
    a.sendall(struct.pack(">I", 10) + b"\x08")
    a.close()
    with pytest.raises(KernelClosed, match=r"closed in the middle of a frame \(1 of 10 bytes\)"):
        read_frame(b, timeout=5)


def test_read_frame_times_out_instead_of_hanging(pair):
    a, b = pair
    a.sendall(struct.pack(">I", 10))  # a header, then nothing
    with pytest.raises(KernelTimeout, match="timed out waiting for a frame"):
        read_frame(b, timeout=0.2)


def test_read_frame_waits_for_a_slow_writer(pair):
    a, b = pair
    frame = encode_frame(MessageProto(urn=0x0116))

    def trickle():
        for byte in frame:
            a.sendall(bytes([byte]))

    thread = threading.Thread(target=trickle)
    thread.start()
    assert read_frame(b, timeout=5).urn == 0x0116
    thread.join()
