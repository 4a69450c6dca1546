"""Protobuf wire format by hand, from the encoding rules and SPEC section 6's field
numbers only (nothing here imports the generated schema), so a frame built here
checks the schema instead of agreeing with it.

Wire types: 0 varint, 1 64-bit, 2 length-delimited, 5 32-bit. A field's key is
``(number << 3) | wire_type``. proto3 leaves out scalar fields holding their
default unless they are members of a oneof; repeated scalars are packed.
"""

from __future__ import annotations

import struct


def varint(value: int) -> bytes:
    """Base-128 varint; negative int32 values take ten bytes (two's complement in 64 bits)."""
    if value < 0:
        value += 1 << 64
    out = bytearray()
    while True:
        byte = value & 0x7F
        value >>= 7
        if value:
            out.append(byte | 0x80)
        else:
            out.append(byte)
            return bytes(out)


def key(number: int, wire_type: int) -> bytes:
    return varint((number << 3) | wire_type)


def int_field(number: int, value: int, *, oneof: bool = False) -> bytes:
    """An int32 or bool field (varint); omitted at 0 unless in a oneof."""
    if value == 0 and not oneof:
        return b""
    return key(number, 0) + varint(int(value))


def bytes_field(number: int, payload: bytes) -> bytes:
    """A length-delimited field: bytes, string, sub-message or packed list."""
    return key(number, 2) + varint(len(payload)) + payload


def string_field(number: int, text: str) -> bytes:
    return bytes_field(number, text.encode("utf-8"))


def double_field(number: int, value: float, *, oneof: bool = False) -> bytes:
    if value == 0 and not oneof:
        return b""
    return key(number, 1) + struct.pack("<d", value)


def packed_ints(number: int, values: list[int]) -> bytes:
    """A packed repeated int32 (omitted when empty)."""
    if not values:
        return b""
    return bytes_field(number, b"".join(varint(v) for v in values))


def int_list(values: list[int]) -> bytes:
    """IntListProto {1: repeated int32 values}."""
    return packed_ints(1, values)


# --- the RCRS messages (SPEC section 6) ---------------------------------------------------
#: MessageComponentProto's oneof members and their field numbers.
COMPONENT = {
    "changeSet": 1, "commandList": 2, "config": 3, "entity": 4, "entityID": 5, "entityIDList": 6,
    "entityList": 7, "floatList": 8, "intValue": 9, "intList": 10, "rawData": 11, "stringValue": 12,
    "stringList": 13,
}


def comp_int(kind: str, value: int) -> bytes:
    """A component holding an int32 member (intValue 9 or entityID 5)."""
    return int_field(COMPONENT[kind], value, oneof=True)


def comp_bytes(kind: str, payload: bytes) -> bytes:
    """A component holding a length-delimited member (lists, rawData, strings, messages)."""
    return bytes_field(COMPONENT[kind], payload)


def message(urn: int, components: dict[int, bytes]) -> bytes:
    """MessageProto {1: urn; 2: map<int32, MessageComponentProto> components}; a map
    is a repeated entry message {1: key, 2: value}, written here in key order."""
    out = int_field(1, urn)
    for component_urn in sorted(components):
        entry = int_field(1, component_urn) + bytes_field(2, components[component_urn])
        out += bytes_field(2, entry)
    return out


def frame(payload: bytes) -> bytes:
    """4-byte big-endian length, then the payload."""
    return struct.pack(">I", len(payload)) + payload


def property_int(urn: int, value: int) -> bytes:
    """PropertyProto {1: urn, 2: defined, 3: intValue (oneof)}."""
    return int_field(1, urn) + int_field(2, 1) + int_field(3, value, oneof=True)


def property_int_list(urn: int, values: list[int]) -> bytes:
    """PropertyProto with 7: intList (oneof, present even when empty)."""
    return int_field(1, urn) + int_field(2, 1) + bytes_field(7, int_list(values))


def edge(start_x: int, start_y: int, end_x: int, end_y: int, neighbour: int = 0) -> bytes:
    """EdgeProto {1: startX, 2: startY, 3: endX, 4: endY, 5: neighbour}."""
    return (int_field(1, start_x) + int_field(2, start_y) + int_field(3, end_x) + int_field(4, end_y)
            + int_field(5, neighbour))


def property_edges(urn: int, edges: list[bytes]) -> bytes:
    """PropertyProto with 9: edgeList = EdgeListProto {1: repeated EdgeProto}."""
    return int_field(1, urn) + int_field(2, 1) + bytes_field(9, b"".join(bytes_field(1, e) for e in edges))


def entity(urn: int, entity_id: int, properties: list[bytes]) -> bytes:
    """EntityProto {1: urn, 2: entityID, 3: repeated PropertyProto}."""
    return int_field(1, urn) + int_field(2, entity_id) + b"".join(bytes_field(3, p) for p in properties)


def config(data: dict[str, str]) -> bytes:
    """ConfigProto {1: map<string, string> data}, entries in key order."""
    return b"".join(bytes_field(1, string_field(1, k) + string_field(2, v)) for k, v in sorted(data.items()))


def entity_change(entity_id: int, urn: int, properties: list[bytes]) -> bytes:
    """ChangeSetProto.EntityChangeProto {1: entityID, 2: urn, 3: repeated PropertyProto}."""
    return int_field(1, entity_id) + int_field(2, urn) + b"".join(bytes_field(3, p) for p in properties)


def change_set(changes: list[bytes], deletes: list[int]) -> bytes:
    """ChangeSetProto {1: repeated EntityChangeProto changes, 2: repeated int32 deletes}."""
    return b"".join(bytes_field(1, c) for c in changes) + packed_ints(2, deletes)
