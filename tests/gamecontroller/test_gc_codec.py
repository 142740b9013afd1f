"""Codecs: golden bytes from the hand-written layout, round trips, strict rejections, unknown values."""

from __future__ import annotations

import pytest

from robotstadium.gamecontroller.codec import (
    HL_PACKET,
    TEAM_INFO,
    PacketDecoder,
    PacketError,
    decode_game_control_data,
    decode_return_data,
    encode_game_control_data,
    encode_return_data,
)
from robotstadium.gamecontroller.constants import GameState, Penalty, ReturnMessage, SecondaryState
from robotstadium.gamecontroller.packets import GameControlData, ReturnData, RobotInfo, TeamInfo
from robotstadium.gamecontroller.spl import (
    SPL_PACKET,
    SplGameControlData,
    SplRobotInfo,
    SplTeamInfo,
    decode_spl_game_control_data,
    encode_spl_game_control_data,
)

from .layout import hl_packet, hl_robot, hl_team, return_packet, spl_packet, spl_team


def _rich_packet() -> GameControlData:
    """Every field distinct from its neighbours, so a swapped field cannot go unnoticed."""
    players0 = [RobotInfo() for _ in range(11)]
    players0[1] = RobotInfo(Penalty.PHYSICAL_CONTACT, 27, 1, 2, 0, 0)
    players0[0] = RobotInfo(goalkeeper=1)
    players1 = [RobotInfo() for _ in range(11)]
    players1[2] = RobotInfo(Penalty.SERVICE, 55, 0, 1, 1, 0)
    team0 = TeamInfo(7, 0, 3, 1, 0x0102, 9, b"hello coach", RobotInfo(penalty=Penalty.MANUAL), tuple(players0))
    team1 = TeamInfo(12, 1, 5, 2, 0xA0B0, 0, b"", RobotInfo(), tuple(players1))
    return GameControlData(
        packet_number=201,
        players_per_team=3,
        game_type=1,
        state=GameState.PLAYING,
        first_half=0,
        kick_off_team=12,
        secondary_state=SecondaryState.THROW_IN,
        secondary_state_info=(7, 1, 2, 3),
        drop_in_team=1,
        drop_in_time=300,
        secs_remaining=-17,
        secondary_time=-2,
        teams=(team0, team1),
    )


def _rich_golden() -> bytes:
    players0 = [hl_robot() for _ in range(11)]
    players0[0] = hl_robot(goalkeeper=1)
    players0[1] = hl_robot(31, 27, 1, 2, 0, 0)
    players1 = [hl_robot() for _ in range(11)]
    players1[2] = hl_robot(35, 55, 0, 1, 1, 0)
    team0 = hl_team(7, 0, 3, 1, 0x0102, 9, b"hello coach", players0)
    # the coach slot of team 0 is MANUAL: patch it into the hand layout (after 260 head bytes)
    team0 = team0[:260] + hl_robot(penalty=15) + team0[266:]
    team1 = hl_team(12, 1, 5, 2, 0xA0B0, 0, b"", players1)
    return hl_packet(
        packet_number=201,
        game_type=1,
        state=3,
        first_half=0,
        kick_off_team=12,
        secondary_state=9,
        secondary_state_info=(7, 1, 2, 3),
        drop_in_team=1,
        drop_in_time=300,
        secs_remaining=-17,
        secondary_time=-2,
        teams=[team0, team1],
    )


def test_layout_sizes_match_spec():
    assert HL_PACKET.sizeof() == 688 and TEAM_INFO.sizeof() == 332
    assert SPL_PACKET.sizeof() == 118
    assert len(_rich_golden()) == 688


def test_hl_golden_bytes_encode_and_decode():
    golden = _rich_golden()
    assert encode_game_control_data(_rich_packet()) == golden
    decoded = decode_game_control_data(golden)
    assert decoded == _rich_packet()
    assert decoded.teams[0].coach_message.rstrip(b"\0") == b"hello coach"
    assert decoded.team(12).player(3).penalty == Penalty.SERVICE
    assert decoded.team(99) is None
    assert decoded.unknown_fields == ()


def test_hl_round_trip_default():
    packet = GameControlData()
    assert decode_game_control_data(encode_game_control_data(packet)) == packet


@pytest.mark.parametrize("value", [128, 255])
def test_dropped_ball_both_values(value):
    packet = decode_game_control_data(hl_packet(kick_off_team=value))
    assert packet.dropped_ball and packet.kick_off_team_name == "DROPPED_BALL"
    assert "kick_off_team" not in packet.unknown_fields


