"""Team messages: golden bytes, round trip with saturation, rejections, receiver counts, fuzz."""

from __future__ import annotations

import math
import struct

import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from robotstadium.gamecontroller.codec import PacketError
from robotstadium.gamecontroller.team_message import (
    TEAM_MESSAGE_SIZE_BYTES,
    RoleIntent,
    TeamMessage,
    TeamMessageReceiver,
    TeamMessageSender,
    decode_team_message,
    encode_team_message,
)

LAYOUT = "<4sBBBBhhhhhHBHB"


def _golden(team=5, player=2, flags=0b111, x=1234, y=-567, theta=15708, bx=-2000, by=300, age=1500, role=2, ttb=4200, seq=9):
    return struct.pack(LAYOUT, b"RStm", 1, team, player, flags, x, y, theta, bx, by, age, role, ttb, seq)


def _message(**values) -> TeamMessage:
    base = dict(
        team=5,
        player=2,
        pose_x_m=1.234,
        pose_y_m=-0.567,
        pose_theta_rad=1.5708,
        pose_valid=True,
        ball_x_m=-2.0,
        ball_y_m=0.3,
        ball_valid=True,
        ball_age_s=1.5,
        role=RoleIntent.STRIKER,
        time_to_ball_s=4.2,
        fallen=True,
        sequence=9,
    )
    return TeamMessage(**{**base, **values})


def test_layout_is_24_bytes_and_golden():
    assert struct.calcsize(LAYOUT) == TEAM_MESSAGE_SIZE_BYTES == 24
    assert encode_team_message(_message()) == _golden()
    assert decode_team_message(_golden()) == _message()


def test_saturation_and_infinity():
    message = _message(ball_age_s=math.inf, time_to_ball_s=1e9, pose_theta_rad=3 * math.pi, sequence=300)
    decoded = decode_team_message(encode_team_message(message))
    assert decoded.ball_age_s == math.inf and decoded.time_to_ball_s == math.inf
    assert abs(decoded.pose_theta_rad) == pytest.approx(math.pi, abs=2e-4) and decoded.sequence == 300 % 256
    with pytest.raises(ValueError, match="finite"):
        encode_team_message(_message(pose_x_m=math.nan))


def test_heading_at_the_limit_round_trips():
    for units in (31416, -31416):
        data = _golden(theta=units)
        assert encode_team_message(decode_team_message(data)) == data


@pytest.mark.parametrize(
    "data, reason",
    [
        (_golden()[:-1], "bad_length"),
        (_golden() + b"\0", "bad_length"),
        (b"RStx" + _golden()[4:], "bad_header"),
        (b"RStm\x02" + _golden()[5:], "bad_version"),
        (_golden(flags=0x80), "bad_value"),
        (_golden(role=99), "bad_value"),
        (_golden(player=0), "bad_value"),
        (_golden(theta=32000), "bad_value"),
        (_golden(x=20000), "bad_value"),
        (b"RSt", "too_short"),
    ],
)
def test_rejections(data, reason):
    with pytest.raises(PacketError) as info:
        decode_team_message(data)
    assert info.value.reason == reason


def test_receiver_keeps_teammates_and_counts_the_rest():
    receiver = TeamMessageReceiver(team=5, own_player=1, teammates=(1, 2, 3))
    inputs = [
        encode_team_message(_message(player=2)),
        encode_team_message(_message(player=3, role=RoleIntent.SUPPORTER)),
        encode_team_message(_message(player=1)),  # our own, looped back
        encode_team_message(_message(team=9, player=2)),  # the other team
        encode_team_message(_message(player=7)),  # not in our team
        _golden()[:20],  # wrong size
    ]
    accepted = [receiver.feed(data, 10.0) for data in inputs]
    assert [a is not None for a in accepted] == [True, True, False, False, False, False]
    assert receiver.accepted == 2
    assert dict(receiver.rejections) == {"own_message": 1, "unknown_sender": 2, "bad_length": 1}
    assert sorted(receiver.heard_from(11.0)) == [2, 3]
    # GameController packets share the channel: ignored, not counted as bad team messages
    assert receiver.feed_many([b"RGme" + bytes(684), b"RGrt\x02\x05\x01\x02"], 10.0) == []
    assert receiver.ignored_not_team == 2 and sum(receiver.rejections.values()) == 4
    assert receiver.heard_from(12.5) == {}  # nobody heard for 2 s: play alone


@settings(max_examples=1500, deadline=None)
@given(st.binary(max_size=64))
def test_fuzz_random_bytes(data):
    receiver = TeamMessageReceiver(team=5, own_player=1, teammates=(1, 2, 3))
    receiver.feed(data, 0.0)
    receiver.feed(b"RStm\x01" + data, 0.0)
    assert receiver.accepted + sum(receiver.rejections.values()) + receiver.ignored_not_team == 2


@settings(max_examples=1500, deadline=None)
@given(st.binary(min_size=19, max_size=19))
def test_fuzz_valid_frames_decode_or_are_refused_for_a_reason(body):
    try:
        message = decode_team_message(b"RStm\x01" + body)
    except PacketError as exc:
        assert exc.reason == "bad_value"
    else:
        assert encode_team_message(message) == b"RStm\x01" + body


def test_sender_stamps_and_limits_the_rate_far_under_1_mbit():
    sender = TeamMessageSender(team=5, player=3, period_s=0.2)
    sent = []
    for tick in range(1000):  # 10 s at 100 Hz
        data = sender.message_due(tick / 100, TeamMessage(team=0, player=1, role=RoleIntent.SUPPORTER))
        if data is not None:
            sent.append(decode_team_message(data))
    assert len(sent) == 50 and [m.sequence for m in sent[:3]] == [0, 1, 2]
    assert all((m.team, m.player) == (5, 3) for m in sent)
    bits_per_s = len(sent) * (TEAM_MESSAGE_SIZE_BYTES + 28) * 8 / 10.0  # with UDP and IP headers
    assert bits_per_s * 3 < 10_000  # three robots: under 1 % of the rules' 1 Mbit/s
