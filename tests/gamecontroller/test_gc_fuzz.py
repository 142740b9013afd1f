"""Fuzzing: random and mutated datagrams never crash a decoder; they decode or raise PacketError.

Some thousands of cases in all (hypothesis plus a seeded mutator), a few seconds to run.
"""

from __future__ import annotations

import random

from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from robotstadium.gamecontroller.codec import (
    PacketDecoder,
    PacketError,
    decode_game_control_data,
    decode_return_data,
    encode_game_control_data,
)
from robotstadium.gamecontroller.json_view import decode_any_packet, packet_json
from robotstadium.gamecontroller.packets import GameControlData
from robotstadium.gamecontroller.spl import SplGameControlData, decode_spl_game_control_data, encode_spl_game_control_data
from robotstadium.gamecontroller.team_message import decode_team_message

FUZZ = settings(max_examples=1500, deadline=None, suppress_health_check=[HealthCheck.too_slow])
DECODERS = (decode_game_control_data, decode_return_data, decode_spl_game_control_data, decode_team_message, decode_any_packet)

u8 = st.integers(0, 255)
#: any 682 bytes after a good header and version form a packet (every field value is kept raw)
valid_raw = st.binary(min_size=682, max_size=682).map(lambda body: b"RGme\x0c\x00" + body)


def _decode_or_packet_error(decode, data: bytes) -> object | None:
    try:
        return decode(data)
    except PacketError as exc:
        assert exc.reason in {"not_bytes", "too_short", "bad_header", "bad_version", "bad_length", "bad_value"}
        return None


@FUZZ
@given(st.binary(max_size=800))
def test_random_bytes_never_crash(data):
    for decode in DECODERS:
        _decode_or_packet_error(decode, data)


@FUZZ
@given(st.sampled_from([b"RGme\x0c\x00", b"RGme\x12", b"RGrt\x02", b"RStm\x01"]), st.binary(max_size=700))
def test_valid_prefix_then_garbage_never_crashes(prefix, tail):
    for decode in DECODERS:
        packet = _decode_or_packet_error(decode, prefix + tail)
        if packet is not None and decode is decode_any_packet:
            assert packet_json(packet)["header"] == (prefix + tail)[:4].decode("ascii")


@FUZZ
@given(valid_raw)
def test_any_field_values_round_trip(raw):
    packet = decode_game_control_data(raw)
    assert encode_game_control_data(packet) == raw
    assert decode_game_control_data(encode_game_control_data(packet)) == packet


@FUZZ
@given(valid_raw, st.data())
def test_mutated_valid_packets_decode_exactly_or_are_rejected(valid, data):
    raw = bytearray(valid)
    kind = data.draw(st.sampled_from(["flip", "truncate", "extend", "splice"]))
    if kind == "flip":
        for _ in range(data.draw(st.integers(1, 8))):
            raw[data.draw(st.integers(0, len(raw) - 1))] = data.draw(u8)
    elif kind == "truncate":
        raw = raw[: data.draw(st.integers(0, len(raw) - 1))]
    elif kind == "extend":
        raw += data.draw(st.binary(min_size=1, max_size=64))
    else:
        cut = data.draw(st.integers(0, len(raw)))
        raw = raw[:cut] + data.draw(st.binary(max_size=16)) + raw[cut + data.draw(st.integers(0, 16)) :]
    decoded = _decode_or_packet_error(decode_game_control_data, bytes(raw))
    if decoded is not None:
        # never half-read: what decodes is exactly the bytes it came from
        assert encode_game_control_data(decoded) == bytes(raw)


def test_seeded_mutator_thousands_of_cases():
    rng = random.Random(6)
    decoder = PacketDecoder(decode_any_packet)
    base = [encode_game_control_data(GameControlData(state=s)) for s in range(5)]
    base.append(encode_spl_game_control_data(SplGameControlData(state=3)))
    for _ in range(4000):
        raw = bytearray(rng.choice(base))
        for _ in range(rng.randint(1, 4)):
            op = rng.random()
            if op < 0.5 and raw:
                raw[rng.randrange(len(raw))] = rng.randrange(256)
            elif op < 0.75:
                del raw[rng.randrange(len(raw) + 1) :]
            else:
                raw += bytes(rng.randrange(256) for _ in range(rng.randint(1, 8)))
        decoder.decode(bytes(raw))
    assert decoder.accepted + decoder.rejected == 4000
    # both outcomes happen: byte flips in the body decode, broken frames are refused
    assert decoder.accepted > 300 and decoder.rejected > 300
    assert {"bad_length", "bad_header", "bad_version"} <= set(decoder.rejections)
