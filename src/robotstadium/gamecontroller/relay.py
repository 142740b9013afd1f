"""A GameController packet a robot heard, forwarded to its teammates: a robot that missed the
packet (UDP loses some) follows the game from a teammate's copy.

`RSgc` followed by the packet's bytes, unchanged. The receiving tracker treats it as any packet:
its team, its values and its packet number are checked, so an older copy is dropped as stale.
"""

from __future__ import annotations

from robotstadium.gamecontroller.constants import GAMECONTROLLER_HEADER, HL_PACKET_SIZE_BYTES

RELAY_HEADER = b"RSgc"
RELAY_SIZE_BYTES = len(RELAY_HEADER) + HL_PACKET_SIZE_BYTES


def wrap(packet: bytes) -> bytes:
    """The relay datagram of a packet the robot accepted."""
    return RELAY_HEADER + bytes(packet)


def unwrap(datagram: object) -> bytes | None:
    """The packet inside a relay datagram, or None if `datagram` is none (any other kind, any size)."""
    if not isinstance(datagram, (bytes, bytearray)) or len(datagram) != RELAY_SIZE_BYTES:
        return None
    data = bytes(datagram)
    if data[:4] != RELAY_HEADER or data[4:8] != GAMECONTROLLER_HEADER:
        return None
    return data[4:]


__all__ = ["RELAY_HEADER", "RELAY_SIZE_BYTES", "wrap", "unwrap"]