def test_unknown_enumerations_are_kept_raw_and_flagged():
    players = [hl_robot() for _ in range(11)]
    players[4] = hl_robot(penalty=77, goalkeeper=3)
    data = hl_packet(state=9, secondary_state=42, game_type=200, first_half=5, kick_off_team=99, teams=[hl_team(1, 0, 0, players=players), hl_team(2, 33, 0)])
    packet = decode_game_control_data(data)
    assert packet.state == 9 and packet.state_name == "UNKNOWN(9)"
    assert packet.teams[0].players[4].penalty == 77
    assert set(packet.unknown_fields) == {
        "state",
        "secondary_state",
        "game_type",
        "first_half",
        "kick_off_team",
        "teams[0].players[4].penalty",
        "teams[0].players[4].goalkeeper",
        "teams[1].team_colour",
    }
    # kept raw: encoding it again gives the same bytes back
    assert encode_game_control_data(packet) == data


@pytest.mark.parametrize(
    "data, reason",
    [
        (b"", "too_short"),
        (b"RGm", "too_short"),
        (b"RGme\x0c", "too_short"),
        (b"XGme" + hl_packet()[4:], "bad_header"),
        (hl_packet(version=11), "bad_version"),
        (hl_packet(version=13), "bad_version"),
        (hl_packet()[:-1], "bad_length"),
        (hl_packet() + b"\0", "bad_length"),
        (hl_packet()[:24], "bad_length"),
        (return_packet(1, 2, 2), "bad_header"),
    ],
)
def test_hl_rejections(data, reason):
    with pytest.raises(PacketError) as info:
        decode_game_control_data(data)
    assert info.value.reason == reason


def test_not_bytes_is_a_packet_error():
    with pytest.raises(PacketError) as info:
        decode_game_control_data("RGme")  # type: ignore[arg-type]
    assert info.value.reason == "not_bytes"


def test_decoder_counts_by_reason():
    decoder = PacketDecoder(decode_game_control_data)
    inputs = [hl_packet(), b"junk", hl_packet(version=7), hl_packet()[:-3], hl_packet(), b"XXXX" + bytes(684)]
    results = [decoder.decode(d) for d in inputs]
    assert [r is not None for r in results] == [True, False, False, False, True, False]
    assert decoder.accepted == 2 and decoder.rejected == 4
    assert dict(decoder.rejections) == {"too_short": 1, "bad_header": 1, "bad_version": 1, "bad_length": 1}
    assert decoder.last_error is not None and decoder.last_error.reason == "bad_header"


def test_encode_out_of_range_raises_value_error():
    with pytest.raises(ValueError, match="out of range"):
        encode_game_control_data(GameControlData(secs_remaining=40000))
    with pytest.raises(ValueError, match="exactly 11"):
        TeamInfo(players=(RobotInfo(),))


def test_return_packet_golden_round_trip_and_rejections():
    golden = return_packet(7, 3, 2)
    assert encode_return_data(ReturnData(7, 3, ReturnMessage.ALIVE)) == golden
    assert decode_return_data(golden) == ReturnData(7, 3, 2)
    assert decode_return_data(return_packet(7, 3, 9)).unknown_fields == ("message",)
    for bad, reason in [(return_packet(7, 3, 2, version=1), "bad_version"), (golden + b"x", "bad_length"), (b"RGme" + golden[4:], "bad_header")]:
        with pytest.raises(PacketError) as info:
            decode_return_data(bad)
        assert info.value.reason == reason


def _spl_sample() -> tuple[SplGameControlData, bytes]:
    players = [SplRobotInfo(0, 0)] * 20
    players = list(players)
    players[1] = SplRobotInfo(5, 30)
    teams = (
        SplTeamInfo(5, 0, 2, 1, 2, 0, 3, 1150, tuple(players)),
        SplTeamInfo(9, 1, 3, 4, 1, 1, 0, 900, tuple([SplRobotInfo(15, 0)] + [SplRobotInfo()] * 19)),
    )
    packet = SplGameControlData(17, 7, 1, 0, 0, 5, 4, 0, 9, -3, 21, teams)
    raw_players = [(0, 0)] * 20
    raw_players[1] = (5, 30)
    golden = spl_packet(
        (17, 7, 1, 0, 0, 5, 4, 0, 9, -3, 21),
        [spl_team(5, 0, 2, 1, 2, 0, 3, 1150, raw_players), spl_team(9, 1, 3, 4, 1, 1, 0, 900, [(15, 0)] + [(0, 0)] * 19)],
    )
    return packet, golden


def test_spl_golden_and_round_trip():
    packet, golden = _spl_sample()
    assert len(golden) == 118
    assert encode_spl_game_control_data(packet) == golden
    decoded = decode_spl_game_control_data(golden)
    assert decoded == packet
    assert decoded.name_of("state") == "STANDBY" and decoded.name_of("set_play") == "KICK_IN"
    assert decoded.unknown_fields == ()


def test_spl_and_hl_never_confused():
    _, spl = _spl_sample()
    with pytest.raises(PacketError) as info:
        decode_game_control_data(spl)
    assert info.value.reason == "bad_version"
    with pytest.raises(PacketError) as info:
        decode_spl_game_control_data(hl_packet())
    assert info.value.reason == "bad_version"
    with pytest.raises(PacketError) as info:
        decode_spl_game_control_data(spl[:-1])
    assert info.value.reason == "bad_length"
