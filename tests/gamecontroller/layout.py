"""Packets written byte by byte with `struct` from SPEC section 7, independent of construct.

The golden-byte tests compare the codec's output with these, so a mistake in the construct
layouts (a field swapped, a wrong width, a wrong sign) cannot hide behind a round trip.
"""

from __future__ import annotations

import struct

HL_TOP = "<4sHBBBBBBB4BBHhh"  # header .. secondaryTime: 24 bytes
HL_TEAM_HEAD = "<BBBBHB253s"  # teamNumber .. coachMessage: 260 bytes
ROBOT = "<6B"
RETURN = "<4sBBBB"
SPL_TOP = "<4sBBBBBBBBBBhh"  # 18 bytes
SPL_TEAM_HEAD = "<BBBBBBHH"  # 10 bytes


def hl_robot(penalty=0, secs=0, warnings=0, yellow=0, red=0, goalkeeper=0) -> bytes:
    return struct.pack(ROBOT, penalty, secs, warnings, yellow, red, goalkeeper)


def hl_team(number, colour, score, penalty_shot=0, single_shots=0, coach_sequence=0, coach_message=b"", players=None):
    players = players if players is not None else [hl_robot() for _ in range(11)]
    assert len(players) == 11
    head = struct.pack(HL_TEAM_HEAD, number, colour, score, penalty_shot, single_shots, coach_sequence, coach_message)
    return head + hl_robot() + b"".join(players)


def hl_packet(
    *,
    version=12,
    packet_number=0,
    players_per_team=3,
    game_type=0,
    state=0,
    first_half=1,
    kick_off_team=0,
    secondary_state=0,
    secondary_state_info=(0, 0, 0, 0),
    drop_in_team=0,
    drop_in_time=0,
    secs_remaining=600,
    secondary_time=0,
    teams=None,
) -> bytes:
    top = struct.pack(
        HL_TOP,
        b"RGme",
        version,
        packet_number,
        players_per_team,
        game_type,
        state,
        first_half,
        kick_off_team,
        secondary_state,
        *secondary_state_info,
        drop_in_team,
        drop_in_time,
        secs_remaining,
        secondary_time,
    )
    teams = teams if teams is not None else [hl_team(1, 0, 0), hl_team(2, 1, 0)]
    return top + b"".join(teams)


def return_packet(team, player, message, version=2) -> bytes:
    return struct.pack(RETURN, b"RGrt", version, team, player, message)


def spl_team(number, field_colour, keeper_colour, goalkeeper, score, penalty_shot, single_shots, budget, players):
    assert len(players) == 20
    head = struct.pack(SPL_TEAM_HEAD, number, field_colour, keeper_colour, goalkeeper, score, penalty_shot, single_shots, budget)
    return head + b"".join(struct.pack("<BB", p, s) for p, s in players)


def spl_packet(values: tuple, teams: list[bytes]) -> bytes:
    """values: packetNumber, playersPerTeam, competitionPhase, competitionType, gamePhase, state,
    setPlay, firstHalf, kickingTeam, secsRemaining, secondaryTime."""
    return struct.pack(SPL_TOP, b"RGme", 18, *values) + b"".join(teams)
